#pragma once
// A YAML input file from disk to a tree, with the protections every input gets
// (docs/robustness.md): a size cap, located syntax errors and a bound on the tree that aliases
// can make of a small text.
#include "mrta/core/stop_token.hpp"

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace mrta::io {

/// What kind of file a loader reads: its name in messages and its size cap.
struct DocumentKind {
  const char* noun;          ///< "scenario", "study": "cannot read study: no such file"
  std::uintmax_t max_bytes;  ///< larger files (and texts) are refused before parsing
};

/// Nodes of the tree once its aliases are expanded, for a text of `bytes` bytes: 1,000,000,
/// or two per byte when that is more (an alias-free tree has at most about one per byte).
std::size_t node_budget(std::size_t bytes);

/// Bytes of all scalars of the tree once its aliases are expanded: 16 MiB, or two per byte of
/// the text when that is more.
std::size_t scalar_budget(std::size_t bytes);

/// Deeper nesting is refused, in the text (yaml-cpp's own limit) and through aliases alike.
inline constexpr int kMaxYamlDepth = 500;

/// The whole file at `path`. Throws mrta::InputError naming `path` when it is missing, is not
/// a regular file, is larger than `kind.max_bytes` (checked before reading) or cannot be read.
std::string read_document(const std::string& path, const DocumentKind& kind);

/// Throws mrta::InputError naming `source` when `text` is larger than `kind.max_bytes`.
void check_document_size(const std::string& text, const std::string& source, const DocumentKind& kind);

/// Parses `text` into a tree. Throws mrta::InputError naming `source` for a text over
/// `kind.max_bytes`, a YAML syntax error (at its line and column), and a tree that, its
/// aliases expanded, exceeds node_budget, scalar_budget or kMaxYamlDepth (at the value whose
/// aliases did it). Polls `stop` while walking the tree.
YAML::Node parse_document(const std::string& text, const std::string& source, const DocumentKind& kind,
                          StopToken stop = {});

/// Throws mrta::InputError "SOURCE:LINE:COL: message", or "SOURCE: message" for a null mark.
[[noreturn]] void throw_at(const std::string& source, const YAML::Mark& mark, const std::string& message);

/// Runs `read`, turning a YAML::Exception it lets through into mrta::InputError at its mark: a
/// safety net, as every expected case is reported by the readers with a clearer message.
template <class Read>
auto with_yaml_errors_located(const std::string& source, Read&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const YAML::Exception& e) {
    throw_at(source, e.mark, e.msg);
  }
}

}  // namespace mrta::io
