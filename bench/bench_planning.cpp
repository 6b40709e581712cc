// One distance field and one far A* query on each map (target: a field on
// a 320x320 map under 2 ms), and a field's repair after a map change against building it
// anew. A missing asset is replaced by a generated 320x320 map.
#include "mrta/core/rng.hpp"
#include "mrta/io/map_loader.hpp"
#include "mrta/planning/astar.hpp"
#include "mrta/planning/distance_field.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

namespace {

using mrta::Cell;
using mrta::GridMap;

/// An inflated map and two far-apart cells of its largest free component.
struct BenchMap {
  std::shared_ptr<const GridMap> map;
  Cell near;  ///< the component's cell with the smallest x + y
  Cell far;   ///< the component's cell with the largest x + y
  bool generated = false;
};

// Stand-in map: 400 random rectangles of 2-12 cells a side on 320x320.
GridMap generated_map() {
  GridMap map(320, 320);
  mrta::Rng rng(2024);
  for (int k = 0; k < 400; ++k) {
    const int x0 = static_cast<int>(rng.below(320));
    const int y0 = static_cast<int>(rng.below(320));
    const int w = 2 + static_cast<int>(rng.below(11));
    const int h = 2 + static_cast<int>(rng.below(11));
    for (int y = y0; y < std::min(320, y0 + h); ++y)
      for (int x = x0; x < std::min(320, x0 + w); ++x) map.set_blocked({x, y}, true);
  }
  return map;
}

BenchMap make_bench_map(const std::string& file) {
  const std::string path = std::string(MRTA_SOURCE_DIR) + "/assets/maps/" + file;
  BenchMap b;
  b.generated = !std::filesystem::exists(path);
  b.map = std::make_shared<GridMap>(mrta::inflate(b.generated ? generated_map() : mrta::io::load_map_png(path), 0.4));
  std::vector<int> labels;
  const int count = mrta::label_components(*b.map, labels);
  std::vector<std::size_t> sizes(std::max(count, 1), 0);
  for (int l : labels)
    if (l >= 0) ++sizes[l];
  const int largest = static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  int lo = 1 << 30, hi = -1;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] != largest) continue;
    const Cell c = b.map->cell(i);
    if (c.x + c.y < lo) lo = c.x + c.y, b.near = c;
    if (c.x + c.y > hi) hi = c.x + c.y, b.far = c;
  }
  return b;
}

const BenchMap& bench_map(const std::string& file) {
  static std::map<std::string, BenchMap> maps;
  auto it = maps.find(file);
  if (it == maps.end()) it = maps.emplace(file, make_bench_map(file)).first;
  return it->second;
}

void label(benchmark::State& state, const BenchMap& b) {
  state.SetLabel(std::to_string(b.map->width()) + "x" + std::to_string(b.map->height()) +
                 (b.generated ? " generated (asset missing)" : ""));
}

// One distance field from the far corner of the largest component to every cell.
void BM_DistanceField(benchmark::State& state, const std::string& file) {
  const BenchMap& b = bench_map(file);
  const mrta::planning::GridGraph graph(b.map);
  std::uint64_t expanded = 0;
  for (auto _ : state) {
    const mrta::planning::DistanceField field(graph, b.far);
    expanded = field.expanded();
    benchmark::DoNotOptimize(field.moves(graph.index(b.near)));
  }
  state.counters["expanded"] = static_cast<double>(expanded);
  label(state, b);
}

// One A* query between the two far corners of the largest component.
void BM_AStarFar(benchmark::State& state, const std::string& file) {
  const BenchMap& b = bench_map(file);
  mrta::planning::AStarTravelCost planner(b.map);
  double cost = 0.0;
  for (auto _ : state) {
    cost = planner.cost(b.near, b.far).cost;
    benchmark::DoNotOptimize(cost);
  }
  state.counters["cost"] = cost;
  state.counters["expanded"] = static_cast<double>(planner.stats().expanded_cells / planner.stats().searches);
  label(state, b);
}

// A query answered from a cached field: the price of a cache hit.
void BM_FieldCachedQuery(benchmark::State& state, const std::string& file) {
  const BenchMap& b = bench_map(file);
  mrta::planning::FieldTravelCost planner(b.map);
  planner.cost(b.near, b.far);
  for (auto _ : state) benchmark::DoNotOptimize(planner.cost(b.near, b.far));
  label(state, b);
}

/// A map change and its reverse: `after` is `before` with the cells `changed` turned to rock.
struct BenchChange {
  std::shared_ptr<const GridMap> before, after;
  std::vector<Cell> changed;
};

// "small": a 5x5 block of rock on the middle of the optimal path near -> far (the path must
// go round it or further); "large": 20 blocks of 8x8 cells at random on the map (an image
// replacement's worth of change).
BenchChange make_change(const BenchMap& b, bool large) {
  BenchChange c;
  c.before = b.map;
  GridMap after = *b.map;
  auto block = [&](int x0, int y0, int size) {
    for (int y = y0; y < y0 + size; ++y)
      for (int x = x0; x < x0 + size; ++x)
        if (after.in_bounds({x, y}) && after.free({x, y})) {
          after.set_blocked({x, y}, true);
          c.changed.push_back({x, y});
        }
  };
  if (large) {
    mrta::Rng rng(99);
    for (int k = 0; k < 20; ++k)
      block(static_cast<int>(rng.below(static_cast<std::uint64_t>(after.width()))),
            static_cast<int>(rng.below(static_cast<std::uint64_t>(after.height()))), 8);
  } else {
    const mrta::planning::GridGraph graph(b.map);
    const mrta::planning::DistanceField field(graph, b.far);
    const std::vector<Cell> path = field.descend(graph, b.near);
    const Cell mid = path[path.size() / 2];
    block(mid.x - 2, mid.y - 2, 5);
  }
  c.after = std::make_shared<const GridMap>(std::move(after));
  return c;
}

// The field of the far corner repaired for the change and back again: two repairs per
// iteration (the time of one change is half the reported time).
void BM_FieldRepair(benchmark::State& state, const std::string& file, bool large) {
  const BenchMap& b = bench_map(file);
  const BenchChange c = make_change(b, large);
  const mrta::planning::GridGraph before(c.before), after(c.after);
  mrta::planning::FieldScratch scratch;
  mrta::planning::DistanceField field(before, b.far);
  std::uint64_t expanded = 0;
  for (auto _ : state) {
    expanded = field.repair(before, after, c.changed, scratch);
    expanded += field.repair(after, before, c.changed, scratch);
    benchmark::DoNotOptimize(field.moves(before.index(b.near)));
  }
  state.counters["expanded"] = static_cast<double>(expanded);
  state.counters["changed"] = static_cast<double>(c.changed.size());
  label(state, b);
}

// The same two changes answered by building the field anew on each map.
void BM_FieldRebuild(benchmark::State& state, const std::string& file, bool large) {
  const BenchMap& b = bench_map(file);
  const BenchChange c = make_change(b, large);
  const mrta::planning::GridGraph before(c.before), after(c.after);
  std::uint64_t expanded = 0;
  for (auto _ : state) {
    const mrta::planning::DistanceField on_after(after, b.far);
    const mrta::planning::DistanceField on_before(before, b.far);
    expanded = on_after.expanded() + on_before.expanded();
    benchmark::DoNotOptimize(on_before.moves(before.index(b.near)));
  }
  state.counters["expanded"] = static_cast<double>(expanded);
  state.counters["changed"] = static_cast<double>(c.changed.size());
  label(state, b);
}

}  // namespace

BENCHMARK_CAPTURE(BM_FieldRepair, map_a_small, std::string("map_a.png"), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FieldRebuild, map_a_small, std::string("map_a.png"), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FieldRepair, map_b_small, std::string("map_b.png"), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FieldRebuild, map_b_small, std::string("map_b.png"), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FieldRepair, map_c_small, std::string("map_c.png"), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FieldRebuild, map_c_small, std::string("map_c.png"), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FieldRepair, map_a_large, std::string("map_a.png"), true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FieldRebuild, map_a_large, std::string("map_a.png"), true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FieldRepair, map_c_large, std::string("map_c.png"), true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FieldRebuild, map_c_large, std::string("map_c.png"), true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DistanceField, map_a, std::string("map_a.png"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DistanceField, map_b, std::string("map_b.png"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DistanceField, map_c, std::string("map_c.png"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AStarFar, map_a, std::string("map_a.png"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AStarFar, map_b, std::string("map_b.png"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AStarFar, map_c, std::string("map_c.png"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FieldCachedQuery, map_a, std::string("map_a.png"))->Unit(benchmark::kNanosecond);
