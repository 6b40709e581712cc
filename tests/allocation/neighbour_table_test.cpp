// The candidate tree's nearest-task lists: the bucket-grid search gives exactly the table of
// the pairwise comparison (the same neighbours, order and distances) on spread, clustered,
// collinear and coincident tasks, and each list is the nearest tasks by (distance, id).
#include "mrta/allocation/neighbour_table.hpp"

#include "mrta/core/geometry.hpp"
#include "mrta/core/rng.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

namespace mrta::allocation {
namespace {

// Tasks at the given points, ids shuffled so that id order is not index order.
std::vector<TaskInfo> tasks_at_points(const std::vector<Vec2>& points, std::uint64_t seed) {
  std::vector<TaskId> ids(points.size());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = TaskId(7 * i + 3);
  Rng rng(seed);
  for (std::size_t i = ids.size(); i > 1; --i) std::swap(ids[i - 1], ids[rng.below(i)]);
  std::vector<TaskInfo> tasks;
  for (std::size_t i = 0; i < points.size(); ++i) tasks.push_back(TaskInfo{ids[i], cell_of(points[i]), points[i]});
  return tasks;
}

void expect_same_tables(const std::vector<TaskInfo>& tasks, std::size_t keep, const std::string& what) {
  NeighbourTable pairwise, grid;
  pairwise.build(tasks, keep, false);
  grid.build(tasks, keep, true);
  ASSERT_EQ(grid.kept(), pairwise.kept()) << what;
  const std::size_t k = grid.kept();
  // Rows asked for in a scattered order: each is made on its own.
  for (std::size_t step = 0; step < tasks.size(); ++step) {
    const std::size_t i = (step * 7919) % tasks.size();
    const Neighbour* g = grid.row(i, tasks);
    ASSERT_TRUE(std::equal(g, g + k, pairwise.row(i, tasks))) << what << ": task " << i << " of " << tasks.size();
  }
}

using Layout = std::function<Vec2(Rng&, std::size_t)>;

TEST(NeighbourTable, GridSearchEqualsPairwise) {
  const std::vector<std::pair<std::string, Layout>> layouts = {
      {"uniform", [](Rng& r, std::size_t) { return Vec2(r.uniform() * 300, r.uniform() * 300); }},
      {"cell centres", [](Rng& r, std::size_t) { return Vec2(r.below(40) + 0.5, r.below(40) + 0.5); }},
      {"clusters",
       [](Rng& r, std::size_t i) {
         const double cx = (i % 5) * 200.0, cy = (i % 3) * 900.0;
         return Vec2(cx + r.uniform() * 3, cy + r.uniform() * 3);
       }},
      {"horizontal line", [](Rng& r, std::size_t) { return Vec2(r.uniform() * 5000, 17.5); }},
      {"vertical line", [](Rng& r, std::size_t) { return Vec2(2.5, r.uniform() * 50); }},
      {"one point", [](Rng&, std::size_t) { return Vec2(9.5, 9.5); }},
      {"two points", [](Rng&, std::size_t i) { return i % 2 ? Vec2(1.5, 1.5) : Vec2(1000.5, 1.5); }},
      {"thin strip", [](Rng& r, std::size_t) { return Vec2(r.uniform() * 8000, r.uniform() * 2); }},
      {"dense and sparse",
       [](Rng& r, std::size_t i) {
         return i % 10 ? Vec2(500 + r.uniform(), 500 + r.uniform()) : Vec2(r.uniform() * 1000, r.uniform() * 1000);
       }},
  };
  for (const auto& [name, layout] : layouts) {
    for (const std::size_t n : {1u, 2u, 3u, 20u, 257u, 600u}) {
      Rng rng(n * 31 + name.size());
      std::vector<Vec2> points;
      for (std::size_t i = 0; i < n; ++i) points.push_back(layout(rng, i));
      const auto tasks = tasks_at_points(points, n);
      for (const std::size_t keep : {0u, 1u, 6u, 13u, 1000u})
        expect_same_tables(tasks, keep, name + " n=" + std::to_string(n) + " keep=" + std::to_string(keep));
    }
  }
}

// A list is the keep smallest (distance, id) over every other task, nearest first.
TEST(NeighbourTable, ListsAreTheNearestByDistanceThenId) {
  Rng rng(4);
  std::vector<Vec2> points;
  for (int i = 0; i < 400; ++i) points.push_back(Vec2(rng.below(30) + 0.5, rng.below(30) + 0.5));
  const auto tasks = tasks_at_points(points, 4);
  NeighbourTable table;
  table.build(tasks, 8);
  ASSERT_EQ(table.kept(), 8u);
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    std::vector<std::pair<double, TaskId>> all;
    for (std::size_t j = 0; j < tasks.size(); ++j)
      if (j != i) all.emplace_back(distance(tasks[i].position, tasks[j].position), tasks[j].id);
    std::sort(all.begin(), all.end());
    std::size_t k = 0;
    for (const Neighbour* e = table.row(i, tasks); e != table.row(i, tasks) + table.kept(); ++e, ++k) {
      EXPECT_EQ(e->second, all[k].first) << "task " << i << " rank " << k;
      EXPECT_EQ(tasks[static_cast<std::size_t>(e->first)].id, all[k].second) << "task " << i << " rank " << k;
    }
  }
}

}  // namespace
}  // namespace mrta::allocation
