// The JSON tree and its parser: a recursive descent over the text, one pass, with the items of
// the containers still open kept on one shared stack and moved into the tree, contiguous, when
// their container closes.
#include "mrta/io/json_document.hpp"

#include "mrta/core/error.hpp"

#include <yaml-cpp/yaml.h>

#include <limits>
#include <utility>
#include <vector>

namespace mrta::io {

using Kind = JsonValue::Kind;

// ---- values ----

Kind JsonValue::kind() const { return doc_->nodes_[index_].kind; }
int JsonValue::line() const { return doc_->nodes_[index_].line; }
int JsonValue::column() const { return doc_->nodes_[index_].column; }
bool JsonValue::boolean() const { return doc_->nodes_[index_].flag; }
bool JsonValue::integral() const { return kind() == Kind::Number && doc_->nodes_[index_].flag; }

std::string_view JsonValue::text() const {
  const auto& n = doc_->nodes_[index_];
  if (n.kind != Kind::String && n.kind != Kind::Number) return {};
  return std::string_view(doc_->text_).substr(n.begin, n.count);
}

std::size_t JsonValue::size() const {
  const auto& n = doc_->nodes_[index_];
  return n.kind == Kind::Array || n.kind == Kind::Object ? n.count : 0;
}

JsonValue JsonValue::item(std::size_t i) const { return {doc_, doc_->kids_[doc_->nodes_[index_].begin + i]}; }
JsonValue JsonValue::key(std::size_t i) const { return {doc_, doc_->kids_[doc_->nodes_[index_].begin + 2 * i]}; }
JsonValue JsonValue::value(std::size_t i) const { return {doc_, doc_->kids_[doc_->nodes_[index_].begin + 2 * i + 1]}; }

std::optional<JsonValue> JsonValue::find(std::string_view name) const {
  if (!is_object()) return std::nullopt;
  for (std::size_t i = 0; i < size(); ++i)
    if (key(i).text() == name) return value(i);
  return std::nullopt;
}

std::string JsonValue::describe() const {
  switch (kind()) {
    case Kind::Null:
      return "null";
    case Kind::Bool:
      return boolean() ? "true" : "false";
    case Kind::Number:
      return std::string("'").append(text()).append("'");
    case Kind::String:
      return std::string("the string \"").append(text()).append("\"");
    case Kind::Array:
      return "a list";
    case Kind::Object:
      break;
  }
  return "a map";
}

// ---- parsing ----

namespace {

// Scans a number as JSON writes it from s[i]: on success i is past it, `integral` tells a
// number without fraction or exponent, and the result is null; else i is where it went wrong
// and the result says what.
const char* scan_number(std::string_view s, std::size_t& i, bool& integral) {
  const auto digits = [&] {
    const std::size_t from = i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
    return i - from;
  };
  if (i < s.size() && s[i] == '-') ++i;
  if (i < s.size() && s[i] == '0') {
    ++i;
    if (i < s.size() && s[i] >= '0' && s[i] <= '9') return "a number has a leading zero";
  } else if (digits() == 0) {
    return "a number needs digits";
  }
  integral = true;
  if (i < s.size() && s[i] == '.') {
    ++i;
    integral = false;
    if (digits() == 0) return "a number needs digits after '.'";
  }
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    integral = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (digits() == 0) return "a number needs digits in its exponent";
  }
  return nullptr;
}

}  // namespace

class JsonParser {
 public:
  JsonParser(std::string_view text, const std::string& source, StopToken stop, JsonDocument& doc)
      : s_(text), source_(source), stop_(stop), doc_(doc) {}

  void run() {
    if (s_.size() >= std::numeric_limits<std::uint32_t>::max()) fail_here("the text is too large");
    doc_.nodes_.reserve(s_.size() / 8 + 1);
    doc_.kids_.reserve(s_.size() / 8 + 1);
    if (s_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = line_start_ = 3;  // a byte-order mark
    skip_space();
    if (at_end()) fail_here("the text is empty");
    const std::uint32_t root = value(0);
    (void)root;  // always node 0: the first value made
    skip_space();
    if (!at_end()) fail_here("unexpected text after the document's value");
  }

 private:
  // Errors are raised at the current position, whose line is always known.
  [[noreturn]] void fail_here(const std::string& message) const {
    throw InputError(source_, line_, static_cast<int>(pos_ - line_start_) + 1, "JSON syntax error: " + message);
  }

  bool at_end() const { return pos_ >= s_.size(); }

  void skip_space() {
    while (pos_ < s_.size()) {
      const char c = s_[pos_];
      if (c == '\n') {
        ++line_;
        line_start_ = ++pos_;
      } else if (c == ' ' || c == '\t' || c == '\r') {
        ++pos_;
      } else {
        return;
      }
    }
  }

  std::uint32_t make(Kind kind) {
    if ((doc_.nodes_.size() & 4095) == 0) stop_.throw_if_requested();
    doc_.nodes_.push_back({kind, false, line_, static_cast<std::int32_t>(pos_ - line_start_) + 1, 0, 0});
    return static_cast<std::uint32_t>(doc_.nodes_.size() - 1);
  }

  std::uint32_t value(int depth) {
    if (at_end()) fail_here("the text ends where a value is expected");
    switch (s_[pos_]) {
      case '{':
        return container(depth, true);
      case '[':
        return container(depth, false);
      case '"':
        return string();
      case 't':
        return literal("true", Kind::Bool, true);
      case 'f':
        return literal("false", Kind::Bool, false);
      case 'n':
        return literal("null", Kind::Null, false);
      default:
        break;
    }
    const char c = s_[pos_];
    if (c == '-' || (c >= '0' && c <= '9')) return number();
    fail_here(std::string("unexpected ") + shown(c) + " where a value is expected");
  }

  static std::string shown(char c) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return "control character";
    return std::string("'") + c + "'";
  }

  std::uint32_t literal(std::string_view word, Kind kind, bool flag) {
    if (s_.substr(pos_, word.size()) != word) fail_here("unexpected word where a value is expected");
    const std::uint32_t n = make(kind);
    doc_.nodes_[n].flag = flag;
    pos_ += word.size();
    return n;
  }

  std::uint32_t number() {
    const std::uint32_t n = make(Kind::Number);
    const std::size_t begin = pos_;
    bool integral = true;
    if (const char* wrong = scan_number(s_, pos_, integral)) fail_here(wrong);
    auto& node = doc_.nodes_[n];
    node.flag = integral;
    node.begin = static_cast<std::uint32_t>(doc_.text_.size());
    node.count = static_cast<std::uint32_t>(pos_ - begin);
    doc_.text_.append(s_.substr(begin, pos_ - begin));
    return n;
  }

  static void append_utf8(std::string& out, std::uint32_t cp) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xc0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3f));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xe0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3f));
      out += static_cast<char>(0x80 | (cp & 0x3f));
    } else {
      out += static_cast<char>(0xf0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3f));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3f));
      out += static_cast<char>(0x80 | (cp & 0x3f));
    }
  }

  std::uint32_t hex4() {
    if (s_.size() - pos_ < 4) fail_here("a \\u escape needs four hex digits");
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i, ++pos_) {
      const char c = s_[pos_];
      v <<= 4;
      if (c >= '0' && c <= '9')
        v |= static_cast<std::uint32_t>(c - '0');
      else if (c >= 'a' && c <= 'f')
        v |= static_cast<std::uint32_t>(c - 'a' + 10);
      else if (c >= 'A' && c <= 'F')
        v |= static_cast<std::uint32_t>(c - 'A' + 10);
      else
        fail_here("a \\u escape needs four hex digits");
    }
    return v;
  }

  std::uint32_t string() {
    const std::uint32_t n = make(Kind::String);
    std::string& out = doc_.text_;
    const std::size_t begin = out.size();
    ++pos_;  // the opening quote
    for (;;) {
      const std::size_t run = pos_;
      while (pos_ < s_.size() && s_[pos_] != '"' && s_[pos_] != '\\' && static_cast<unsigned char>(s_[pos_]) >= 0x20)
        ++pos_;
      out.append(s_.substr(run, pos_ - run));
      if (at_end()) fail_here("the text ends inside a string");
      const char c = s_[pos_];
      if (c == '"') {
        ++pos_;
        break;
      }
      if (c != '\\') fail_here("a string holds a raw control character (write it as an escape)");
      ++pos_;
      if (at_end()) fail_here("the text ends inside a string");
      const char e = s_[pos_++];
      switch (e) {
        case '"':
          out += '"';
          break;
        case '\\':
          out += '\\';
          break;
        case '/':
          out += '/';
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u': {
          std::uint32_t cp = hex4();
          if (cp >= 0xd800 && cp < 0xdc00 && s_.substr(pos_, 2) == "\\u") {
            const std::size_t back = pos_;
            pos_ += 2;
            const std::uint32_t low = hex4();
            if (low >= 0xdc00 && low < 0xe000)
              cp = 0x10000 + ((cp - 0xd800) << 10) + (low - 0xdc00);
            else
              pos_ = back;  // a lone high surrogate, kept as it is
          }
          append_utf8(out, cp);
          break;
        }
        default:
          --pos_;
          fail_here("unknown escape '\\" + std::string(1, e) + "' in a string");
      }
    }
    auto& node = doc_.nodes_[n];
    node.begin = static_cast<std::uint32_t>(begin);
    node.count = static_cast<std::uint32_t>(out.size() - begin);
    return n;
  }

  std::uint32_t container(int depth, bool object) {
    if (depth >= JsonDocument::kMaxDepth)
      fail_here("the document is nested more than " + std::to_string(JsonDocument::kMaxDepth) + " levels deep");
    const std::uint32_t n = make(object ? Kind::Object : Kind::Array);
    const char close = object ? '}' : ']';
    const std::size_t mark = pending_.size();
    ++pos_;
    skip_space();
    if (!at_end() && s_[pos_] == close) {
      ++pos_;
    } else {
      for (;;) {
        if (object) {
          if (at_end() || s_[pos_] != '"')
            fail_here(at_end() ? "the text ends inside a map" : "a key must be a string");
          pending_.push_back(string());
          skip_space();
          if (at_end() || s_[pos_] != ':') fail_here("expected ':' after a key");
          ++pos_;
          skip_space();
        }
        pending_.push_back(value(depth + 1));
        skip_space();
        if (at_end()) fail_here(object ? "the text ends inside a map" : "the text ends inside a list");
        if (s_[pos_] == close) {
          ++pos_;
          break;
        }
        if (s_[pos_] != ',') fail_here(std::string("expected ',' or '") + close + "'");
        ++pos_;
        skip_space();
        if (!at_end() && s_[pos_] == close) fail_here(std::string("a trailing ',' before '") + close + "'");
      }
    }
    auto& node = doc_.nodes_[n];
    node.begin = static_cast<std::uint32_t>(doc_.kids_.size());
    node.count = static_cast<std::uint32_t>((pending_.size() - mark) / (object ? 2 : 1));
    doc_.kids_.insert(doc_.kids_.end(), pending_.begin() + static_cast<std::ptrdiff_t>(mark), pending_.end());
    pending_.resize(mark);
    return n;
  }

  std::string_view s_;
  const std::string& source_;
  StopToken stop_;
  JsonDocument& doc_;
  std::size_t pos_ = 0;
  std::size_t line_start_ = 0;
  std::int32_t line_ = 1;
  std::vector<std::uint32_t> pending_;
};

JsonDocument JsonDocument::parse(std::string_view text, const std::string& source, StopToken stop) {
  JsonDocument doc;
  JsonParser(text, source, stop, doc).run();
  return doc;
}

// ---- from a YAML tree ----

class YamlToJson {
 public:
  YamlToJson(JsonDocument& doc, StopToken stop) : doc_(doc), stop_(stop) {}

  std::uint32_t convert(const YAML::Node& node) {
    if ((doc_.nodes_.size() & 4095) == 0) stop_.throw_if_requested();
    const std::uint32_t n = static_cast<std::uint32_t>(doc_.nodes_.size());
    const YAML::Mark m = node.Mark();
    doc_.nodes_.push_back({Kind::Null, false, m.is_null() ? 0 : m.line + 1, m.is_null() ? 0 : m.column + 1, 0, 0});
    std::vector<std::uint32_t> kids;
    Kind kind = Kind::Null;
    bool flag = false;
    std::uint32_t begin = 0, count = 0;
    if (node.IsMap() || node.IsSequence()) {
      // A container reached again inside itself (`&a [*a]`) would expand without end: JSON
      // has no such value.
      for (const YAML::Node& up : open_)
        if (up.is(node)) throw YAML::Exception(m, "this value holds itself through an alias: it has no JSON form");
      open_.push_back(node);
    }
    if (node.IsMap()) {
      kind = Kind::Object;
      for (const auto& kv : node) {
        kids.push_back(convert(kv.first));
        kids.push_back(convert(kv.second));
      }
      count = static_cast<std::uint32_t>(kids.size() / 2);
      open_.pop_back();
    } else if (node.IsSequence()) {
      kind = Kind::Array;
      for (const auto& item : node) kids.push_back(convert(item));
      count = static_cast<std::uint32_t>(kids.size());
      open_.pop_back();
    } else if (node.IsScalar()) {
      const std::string& s = node.Scalar();
      const bool plain = node.Tag() != "!";
      if (plain && (s == "~" || s == "null" || s == "Null" || s == "NULL" || s.empty())) {
        kind = Kind::Null;
      } else if (plain && (s == "true" || s == "True" || s == "TRUE" || s == "false" || s == "False" || s == "FALSE")) {
        kind = Kind::Bool;
        flag = s[0] == 't' || s[0] == 'T';
      } else {
        std::size_t end = 0;
        kind = plain && scan_number(s, end, flag) == nullptr && end == s.size() ? Kind::Number : Kind::String;
        begin = static_cast<std::uint32_t>(doc_.text_.size());
        count = static_cast<std::uint32_t>(s.size());
        doc_.text_ += s;
      }
    }
    if (kind == Kind::Object || kind == Kind::Array) {
      begin = static_cast<std::uint32_t>(doc_.kids_.size());
      doc_.kids_.insert(doc_.kids_.end(), kids.begin(), kids.end());
    }
    auto& out = doc_.nodes_[n];
    out.kind = kind;
    out.flag = flag;
    out.begin = begin;
    out.count = count;
    return n;
  }

 private:
  JsonDocument& doc_;
  StopToken stop_;
  std::vector<YAML::Node> open_;  // the containers being converted, outermost first
};

JsonDocument JsonDocument::from_yaml(const YAML::Node& root, StopToken stop) {
  JsonDocument doc;
  YamlToJson(doc, stop).convert(root);
  return doc;
}

}  // namespace mrta::io
