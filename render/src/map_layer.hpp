#pragma once
// The obstacle map as GL geometry: merged obstacle rectangles compiled once into a display
// list, compiled again only when the cells change.
#include "mrta/core/grid_map.hpp"
#include "mrta/render/image.hpp"

#include <GL/gl.h>

#include <cstdint>
#include <vector>

namespace mrta::render {

/// An axis-aligned block of obstacle cells, [x0, x1) x [y0, y1).
struct CellRect {
  int x0 = 0;
  int y0 = 0;
  int x1 = 0;
  int y1 = 0;
};

/// Covers the blocked cells with rectangles: runs of a row, extended down while the run below
/// is identical. Every blocked cell is covered exactly once.
std::vector<CellRect> obstacle_rects(const GridMap& map);

/// Draws the obstacles of a map over the cleared (free-coloured) frame.
///
/// Why geometry and not a texture: llvmpipe shades a full-frame textured quad per pixel
/// (18 ms for a 1920x1280 drawing buffer), while flat-coloured rectangles take its fast
/// opaque path; the cache is the same idea: compiled once per map contents.
/// The display list dies with its context: deleting it here could hit another renderer's
/// context when several share a thread.
class MapLayer {
 public:
  /// Draws `map`'s obstacles in `colour`; compiles them on first use or when the cells change.
  void draw(const GridMap& map, Rgb colour);
  /// Number of compilations so far (cache check).
  int uploads() const { return uploads_; }

 private:
  void compile(const GridMap& map, Rgb colour);

  GLuint list_ = 0;
  int width_ = 0;
  int height_ = 0;
  Rgb colour_;
  std::vector<std::uint8_t> cells_;  ///< the cells last compiled
  int uploads_ = 0;
};

}  // namespace mrta::render
