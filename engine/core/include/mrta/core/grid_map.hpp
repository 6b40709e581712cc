#pragma once
// An occupancy grid: plain data, no loading (engine/io loads PNG and Moving AI maps into it).
#include "mrta/core/geometry.hpp"
#include "mrta/core/stop_token.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace mrta {

/// Occupancy grid, row-major, one byte per cell: 1 = obstacle (or inflated), 0 = free.
class GridMap {
 public:
  GridMap() = default;
  /// An all-free map of the given size in cells.
  GridMap(int width, int height) : width_(width), height_(height), cells_(std::size_t(width) * height, 0) {}

  int width() const { return width_; }
  int height() const { return height_; }
  /// Number of cells, width * height.
  std::size_t size() const { return cells_.size(); }

  /// True when the cell lies on the map.
  bool in_bounds(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_; }
  /// True when the cell is off the map or an obstacle.
  bool blocked(Cell c) const { return !in_bounds(c) || cells_[index(c)] != 0; }
  /// True when the cell is on the map and free.
  bool free(Cell c) const { return !blocked(c); }
  /// Marks a cell (must be in bounds) as obstacle or free.
  void set_blocked(Cell c, bool b) { cells_[index(c)] = b ? 1 : 0; }

  /// Row-major index of an in-bounds cell.
  std::size_t index(Cell c) const { return std::size_t(c.y) * width_ + c.x; }
  /// The cell of a row-major index.
  Cell cell(std::size_t i) const { return Cell{int(i % width_), int(i / width_)}; }
  /// Number of free cells.
  std::size_t free_count() const;
  /// Raw cells, row-major, 1 = blocked.
  const std::vector<std::uint8_t>& cells() const { return cells_; }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> cells_;
};

/// Labels 8-connected free components (no corner cutting, as the planners move); -1 for blocked.
/// Returns the number of components.
int label_components(const GridMap& map, std::vector<int>& labels);

}  // namespace mrta

namespace mrta {

/// Obstacles grown by an agent body of `radius` map units: a free cell becomes blocked when a
/// disc of `radius` at its centre would overlap an obstacle cell's square (cells off the map
/// count as obstacles), so a body standing at any free centre touches no rock. radius < 0.5
/// changes nothing; radius 0.8 also blocks the diagonal neighbours (corner at 0.707); radius 1
/// closes 1-cell gaps.
GridMap inflate(const GridMap& map, double radius, StopToken stop = {});

/// Brings `inflated`, the inflation of an earlier obstacle map by `radius`, up to date with
/// `map` after the obstacle cells `changed` flipped; only cells within reach of a change are
/// recomputed. Returns the cells of `inflated` that flipped, row-major order. Afterwards
/// `inflated` equals inflate(map, radius).
std::vector<Cell> reinflate(const GridMap& map, double radius, const std::vector<Cell>& changed, GridMap& inflated);

}  // namespace mrta
