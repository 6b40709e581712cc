#pragma once
// A small streaming JSON writer: commas and indentation are its business, not the caller's.
#include <cstdint>
#include <ostream>
#include <string_view>
#include <vector>

namespace mrta::io {

/// Writes one JSON value to a stream as it is built:
///   JsonWriter j(out); j.begin_object().key("runs").value(3).key("ok").value(true).end_object();
/// gives {"runs": 3, "ok": true} (pretty printed when indent > 0). Non-finite doubles are
/// written as null (JSON has no NaN). Misuse (a value where a key is due, unbalanced
/// end_*) throws std::logic_error.
class JsonWriter {
 public:
  /// Writes to `out`; `indent` spaces per level, 0 for one line.
  explicit JsonWriter(std::ostream& out, int indent = 2);

  /// Opens an object.
  JsonWriter& begin_object();
  /// Closes the innermost object.
  JsonWriter& end_object();
  /// Opens an array.
  JsonWriter& begin_array();
  /// Closes the innermost array.
  JsonWriter& end_array();
  /// The key of the next member of the innermost object.
  JsonWriter& key(std::string_view name);

  /// A string value.
  JsonWriter& value(std::string_view text);
  /// A string value (keeps string literals from converting to bool).
  JsonWriter& value(const char* text) { return value(std::string_view(text)); }
  /// A number in shortest round-trip form; null when not finite.
  JsonWriter& value(double number);
  /// An integer.
  JsonWriter& value(std::int64_t number);
  /// An unsigned integer (seeds).
  JsonWriter& value(std::uint64_t number);
  /// An integer.
  JsonWriter& value(int number) { return value(static_cast<std::int64_t>(number)); }
  /// true or false.
  JsonWriter& value(bool flag);
  /// null.
  JsonWriter& null();

  /// True when every opened object and array was closed and one value was written.
  bool complete() const { return stack_.empty() && wrote_root_; }

 private:
  enum class Frame { Object, Array };
  void before_value();
  void open(Frame frame, char bracket);
  void close(Frame frame, char bracket);
  void newline();

  std::ostream& out_;
  int indent_;
  std::vector<Frame> stack_;
  std::vector<bool> has_items_;  ///< parallel to stack_
  bool key_pending_ = false;
  bool wrote_root_ = false;
};

}  // namespace mrta::io
