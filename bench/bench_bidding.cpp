// Bidding cost per agent per round: 50 open tasks (500 and 10 000 in BM_SelectiveManyTasks), the paper's widths,
// depth 9, K_b = 1500, "field" travel costs, timed after the first round has built the
// one-off distance fields. Also the reactive baseline, and D_T = 6 with the Euclidean and
// the coupled tree. One benchmark argument per map.
#include "mrta/allocation/nearest_bidder.hpp"
#include "mrta/allocation/selective_bidder.hpp"
#include "mrta/app/steady_clock.hpp"
#include "mrta/io/map_loader.hpp"
#include "mrta/planning/planners.hpp"

#include "mrta/core/rng.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>

namespace {

using namespace mrta;

/// A 320x320 map with 40 seeded random blocks, used when an asset map is missing.
GridMap generated_map() {
  GridMap map(320, 320);
  Rng rng(99);
  for (int b = 0; b < 40; ++b) {
    const int w = 5 + int(rng.below(30)), h = 5 + int(rng.below(30));
    const int x0 = int(rng.below(320 - w)), y0 = int(rng.below(320 - h));
    for (int y = y0; y < y0 + h; ++y)
      for (int x = x0; x < x0 + w; ++x) map.set_blocked(Cell{x, y}, true);
  }
  return map;
}

/// One map's world: inflated map, the agent's start in the largest free component, and 50
/// tasks uniform on that component (seeded).
struct World {
  std::string name;
  std::shared_ptr<const GridMap> map;
  std::vector<Cell> component;  ///< free cells reachable from the agent
  Announcement announcement;
  AgentState agent;
};

World make_world(int index, int tasks = 50) {
  const std::string file = std::string(MRTA_SOURCE_DIR) + "/assets/maps/map_" + char('a' + index) + ".png";
  World w;
  const bool asset = std::filesystem::exists(file);
  w.name = asset ? file.substr(file.rfind('/') + 1) : "generated";
  w.map = std::make_shared<const GridMap>(inflate(asset ? io::load_map_png(file) : generated_map(), 0.4));
  std::vector<int> labels;
  const int components = label_components(*w.map, labels);
  std::vector<std::size_t> sizes(std::size_t(std::max(components, 1)), 0);
  for (int l : labels)
    if (l >= 0) ++sizes[std::size_t(l)];
  const int largest = int(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (labels[i] == largest) w.component.push_back(w.map->cell(i));
  Rng rng(2024 + std::uint64_t(index));
  for (TaskId id = 0; id < tasks; ++id) {
    const Cell c = w.component[rng.below(w.component.size())];
    w.announcement.tasks.push_back(TaskInfo{id, c, centre_of(c)});
  }
  w.agent.start = w.component[rng.below(w.component.size())];
  w.agent.position = centre_of(w.agent.start);
  return w;
}

const World& world(int index) {
  static std::map<int, World> worlds;
  if (!worlds.count(index)) worlds.emplace(index, make_world(index));
  return worlds.at(index);
}

/// The agent a few cells further along: the next reachable cell in the component list.
AgentState moved(const World& w, std::size_t step) {
  AgentState a = w.agent;
  const auto it = std::find(w.component.begin(), w.component.end(), w.agent.start);
  const std::size_t base = std::size_t(it - w.component.begin());
  a.start = w.component[(base + 1 + step % 8) % w.component.size()];
  a.position = centre_of(a.start) + Vec2(0.3, 0.0);
  a.start_offset = 0.3;
  a.current_target = w.announcement.tasks[3].id;
  a.distance_to_target = 40.0;
  return a;
}

/// `depth` 0: the paper's default (9); `tree`: auction.tree of the selective bidder.
void run_rounds(benchmark::State& state, bool selective, int depth = 0, const char* tree = "euclidean") {
  const World& w = world(int(state.range(0)));
  app::SteadyClock clock;
  AuctionDef def;  // the paper's: depth 9, widths 6,5,4,3,3,3,2,1,1, K_b 1500, nearest 6
  if (depth > 0) def.depth = depth;
  def.tree = tree;
  auto cost = planning::make_travel_cost("field", w.map);
  std::unique_ptr<Bidder> bidder;
  if (selective)
    bidder = std::make_unique<allocation::SelectiveBidder>(def, std::move(cost), &clock);
  else
    bidder = std::make_unique<allocation::NearestBidder>(def, std::move(cost), &clock);
  const BidSet warm = bidder->bid(w.announcement, w.agent);  // first round: the distance fields
  BidStats sum;
  std::size_t step = 0, bids = 0;
  for (auto _ : state) {
    const BidSet out = bidder->bid(w.announcement, moved(w, step++));
    benchmark::DoNotOptimize(out.bids.data());
    sum.tree_ms += out.stats.tree_ms;
    sum.refine_ms += out.stats.refine_ms;
    sum.planner_calls += out.stats.planner_calls;
    sum.cache_hits += out.stats.cache_hits;
    sum.tree_nodes += out.stats.tree_nodes;
    sum.expanded_cells += out.stats.expanded_cells;
    bids += out.bids.size();
  }
  const double n = double(std::max<std::size_t>(step, 1));
  state.SetLabel(w.name);
  state.counters["tree_ms"] = sum.tree_ms / n;
  state.counters["refine_ms"] = sum.refine_ms / n;
  state.counters["planner_calls"] = double(sum.planner_calls) / n;
  state.counters["cache_hits"] = double(sum.cache_hits) / n;
  state.counters["tree_nodes"] = double(sum.tree_nodes) / n;
  state.counters["expanded_cells"] = double(sum.expanded_cells) / n;
  state.counters["bids"] = double(bids) / n;
  state.counters["warm_planner_calls"] = double(warm.stats.planner_calls);
  state.counters["warm_ms"] = warm.stats.tree_ms + warm.stats.refine_ms;
}

// Many open tasks on map A (range: the task count): each round announces one task fewer than
// the last, alternately, so that the tree and its nearest-task lists are built afresh, as
// after a task is done. Timed after a first round has built the fields it needs.
void BM_SelectiveManyTasks(benchmark::State& state) {
  static std::map<int, World> worlds;
  const int count = int(state.range(0));
  if (!worlds.count(count)) worlds.emplace(count, make_world(0, count));
  const World& w = worlds.at(count);
  Announcement fewer = w.announcement;
  fewer.tasks.erase(fewer.tasks.begin() + 7);
  app::SteadyClock clock;
  AuctionDef def;
  allocation::SelectiveBidder bidder(def, planning::make_travel_cost("field", w.map), &clock);
  bidder.bid(w.announcement, w.agent);
  std::size_t step = 0;
  double tree_ms = 0.0;
  for (auto _ : state) {
    const BidSet out = bidder.bid(step % 2 ? fewer : w.announcement, moved(w, step));
    ++step;
    benchmark::DoNotOptimize(out.bids.data());
    tree_ms += out.stats.tree_ms;
  }
  state.counters["tree_ms"] = tree_ms / double(std::max<std::size_t>(step, 1));
  state.SetLabel(std::to_string(count) + " tasks, " + w.name);
}

void BM_SelectiveRound(benchmark::State& state) { run_rounds(state, true); }
void BM_NearestRound(benchmark::State& state) { run_rounds(state, false); }
// D_T = 6, the Euclidean tree beside the coupled one (auction.tree: coupled).
void BM_SelectiveD6Round(benchmark::State& state) { run_rounds(state, true, 6); }
void BM_CoupledD6Round(benchmark::State& state) { run_rounds(state, true, 6, "coupled"); }

BENCHMARK(BM_SelectiveRound)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NearestRound)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SelectiveD6Round)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CoupledD6Round)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SelectiveManyTasks)->Arg(500)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace
