#pragma once
// One OSMesa context with its own RGBA colour buffer: the only file pair that touches OSMesa.
#include "mrta/render/image.hpp"

#include <GL/osmesa.h>

#include <cstdint>
#include <vector>

namespace mrta::render {

/// An off-screen GL context (compatibility profile) drawing into a buffer it owns.
/// It draws `supersample` times larger than the image it returns and averages each block:
/// OSMesa does not antialias polygon edges, and discs and diagonal paths look ragged without.
class OffscreenContext {
 public:
  /// Creates the context and counts it in contexts_created(); `supersample` is a power of
  /// two. Throws std::runtime_error.
  OffscreenContext(int width, int height, int supersample);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  /// Binds this context and its buffer to the calling thread (several may share a thread).
  void make_current();
  /// Waits for GL to finish and returns the buffer averaged down to RGB, top row first.
  Image read_image() const;

  /// Size of the returned image in pixels.
  int width() const { return width_; }
  int height() const { return height_; }
  /// Drawing pixels per image pixel along each axis.
  int supersample() const { return supersample_; }

 private:
  OSMesaContext context_ = nullptr;
  int width_ = 0;
  int height_ = 0;
  int supersample_ = 1;
  std::vector<std::uint8_t> rgba_;  ///< drawing-size RGBA, bottom row first as GL writes it
};

}  // namespace mrta::render
