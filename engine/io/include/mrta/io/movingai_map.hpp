#pragma once
// Moving AI benchmark maps (Sturtevant's grid-based pathfinding benchmarks, files `*.map`;
// docs/maps.md, "Moving AI benchmark maps"): a text header of four lines, `type octile`,
// `height H`, `width W` and `map`, then H rows of W characters. `.`, `G` and `S` are free;
// `@`, `O`, `T` and `W` are obstacles. Cell (x, y) is character x of row y, row 0 being the
// line after `map`: x right, y down, origin top-left, 1 character = 1 map unit, as for PNG maps.
#include "mrta/core/grid_map.hpp"

#include <cstdint>
#include <string>

namespace mrta::io {

/// Largest Moving AI file read, in bytes (a map of kMaxMapSide x kMaxMapSide cells with CRLF
/// line ends is 67,125,248 bytes plus its header); a larger file is refused before it is read.
inline constexpr std::uintmax_t kMaxMovingAiFileBytes = std::uintmax_t(128) << 20;

/// Loads a Moving AI map. Accepts LF or CRLF line ends, a last line with or without its line
/// end, spaces or tabs around the header's words and blank lines after the last row. Throws
/// mrta::InputError naming the file, and the line and column where there is one, for a
/// missing, unreadable or oversized file; a header line missing, out of order or not of the
/// form `key value`; a type other than `octile`; a height or width that is not an integer in
/// 1..kMaxMapSide (checked before allocating); no `map` line; a row shorter or longer than the
/// width; fewer or more rows than the height; or a character outside `. G S @ O T W`. The map
/// is allocated only when the file holds at least as many bytes as the cells it claims.
GridMap load_map_movingai(const std::string& path);

}  // namespace mrta::io
