#pragma once
// A JSON text parsed to a compact tree in which every value keeps its line and column, for
// readers that must name the place of an error. Strict JSON (RFC 8259): no comments, no
// trailing commas, no NaN. Large machine-written files (round dumps of tens of MB) parse in a
// small fraction of the time and memory a general YAML parser takes, as the tree is a few flat
// arrays rather than a node object per value.
#include "mrta/core/stop_token.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace YAML {
class Node;
}

namespace mrta::io {

class JsonDocument;

/// One value of a JsonDocument: a cheap handle, valid while its document lives.
class JsonValue {
 public:
  enum class Kind : std::uint8_t { Null, Bool, Number, String, Array, Object };

  Kind kind() const;
  bool is_null() const { return kind() == Kind::Null; }
  bool is_array() const { return kind() == Kind::Array; }
  bool is_object() const { return kind() == Kind::Object; }
  /// 1-based line and column of the value's first character.
  int line() const;
  int column() const;

  /// A Bool's value.
  bool boolean() const;
  /// A String's text (escapes resolved), or a Number's text as written.
  std::string_view text() const;
  /// True for a Number written without fraction or exponent ("-12", not "12.0" or "1e3").
  bool integral() const;

  /// Items of an Array, members of an Object; 0 for a scalar.
  std::size_t size() const;
  /// Item `i` of an Array.
  JsonValue item(std::size_t i) const;
  /// Key and value of member `i` of an Object (the key is a String value, for its place).
  JsonValue key(std::size_t i) const;
  JsonValue value(std::size_t i) const;
  /// The value of the first member named `name` of an Object (linear in its members).
  std::optional<JsonValue> find(std::string_view name) const;

  /// How the value reads in a message: "null", "a list", "a map", "true", "'12'", "the string \"x\"".
  std::string describe() const;

 private:
  friend class JsonDocument;
  JsonValue(const JsonDocument* doc, std::uint32_t index) : doc_(doc), index_(index) {}
  const JsonDocument* doc_;
  std::uint32_t index_;
};

/// A parsed JSON text (or a YAML tree brought into the same form).
class JsonDocument {
 public:
  /// Nesting deeper than this is refused.
  static constexpr int kMaxDepth = 500;

  /// Parses `text`; throws mrta::InputError "SOURCE:LINE:COL: JSON syntax error: ..." at the
  /// first character that does not fit, and for nesting over kMaxDepth. Polls `stop`.
  static JsonDocument parse(std::string_view text, const std::string& source, StopToken stop = {});
  /// The same tree of a YAML node (`parse_document`'s result): maps become objects, sequences
  /// arrays; a plain scalar is null (`~`, `null`, empty), a boolean (`true`, `false`), a
  /// number when it is written as a JSON number, else a string; a quoted scalar is a string.
  static JsonDocument from_yaml(const YAML::Node& root, StopToken stop = {});

  JsonValue root() const { return {this, 0}; }

 private:
  friend class JsonValue;
  friend class JsonParser;
  friend class YamlToJson;
  struct Node {
    JsonValue::Kind kind;
    bool flag;            // Bool: its value; Number: written as an integer
    std::int32_t line;    // 1-based
    std::int32_t column;  // 1-based
    std::uint32_t begin;  // String/Number: offset in text_; Array/Object: offset in kids_
    std::uint32_t count;  // String/Number: length; Array: items; Object: members
  };
  std::vector<Node> nodes_;          // nodes_[0] is the root
  std::vector<std::uint32_t> kids_;  // an Array's items, an Object's (key, value) pairs, contiguous
  std::string text_;                 // the texts of strings and numbers
};

}  // namespace mrta::io
