#include "yaml_document.hpp"

#include "mrta/core/error.hpp"

#include <yaml-cpp/depthguard.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>
#include <vector>

namespace mrta::io {

namespace {

std::string size_text(std::uintmax_t bytes) {
  if (bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  if (bytes % (1u << 10) == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

std::string too_large(const DocumentKind& kind) {
  return std::string(kind.noun) + " file is larger than " + size_text(kind.max_bytes);
}

// The first tab in the indentation of a line up to `last_line` (0-based), as a mark; YAML
// indents with spaces only, and a parser error after such a tab is caused by it.
YAML::Mark tab_in_indentation(const std::string& text, int last_line) {
  int line = 0;
  std::size_t begin = 0;
  while (begin <= text.size() && line <= last_line) {
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    for (std::size_t i = begin; i < end && (text[i] == ' ' || text[i] == '\t'); ++i) {
      if (text[i] != '\t') continue;
      YAML::Mark m;
      m.pos = static_cast<int>(i);
      m.line = line;
      m.column = static_cast<int>(i - begin);
      // A tab before a comment or at the end of a blank line indents nothing.
      const std::size_t first = text.find_first_not_of(" \t", i);
      if (first < end && text[first] != '#') return m;
      break;
    }
    begin = end + 1;
    ++line;
  }
  return YAML::Mark::null_mark();
}

YAML::Node load(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    throw_at(source, e.mark, "the document is nested more than " + std::to_string(kMaxYamlDepth) + " levels deep");
  } catch (const YAML::ParserException& e) {
    const YAML::Mark tab = tab_in_indentation(text, e.mark.is_null() ? 0 : e.mark.line);
    if (!tab.is_null())
      throw_at(source, tab,
               "line " + std::to_string(tab.line + 1) +
                   " is indented with a tab: YAML indents with spaces only (the parser then says: " + e.msg + ")");
    throw_at(source, e.mark, "YAML syntax error: " + e.msg);
  }
}

// A child placed before its parent in the text is reached through an alias: the outermost
// such step on the path names the value whose aliases did it.
const YAML::Node* alias_holder(const std::vector<YAML::Node>& path) {
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const YAML::Mark parent = path[i].Mark(), child = path[i + 1].Mark();
    if (!parent.is_null() && !child.is_null() && child.pos < parent.pos) return &path[i];
  }
  return nullptr;
}

struct Frame {
  YAML::Node node;
  YAML::const_iterator it, end;
  bool value_next = false;  // in a map: the key of *it was visited, its value comes next
  std::size_t nodes_before = 0, bytes_before = 0;
  int height = 1;  // levels of containers from this one down, so far
};

// What a container holds once its aliases are expanded.
struct Expanded {
  YAML::Node node;
  std::size_t nodes, bytes;
  int height;
};

// Counts the tree as the readers would see it, each alias as often as it is used, without
// recursion and against the budgets. A container walked once is not walked again: where an
// alias repeats it, its counts are added, so the work is linear in the text however far the
// aliases expand. A container inside itself (`&a [*a]`) counts once, as the readers only go
// as deep as the format they read.
class TreeCheck {
 public:
  TreeCheck(const std::string& source, std::size_t text_bytes, StopToken stop)
      : source_(source),
        max_nodes_(node_budget(text_bytes)),
        max_scalar_bytes_(scalar_budget(text_bytes)),
        stop_(stop) {}

  void run(const YAML::Node& root) {
    enter(root);
    while (!frames_.empty()) {
      Frame& f = frames_.back();
      if (f.it == f.end) {
        leave();
      } else if (!f.node.IsMap()) {
        const YAML::Node item = *f.it;
        ++f.it;
        enter(item);  // may grow `frames_`: `f` is not used after this
      } else if (!f.value_next) {
        f.value_next = true;
        const YAML::Node key = f.it->first;
        enter(key);
      } else {
        f.value_next = false;
        const YAML::Node value = f.it->second;
        ++f.it;
        enter(value);
      }
    }
  }

 private:
  // Below this many nodes a container is cheaper to walk again than to remember.
  static constexpr std::size_t kRemembered = 32;

  [[noreturn]] void refuse(const YAML::Node& at, const std::string& what) const {
    std::vector<YAML::Node> path;
    for (const Frame& f : frames_) path.push_back(f.node);
    path.push_back(at);
    if (const YAML::Node* holder = alias_holder(path))
      throw_at(source_, holder->Mark(), "aliases in this value make the document " + what);
    throw_at(source_, at.Mark(), "the document, its aliases expanded, is " + what);
  }

  void check(const YAML::Node& at, int height) const {
    if (visited_ > max_nodes_) refuse(at, "larger than " + std::to_string(max_nodes_) + " YAML nodes");
    if (scalar_bytes_ > max_scalar_bytes_)
      refuse(at, "larger than " + size_text(max_scalar_bytes_) + " of scalar text");
    if (frames_.size() + static_cast<std::size_t>(height) > static_cast<std::size_t>(kMaxYamlDepth))
      refuse(at, "nested more than " + std::to_string(kMaxYamlDepth) + " levels deep");
  }

  // Containers at the same place in the text as `node` that are `node` itself.
  bool open(const YAML::Node& node) const {
    const auto it = open_at_.find(node.Mark().pos);
    if (it == open_at_.end() || it->second == 0) return false;
    return std::any_of(frames_.begin(), frames_.end(), [&](const Frame& f) { return f.node.is(node); });
  }
  const Expanded* walked(const YAML::Node& node) const {
    const auto it = walked_.find(node.Mark().pos);
    if (it == walked_.end()) return nullptr;
    for (const Expanded& e : it->second)
      if (e.node.is(node)) return &e;
    return nullptr;
  }

  void grow_parent(int height) {
    if (!frames_.empty()) frames_.back().height = std::max(frames_.back().height, height + 1);
  }

  void enter(const YAML::Node& node) {
    ++visited_;
    if (visited_ % 4096 == 0) stop_.throw_if_requested();
    if (node.IsScalar()) scalar_bytes_ += node.Scalar().size();
    const bool container = node.IsMap() || node.IsSequence();
    if (!container || open(node)) return check(node, 0);
    if (const Expanded* e = walked(node)) {
      visited_ += e->nodes - 1;
      scalar_bytes_ += e->bytes;
      check(node, e->height);
      return grow_parent(e->height);
    }
    check(node, 1);
    ++open_at_[node.Mark().pos];
    frames_.push_back({node, node.begin(), node.end(), false, visited_ - 1, scalar_bytes_});
  }

  void leave() {
    const Frame& f = frames_.back();
    const Expanded e{f.node, visited_ - f.nodes_before, scalar_bytes_ - f.bytes_before, f.height};
    --open_at_[f.node.Mark().pos];
    if (e.nodes >= kRemembered) walked_[f.node.Mark().pos].push_back(e);
    frames_.pop_back();
    grow_parent(e.height);
  }

  const std::string& source_;
  std::size_t max_nodes_, max_scalar_bytes_;
  StopToken stop_;
  std::vector<Frame> frames_;
  std::unordered_map<int, int> open_at_;                   // containers on the path, by place
  std::unordered_map<int, std::vector<Expanded>> walked_;  // containers walked, by place
  std::size_t visited_ = 0, scalar_bytes_ = 0;
};

}  // namespace

std::size_t node_budget(std::size_t bytes) { return std::max<std::size_t>(1'000'000, 2 * bytes); }

std::size_t scalar_budget(std::size_t bytes) { return std::max<std::size_t>(16u << 20, 2 * bytes); }

void throw_at(const std::string& source, const YAML::Mark& mark, const std::string& message) {
  if (mark.is_null()) throw InputError(source, message);
  throw InputError(source, mark.line + 1, mark.column + 1, message);
}

std::string read_document(const std::string& path, const DocumentKind& kind) {
  namespace fs = std::filesystem;
  const std::string cannot = std::string("cannot read ") + kind.noun + ": ";
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, cannot + "no such file");
  if (!fs::is_regular_file(path, ec)) throw InputError(path, cannot + "not a regular file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > kind.max_bytes) throw InputError(path, too_large(kind));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, cannot + errno_text(errno));
  // Read in one piece at the size the file has (a stream copy grows its buffer step by step:
  // a third of the time of reading a large round); a file that grew meanwhile is read to its
  // end, within the cap.
  std::string text(ec ? 0 : static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (in.bad()) throw InputError(path, cannot + errno_text(errno));
  if (!in.eof()) {
    std::ostringstream rest;
    rest << in.rdbuf();
    if (in.bad()) throw InputError(path, cannot + errno_text(errno));
    text += rest.str();
    if (text.size() > kind.max_bytes) throw InputError(path, too_large(kind));
  }
  return text;
}

void check_document_size(const std::string& text, const std::string& source, const DocumentKind& kind) {
  if (text.size() > kind.max_bytes) throw InputError(source, too_large(kind));
}

YAML::Node parse_document(const std::string& text, const std::string& source, const DocumentKind& kind,
                          StopToken stop) {
  check_document_size(text, source, kind);
  YAML::Node root = load(text, source);
  TreeCheck(source, text.size(), stop).run(root);
  return root;
}

}  // namespace mrta::io
