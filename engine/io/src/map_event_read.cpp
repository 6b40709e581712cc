// map.events and map.sensing (docs/scenarios.md, "Map events"): each event read and checked
// against the map, the mission and the agents' starts, then resolved in time order.
#include "mrta/core/error.hpp"
#include "mrta/io/map_loader.hpp"
#include "mrta/io/text_format.hpp"
#include "scenario_read.hpp"

#include <algorithm>
#include <array>
#include <filesystem>
#include <limits>

namespace mrta::io {

namespace {

constexpr std::int64_t kMaxEventStep = 10'000'000;  // as mission.max_steps
constexpr std::int64_t kMaxCoordinate = 1'000'000;  // far beyond any map; checked against it later
constexpr double kSightMargin = 2.5;                // sensing range >= agent_radius + this (docs/method.md)

const std::array<const char*, 4> kEventKeys = {"at", "image", "block", "clear"};

std::string event_path(std::size_t i) { return "map.events[" + std::to_string(i) + "]"; }

// The one change key of an event (image, block or clear), checking the keys on the way.
std::string change_key(const Reporter& rep, const YAML::Node& event, const std::string& what) {
  std::string found;
  for (const auto& kv : event) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string();
    if (std::find(kEventKeys.begin(), kEventKeys.end(), key) == kEventKeys.end())
      rep.fail(kv.first, "unknown key '" + what + "." + key + "'; expected one of: at, image, block, clear");
    if (key == "at") continue;
    if (!found.empty())
      rep.fail(kv.first, what + " gives both " + found + " and " + key + "; one event makes one change");
    found = key;
  }
  if (found.empty())
    rep.fail(event, what + " needs one of image: FILE.png (or FILE.map), block: [x0, y0, x1, y1] or clear: [...]");
  if (!event["at"].IsDefined()) rep.fail(event, "missing required key '" + what + ".at' (the step of the change)");
  return found;
}

MapEventDef read_event(const Reporter& rep, const YAML::Node& event, const std::string& what, const std::string& source,
                       YAML::Node& value) {
  if (!event.IsMap())
    rep.fail(event, what + " must be a map {at: STEP, block: [x0, y0, x1, y1]}, got " + describe(event));
  const std::string key = change_key(rep, event, what);
  MapEventDef e;
  e.at = read_int(rep, event["at"], what + ".at", 0, kMaxEventStep);
  value = event[key];
  if (key == "image") {
    e.kind = MapEventDef::Kind::Image;
    const std::string image = read_string(rep, value, what + ".image");
    if (image.empty())
      rep.fail(value, what + ".image must name a map file (a PNG image or a Moving AI .map), got an empty string");
    std::filesystem::path path(image);
    if (path.is_relative()) path = std::filesystem::path(source).parent_path() / path;
    e.image = path.lexically_normal().string();
    return e;
  }
  e.kind = key == "block" ? MapEventDef::Kind::Block : MapEventDef::Kind::Clear;
  const std::string list = what + "." + key;
  if (!value.IsSequence() || value.size() != 4)
    rep.fail(value, list + " must be a rectangle of cells [x0, y0, x1, y1], got " + describe(value));
  int* corners[4] = {&e.x0, &e.y0, &e.x1, &e.y1};
  for (std::size_t k = 0; k < 4; ++k)
    *corners[k] = static_cast<int>(
        read_int(rep, value[k], list + "[" + std::to_string(k) + "]", -kMaxCoordinate, kMaxCoordinate));
  return e;
}

std::string rect_text(const MapEventDef& e) {
  return "[" + std::to_string(e.x0) + ", " + std::to_string(e.y0) + ", " + std::to_string(e.x1) + ", " +
         std::to_string(e.y1) + "]";
}

void check_rect(const Reporter& rep, const YAML::Node& at, const std::string& what, const MapEventDef& e,
                const GridMap& map) {
  const char* names[4] = {"x0", "y0", "x1", "y1"};
  const int values[4] = {e.x0, e.y0, e.x1, e.y1};
  for (int k = 0; k < 4; ++k) {
    const int limit = (k % 2 == 0 ? map.width() : map.height()) - 1;
    if (values[k] < 0 || values[k] > limit)
      rep.fail(at, what + " " + rect_text(e) + " is off the map (" + std::to_string(map.width()) + "x" +
                       std::to_string(map.height()) + " cells): " + names[k] + " = " + std::to_string(values[k]) +
                       " is not in 0.." + std::to_string(limit));
  }
}

GridMap load_event_image(const Reporter& rep, const YAML::Node& at, const std::string& what, const MapEventDef& e,
                         const GridMap& map) {
  GridMap image;
  try {
    image = load_map(e.image);
  } catch (const InputError& err) {
    rep.fail(at, "cannot load " + what + ".image: " + err.what());
  }
  if (image.width() != map.width() || image.height() != map.height())
    rep.fail(at, what + ".image " + e.image + " is " + std::to_string(image.width()) + "x" +
                     std::to_string(image.height()) + " cells but map.image is " + std::to_string(map.width()) + "x" +
                     std::to_string(map.height()) + " cells; an event image must have the map's size");
  return image;
}

}  // namespace

void read_map_events(const Section& m, const std::string& source, ScenarioDef& def, ScenarioNodes& nodes) {
  const Reporter& rep = m.reporter();
  if (m.has("events") && !m.at("events").IsNull()) {
    const YAML::Node events = m.at("events");
    require_list(rep, events, "map.events", 0, 10000);
    for (std::size_t i = 0; i < events.size(); ++i) {
      nodes.events.push_back(events[i]);
      nodes.changes.emplace_back();
      def.map.events.push_back(read_event(rep, events[i], event_path(i), source, nodes.changes.back()));
    }
  }
  if (!m.has("sensing")) return;
  const YAML::Node s = m.at("sensing");
  if (s.IsScalar() && s.Scalar() == "global") return;
  double number = 0.0;
  if (!s.IsScalar() || !YAML::convert<double>::decode(s, number))
    rep.fail(s, "map.sensing must be 'global' or a range in map units, got " + describe(s));
  const double lo = def.map.agent_radius + kSightMargin;
  const double range = read_real(rep, s, "map.sensing", RealRange{0.0, 1e9, true, false});
  if (range < lo)
    rep.fail(s, "map.sensing must be 'global' or a range >= map.agent_radius + " + format_number(kSightMargin) + " = " +
                    format_number(lo) + " map units (an agent must see rock before it touches it), got " +
                    format_number(range));
  def.map.sensing_range = range;
}

std::vector<MapChange> check_map_events(const Reporter& rep, const ScenarioDef& def, const ScenarioNodes& nodes,
                                        const GridMap& map, const GridMap& inflated_at_start) {
  const std::vector<MapEventDef>& events = def.map.events;
  if (events.empty()) return {};
  const std::int64_t end = def.mission.max_steps.value_or(MissionDef::kSafetyCapSteps);
  std::vector<GridMap> images(events.size());
  for (std::size_t i = 0; i < events.size(); ++i) {
    const std::string what = event_path(i);
    const MapEventDef& e = events[i];
    if (e.at >= end)
      rep.fail(nodes.events[i]["at"], what + ".at is " + std::to_string(e.at) + " but the mission ends at step " +
                                          std::to_string(end) +
                                          (def.mission.max_steps ? " (mission.max_steps)" : " (the safety cap)") +
                                          "; an event must come before the end");
    if (e.kind == MapEventDef::Kind::Image)
      images[i] = load_event_image(rep, nodes.changes[i], what, e, map);
    else
      check_rect(rep, nodes.changes[i], what + (e.kind == MapEventDef::Kind::Block ? ".block" : ".clear"), e, map);
  }
  std::vector<MapChange> changes = resolve_map_events(map, events, images);
  // A start must stay usable: an event that buries one (obstacle or its inflation) is refused.
  GridMap raw = map;
  GridMap inflated = inflated_at_start;
  for (const MapChange& c : changes) {
    apply(raw, c);
    std::vector<Cell> flipped = c.blocked;
    flipped.insert(flipped.end(), c.cleared.begin(), c.cleared.end());
    reinflate(raw, def.map.agent_radius, flipped, inflated);
    for (std::size_t a = 0; a < def.agents.size(); ++a) {
      const Vec2& p = def.agents[a].start;
      if (inflated.blocked(cell_of(p)))
        rep.fail(nodes.changes[c.event], event_path(c.event) + " (at step " + std::to_string(c.at) +
                                             ") buries agents[" + std::to_string(a) + "] start (" +
                                             format_number(p.x()) + ", " + format_number(p.y()) +
                                             "); move the start or the change");
    }
  }
  return changes;
}

}  // namespace mrta::io
