#pragma once
// Text for output files: shortest round-trip numbers, CSV fields and JSON strings.
#include <string>
#include <string_view>
#include <vector>

namespace mrta::io {

/// Shortest text that reads back as the same double (std::to_chars); "nan", "inf", "-inf"
/// for non-finite values. 0.1 -> "0.1", 300.0 -> "300", 1e-7 -> "1e-07".
std::string format_number(double value);

/// One CSV field (RFC 4180): quoted, with quotes doubled, when it holds a comma, a quote or
/// a line break; as is otherwise.
std::string csv_field(std::string_view text);

/// One CSV row of already formatted fields, comma separated, ending in "\n".
std::string csv_row(const std::vector<std::string>& fields);

/// A JSON string literal with its quotes: `"`, `\` and control characters escaped
/// (\n, \t, ... or \u00XX); other bytes, UTF-8 included, pass through.
std::string json_string(std::string_view text);

}  // namespace mrta::io
