// libFuzzer target for the scenario loader: the input is YAML text, then
// optional --set overrides, separated by NUL bytes ("map: ...\0auction.depth=3\0runs=2").
// The scenario sits in a scratch folder holding small maps, so `image: map.png` resolves.
// Any exception but mrta::InputError aborts, and so does an accepted scenario that breaks a
// documented limit (docs/scenarios.md): the loader must reject what the engine cannot run.
#include "fuzz_support.hpp"
#include "mrta/io/map_loader.hpp"
#include "mrta/io/scenario_loader.hpp"

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace {

constexpr std::size_t kMaxOverrides = 4;

// map.png: 32x24 with a block in the middle; split.png: two halves no agent can cross;
// dark.png: no free cell; corrupt.png: a PNG signature and garbage.
void write_maps(const std::string& dir) {
  mrta::GridMap map(32, 24), split(32, 24), dark(8, 8);
  for (int y = 4; y < 20; ++y)
    for (int x = 10; x < 14; ++x) map.set_blocked({x, y}, true);
  for (int y = 0; y < 24; ++y) split.set_blocked({16, y}, true);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) dark.set_blocked({x, y}, true);
  mrta::io::save_map_png(dir + "/map.png", map);
  mrta::io::save_map_png(dir + "/split.png", split);
  mrta::io::save_map_png(dir + "/dark.png", dark);
  const char corrupt[] = "\x89PNG\r\n\x1a\n\0\0\0\rIHDR\0\0\0\x20\0\0\0\x20\x08\0\0\0\0garbage";
  mrta::fuzz::write_bytes(dir + "/corrupt.png", corrupt, sizeof corrupt - 1);
}

void check(bool ok, const std::string& what) {
  if (!ok) mrta::fuzz::die("fuzz_scenario", "accepted a scenario that breaks a documented limit: " + what);
}

// A start or explicit task the loader accepted must lie on a free cell of the inflated map.
void check_position(const mrta::GridMap& inflated, const mrta::Vec2& p, const std::string& what) {
  check(std::isfinite(p.x()) && std::isfinite(p.y()), what + " is not finite");
  check(p.x() >= 0 && p.y() >= 0 && p.x() < inflated.width() && p.y() < inflated.height(), what + " is off the map");
  check(inflated.free(mrta::cell_of(p)), what + " is blocked");
}

void check_scenario(const mrta::io::Scenario& s) {
  const mrta::ScenarioDef& d = s.def;
  check(s.map.width() >= 1 && s.map.height() >= 1 && s.map.free_count() > 0, "map empty or all obstacle");
  check(d.runs >= 1 && d.runs <= 100000, "runs");
  check(!d.agents.empty() && d.agents.size() <= 256, "number of agents");
  check(d.map.agent_radius >= 0 && d.map.agent_radius <= 32, "map.agent_radius");
  const mrta::GridMap inflated = mrta::inflate(s.map, d.map.agent_radius);
  for (const mrta::AgentDef& a : d.agents) check_position(inflated, a.start, "an agent start");
  for (const mrta::Vec2& p : d.tasks.points) check_position(inflated, p, "a task");
  const mrta::AuctionDef& a = d.auction;
  check(a.alpha > 0 && a.alpha < 1, "auction.alpha");
  check(a.reward > 0 && std::isfinite(a.reward), "auction.reward");
  check(std::isfinite(a.beta) && a.beta >= 0 && std::isfinite(a.gamma) && a.gamma >= 0, "auction.beta/gamma");
  check(!a.widths.empty() && a.widths.size() <= 16 && a.depth >= 1 && std::size_t(a.depth) <= a.widths.size(),
        "auction.depth/widths");
  for (const int w : a.widths) check(w >= 1 && w <= 64, "auction.widths entry");
  check(a.period >= 1 && a.bundles >= 1, "auction counts");
  for (const auto& [key, value] : a.params) check(!value.empty(), "a plug-in parameter");
  check(!d.mission.max_steps || (*d.mission.max_steps >= 1 && *d.mission.max_steps <= 10'000'000), "mission.max_steps");
  check(!d.tasks.arrival || (d.tasks.arrival->probability >= 0 && d.tasks.arrival->probability <= 1),
        "tasks.arrival.probability");
  check(d.render.scale >= 1 && d.render.scale <= 16 && d.render.fps >= 1 && d.render.every >= 1, "render");
  check(!d.name.empty() && d.name.size() <= 128 && d.name.find('/') == std::string::npos && d.name != "." &&
            d.name != "..",
        "name");
  check(d.paper.empty() || d.paper == "s1" || d.paper == "s2" || d.paper == "s3", "paper");
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  write_maps(mrta::fuzz::scratch_dir());
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  std::size_t end = bytes.find('\0');
  const std::string text = bytes.substr(0, end);
  std::vector<std::string> overrides;
  while (end != std::string::npos && overrides.size() < kMaxOverrides) {
    const std::size_t next = bytes.find('\0', end + 1);
    overrides.push_back(bytes.substr(end + 1, next == std::string::npos ? std::string::npos : next - end - 1));
    end = next;
  }
  const std::string source = mrta::fuzz::scratch_dir() + "/fuzz.yaml";
  mrta::fuzz::expect_input_error_only("fuzz_scenario",
                                      [&] { check_scenario(mrta::io::load_scenario_text(text, source, overrides)); });
  return 0;
}
