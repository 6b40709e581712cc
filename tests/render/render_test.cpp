// Renderer tests: golden images of small committed scenes, orientation, colours, the step
// counter, the map texture cache and the GL context counter.
#include "golden.hpp"
#include "mrta/render/renderer.hpp"
#include "test_scenes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <thread>
#include <tuple>

namespace mrta::render {
namespace {

using testing::matches_golden;

constexpr Rgb kObstacle{48, 48, 48};
constexpr Rgb kFree{240, 240, 240};
constexpr Rgb kText{20, 20, 20};

bool red_dominant(Rgb c) { return c.r > 150 && c.r > c.g + 80 && c.r > c.b + 80; }
bool blue_dominant(Rgb c) { return c.b > 150 && c.b > c.r + 80 && c.b > c.g + 80; }
bool green_dominant(Rgb c) { return c.g > 120 && c.g > c.r + 50 && c.g > c.b + 50; }

// small_scene() drawn on small_map() at `scale`, with or without the step counter.
Image draw_small_scene(int scale, bool step_counter) {
  const GridMap map = testing::small_map();
  Renderer renderer(40, 30, RenderStyle{scale, step_counter});
  return renderer.draw(testing::small_scene(map));
}

// Golden scene: small_scene() (3 open tasks, 1 done, 2 agents with paths) at scale 2 with the
// step counter "t = 42" is an 80x78 image, the 80x60 map below an 18-pixel label band, equal
// to data/small_scale2.png.
TEST(RendererGolden, SmallSceneScale2WithCounter) {
  const Image image = draw_small_scene(2, true);
  ASSERT_EQ(image.width, 80);
  ASSERT_EQ(image.height, 78);
  EXPECT_TRUE(matches_golden("small_scale2", image));
}

// Golden scene: the same scene at scale 3 without the counter is 120x90, data/small_scale3.png.
TEST(RendererGolden, SmallSceneScale3) {
  const Image image = draw_small_scene(3, false);
  ASSERT_EQ(image.width, 120);
  ASSERT_EQ(image.height, 90);
  EXPECT_TRUE(matches_golden("small_scale3", image));
}

// Golden scene: small_scene() just after a map event at step 40, drawn at scale 3 with the
// counter (in its band above the map): rock fell on x 12..14, y 9..11 (drawn orange, old rock stays grey) and the foot
// of the wall, x 20..21, y 14..15, was cleared (drawn pale yellow); data/event_scale3.png.
TEST(RendererGolden, FrameJustAfterAMapEvent) {
  GridMap map = testing::small_map();
  testing::block_rect(map, 12, 9, 14, 11);
  WorldSnapshot s = testing::small_scene(map);
  for (int y = 9; y <= 11; ++y)
    for (int x = 12; x <= 14; ++x) s.changed.push_back({Cell{x, y}, true, 40});
  for (int y = 14; y <= 15; ++y)
    for (int x = 20; x <= 21; ++x) {
      map.set_blocked({x, y}, false);
      s.changed.push_back({Cell{x, y}, false, 40});
    }
  Renderer renderer(40, 30, RenderStyle{3, true});
  const Image image = renderer.draw(s);
  EXPECT_TRUE(matches_golden("event_scale3", image));
  const int band = image.height - 30 * 3;  // the label band above the map
  ASSERT_GT(band, 0);
  const Rgb new_rock = image.at(13 * 3 + 1, band + 10 * 3 + 1);
  EXPECT_GT(new_rock.r, 180);
  EXPECT_LT(new_rock.b, 70);
  EXPECT_EQ(image.at(32 * 3 + 1, band + 22 * 3 + 1), kObstacle);  // the old lower block
  const Rgb cleared = image.at(20 * 3 + 1, band + 15 * 3 + 1);
  EXPECT_GT(cleared.r, 230);
  EXPECT_LT(cleared.b, 150);
}

// Golden scene: nine agents on a 60x14 map at scale 3 show the palette, the ninth red again.
TEST(RendererGolden, PaletteScale3) {
  const GridMap map(60, 14);
  Renderer renderer(60, 14, RenderStyle{3, false});
  const Image image = renderer.draw(testing::palette_scene(map));
  EXPECT_TRUE(matches_golden("palette_scale3", image));
  // Agent 0 at map (4, 5) -> pixel (12, 15); agent 8 at (56, 5) -> (168, 15).
  EXPECT_EQ(image.at(168, 15), image.at(12, 15)) << "agent 8 is drawn in agent 0's colour";
  EXPECT_TRUE(red_dominant(image.at(168, 15)));
}

// A 40x30 map whose only obstacle is cell (0,0), at scale 2: image pixels (0..1, 0..1) are
// dark, and the top-right, bottom-left and bottom-right corners are light (not flipped).
TEST(RendererOrientation, TopLeftObstacleIsTopLeft) {
  GridMap map(40, 30);
  map.set_blocked({0, 0}, true);
  WorldSnapshot snapshot;
  snapshot.map = &map;
  Renderer renderer(40, 30, RenderStyle{2, false});
  const Image image = renderer.draw(snapshot);
  EXPECT_EQ(image.at(0, 0), kObstacle);
  EXPECT_EQ(image.at(1, 1), kObstacle);
  EXPECT_EQ(image.at(2, 0), kFree);
  EXPECT_EQ(image.at(0, 2), kFree);
  EXPECT_EQ(image.at(79, 0), kFree);
  EXPECT_EQ(image.at(0, 59), kFree);
  EXPECT_EQ(image.at(79, 59), kFree);
}

// small_scene() at scale 2: agent 0 at map (3.5, 22.5) -> pixel (7, 45) is red, agent 1 at
// (16.5, 24.5) -> (33, 49) blue, open task (12, 20) -> (25, 41) green, block cell (7, 6) ->
// (15, 13) dark, free cell (2, 2) -> (5, 5) light, done task (4, 14) -> (9, 29) faint green.
TEST(RendererColours, AgentsTasksAndMap) {
  const Image image = draw_small_scene(2, false);
  EXPECT_TRUE(red_dominant(image.at(7, 45)));
  EXPECT_TRUE(blue_dominant(image.at(33, 49)));
  EXPECT_TRUE(green_dominant(image.at(25, 41)));
  EXPECT_TRUE(green_dominant(image.at(75, 25)));
  EXPECT_EQ(image.at(15, 13), kObstacle);
  EXPECT_EQ(image.at(5, 5), kFree);
  const Rgb done = image.at(9, 29);
  EXPECT_NE(done, kFree);
  EXPECT_GT(done.g, done.r + 20);
  EXPECT_GT(int(done.r) + done.g + done.b, int(image.at(25, 41).r) + image.at(25, 41).g + image.at(25, 41).b)
      << "a completed task is fainter (lighter) than an open one";
}

// A path from agent 1 at (16.5, 24.5) to (22.5, 18.5) passes through map (19.75, 21.25), the
// centre of pixel (39, 42): drawn in agent 1's blue.
TEST(RendererColours, PathInAgentColour) {
  const Image image = draw_small_scene(2, false);
  EXPECT_TRUE(blue_dominant(image.at(39, 42)));
}

// Agents 0, 1 are red and blue; the palette has eight distinct colours and agent 8 is red.
TEST(RendererColours, PaletteCycles) {
  EXPECT_TRUE(red_dominant(agent_colour(0)));
  EXPECT_TRUE(blue_dominant(agent_colour(1)));
  EXPECT_EQ(agent_colour(8), agent_colour(0));
  EXPECT_EQ(agent_colour(9), agent_colour(1));
  for (int i = 0; i < 8; ++i) {
    for (int j = i + 1; j < 8; ++j) EXPECT_NE(agent_colour(i), agent_colour(j)) << i << " vs " << j;
  }
}

// "t = 42" at scale 2 (font pixel 2, text from (2, 2) in the band): the '=' bar's first dot
// covers pixels (26..27, 6..7) in text colour; "t = 43" differs from it only inside the last
// digit's cell, x in [62, 72), y in [2, 16).
TEST(RendererLabel, StepCounterDrawsTime) {
  const GridMap map = testing::small_map();
  WorldSnapshot snapshot = testing::small_scene(map);
  Renderer with(40, 30, RenderStyle{2, true});
  const Image t42 = with.draw(snapshot);
  snapshot.time = 43;
  const Image t43 = with.draw(snapshot);
  EXPECT_EQ(t42.at(27, 7), kText);
  int changed = 0;
  for (int y = 0; y < t42.height; ++y) {
    for (int x = 0; x < 80; ++x) {
      if (t42.at(x, y) == t43.at(x, y)) continue;
      ++changed;
      EXPECT_TRUE(x >= 62 && x < 72 && y >= 2 && y < 16) << "pixel (" << x << ", " << y << ") changed";
    }
  }
  EXPECT_GT(changed, 0);
}

// The rows below the band of a frame with the label, the legend or both are the frame
// without them: neither ever covers the map, at any scale or map size.
TEST(RendererBand, NeverCoversTheMap) {
  const GridMap small = testing::small_map();
  const GridMap cave = testing::cave_map(64, 64, 1);
  struct Case {
    const GridMap* map;
    WorldSnapshot scene;
    int scale;
  };
  const std::vector<Case> cases = {{&small, testing::small_scene(small), 1},
                                   {&small, testing::small_scene(small), 3},
                                   {&cave, testing::cave_scene(cave, 8, 2), 2}};
  for (const Case& c : cases) {
    Renderer plain(c.map->width(), c.map->height(), RenderStyle{c.scale, false});
    const Image bare = plain.draw(c.scene);
    for (const auto& [label, legend] : {std::pair{true, false}, {false, true}, {true, true}}) {
      RenderStyle style{c.scale, label};
      style.legend = legend;
      Renderer banded(c.map->width(), c.map->height(), style);
      const Image image = banded.draw(c.scene);
      ASSERT_EQ(image.width, bare.width);
      ASSERT_GT(image.height, bare.height);
      EXPECT_EQ(banded.height(), image.height);
      const int band = image.height - bare.height;
      Image map_area = bare;
      std::copy(image.rgb.begin() + std::ptrdiff_t(band) * image.width * 3, image.rgb.end(), map_area.rgb.begin());
      Image diff;
      // As a golden image: llvmpipe may round an edge pixel differently at another offset.
      EXPECT_LE(testing::count_differing(map_area, bare, diff), 2)
          << "scale " << c.scale << " label " << label << " legend " << legend;
      // The band is the white backdrop with ink on it, never the map's free-space grey.
      int backdrop = 0;
      for (int y = 0; y < band; ++y)
        for (int x = 0; x < image.width; ++x) backdrop += image.at(x, y) == Rgb{255, 255, 255} ? 1 : 0;
      EXPECT_GT(backdrop, image.width * band / 2);
    }
  }
}

// The legend shows each symbol in the scene's colours: an agent in agent 0's red, an open
// task's green, a path in agent 1's blue; on a narrow frame it wraps onto more rows, and its
// height does not depend on the step (a video keeps one frame size).
TEST(RendererBand, LegendShowsTheSymbols) {
  const GridMap wide_map(320, 40);
  WorldSnapshot scene;
  scene.map = &wide_map;
  RenderStyle style{2, true};
  style.legend = true;
  Renderer wide(320, 40, style);
  const Image image = wide.draw(scene);
  const int band = image.height - 80;
  EXPECT_EQ(band, 18);  // one row: label and legend side by side at font pixel 2
  int red = 0, green = 0, blue = 0;
  for (int y = 0; y < band; ++y)
    for (int x = 0; x < image.width; ++x) {
      red += red_dominant(image.at(x, y)) ? 1 : 0;
      green += green_dominant(image.at(x, y)) ? 1 : 0;
      blue += blue_dominant(image.at(x, y)) ? 1 : 0;
    }
  EXPECT_GT(red, 20);
  EXPECT_GT(green, 10);
  EXPECT_GT(blue, 10);
  scene.time = 10000000;
  EXPECT_EQ(wide.draw(scene).height, image.height);
  const GridMap narrow_map(40, 30);
  scene.map = &narrow_map;
  Renderer narrow(40, 30, style);
  EXPECT_GT(narrow.draw(scene).height - 60, 18);  // several rows of a smaller font
}

// Two frames of one map upload it once; a copy at another address with the same cells needs
// no upload; editing cell (2, 2) in place uploads again and pixel (5, 5) turns dark.
TEST(RendererCache, MapUploadedOncePerContents) {
  GridMap map = testing::small_map();
  Renderer renderer(40, 30, RenderStyle{2, false});
  renderer.draw(testing::small_scene(map));
  renderer.draw(testing::small_scene(map));
  EXPECT_EQ(renderer.map_uploads(), 1);
  const GridMap copy = map;
  renderer.draw(testing::small_scene(copy));
  EXPECT_EQ(renderer.map_uploads(), 1);
  map.set_blocked({2, 2}, true);
  const Image image = renderer.draw(testing::small_scene(map));
  EXPECT_EQ(renderer.map_uploads(), 2);
  EXPECT_EQ(image.at(5, 5), kObstacle);
}

// small_scene() without the counter uses 8 colours (obstacle, free, task ring and fill, done
// task, outline, red, blue): drawn with supersample 1 no other colour appears; with 2 the
// averaged disc and path edges add intermediate ones.
TEST(RendererAntialiasing, SupersamplingSmoothsEdges) {
  const GridMap map = testing::small_map();
  auto distinct_colours = [&](int supersample) {
    Renderer renderer(40, 30, RenderStyle{2, false, supersample});
    const Image image = renderer.draw(testing::small_scene(map));
    std::set<std::tuple<int, int, int>> colours;
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) colours.insert({image.at(x, y).r, image.at(x, y).g, image.at(x, y).b});
    }
    return colours.size();
  };
  EXPECT_EQ(distinct_colours(1), 8u);
  EXPECT_GT(distinct_colours(2), 20u);
  EXPECT_THROW(Renderer(40, 30, RenderStyle{2, false, 3}), std::runtime_error);
}

// A 40x30 renderer given a 30x30 map throws instead of drawing garbage.
TEST(RendererErrors, MapSizeMismatchThrows) {
  const GridMap map(30, 30);
  WorldSnapshot snapshot;
  snapshot.map = &map;
  Renderer renderer(40, 30, RenderStyle{});
  EXPECT_THROW(renderer.draw(snapshot), std::runtime_error);
  EXPECT_THROW(Renderer(0, 30, RenderStyle{}), std::runtime_error);
}

// Two renderers drawing alternately on one thread, and one drawing on another thread, give
// the same image for the same scene: each draw binds its own context.
TEST(RendererContexts, InterleavedAndThreadedDrawsAgree) {
  const GridMap map = testing::small_map();
  const GridMap cave = testing::cave_map(64, 64, 1);
  const WorldSnapshot scene = testing::small_scene(map);
  Renderer a(40, 30, RenderStyle{2, true});
  Renderer b(64, 64, RenderStyle{1, true});
  const Image first = a.draw(scene);
  b.draw(testing::cave_scene(cave, 8, 2));
  EXPECT_EQ(a.draw(scene).rgb, first.rgb);
  Image threaded;
  std::thread worker([&] {
    Renderer c(40, 30, RenderStyle{2, true});
    threaded = c.draw(scene);
  });
  worker.join();
  EXPECT_EQ(threaded.rgb, first.rgb);
}

// Making one Renderer creates exactly one context; drawing with it creates none.
TEST(RendererContexts, OneContextPerRenderer) {
  const std::int64_t before = contexts_created();
  const GridMap map = testing::small_map();
  Renderer renderer(40, 30, RenderStyle{});
  EXPECT_EQ(contexts_created(), before + 1);
  renderer.draw(testing::small_scene(map));
  renderer.draw(testing::small_scene(map));
  EXPECT_EQ(contexts_created(), before + 1);
}

// An expired task at cell (10, 7) of an empty 40x30 map at scale 4 (centre (10.5, 7.5) ->
// pixel (42, 30)): its ring (1.75 map units right of the centre -> pixel (49, 30)) and its
// cross (the centre) are red, inside the ring between the arms (1 unit above) is free space,
// and an open task in its place is green at the centre and not red on the ring.
TEST(RendererTasks, ExpiredTaskIsARedCrossInARing) {
  const GridMap map(40, 30);
  Renderer renderer(40, 30, RenderStyle{4, false});
  WorldSnapshot s;
  s.map = &map;
  s.expired_tasks = {testing::task_at(0, {10, 7})};
  const Image expired = renderer.draw(s);
  EXPECT_TRUE(red_dominant(expired.at(42, 30)));
  EXPECT_TRUE(red_dominant(expired.at(49, 30)));
  EXPECT_EQ(expired.at(42, 26), kFree);
  s.open_tasks = s.expired_tasks;
  s.expired_tasks.clear();
  const Image open = renderer.draw(s);
  EXPECT_TRUE(green_dominant(open.at(42, 30)));
  EXPECT_FALSE(red_dominant(open.at(49, 30)));
}

}  // namespace
}  // namespace mrta::render

namespace mrta::render {
namespace {

// A frame above kMaxDrawnPixels is refused before OSMesa sees it (it crashed Mesa's
// rasteriser): a 1024 x 1024 map draws at scale 11 (11264 px, 22528 drawn at supersample 2)
// and not at scale 12; without supersampling scale 16 fits.
TEST(RendererLimits, FramesAboveTheDrawnPixelLimitAreRefused) {
  EXPECT_EQ(frame_size_problem(1024, 1024, RenderStyle{11, false}), "");
  const std::string problem = frame_size_problem(1024, 1024, RenderStyle{12, false});
  EXPECT_EQ(problem,
            "the frame would be 12288 x 12288 px, drawn 24576 x 24576 at supersample 2: more than the 536870911 drawn "
            "px the renderer can draw");
  EXPECT_EQ(frame_size_problem(1024, 1024, RenderStyle{16, false, 1}), "");
  EXPECT_NE(frame_size_problem(8192, 8192, RenderStyle{16, true, 4}), "");
  // The band above the map counts: a map just fitting without it does not fit with it.
  EXPECT_EQ(frame_size_problem(8192, 16380, RenderStyle{1, false, 2}), "");
  EXPECT_NE(frame_size_problem(8192, 16380, RenderStyle{1, true, 2}), "");
  EXPECT_THROW(Renderer(1024, 1024, RenderStyle{12, false}), std::runtime_error);
}

}  // namespace
}  // namespace mrta::render
