#pragma once
// FrameSink implementations the app attaches to a Simulation as observers.
#include "mrta/core/world_snapshot.hpp"
#include "mrta/render/renderer.hpp"

#include <memory>
#include <string>

namespace mrta::render {

/// Writes each frame it receives to `<dir>/step-<T>.png`.
class SnapshotSink : public FrameSink {
 public:
  SnapshotSink(std::string dir, int map_width, int map_height, const RenderStyle& style);
  void on_frame(const WorldSnapshot& snapshot) override;
  /// Files written so far.
  int written() const { return written_; }

 private:
  std::string dir_;
  Renderer renderer_;
  int written_ = 0;
};

/// Encodes each frame it receives into one MP4; finish() closes it.
class VideoSink : public FrameSink {
 public:
  VideoSink(const std::string& path, int map_width, int map_height, const RenderStyle& style, int fps);
  void on_frame(const WorldSnapshot& snapshot) override;
  void finish() override;

 private:
  Renderer renderer_;
  VideoWriter writer_;
};

}  // namespace mrta::render
