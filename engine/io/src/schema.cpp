#include "schema.hpp"

#include "mrta/io/did_you_mean.hpp"
#include "mrta/io/scenario_loader.hpp"

#include "mrta/allocation/methods.hpp"
#include "mrta/planning/planners.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace mrta::io {

namespace {

constexpr std::string_view kAuction = "auction.";

struct SchemaSection {
  std::string_view path;
  std::vector<std::string_view> keys;
};

// The common keys of `auction:`: the plug-ins' names, the engine's period and the parameters
// several methods share, each read into a typed AuctionDef field (docs/extending.md).
const std::vector<std::string_view>& common_auction_keys() {
  static const std::vector<std::string_view> keys = {
      "period", "method",       "reward",        "alpha",     "widths",  "depth", "bundles", "beta",       "gamma",
      "solver", "solve_budget", "solve_time_ms", "solve_gap", "planner", "idle",  "tree",    "keep_target"};
  return keys;
}

bool same_spec(const ParamSpec& a, const ParamSpec& b) {
  return a.type == b.type && a.fallback == b.fallback && a.lo == b.lo && a.hi == b.hi && a.choices == b.choices;
}

// The fixed sections (the common `auction:` keys, then the plug-ins' own keys there), plus one
// section `auction.<name>` for every registered method or planner with parameters under its
// own keys (their strings live in the immutable registry).
const std::vector<SchemaSection>& schema() {
  static const std::vector<SchemaSection> table = [] {
    std::vector<SchemaSection> t = {
        {"", {"name", "seed", "runs", "map", "agents", "tasks", "mission", "auction", "render", "paper"}},
        {"map", {"image", "agent_radius", "agent_collisions", "events", "sensing"}},
        {"agents", {"budget", "starts"}},
        {"agents[]", {"start", "budget"}},
        {"agents.starts[]", {"start", "budget"}},
        {"tasks", {"initial", "points", "arrival", "placement", "allow_unreachable", "deadline"}},
        {"tasks.points[]", {"position", "deadline"}},
        {"tasks.arrival", {"probability", "max_open"}},
        {"tasks.deadline", {"min", "max"}},
        {"mission", {"max_steps"}},
        {"auction", common_auction_keys()},
        {"render", {"snapshots", "video", "scale", "every", "fps", "step_counter", "legend", "highlight"}},
    };
    // New sections wait in `sections`: a push into `t` would move the `auction` keys extended here.
    std::vector<std::string_view>& auction =
        std::find_if(t.begin(), t.end(), [](const SchemaSection& s) { return s.path == "auction"; })->keys;
    for (const ParamSpec* p : own_auction_params()) auction.push_back(std::string_view(p->key).substr(kAuction.size()));
    std::vector<SchemaSection> sections;
    for (const MethodSection& m : method_sections()) {
      if (std::find(auction.begin(), auction.end(), m.method) != auction.end())
        throw std::logic_error("'" + m.path + "' is both a key and the section of '" + std::string(m.method) + "'");
      auction.push_back(m.method);
      sections.push_back(SchemaSection{m.path, {}});
      for (const ParamSpec* p : m.params)
        sections.back().keys.push_back(std::string_view(p->key).substr(m.path.size() + 1));
    }
    t.insert(t.end(), sections.begin(), sections.end());
    return t;
  }();
  return table;
}

std::string join(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

}  // namespace

namespace {

// The sections `auction.<name>` of a registry's entries that have parameters there.
template <class Factory>
void add_sections(const Registry<Factory>& registry, std::vector<MethodSection>& out) {
  for (const auto& entry : registry.entries()) {
    MethodSection m{entry.name, "auction." + entry.name, {}};
    for (const ParamSpec& p : entry.params)
      if (p.key.rfind(m.path + ".", 0) == 0) m.params.push_back(&p);
    if (!m.params.empty()) out.push_back(std::move(m));
  }
}

}  // namespace

namespace {

// A registry's parameters written directly under `auction:` that are not common keys; one
// key declared by several entries must be declared alike.
template <class Factory>
void add_own_params(const Registry<Factory>& registry, std::vector<const ParamSpec*>& out) {
  for (const auto& entry : registry.entries())
    for (const ParamSpec& p : entry.params) {
      const std::string_view key(p.key);
      if (key.rfind(kAuction, 0) != 0 || key.find('.', kAuction.size()) != std::string_view::npos) continue;
      if (is_common_auction_key(p.key)) continue;
      const auto same = std::find_if(out.begin(), out.end(), [&](const ParamSpec* q) { return q->key == p.key; });
      if (same == out.end())
        out.push_back(&p);
      else if (!same_spec(**same, p))
        throw std::logic_error("'" + p.key + "' is declared twice with different types, defaults or ranges");
    }
}

}  // namespace

bool is_common_auction_key(const std::string& key) {
  if (key.rfind(kAuction, 0) != 0) return false;
  const std::vector<std::string_view>& keys = common_auction_keys();
  return std::find(keys.begin(), keys.end(), std::string_view(key).substr(kAuction.size())) != keys.end();
}

const std::vector<const ParamSpec*>& own_auction_params() {
  static const std::vector<const ParamSpec*> params = [] {
    std::vector<const ParamSpec*> out;
    add_own_params(allocation::methods(), out);
    add_own_params(planning::planners(), out);
    return out;
  }();
  return params;
}

const std::vector<MethodSection>& method_sections() {
  static const std::vector<MethodSection> sections = [] {
    std::vector<MethodSection> out;
    add_sections(allocation::methods(), out);
    add_sections(planning::planners(), out);
    return out;
  }();
  return sections;
}

const std::vector<std::string_view>* section_keys(std::string_view path) {
  for (const SchemaSection& s : schema())
    if (s.path == path) return &s.keys;
  return nullptr;
}

std::string unknown_key_hint(const std::string& path, std::string_view key) {
  std::vector<std::string> siblings;
  for (const std::string_view k : *section_keys(path)) siblings.push_back(join(path, k));
  const std::vector<std::string_view> views(siblings.begin(), siblings.end());
  const std::string full = join(path, key);
  if (!closest_match(full, views).empty()) return suggestion(full, views);
  for (const SchemaSection& s : schema()) {
    if (s.path.find("[]") != std::string_view::npos) continue;  // list entries: not a place to move a key to
    for (const std::string_view k : s.keys)
      if (k == key) return "; did you mean '" + join(std::string(s.path), k) + "'?";
  }
  return suggestion(full, views);
}

namespace {

// The keys of each map entry of a list whose entries may be maps (`agents[]`, schema path
// `list[]`): messages name the entry by its index, `agents[1].budget`.
void check_entry_keys(Reporter& rep, const YAML::Node& list, const std::string& path) {
  const std::vector<std::string_view>* keys = section_keys(path + "[]");
  if (keys == nullptr || !list.IsSequence()) return;
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (!list[i].IsMap()) continue;
    const std::string at = path + "[" + std::to_string(i) + "]";
    std::vector<std::string> siblings;
    for (const std::string_view k : *keys) siblings.push_back(join(at, k));
    const std::vector<std::string_view> views(siblings.begin(), siblings.end());
    const KeyWords words{[&](const std::string& key) { return "'" + join(at, key) + "'"; },
                         [&](const std::string& key) { return suggestion(join(at, key), views); }};
    check_map_keys(rep, list[i], *keys, words);
  }
}

}  // namespace

void check_keys(Reporter& rep, const YAML::Node& node, const std::string& path) {
  if (!node.IsMap()) return;
  const KeyWords words{[&](const std::string& key) { return "'" + join(path, key) + "'"; },
                       [&](const std::string& key) { return unknown_key_hint(path, key); }};
  check_map_keys(rep, node, *section_keys(path), words, [&](const std::string& key, const YAML::Node& value) {
    const std::string full = join(path, key);
    if (section_keys(full) != nullptr) check_keys(rep, value, full);
    check_entry_keys(rep, value, full);
  });
}

}  // namespace mrta::io
