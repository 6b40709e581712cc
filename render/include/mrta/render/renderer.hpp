#pragma once
// Off-screen drawing of a WorldSnapshot with OSMesa (no display needed). OSMesa and GL types
// stay inside this module.
#include "mrta/core/world_snapshot.hpp"
#include "mrta/render/image.hpp"

#include <cstdint>
#include <memory>
#include <string>

namespace mrta::render {

/// How a frame is drawn.
struct RenderStyle {
  int scale = 2;             ///< output pixels per map pixel
  bool step_counter = true;  ///< draw "t = N" in a band above the map (never over it)
  int supersample = 2;       ///< antialiasing: drawn this many times larger per axis, then averaged (1, 2 or 4)
  bool legend = false;       ///< a key of agents, open and done tasks and paths in the band above the map
};

/// Colour of the agent at `index` in the scenario: red, blue, then orange, purple, teal,
/// brown, magenta, olive, cycling.
Rgb agent_colour(int index);

/// Largest frame drawn, in drawn pixels (output width x height x supersample^2): OSMesa's
/// software rasteriser addresses the RGBA buffer with 32-bit offsets, and a larger frame
/// crashed it (a 12288 px square frame at supersample 2; 11264 px drew).
inline constexpr std::int64_t kMaxDrawnPixels = (std::int64_t(1) << 29) - 1;

/// Empty when a map of `map_width` x `map_height` cells can be drawn in `style`; else what
/// is wrong, e.g. "the frame would be 16384 x 16408 px, drawn 32768 x 32816 at supersample 2:
/// more than the 536870911 drawn px the renderer can draw".
std::string frame_size_problem(int map_width, int map_height, const RenderStyle& style);

/// Number of OSMesa contexts created in this process so far (for the rendering-off test).
std::int64_t contexts_created();

/// Draws snapshots of one map: obstacles dark, free space light, open tasks green dots,
/// completed tasks faint, each agent a disc in its colour (red, blue, then a fixed palette)
/// with its planned path as a line in that colour. Owns one OSMesa context.
class Renderer {
 public:
  /// A renderer for maps of `map_width` x `map_height` cells; throws std::runtime_error
  /// for a bad size, scale or supersample, a frame above kMaxDrawnPixels
  /// (frame_size_problem), or when no OSMesa context can be created.
  Renderer(int map_width, int map_height, const RenderStyle& style);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Draws one frame, top row first: the map at (map size x scale), below a band holding the
  /// step label and the legend when either is on. A snapshot without a map draws free space;
  /// a map of another size throws std::runtime_error.
  Image draw(const WorldSnapshot& snapshot);
  /// Output width in pixels (map width x scale).
  int width() const;
  /// Output height in pixels (map height x scale, plus the band's height).
  int height() const;
  /// Times the map was compiled into GL geometry (once per distinct map contents in a row).
  int map_uploads() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mrta::render
