#pragma once
// A max-heap with four children per node, over a std::vector, for the best-first queues of
// bundle pricing and of the coupled tree's neighbour lists. Same contract as std::make_heap /
// push_heap / pop_heap with a "less" order; half the depth of a binary heap, and a node's
// children share a cache line, so a pop touches fewer lines. When `less` is a strict total
// order on the queued elements (both queues break ties by a unique index), the sequence of
// pops is the same as with the std heap: only the speed differs.
#include <cstddef>
#include <utility>
#include <vector>

namespace mrta::allocation::heap4 {

template <class T, class Less>
void sift_down(std::vector<T>& v, std::size_t i, Less& less) {
  const std::size_t n = v.size();
  T x = std::move(v[i]);
  for (;;) {
    const std::size_t first = 4 * i + 1;
    if (first >= n) break;
    const std::size_t end = first + 4 < n ? first + 4 : n;
    std::size_t best = first;
    for (std::size_t c = first + 1; c < end; ++c)
      if (less(v[best], v[c])) best = c;
    if (!less(x, v[best])) break;
    v[i] = std::move(v[best]);
    i = best;
  }
  v[i] = std::move(x);
}

/// Arranges `v` into a heap (its greatest element by `less` first).
template <class T, class Less>
void make(std::vector<T>& v, Less less) {
  if (v.size() < 2) return;
  for (std::size_t i = (v.size() - 2) / 4 + 1; i-- > 0;) sift_down(v, i, less);
}

/// Adds `x` to the heap `v`.
template <class T, class Less>
void push(std::vector<T>& v, T x, Less less) {
  std::size_t i = v.size();
  v.push_back(std::move(x));
  T y = std::move(v[i]);
  while (i > 0) {
    const std::size_t parent = (i - 1) / 4;
    if (!less(v[parent], y)) break;
    v[i] = std::move(v[parent]);
    i = parent;
  }
  v[i] = std::move(y);
}

/// Removes and returns the greatest element of the non-empty heap `v`.
template <class T, class Less>
T pop(std::vector<T>& v, Less less) {
  T top = std::move(v.front());
  if (v.size() > 1) {
    v.front() = std::move(v.back());
    v.pop_back();
    sift_down(v, 0, less);
  } else {
    v.pop_back();
  }
  return top;
}

}  // namespace mrta::allocation::heap4
