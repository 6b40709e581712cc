#pragma once
// Points, cells and the map convention shared by every module.
// Convention (docs/maps.md): x right, y down, origin top-left; 1 px = 1 unit = one step of travel.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <functional>

namespace mrta {

/// A point in map units (pixels), continuous.
using Vec2 = Eigen::Vector2d;

/// A grid cell; the point (x, y) lies in cell (floor x, floor y).
struct Cell {
  int x = 0;
  int y = 0;
  friend bool operator==(const Cell&, const Cell&) = default;
};

/// The cell that contains a point.
inline Cell cell_of(const Vec2& p) {
  return Cell{static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y()))};
}

/// The centre of a cell in map units.
inline Vec2 centre_of(Cell c) { return Vec2(c.x + 0.5, c.y + 0.5); }

/// Euclidean distance between two points, in map units.
inline double distance(const Vec2& a, const Vec2& b) { return (a - b).norm(); }

/// Cost of one orthogonal grid move and of one diagonal grid move.
inline constexpr double kOrthogonalCost = 1.0;
inline constexpr double kDiagonalCost = 1.41421356237309504880;

/// Octile path cost for a path of `orthogonal` straight and `diagonal` diagonal moves.
/// Computed one way everywhere so that equal move counts give bit-identical costs.
inline double octile_cost(std::uint32_t orthogonal, std::uint32_t diagonal) {
  return static_cast<double>(orthogonal) + static_cast<double>(diagonal) * kDiagonalCost;
}

}  // namespace mrta

template <>
struct std::hash<mrta::Cell> {
  std::size_t operator()(const mrta::Cell& c) const noexcept {
    return std::hash<std::uint64_t>()((static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x)) << 32) |
                                      static_cast<std::uint32_t>(c.y));
  }
};
