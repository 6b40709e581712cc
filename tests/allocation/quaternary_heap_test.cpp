// The four-ary heap of the best-first queues: on entries ordered strictly (ties broken by a
// unique index, as in bundle pricing), its pops come out in the same sequence as the std
// heap's, through interleaved pushes and pops and with many equal keys.
#include "quaternary_heap.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

namespace {

struct Entry {
  double score;
  std::int32_t node;
};

bool lower(const Entry& a, const Entry& b) { return a.score < b.score || (a.score == b.score && a.node > b.node); }

TEST(QuaternaryHeap, PopsInTheStdHeapsOrder) {
  for (std::uint32_t seed = 1; seed <= 40; ++seed) {
    std::mt19937 rng(seed);
    // Few distinct scores: most comparisons are decided by the node index.
    std::uniform_int_distribution<int> score(0, seed % 2 == 0 ? 5 : 100000);
    const int n = static_cast<int>(rng() % 3000);
    std::vector<Entry> ours, theirs;
    for (int v = 0; v < n; ++v) ours.push_back(Entry{score(rng) * 0.5, v});
    theirs = ours;
    mrta::allocation::heap4::make(ours, lower);
    std::make_heap(theirs.begin(), theirs.end(), lower);
    std::int32_t next = n;
    int pops = 0;
    while (!theirs.empty()) {
      ASSERT_EQ(ours.size(), theirs.size());
      std::pop_heap(theirs.begin(), theirs.end(), lower);
      const Entry want = theirs.back();
      theirs.pop_back();
      const Entry got = mrta::allocation::heap4::pop(ours, lower);
      ASSERT_EQ(got.node, want.node) << "seed " << seed << ", pop " << pops;
      ASSERT_EQ(got.score, want.score);
      ++pops;
      // Like a re-scored node: pushed back with a lower score, or a fresh one now and then.
      if (rng() % 3 != 0) {
        const Entry again{rng() % 4 == 0 ? score(rng) * 0.5 : want.score - 1.0, rng() % 5 == 0 ? next++ : want.node};
        mrta::allocation::heap4::push(ours, again, lower);
        theirs.push_back(again);
        std::push_heap(theirs.begin(), theirs.end(), lower);
      }
      if (pops > 4 * n + 10) break;
    }
    EXPECT_GE(pops, n);
  }
}

TEST(QuaternaryHeap, SmallHeaps) {
  std::vector<Entry> h;
  mrta::allocation::heap4::make(h, lower);
  mrta::allocation::heap4::push(h, Entry{1.0, 3}, lower);
  EXPECT_EQ(mrta::allocation::heap4::pop(h, lower).node, 3);
  EXPECT_TRUE(h.empty());
  h = {Entry{2.0, 1}, Entry{2.0, 0}, Entry{3.0, 9}};
  mrta::allocation::heap4::make(h, lower);
  EXPECT_EQ(mrta::allocation::heap4::pop(h, lower).node, 9);
  EXPECT_EQ(mrta::allocation::heap4::pop(h, lower).node, 0);  // equal scores: smaller node first
  EXPECT_EQ(mrta::allocation::heap4::pop(h, lower).node, 1);
}

}  // namespace
