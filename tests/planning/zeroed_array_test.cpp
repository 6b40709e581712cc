#include "mrta/planning/zeroed_array.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <string>
#include <utility>

namespace mrta::planning {
namespace {

// Resident set size of this process in kB, from /proc (Linux).
long resident_kb() {
  std::ifstream status("/proc/self/status");
  std::string key;
  long value = -1;
  while (status >> key) {
    if (key == "VmRSS:") {
      status >> value;
      break;
    }
    status.ignore(1 << 12, '\n');
  }
  return value;
}

// Small (calloc) and large (mapped) arrays start all zero, copy their words, move their
// storage, and report the bytes they span.
TEST(ZeroedArray, StartsZeroCopiesAndMoves) {
  for (const std::size_t n : {std::size_t{2}, std::size_t{1000}, std::size_t{1} << 20}) {
    ZeroedArray<std::uint32_t> a(n);
    ASSERT_EQ(a.size(), n);
    EXPECT_EQ(a.bytes(), 4 * n);
    for (std::size_t i = 0; i < n; i += 997) ASSERT_EQ(a[i], 0u) << n;
    a[n - 1] = 7;
    a[0] = 3;
    const ZeroedArray<std::uint32_t> b(a);
    EXPECT_EQ(b[0], 3u);
    EXPECT_EQ(b[n - 1], 7u);
    a[0] = 4;
    EXPECT_EQ(b[0], 3u);  // a deep copy
    ZeroedArray<std::uint32_t> c(std::move(a));
    EXPECT_TRUE(a.empty());
    EXPECT_EQ(c[0], 4u);
    c = {};
    EXPECT_TRUE(c.empty());
    EXPECT_EQ(c.bytes(), 0u);
  }
}

// A large array costs resident memory only for the pages written: 256 MiB spanned, one word
// written every 64 KiB (4096 pages of 4 KiB), adds far less than the span.
TEST(ZeroedArray, UnwrittenPagesStayOffTheResidentSet) {
  const long before = resident_kb();
  ASSERT_GT(before, 0);
  ZeroedArray<std::uint64_t> big(std::size_t{32} << 20);  // 256 MiB
  for (std::size_t i = 0; i < big.size(); i += 8192) big[i] = i;
  const long grown = resident_kb() - before;
  EXPECT_LT(grown, 64 * 1024) << "kB";  // 4096 pages are 16 MiB; the span is 256 MiB
  EXPECT_EQ(big[8192 * 5], 8192u * 5);
  EXPECT_EQ(big[1], 0u);
}

}  // namespace
}  // namespace mrta::planning
