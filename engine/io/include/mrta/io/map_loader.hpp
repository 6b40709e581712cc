#pragma once
// Occupancy maps (docs/maps.md): load_map reads a Moving AI benchmark map (movingai_map.hpp)
// for a file named `*.map`, a PNG map for any other.
// PNG maps (convention in docs/scenarios.md, "Units and the map convention"): 8-bit
// gray, gray+alpha, RGB or RGBA (palette, 1/2/4/16-bit and interlaced files are converted by
// the codec in png_codec.hpp); luminance 0.299R + 0.587G + 0.114B < 128 is an obstacle, alpha
// and a palette's transparency are ignored; x right, y down, origin top-left; 1 px = 1 unit.
#include "mrta/core/grid_map.hpp"

#include <string>

namespace mrta::io {

/// Largest width or height accepted, in cells: pixels of a PNG, characters of a Moving AI row
/// (a header claiming more is an error, no allocation).
inline constexpr int kMaxMapSide = 8192;

/// Loads the map a user names: a Moving AI map (load_map_movingai) when the file name ends in
/// `.map` in any case, else a PNG map (load_map_png), with that reader's errors.
GridMap load_map(const std::string& path);

/// Loads a PNG map. Throws mrta::InputError naming the file for a missing, unreadable,
/// truncated or corrupt file, or a size of 0 or above kMaxMapSide (checked before allocating;
/// the map itself is allocated only once its first row has decoded).
GridMap load_map_png(const std::string& path);

/// Writes an occupancy map as an 8-bit gray PNG (obstacle 0, free 255), atomically.
void save_map_png(const std::string& path, const GridMap& map);

}  // namespace mrta::io
