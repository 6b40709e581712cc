// Every mrtasim command that reads a map takes a Moving AI benchmark map (.map) as it takes a
// PNG: check, run and render through a scenario's map.image and its map events, plan and maps
// on the command line (docs/maps.md, "Moving AI benchmark maps").
#include "cli_process.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

using mrta::testing::Output;
using mrta::testing::run;

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// A 12 x 6 arena framed by trees, with a pond (W, an obstacle), rock (@) and swamp (S, free);
// CRLF line ends as in files made on Windows.
const std::string kArena =
    "type octile\r\nheight 6\r\nwidth 12\r\nmap\r\n"
    "TTTTTTTTTTTT\r\n"
    "T....SS....T\r\n"
    "T..WW......T\r\n"
    "T..WW..@@..T\r\n"
    "T.......G..T\r\n"
    "TTTTTTTTTTTT\r\n";

class MovingAiCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = mrta::testing::scratch("mrtasim-movingai-", ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    write_text(dir_ / "arena.map", kArena);
    std::string closed = kArena;
    closed.replace(closed.find("T.......G"), 12, "T.....@@G..T");
    write_text(dir_ / "arena_closed.map", closed);
    write_text(dir_ / "arena.yaml",
               "name: arena\nruns: 1\n"
               "map:\n  image: arena.map\n  agent_radius: 0.4\n"
               "  events: [{at: 3, image: arena_closed.map}]\n"
               "agents: [[1.5, 1.5], [10.5, 4.5]]\n"
               "tasks: {initial: 3, points: [[5.5, 1.5]]}\n"
               "mission: {max_steps: 60}\n"
               "auction: {solver: exact, depth: 2, bundles: 20}\n");
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

// check reads the .map and its event map; run and render go through the same loader.
TEST_F(MovingAiCli, ScenarioCommandsReadAMovingAiMap) {
  const Output check = run("check " + path("arena.yaml"));
  ASSERT_EQ(check.status, 0) << check.text;
  EXPECT_NE(check.text.find("arena.map: 12x6, 34 free cells"), std::string::npos) << check.text;
  EXPECT_NE(check.text.find("map events 1 (2 cells to rock, 0 cleared)"), std::string::npos) << check.text;
  const Output r = run("run " + path("arena.yaml") + " --quiet --no-render --out " + path("out"));
  ASSERT_EQ(r.status, 0) << r.text;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "runs.csv"));
  const Output img = run("render " + path("arena.yaml") + " --quiet --at 0,5 --out " + path("images"));
  ASSERT_EQ(img.status, 0) << img.text;
  EXPECT_TRUE(fs::exists(dir_ / "images" / "render" / "run-0" / "step-0.png"));
  EXPECT_TRUE(fs::exists(dir_ / "images" / "render" / "run-0" / "step-5.png"));
}

// plan and maps take a .map on the command line: plan finds the straight path along a free row
// and refuses a start on water; maps writes the figure arena.png.
TEST_F(MovingAiCli, PlanAndMapsReadAMovingAiMap) {
  // Straight along row 4 from x = 1 to x = 10 through the G cell: 9 orthogonal moves.
  const Output plan = run("plan " + path("arena.map") + " 1.5 4.5 10.5 4.5");
  ASSERT_EQ(plan.status, 0) << plan.text;
  EXPECT_EQ(plan.text, "cost 9\nlength 10\n");
  // Water is an obstacle: a start on the pond is refused.
  const Output wet = run("plan " + path("arena.map") + " 3.5 2.5 10.5 4.5");
  EXPECT_EQ(wet.status, 2) << wet.text;
  EXPECT_NE(wet.text.find("obstacle"), std::string::npos) << wet.text;
  const Output maps = run("maps " + path("arena.map") + " --scale 2 --out " + path("figures"));
  ASSERT_EQ(maps.status, 0) << maps.text;
  EXPECT_TRUE(fs::exists(dir_ / "figures" / "arena.png"));
}

// A malformed .map is exit 2 with the map file, line and column, from plan and from check.
TEST_F(MovingAiCli, MalformedMapNamesFileLineAndColumn) {
  std::string bad = kArena;
  bad.replace(bad.find("T..WW..@@..T"), 12, "T..WW..@@.T");  // row 3 one character short
  write_text(dir_ / "arena.map", bad);
  const Output plan = run("plan " + path("arena.map") + " 1.5 1.5 10.5 4.5");
  EXPECT_EQ(plan.status, 2) << plan.text;
  EXPECT_NE(plan.text.find("arena.map:8:12: map row 3 has 11 characters; the header says width 12"), std::string::npos)
      << plan.text;
  const Output check = run("check " + path("arena.yaml"));
  EXPECT_EQ(check.status, 2) << check.text;
  EXPECT_NE(check.text.find("arena.yaml:4:10: cannot load map: " + path("arena.map") + ":8:12: map row 3 has 11"),
            std::string::npos)
      << check.text;
}

}  // namespace
