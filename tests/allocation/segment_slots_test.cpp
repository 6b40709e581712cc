// The refinement's segment slots: two tree nodes share a slot exactly when they share a
// segment (the same parent task, or both first, and the same task), in the table form and in
// the hash form, and the storage follows the tree, not the square of the task count.
#include "mrta/allocation/segment_slots.hpp"

#include "bidder_fixtures.hpp"

#include <gtest/gtest.h>

#include <map>
#include <utility>

namespace mrta::allocation {
namespace {

const std::vector<int> kSlotWidths = {6, 5, 4, 3, 3, 3, 2, 1, 1};

// The segment of node v: (parent's task, or -1 for the agent; v's task).
std::pair<std::int32_t, std::int32_t> segment_of(const std::vector<TreeNode>& nodes, std::size_t v) {
  const TreeNode& n = nodes[v];
  return {n.parent > 0 ? nodes[static_cast<std::size_t>(n.parent)].task : -1, n.task};
}

// Slots equal iff segments equal, every slot in range; returns the number of distinct segments.
std::size_t expect_one_slot_per_segment(const SegmentSlots& slots, const std::vector<TreeNode>& nodes) {
  std::map<std::pair<std::int32_t, std::int32_t>, std::int32_t> slot_of_segment;
  std::map<std::int32_t, std::pair<std::int32_t, std::int32_t>> segment_of_slot;
  for (std::size_t v = 1; v < nodes.size(); ++v) {
    const auto seg = segment_of(nodes, v);
    const std::int32_t s = slots[static_cast<std::int32_t>(v)];
    EXPECT_GE(s, 0);
    EXPECT_LT(static_cast<std::size_t>(s), slots.count());
    const auto [a, new_segment] = slot_of_segment.emplace(seg, s);
    EXPECT_EQ(a->second, s) << "node " << v << " left its segment's slot";
    const auto [b, new_slot] = segment_of_slot.emplace(s, seg);
    EXPECT_EQ(b->second, seg) << "node " << v << " shares slot " << s << " with another segment";
  }
  return slot_of_segment.size();
}

TEST(SegmentSlots, OneSlotPerSegmentInBothForms) {
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    for (const int n : {1, 2, 12, 50, 400}) {
      const auto tasks = test::random_instance(seed, 200, 0, n, 0).announcement.tasks;
      CandidateTree tree;
      tree.build(tasks, Vec2(31.5, 77.25), kSlotWidths, 9);
      const auto& nodes = tree.nodes();
      SegmentSlots table, hashed;
      table.assign(nodes, tasks.size());
      hashed.assign(nodes, tasks.size(), 0);
      EXPECT_TRUE(table.dense());
      EXPECT_FALSE(hashed.dense());
      const std::size_t distinct = expect_one_slot_per_segment(table, nodes);
      EXPECT_EQ(expect_one_slot_per_segment(hashed, nodes), distinct);
      EXPECT_EQ(hashed.count(), distinct) << "the hash numbers only the distinct segments";
      EXPECT_GE(table.count(), distinct);
      EXPECT_LE(table.count(), (tasks.size() + 1) * tasks.size());
    }
  }
}

// Many tasks, one local tree: the table covers the tasks the tree uses, far fewer cells
// than (tasks + 1) x tasks, and within the default limit of the tree's size.
TEST(SegmentSlots, StorageFollowsTheTreeNotTheTaskCount) {
  const auto tasks = test::random_instance(5, 2000, 0, 20000, 0).announcement.tasks;
  CandidateTree tree;
  tree.build(tasks, Vec2(1000.5, 1000.5), kSlotWidths, 9);
  SegmentSlots slots;
  slots.assign(tree.nodes(), tasks.size());
  expect_one_slot_per_segment(slots, tree.nodes());
  EXPECT_LE(slots.count(), SegmentSlots::default_limit(tree.nodes().size()));
  EXPECT_LT(slots.count() * 100, tasks.size() * tasks.size());
}

// A tree reused with another task count: the old rows and columns do not leak into the new.
TEST(SegmentSlots, ReassignStartsAfresh) {
  const auto many = test::random_instance(9, 100, 0, 60, 0).announcement.tasks;
  const auto few = test::random_instance(9, 100, 0, 7, 0).announcement.tasks;
  CandidateTree tree;
  SegmentSlots slots;
  for (const auto* tasks : {&many, &few, &many}) {
    tree.build(*tasks, Vec2(10.5, 10.5), kSlotWidths, 6);
    slots.assign(tree.nodes(), tasks->size());
    expect_one_slot_per_segment(slots, tree.nodes());
  }
}

}  // namespace
}  // namespace mrta::allocation
