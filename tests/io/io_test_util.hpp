#pragma once
// Test helpers: a scratch folder, PNG files written with libpng, and hand-made PNG bytes.
#include <png.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace mrta::io::test {

/// A fresh folder under the system temp dir, removed with everything in it.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "mrta_io_XXXXXX").string();
    if (mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  /// A path inside the folder.
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }
  /// Names of the entries in the folder, sorted.
  std::vector<std::string> entries() const {
    std::vector<std::string> out;
    for (const auto& e : std::filesystem::directory_iterator(path_)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }

 private:
  std::filesystem::path path_;
};

/// Writes raw bytes to a file.
inline void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

/// Reads a whole file.
inline std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// Writes a PNG with libpng: `samples` holds width * height * channels values, row-major.
/// Bit depth 8 or 16 (16-bit samples are written big-endian by libpng from the values given).
inline void write_png(const std::string& path, int width, int height, int color_type, int bit_depth,
                      const std::vector<std::uint16_t>& samples, int interlace = PNG_INTERLACE_NONE,
                      const std::vector<png_color>& palette = {}) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) throw std::runtime_error("cannot write " + path);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) throw std::runtime_error("libpng failed writing " + path);
  png_init_io(png, f);
  png_set_IHDR(png, info, width, height, bit_depth, color_type, interlace, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  if (!palette.empty()) png_set_PLTE(png, info, palette.data(), static_cast<int>(palette.size()));
  png_write_info(png, info);
  if (bit_depth < 8) png_set_packing(png);  // one sample per byte in, packed bits out
  const int channels = static_cast<int>(samples.size() / (std::size_t(width) * height));
  const int bytes_per_sample = bit_depth == 16 ? 2 : 1;
  std::vector<png_byte> image(std::size_t(width) * height * channels * bytes_per_sample);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (bytes_per_sample == 2) {
      image[2 * i] = png_byte(samples[i] >> 8);
      image[2 * i + 1] = png_byte(samples[i] & 0xff);
    } else {
      image[i] = png_byte(samples[i]);
    }
  }
  std::vector<png_bytep> rows(height);
  for (int y = 0; y < height; ++y) rows[y] = image.data() + std::size_t(y) * width * channels * bytes_per_sample;
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
}

/// CRC-32 as PNG chunks use it (ISO 3309, polynomial 0xEDB88320).
inline std::uint32_t png_crc(const std::string& bytes) {
  std::uint32_t c = 0xffffffffu;
  for (const unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
  }
  return c ^ 0xffffffffu;
}

inline std::string be32(std::uint32_t v) {
  return {char(v >> 24), char((v >> 16) & 0xff), char((v >> 8) & 0xff), char(v & 0xff)};
}

/// The PNG signature followed by an IHDR chunk (correct CRC) claiming a size and 8-bit gray,
/// and nothing else: no image data.
inline std::string png_header_only(std::uint32_t width, std::uint32_t height) {
  const std::string body = "IHDR" + be32(width) + be32(height) + std::string("\x08\x00\x00\x00\x00", 5);
  return std::string("\x89PNG\r\n\x1a\n", 8) + be32(13) + body + be32(png_crc(body));
}

}  // namespace mrta::io::test
