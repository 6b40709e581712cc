// Rendering costs per frame, measured separately: drawing a 640x640 frame (320x320 map at
// scale 2, 50 tasks, 2 agents with long paths), PNG encoding it, and H.264 encoding it.
#include "../tests/render/test_scenes.hpp"
#include "mrta/io/map_loader.hpp"
#include "mrta/render/frame_sinks.hpp"
#include "mrta/render/renderer.hpp"
#include "mrta/render/video_writer.hpp"

#include <benchmark/benchmark.h>

#include <unistd.h>
#include <filesystem>
#include <string>

namespace {

using namespace mrta;
using namespace mrta::render;

struct Scene {
  GridMap map = render::testing::cave_map(320, 320, 7);
  WorldSnapshot snapshot = render::testing::cave_scene(map, 50, 3);
};

std::string scratch_file(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("mrta-bench-" + std::to_string(::getpid()) + "-" + name)).string();
}

// Argument: supersample (1 = no antialiasing, 2 = the default).
void BM_Draw640(benchmark::State& state) {
  Scene scene;
  Renderer renderer(320, 320, RenderStyle{2, true, int(state.range(0))});
  for (auto _ : state) {
    ++scene.snapshot.time;
    benchmark::DoNotOptimize(renderer.draw(scene.snapshot));
  }
}
BENCHMARK(BM_Draw640)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_PngEncode640(benchmark::State& state) {
  Scene scene;
  Renderer renderer(320, 320, RenderStyle{2, true});
  const Image frame = renderer.draw(scene.snapshot);
  const std::string path = scratch_file("frame.png");
  for (auto _ : state) write_png(path, frame);
  std::filesystem::remove(path);
}
BENCHMARK(BM_PngEncode640)->Unit(benchmark::kMillisecond);

// Frames are drawn beforehand (the agent moves along its path), so only encoding is timed;
// the flush at close() is included once, spread over the frames.
void BM_VideoEncode640(benchmark::State& state) {
  Scene scene;
  Renderer renderer(320, 320, RenderStyle{2, true});
  std::vector<Image> frames;
  for (int k = 0; k < 30; ++k) {
    scene.snapshot.time = k;
    scene.snapshot.agents[0].position = scene.snapshot.agents[0].path[std::size_t(k) * 10];
    frames.push_back(renderer.draw(scene.snapshot));
  }
  const std::string path = scratch_file("video.mp4");
  // The frame's own size: the drawing adds a status bar below the 640x640 map.
  VideoWriter writer(path, frames.front().width, frames.front().height, 30);
  std::size_t k = 0;
  for (auto _ : state) writer.add(frames[k++ % frames.size()]);
  writer.close();
  state.SetLabel(writer.codec());
  std::filesystem::remove(path);
}
BENCHMARK(BM_VideoEncode640)->Unit(benchmark::kMillisecond);

// A stand-in for the full s3 render (the scenario itself is run by the app): map_c, 50
// inspection tasks next to rock, 2 agents touring them; 520 steps, one video frame per step
// (VideoSink) and the four paper snapshots (SnapshotSink), files closed at the end.
void BM_MissionMapC520Steps(benchmark::State& state) {
  const GridMap map = io::load_map_png(std::string(MRTA_SOURCE_DIR) + "/assets/maps/map_c.png");
  WorldSnapshot snapshot = render::testing::cave_scene(map, 50, 5);
  const std::vector<Vec2> route = snapshot.agents[0].path;
  const std::string dir = scratch_file("mission");
  for (auto _ : state) {
    VideoSink video(dir + "/s3.mp4", map.width(), map.height(), RenderStyle{2, true}, 30);
    SnapshotSink snapshots(dir + "/snapshots", map.width(), map.height(), RenderStyle{2, true});
    for (std::int64_t t = 0; t <= 520; ++t) {
      snapshot.time = t;
      if (!route.empty()) snapshot.agents[0].position = route[std::size_t(t) % route.size()];
      video.on_frame(snapshot);
      if (t == 0 || t == 100 || t == 275 || t == 520) snapshots.on_frame(snapshot);
    }
    video.finish();
  }
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_MissionMapC520Steps)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
