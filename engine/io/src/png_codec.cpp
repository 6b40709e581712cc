#include "mrta/io/png_codec.hpp"

#include "mrta/core/error.hpp"
#include "mrta/io/atomic_file.hpp"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace mrta::io {

namespace {

// libpng reports errors by longjmp. Every function below that calls into libpng with a
// setjmp guard keeps no C++ object with a destructor in its own frame, so the jump skips
// nothing; buffers live in the caller. The reader owns the FILE and the libpng structs.
struct PngReader {
  std::FILE* file = nullptr;
  png_structp png = nullptr;
  png_infop info = nullptr;
  char message[256] = "";

  ~PngReader() {
    if (png != nullptr) png_destroy_read_struct(&png, info != nullptr ? &info : nullptr, nullptr);
    if (file != nullptr) std::fclose(file);
  }
};

// Keeps libpng's message for the exception thrown once the jump has landed.
[[noreturn]] void on_png_error(png_structp png, png_const_charp msg) {
  auto* message = static_cast<char*>(png_get_error_ptr(png));
  std::snprintf(message, sizeof PngReader::message, "%s", msg);
  png_longjmp(png, 1);
}

void on_png_warning(png_structp, png_const_charp) {}

// A short read is a truncated file; libpng's own reader would only say "Read Error".
void read_bytes(png_structp png, png_bytep out, png_size_t count) {
  auto* reader = static_cast<PngReader*>(png_get_io_ptr(png));
  if (std::fread(out, 1, count, reader->file) != count) png_error(png, "file is truncated");
}

// Reads the signature and every chunk up to the first IDAT.
bool read_header(PngReader& r) {
  if (setjmp(png_jmpbuf(r.png))) return false;
  png_set_read_fn(r.png, &r, read_bytes);
  png_read_info(r.png, r.info);
  return true;
}

// Transforms to 8-bit gray or 8-bit RGB without alpha: palettes are expanded (their
// transparency becomes alpha, which is dropped with the rest), small gray depths widened,
// 16 bits scaled, and with `rgb` gray becomes RGB. Returns the number of interlace passes,
// 0 on error.
int set_transforms(PngReader& r, bool rgb) {
  if (setjmp(png_jmpbuf(r.png))) return 0;
  const png_byte color = png_get_color_type(r.png, r.info);
  if (color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(r.png);
  if (color == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(r.png, r.info) < 8) png_set_expand_gray_1_2_4_to_8(r.png);
  if (png_get_bit_depth(r.png, r.info) == 16) png_set_scale_16(r.png);
  png_set_strip_alpha(r.png);
  if (rgb && (color & PNG_COLOR_MASK_COLOR) == 0) png_set_gray_to_rgb(r.png);
  const int passes = png_set_interlace_handling(r.png);
  png_read_update_info(r.png, r.info);
  return passes;
}

bool read_row(PngReader& r, png_bytep row) {
  if (setjmp(png_jmpbuf(r.png))) return false;
  png_read_row(r.png, row, nullptr);
  return true;
}

bool read_end(PngReader& r) {
  if (setjmp(png_jmpbuf(r.png))) return false;
  png_read_end(r.png, nullptr);
  return true;
}

std::uint32_t big_endian(const png_byte* b) {
  return (std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16) | (std::uint32_t(b[2]) << 8) | b[3];
}

// Reads the signature and the IHDR's size fields straight from the file, so that a header
// claiming a hostile size is rejected with its size before libpng or any buffer is involved.
void check_header(PngReader& r, const std::string& path, const PngReadOptions& options) {
  png_byte head[24] = {};
  const std::size_t got = std::fread(head, 1, sizeof head, r.file);
  if (std::ferror(r.file)) throw InputError(path, std::string("cannot read: ") + errno_text(errno));
  if (got < 8 || png_sig_cmp(head, 0, 8) != 0) throw InputError(path, "not a PNG file");
  if (got < sizeof head) throw InputError(path, "corrupt PNG: file is truncated");
  if (std::memcmp(head + 12, "IHDR", 4) != 0) throw InputError(path, "corrupt PNG: first chunk is not IHDR");
  const std::uint32_t width = big_endian(head + 16);
  const std::uint32_t height = big_endian(head + 20);
  const auto side = std::uint32_t(options.max_side);
  if (width == 0 || height == 0 || width > side || height > side)
    throw InputError(path, options.what + " is " + std::to_string(width) + "x" + std::to_string(height) +
                               " px; each side must be in 1.." + std::to_string(options.max_side));
  if (std::fseek(r.file, 8, SEEK_SET) != 0) throw InputError(path, "cannot seek in " + options.what + " file");
}

void open_reader(PngReader& r, const std::string& path, const PngReadOptions& options) {
  // A pipe or a device would block or never end: only regular files are read.
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw InputError(path, "not a regular file");
  r.file = std::fopen(path.c_str(), "rb");
  if (r.file == nullptr) throw InputError(path, std::string("cannot open: ") + errno_text(errno));
  check_header(r, path, options);
  r.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, r.message, on_png_error, on_png_warning);
  if (r.png != nullptr) r.info = png_create_info_struct(r.png);
  if (r.png == nullptr || r.info == nullptr) throw InputError(path, "out of memory creating the PNG reader");
  png_set_sig_bytes(r.png, 8);
  png_set_user_limits(r.png, png_uint_32(options.max_side), png_uint_32(options.max_side));
}

[[noreturn]] void fail_corrupt(const PngReader& r, const std::string& path) {
  throw InputError(path, std::string("corrupt PNG: ") + r.message);
}

// Decodes the rows into `on_row`: one row buffer for plain images; interlaced images keep
// every row (each pass revisits them), in a buffer that grows as the first pass reaches each
// row, so its size follows the data decoded rather than the size the header claims.
void read_pixels(PngReader& r, const std::string& path, int passes, const std::function<void(const PngRow&)>& on_row) {
  PngRow row;
  row.width = static_cast<int>(png_get_image_width(r.png, r.info));
  row.height = static_cast<int>(png_get_image_height(r.png, r.info));
  row.channels = png_get_channels(r.png, r.info);
  const std::size_t row_bytes = png_get_rowbytes(r.png, r.info);
  if ((row.channels != 1 && row.channels != 3) || row_bytes < std::size_t(row.width) * row.channels)
    throw InputError(path, "unsupported PNG pixel layout");
  if (passes == 1) {
    std::vector<png_byte> buffer(row_bytes);
    for (row.y = 0; row.y < row.height; ++row.y) {
      if (!read_row(r, buffer.data())) fail_corrupt(r, path);
      row.pixels = buffer.data();
      on_row(row);
    }
    return;
  }
  std::vector<png_byte> image;
  for (int pass = 0; pass < passes; ++pass) {
    for (int y = 0; y < row.height; ++y) {
      if (pass == 0) image.resize(row_bytes * (std::size_t(y) + 1));
      if (!read_row(r, image.data() + row_bytes * y)) fail_corrupt(r, path);
    }
  }
  for (row.y = 0; row.y < row.height; ++row.y) {
    row.pixels = image.data() + row_bytes * row.y;
    on_row(row);
  }
}

}  // namespace

void read_png_rows(const std::string& path, const PngReadOptions& options,
                   const std::function<void(const PngRow&)>& on_row) {
  PngReader r;
  open_reader(r, path, options);
  if (!read_header(r)) fail_corrupt(r, path);
  const int passes = set_transforms(r, options.rgb);
  if (passes == 0) fail_corrupt(r, path);
  read_pixels(r, path, passes, on_row);
  if (!read_end(r)) fail_corrupt(r, path);
}

PngImage read_png_file(const std::string& path, const PngReadOptions& options) {
  PngImage image;
  read_png_rows(path, options, [&](const PngRow& row) {
    image.width = row.width;
    image.height = row.height;
    image.channels = row.channels;
    image.pixels.insert(image.pixels.end(), row.pixels, row.pixels + std::size_t(row.width) * row.channels);
  });
  return image;
}

namespace {

struct PngWriter {
  png_structp png = nullptr;
  png_infop info = nullptr;
  std::string* bytes = nullptr;
  char message[256] = "";

  ~PngWriter() {
    if (png != nullptr) png_destroy_write_struct(&png, info != nullptr ? &info : nullptr);
  }
};

void append_bytes(png_structp png, png_bytep data, png_size_t count) {
  auto* writer = static_cast<PngWriter*>(png_get_io_ptr(png));
  try {
    writer->bytes->append(reinterpret_cast<const char*>(data), count);
  } catch (...) {
    png_error(png, "out of memory");
  }
}

void flush_nothing(png_structp) {}

int channels_of(PngColour colour) {
  switch (colour) {
    case PngColour::Gray:
    case PngColour::Palette:
      return 1;
    case PngColour::GrayAlpha:
      return 2;
    case PngColour::Rgb:
      return 3;
    case PngColour::Rgba:
      return 4;
  }
  return 0;
}

bool encode(PngWriter& w, const PngFormat& f, png_bytepp rows, const png_color* palette, int palette_size) {
  if (setjmp(png_jmpbuf(w.png))) return false;
  png_set_write_fn(w.png, &w, append_bytes, flush_nothing);
  png_set_IHDR(w.png, w.info, png_uint_32(f.width), png_uint_32(f.height), f.bit_depth, static_cast<int>(f.colour),
               f.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  if (palette_size > 0) png_set_PLTE(w.png, w.info, palette, palette_size);
  if (f.srgb) png_set_sRGB(w.png, w.info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_write_info(w.png, w.info);
  if (f.bit_depth < 8) png_set_packing(w.png);  // one sample per byte in, packed bits out
  png_write_image(w.png, rows);                 // handles the interlace passes itself
  png_write_end(w.png, nullptr);
  return true;
}

}  // namespace

std::size_t png_row_bytes(const PngFormat& format) {
  return std::size_t(std::max(format.width, 0)) * channels_of(format.colour) * (format.bit_depth == 16 ? 2 : 1);
}

std::string encode_png(const PngFormat& format, std::span<const std::uint8_t> pixels) {
  const std::size_t row_bytes = png_row_bytes(format);
  if (format.height < 0 || pixels.size() != row_bytes * std::size_t(format.height) || format.palette.size() % 3 != 0)
    throw std::runtime_error("cannot encode PNG: " + std::to_string(pixels.size()) + " bytes of pixels for " +
                             std::to_string(format.width) + "x" + std::to_string(format.height) + " px");
  std::vector<png_color> palette(format.palette.size() / 3);
  for (std::size_t i = 0; i < palette.size(); ++i)
    palette[i] = png_color{format.palette[3 * i], format.palette[3 * i + 1], format.palette[3 * i + 2]};
  // libpng copies each row before transforming it, so the const pixels are only read; its row
  // pointers are non-const in the API all the same.
  std::vector<png_bytep> rows(std::size_t(format.height));
  for (std::size_t y = 0; y < rows.size(); ++y)
    rows[y] = const_cast<png_bytep>(pixels.data()) + row_bytes * y;  // NOLINT(cppcoreguidelines-pro-type-const-cast)
  std::string bytes;
  PngWriter w;
  w.bytes = &bytes;
  w.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, w.message, on_png_error, on_png_warning);
  if (w.png != nullptr) w.info = png_create_info_struct(w.png);
  if (w.png == nullptr || w.info == nullptr) throw std::runtime_error("out of memory creating the PNG writer");
  if (!encode(w, format, rows.data(), palette.data(), static_cast<int>(palette.size())))
    throw std::runtime_error(std::string("cannot encode PNG: ") + w.message);
  return bytes;
}

void write_png_file(const std::string& path, const PngFormat& format, std::span<const std::uint8_t> pixels) {
  std::string bytes;
  try {
    bytes = encode_png(format, pixels);
  } catch (const std::runtime_error& e) {
    throw InputError(path, e.what());
  }
  write_file_atomic(path, bytes);
}

}  // namespace mrta::io
