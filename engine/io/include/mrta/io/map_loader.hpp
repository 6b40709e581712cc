#pragma once
// PNG occupancy maps (docs/maps.md): 8-bit gray, gray+alpha, RGB or RGBA; luminance < 128 is
// an obstacle; x right, y down, origin top-left; 1 px = 1 unit.
#include "mrta/core/grid_map.hpp"

#include <string>

namespace mrta::io {

/// Largest width or height accepted, in pixels (a header claiming more is an error, no allocation).
inline constexpr int kMaxMapSide = 8192;

/// Loads a PNG map. Throws mrta::InputError naming the file for a missing, unreadable,
/// truncated or corrupt file, a size of 0 or above kMaxMapSide, or an unsupported bit depth.
GridMap load_map_png(const std::string& path);

/// Writes an occupancy map as an 8-bit gray PNG (obstacle 0, free 255), atomically.
void save_map_png(const std::string& path, const GridMap& map);

}  // namespace mrta::io
