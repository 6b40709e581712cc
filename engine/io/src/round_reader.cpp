// Reading a dumped round (docs/outputs.md, "Round files as input"). The dumps are JSON and can
// be tens of MB, so a JSON text is read by the JSON parser (json_document.hpp), which keeps
// every value's line and column; any other text is read as YAML and brought into the same tree,
// for rounds written by hand. Keys are checked, so that a misspelt key is an error rather than
// a silent default.
#include "mrta/io/round_reader.hpp"

#include "mrta/core/error.hpp"
#include "mrta/io/cats_reader.hpp"
#include "mrta/io/did_you_mean.hpp"
#include "mrta/io/json_document.hpp"
#include "yaml_document.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <type_traits>
#include <unordered_map>

namespace mrta::io {

namespace {

// A 50-agent round with 1500 bids each is about 18 MB.
constexpr DocumentKind kRoundFile{"round", 1u << 30};
constexpr std::int64_t kMaxId = std::numeric_limits<std::int32_t>::max();

class RoundReader {
 public:
  RoundReader(const std::string& source, StopToken stop) : source_(source), stop_(stop) {}

  RoundFile read(const JsonValue& root) {
    check_keys(root,
               {"time", "params", "tasks", "agents", "bids", "assignment", "objective", "program", "solver", "status"},
               "the round");
    RoundFile out;
    if (const auto time = root.find("time")) out.time = read_int(*time, "time", 0, kMaxSteps);
    out.tasks = ids(required(root, "tasks"), "tasks", {"id", "x", "y"}, task_rows_);
    out.agents = ids(required(root, "agents"), "agents",
                     {"id", "x", "y", "current_task", "planner_calls", "cache_hits"}, agent_rows_);
    const JsonValue bids = required(root, "bids");
    require_list(bids, "bids", std::numeric_limits<std::size_t>::max());
    out.bids.reserve(bids.size());
    for (std::size_t b = 0; b < bids.size(); ++b) {
      if ((b & 1023) == 0) stop_.throw_if_requested();
      out.bids.push_back(bid(bids.item(b), "bids[" + std::to_string(b) + "]"));
    }
    if (const auto program = root.find("program")) {
      check_keys(*program, {"objective", "bound", "gap", "work"}, "'program'");
      if (const auto objective = program->find("objective"))
        out.program_objective = read_real(*objective, "program.objective");
    }
    return out;
  }

 private:
  [[noreturn]] void fail(const JsonValue& at, const std::string& message) const {
    throw InputError(source_, at.line(), at.column(), message);
  }

  // Each key of the map one of `allowed` and written once.
  void check_keys(const JsonValue& map, const std::vector<std::string_view>& allowed, const std::string& where) const {
    if (!map.is_object()) fail(map, where + " must be a map of keys, got " + map.describe());
    for (std::size_t i = 0; i < map.size(); ++i) {
      const JsonValue key = map.key(i);
      if (key.kind() != JsonValue::Kind::String) fail(key, "a key must be a plain name, got " + key.describe());
      const std::string_view name = key.text();
      if (std::find(allowed.begin(), allowed.end(), name) == allowed.end())
        fail(key, "unknown key '" + std::string(name) + "' in " + where + suggestion(name, allowed));
      for (std::size_t j = 0; j < i; ++j)
        if (map.key(j).text() == name)
          fail(key, "duplicate key '" + std::string(name) + "' in " + where + " (first at line " +
                        std::to_string(map.key(j).line()) + ")");
    }
  }

  JsonValue required(const JsonValue& map, const char* key) const {
    const auto v = map.find(key);
    if (!v) fail(map, std::string("the round has no '") + key + "' list");
    return *v;
  }

  void require_list(const JsonValue& node, const std::string& what, std::size_t max_items) const {
    if (!node.is_array()) fail(node, what + " must be a list, got " + node.describe());
    if (node.size() > max_items)
      fail(node, what + " must have 0.." + std::to_string(max_items) + " entries, got " + std::to_string(node.size()));
  }

  // An integer written as one, in lo..hi. `what` is the value's name in messages, or a
  // callable making it (only when there is an error to report).
  template <class What>
  std::int64_t read_int(const JsonValue& node, const What& what, std::int64_t lo, std::int64_t hi) const {
    const auto named = [&](const std::string& rest) {
      if constexpr (std::is_invocable_v<What>)
        return what() + rest;
      else
        return std::string(what) + rest;
    };
    if (node.kind() != JsonValue::Kind::Number) fail(node, named(" must be an integer, got " + node.describe()));
    const std::string_view text = node.text();
    std::int64_t v = 0;
    const auto res = std::from_chars(text.data(), text.data() + text.size(), v);
    if (!node.integral()) fail(node, named(" must be an integer, got " + std::string(text)));
    if (res.ec != std::errc{} || v < lo || v > hi)
      fail(node, named(" must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " + std::string(text)));
    return v;
  }

  // A finite number.
  double read_real(const JsonValue& node, const std::string& what) const {
    if (node.kind() != JsonValue::Kind::Number) fail(node, what + " must be a number, got " + node.describe());
    const std::string_view text = node.text();
    double d = 0.0;
    const auto res = std::from_chars(text.data(), text.data() + text.size(), d);
    if (res.ec != std::errc{} || !std::isfinite(d))
      fail(node, what + " must be a finite number, got " + std::string(text));
    return d;
  }

  // The ids of a list of objects (tasks or agents), distinct; `rows` maps id -> position.
  std::vector<std::int32_t> ids(const JsonValue& list, const std::string& what,
                                const std::vector<std::string_view>& keys,
                                std::unordered_map<std::int32_t, std::size_t>& rows) const {
    require_list(list, what, std::numeric_limits<std::size_t>::max());
    std::vector<std::int32_t> out;
    out.reserve(list.size());
    rows.reserve(list.size());
    for (std::size_t i = 0; i < list.size(); ++i) {
      const JsonValue item = list.item(i);
      const std::string at = what + "[" + std::to_string(i) + "]";
      check_keys(item, keys, at);
      const auto id_node = item.find("id");
      if (!id_node) fail(item, at + " has no 'id'");
      const auto id = static_cast<std::int32_t>(read_int(*id_node, at + ".id", 0, kMaxId));
      if (!rows.emplace(id, i).second)
        fail(*id_node, at + ".id " + std::to_string(id) + " repeats " + what + "[" + std::to_string(rows[id]) + "]");
      out.push_back(id);
    }
    return out;
  }

  RoundBid bid(const JsonValue& node, const std::string& at) const {
    check_keys(node, {"agent", "tasks", "travel_cost", "penalty", "reward", "utility"}, at);
    const auto agent = node.find("agent"), tasks = node.find("tasks"), utility = node.find("utility");
    if (!agent) fail(node, at + " has no 'agent'");
    if (!tasks) fail(node, at + " has no 'tasks'");
    if (!utility) fail(node, at + " has no 'utility'");
    RoundBid out;
    out.agent = static_cast<AgentId>(read_int(*agent, at + ".agent", 0, kMaxId));
    if (!agent_rows_.contains(out.agent))
      fail(*agent, at + ".agent " + std::to_string(out.agent) + " is not listed in 'agents'");
    require_list(*tasks, at + ".tasks", task_rows_.size());
    out.tasks.reserve(tasks->size());
    for (std::size_t k = 0; k < tasks->size(); ++k) {
      const JsonValue task = tasks->item(k);
      const auto where = [&] { return at + ".tasks[" + std::to_string(k) + "]"; };
      const auto id = static_cast<TaskId>(read_int(task, where, 0, kMaxId));
      if (!task_rows_.contains(id))
        fail(task, where() + ": task " + std::to_string(id) + " is not announced in 'tasks'");
      if (std::find(out.tasks.begin(), out.tasks.end(), id) != out.tasks.end())
        fail(task, where() + ": task " + std::to_string(id) + " appears twice in the bid");
      out.tasks.push_back(id);
    }
    // A dump writes a non-finite utility (a bid the coordinator drops) as null.
    out.utility = utility->is_null() ? -std::numeric_limits<double>::infinity() : read_real(*utility, at + ".utility");
    if (std::abs(out.utility) > kMaxUtility && std::isfinite(out.utility))
      fail(*utility, at + ".utility must be within -1e15..1e15, got " + std::string(utility->text()));
    return out;
  }

  static constexpr std::int64_t kMaxSteps = std::numeric_limits<std::int64_t>::max();
  const std::string& source_;
  StopToken stop_;
  std::unordered_map<std::int32_t, std::size_t> task_rows_;
  std::unordered_map<std::int32_t, std::size_t> agent_rows_;
};

// JSON when the text, past blanks (and a byte-order mark), opens a map or a list.
bool looks_like_json(const std::string& text) {
  std::size_t i = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\r' || text[i] == '\n')) ++i;
  return i < text.size() && (text[i] == '{' || text[i] == '[');
}

}  // namespace

RoundFile parse_round(const std::string& text, const std::string& source, StopToken stop) {
  check_document_size(text, source, kRoundFile);
  if (looks_like_cats(text)) return parse_cats(text, source, stop);
  if (looks_like_json(text)) return RoundReader(source, stop).read(JsonDocument::parse(text, source, stop).root());
  const JsonDocument doc = with_yaml_errors_located(
      source, [&] { return JsonDocument::from_yaml(parse_document(text, source, kRoundFile, stop), stop); });
  return RoundReader(source, stop).read(doc.root());
}

RoundFile read_round(const std::string& path, StopToken stop) {
  return parse_round(read_document(path, kRoundFile), path, stop);
}

}  // namespace mrta::io
