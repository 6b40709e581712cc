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
  int scale = 2;              ///< output pixels per map pixel
  bool step_counter = true;   ///< draw "t = N" in the top-left corner
  int supersample = 2;        ///< antialiasing: drawn this many times larger per axis, then averaged (1, 2 or 4)
};

/// Colour of the agent at `index` in the scenario: red, blue, then orange, purple, teal,
/// brown, magenta, olive, cycling.
Rgb agent_colour(int index);

/// Number of OSMesa contexts created in this process so far (for the rendering-off test).
std::int64_t contexts_created();

/// Draws snapshots of one map: obstacles dark, free space light, open tasks green dots,
/// completed tasks faint, each agent a disc in its colour (red, blue, then a fixed palette)
/// with its planned path as a line in that colour. Owns one OSMesa context.
class Renderer {
 public:
  /// A renderer for maps of `map_width` x `map_height` cells; throws std::runtime_error
  /// for a bad size, scale or supersample, or when no OSMesa context can be created.
  Renderer(int map_width, int map_height, const RenderStyle& style);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Draws one frame; the image is (map size x scale), top row first. A snapshot without a
  /// map draws free space; a map of another size throws std::runtime_error.
  Image draw(const WorldSnapshot& snapshot);
  /// Output width in pixels (map width x scale).
  int width() const;
  /// Output height in pixels (map height x scale).
  int height() const;
  /// Times the map was compiled into GL geometry (once per distinct map contents in a row).
  int map_uploads() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Which encoder a VideoWriter uses.
enum class VideoCodec {
  Auto,   ///< H.264 when an encoder exists, else MPEG-4 Part 2
  Mpeg4,  ///< MPEG-4 Part 2 ("mpeg4") even when H.264 exists (tests the fallback)
};

/// Encodes frames into an MP4 (H.264, or MPEG-4 Part 2 when no H.264 encoder exists).
class VideoWriter {
 public:
  /// Opens the output (written to a temporary, renamed on close()); throws std::runtime_error.
  /// Odd sizes are padded by one pixel (H.264 in yuv420p needs even sizes).
  VideoWriter(const std::string& path, int width, int height, int fps = 30,
              VideoCodec codec = VideoCodec::Auto);
  /// Without close(), removes the temporary: no half-written video is left.
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Encodes one frame of the size given at construction; throws std::runtime_error.
  void add(const Image& frame);
  /// Flushes the encoder, writes the trailer and renames onto the target.
  void close();
  /// Name of the encoder in use, e.g. "libx264" or "mpeg4".
  std::string codec() const;
  /// Frames added so far.
  std::int64_t frames() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Number of frames in a video file, by decoding it; throws std::runtime_error.
std::int64_t count_video_frames(const std::string& path);

}  // namespace mrta::render
