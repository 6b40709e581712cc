// Physics costs on a 320x320 forest/cave-like map with 30% obstacles: merging the obstacle
// cells, building the world, and one step of 4 agents following straight lines.
#include "mrta/physics/physics_world.hpp"
#include "random_maps.hpp"

#include <benchmark/benchmark.h>

namespace mrta::physics {
namespace {

GridMap bench_map() {
  GridMap map = testing::blob_map(320, 320, 0.3, 1);
  for (int x = 0; x < 320; ++x) map.set_blocked({x, 160}, false);  // a free lane for the agents
  return map;
}

void BM_MergeObstacles(benchmark::State& state) {
  const GridMap map = bench_map();
  for (auto _ : state) benchmark::DoNotOptimize(merge_obstacles(map));
  state.counters["rects"] = static_cast<double>(merge_obstacles(map).size());
}
BENCHMARK(BM_MergeObstacles)->Unit(benchmark::kMillisecond);

void BM_BuildWorld(benchmark::State& state) {
  const GridMap map = bench_map();
  for (auto _ : state) {
    PhysicsWorld world(map, PhysicsDef{});
    benchmark::DoNotOptimize(world.obstacle_rectangles());
  }
}
BENCHMARK(BM_BuildWorld)->Unit(benchmark::kMillisecond);

// Arg: agent contacts off (0) or on (1, agents are bullets).
void BM_Step4Agents(benchmark::State& state) {
  PhysicsDef def;
  def.agent_collisions = state.range(0) != 0;
  PhysicsWorld world(bench_map(), def);
  for (int i = 0; i < 4; ++i) world.add_agent(Vec2(10.5 + 20 * i, 160.5));
  int k = 0;
  for (auto _ : state) {
    const double dir = (k++ / 200) % 2 == 0 ? 1.0 : -1.0;  // back and forth along the lane
    for (int i = 0; i < 4; ++i) world.set_velocity(i, Vec2(dir, 0.0));
    world.step();
  }
}
BENCHMARK(BM_Step4Agents)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace mrta::physics
