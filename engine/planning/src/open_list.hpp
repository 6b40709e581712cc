#pragma once
// A*'s open list: an indexed binary min-heap of cells keyed by (f, h). Each cell is in it at
// most once and its key is lowered in place (decrease-key), so pops equal expansions (lazy
// duplicates in a std::push_heap list made the far query on map_b 1.7x slower).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace mrta::planning {

/// Indexed min-heap over the cells of one map.
class OpenList {
 public:
  /// An empty list for a map of `cells` cells.
  explicit OpenList(std::size_t cells) : pos_(cells, 0) {}

  /// Removes every cell.
  void clear() { heap_.clear(); }
  /// True when no cell is open.
  bool empty() const { return heap_.empty(); }
  /// Adds a cell that is not in the list.
  void insert(std::uint32_t cell, double f, float h) {
    heap_.push_back(Entry{f, h, cell});
    sift_up(heap_.size() - 1);
  }
  /// Lowers the key of a cell that is in the list.
  void decrease(std::uint32_t cell, double f, float h) {
    const std::size_t i = pos_[cell];
    heap_[i].f = f;
    heap_[i].h = h;
    sift_up(i);
  }
  /// Removes and returns the cell of the smallest key.
  std::uint32_t pop() {
    const std::uint32_t top = heap_.front().cell;
    const Entry last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) {
      heap_.front() = last;
      sift_down(0);
    }
    return top;
  }

 private:
  struct Entry {
    double f;
    float h;  ///< tie-break only: among equal f, the smallest h (largest g) first
    std::uint32_t cell;
  };

  // f values are octile costs of move counts: equal ones are bit-equal (see distance_field.cpp).
  static bool before(const Entry& a, const Entry& b) { return a.f < b.f || (a.f == b.f && a.h < b.h); }

  void place(std::size_t i, const Entry& e) {
    heap_[i] = e;
    pos_[e.cell] = static_cast<std::uint32_t>(i);
  }
  void sift_up(std::size_t i) {
    const Entry e = heap_[i];
    while (i > 0 && before(e, heap_[(i - 1) / 2])) {
      place(i, heap_[(i - 1) / 2]);
      i = (i - 1) / 2;
    }
    place(i, e);
  }
  void sift_down(std::size_t i) {
    const Entry e = heap_[i];
    const std::size_t n = heap_.size();
    for (std::size_t c = 2 * i + 1; c < n; c = 2 * i + 1) {
      if (c + 1 < n && before(heap_[c + 1], heap_[c])) ++c;
      if (!before(heap_[c], e)) break;
      place(i, heap_[c]);
      i = c;
    }
    place(i, e);
  }

  std::vector<Entry> heap_;
  std::vector<std::uint32_t> pos_;  ///< heap position of each cell in the list
};

}  // namespace mrta::planning
