#pragma once
// An RGB image in memory, top row first.
#include <cstdint>
#include <string>
#include <vector>

namespace mrta::render {

/// 8-bit RGB pixels, row-major, top row first (already flipped from GL's bottom-up rows).
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< width * height * 3 bytes
};

/// Writes an image as PNG atomically (temporary file, then rename). Throws std::runtime_error.
void write_png(const std::string& path, const Image& image);

/// Reads an 8-bit RGB or RGBA PNG (alpha dropped); throws std::runtime_error naming the file.
Image read_png(const std::string& path);

}  // namespace mrta::render
