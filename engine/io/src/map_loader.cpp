#include "mrta/io/map_loader.hpp"

#include "mrta/core/error.hpp"
#include "mrta/io/movingai_map.hpp"
#include "mrta/io/png_codec.hpp"

#include <cctype>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mrta::io {

namespace {

// Luminance 0.299 R + 0.587 G + 0.114 B below 128, in exact integer arithmetic.
bool dark(const std::uint8_t* px, int channels) {
  if (channels == 1) return px[0] < 128;
  return 299 * px[0] + 587 * px[1] + 114 * px[2] < 128000;
}

// True when the file name ends in ".map", in any case ("arena.map", "ARENA.MAP", ".map").
bool names_movingai_map(const std::string& path) {
  const std::string name = std::filesystem::path(path).filename().string();
  if (name.size() < 4) return false;
  std::string end = name.substr(name.size() - 4);
  for (char& c : end) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return end == ".map";
}

}  // namespace

GridMap load_map(const std::string& path) {
  return names_movingai_map(path) ? load_map_movingai(path) : load_map_png(path);
}

GridMap load_map_png(const std::string& path) {
  // The map is allocated once its first row has decoded: a header alone allocates nothing.
  std::optional<GridMap> map;
  read_png_rows(path, {.max_side = kMaxMapSide, .what = "map"}, [&](const PngRow& row) {
    if (!map) map.emplace(row.width, row.height);
    for (int x = 0; x < row.width; ++x)
      map->set_blocked({x, row.y}, dark(row.pixels + std::size_t(x) * row.channels, row.channels));
  });
  return std::move(*map);
}

void save_map_png(const std::string& path, const GridMap& map) {
  if (map.width() <= 0 || map.height() <= 0) throw InputError(path, "cannot write an empty map");
  std::vector<std::uint8_t> pixels(map.size());
  for (std::size_t i = 0; i < map.size(); ++i) pixels[i] = map.cells()[i] != 0 ? 0 : 255;
  PngFormat format;
  format.width = map.width();
  format.height = map.height();
  format.colour = PngColour::Gray;
  write_png_file(path, format, pixels);
}

}  // namespace mrta::io
