// Moving AI benchmark maps (docs/maps.md, "Moving AI benchmark maps"): the reader, the choice
// of reader by file name, and scenarios pointing at a .map.
#include "mrta/io/movingai_map.hpp"

#include "io_test_util.hpp"
#include "largest_allocation.hpp"
#include "mrta/core/error.hpp"
#include "mrta/io/map_loader.hpp"
#include "mrta/io/scenario_loader.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace mrta::io {
namespace {

using test::TempDir;
using test::write_bytes;
using ::testing::HasSubstr;
using ::testing::StartsWith;

// The message of the InputError that loading `path` as a Moving AI map throws ("" when it loads).
std::string movingai_error(const std::string& path) {
  try {
    load_map_movingai(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The four header lines of a map of `width` x `height` cells.
std::string header(int height, int width) {
  return "type octile\nheight " + std::to_string(height) + "\nwidth " + std::to_string(width) + "\nmap\n";
}

// A 4x3 map: every cell checked. Row 0 is the line after "map", character x of it is cell x.
TEST(MovingAiMap, SmallMapCellByCell) {
  TempDir dir;
  write_bytes(dir.file("small.map"), header(3, 4) + "..@.\n@T.S\nGWO.\n");
  const GridMap m = load_map_movingai(dir.file("small.map"));
  ASSERT_EQ(m.width(), 4);
  ASSERT_EQ(m.height(), 3);
  const std::vector<std::string> blocked = {"..#.", "##..", ".##."};
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) EXPECT_EQ(m.blocked({x, y}), blocked[y][x] == '#') << "cell (" << x << ", " << y << ")";
  EXPECT_EQ(m.free_count(), 7u);
}

// Each terrain character: . G S passable; @ O T W obstacles (water too: ground agents).
TEST(MovingAiMap, EachTerrainCharacter) {
  TempDir dir;
  const std::string chars = ".GS@OTW";
  const std::vector<bool> obstacle = {false, false, false, true, true, true, true};
  for (std::size_t i = 0; i < chars.size(); ++i) {
    const std::string path = dir.file("one.map");
    write_bytes(path, header(1, 1) + chars[i] + "\n");
    const GridMap m = load_map_movingai(path);
    ASSERT_EQ(m.size(), 1u);
    EXPECT_EQ(m.blocked({0, 0}), obstacle[i]) << "character " << chars[i];
  }
  write_bytes(dir.file("row.map"), header(1, 7) + chars + "\n");
  EXPECT_EQ(load_map_movingai(dir.file("row.map")).cells(), (std::vector<std::uint8_t>{0, 0, 0, 1, 1, 1, 1}));
}

// LF or CRLF, a final line end or none, blank lines after the map, spaces and tabs around the
// header's words and a UTF-8 byte-order mark: all read as the same map.
TEST(MovingAiMap, LineEndsAndWhitespaceAreTolerated) {
  TempDir dir;
  const std::string rows = ".@.\n..T\n";
  write_bytes(dir.file("lf.map"), header(2, 3) + rows);
  const GridMap expected = load_map_movingai(dir.file("lf.map"));
  ASSERT_EQ(expected.cells(), (std::vector<std::uint8_t>{0, 1, 0, 0, 0, 1}));
  const std::vector<std::pair<const char*, std::string>> variants = {
      {"crlf", "type octile\r\nheight 2\r\nwidth 3\r\nmap\r\n.@.\r\n..T\r\n"},
      {"crlf, no final line end", "type octile\r\nheight 2\r\nwidth 3\r\nmap\r\n.@.\r\n..T"},
      {"lf, no final line end", header(2, 3) + ".@.\n..T"},
      {"a final CR alone", header(2, 3) + ".@.\n..T\r"},
      {"blank lines after", header(2, 3) + rows + "\n\n\r\n  \t\n"},
      {"spaced header", "type \t octile  \nheight   2\t\n  width 3\nmap  \n" + rows},
      {"byte-order mark", "\xEF\xBB\xBF" + header(2, 3) + rows},
  };
  for (const auto& [name, text] : variants) {
    write_bytes(dir.file("v.map"), text);
    const GridMap m = load_map_movingai(dir.file("v.map"));
    EXPECT_EQ(m.width(), 3) << name;
    EXPECT_EQ(m.height(), 2) << name;
    EXPECT_EQ(m.cells(), expected.cells()) << name;
  }
}

// Bad files: each an InputError "FILE:LINE[:COL]: what is wrong".
struct BadMovingAi {
  const char* name;
  std::string text;
  const char* place;  // ":LINE:COL: " or ":LINE: " after the file name
  const char* expected;
};

TEST(MovingAiMap, MalformedFilesNameTheFileAndLine) {
  TempDir dir;
  const std::string h = header(3, 4);
  const std::vector<BadMovingAi> cases = {
      // rows
      {"short row", h + "....\n...\n....\n", ":6:4: ", "map row 1 has 3 characters; the header says width 4"},
      {"long row", h + "....\n.....\n....\n", ":6:5: ", "map row 1 has 5 characters; the header says width 4"},
      {"very long row", h + "....\n" + std::string(100000, '.') + "\n....\n",
       ":6:5: ", "map row 1 has 100000 characters"},
      {"long row, crlf", "type octile\r\nheight 1\r\nwidth 2\r\nmap\r\n...\r\n", ":5:3: ", "has 3 characters"},
      {"empty row inside", h + "....\n\n....\n", ":6:1: ", "map row 1 is empty; the header says width 4"},
      {"fewer rows", h + "....\n....\n", ":7: ", "the map ends after 2 rows; the header says height 3"},
      {"fewer rows, no line end", h + "....", ":6: ", "the map ends after 1 row; the header says height 3"},
      {"fewer rows, blank lines", h + "....\n....\n\n\n",
       ":7: ", "the map ends after 2 rows; the header says height 3"},
      {"no rows", h, ":5: ", "the map ends after 0 rows"},
      {"more rows", h + "....\n....\n....\n....\n", ":8:1: ", "more rows than the header's height 3"},
      {"more rows after a blank", h + "....\n....\n....\n\n@@@@\n", ":9:1: ", "more rows than the header's height 3"},
      // characters
      {"unknown letter", h + "....\n..x.\n....\n", ":6:3: ", "unknown character 'x' in map row 1"},
      {"lower-case tree", h + "....\n....\n...t\n", ":7:4: ", "unknown character 't' in map row 2"},
      {"space", h + ". ..\n....\n....\n", ":5:2: ", "unknown character a space in map row 0"},
      {"tab", h + "....\n\t...\n....\n", ":6:1: ", "unknown character a tab"},
      {"NUL byte", h + "....\n....\n.." + std::string(1, '\0') + ".\n", ":7:3: ", "unknown character byte 0x00"},
      {"high byte", h + "\xC3\xA9...\n....\n....\n", ":5:1: ", "unknown character byte 0xC3"},
      {"CR inside a row", h + "..\r.\n....\n....\n", ":5:3: ", "unknown character a carriage return"},
      {"unknown before short", h + "....\n.?\n....\n", ":6:2: ", "unknown character '?'"},
      // sizes
      {"height 0", "type octile\nheight 0\nwidth 4\nmap\n",
       ":2:8: ", "height must be a positive integer (1..8192), got \"0\""},
      {"height negative", "type octile\nheight -3\nwidth 4\nmap\n", ":2:8: ", "got \"-3\""},
      {"height word", "type octile\nheight ten\nwidth 4\nmap\n", ":2:8: ", "got \"ten\""},
      {"height fraction", "type octile\nheight 2.5\nwidth 4\nmap\n", ":2:8: ", "got \"2.5\""},
      {"height signed", "type octile\nheight +3\nwidth 4\nmap\n", ":2:8: ", "got \"+3\""},
      {"height above", "type octile\nheight 8193\nwidth 4\nmap\n",
       ":2:8: ", "height 8193 is above the limit of 8192 cells a side"},
      {"height huge", "type octile\nheight 99999999999999999999999\nwidth 4\nmap\n",
       ":2:8: ", "height 999999999999... is above the limit of 8192"},
      {"width 0", "type octile\nheight 3\nwidth 0\nmap\n",
       ":3:7: ", "width must be a positive integer (1..8192), got \"0\""},
      {"width above", "type octile\nheight 3\nwidth 100000\nmap\n", ":3:7: ", "width 100000 is above the limit"},
      {"height without value", "type octile\nheight\nwidth 4\nmap\n",
       ":2:7: ", "\"height\" needs a value: \"height H\""},
      {"height two values", "type octile\nheight 3 4\nwidth 4\nmap\n",
       ":2:10: ", "unexpected \"4\" after \"height 3\""},
      // header
      {"empty file", "", ":1: ", "the file ends before the header line \"type octile\""},
      {"ends after type", "type octile\n", ":2: ", "the file ends before the header line \"height H\""},
      {"ends after width", "type octile\nheight 3\nwidth 4\n", ":4: ", "missing the line \"map\" after the width"},
      {"no map line", "type octile\nheight 3\nwidth 4\n....\n....\n....\n",
       ":4:1: ", "missing the line \"map\" after the width (it starts the map's rows), got \"....\""},
      {"map line with more", "type octile\nheight 1\nwidth 1\nmap data\n.\n", ":4:1: ", "missing the line \"map\""},
      {"width before height", "type octile\nwidth 4\nheight 3\nmap\n",
       ":2:1: ", "expected the header line \"height H\", got \"width 4\""},
      {"no type line", "height 3\nwidth 4\nmap\n",
       ":1:1: ", "expected the header line \"type octile\", got \"height 3\""},
      {"capitalised key", "Type octile\nheight 1\nwidth 1\nmap\n.\n",
       ":1:1: ", "expected the header line \"type octile\""},
      {"type tile", "type tile\nheight 1\nwidth 1\nmap\n.\n", ":1:6: ", "map type \"tile\": only \"type octile\" maps"},
      {"type hex", "type hex\nheight 1\nwidth 1\nmap\n.\n", ":1:6: ", "map type \"hex\": only \"type octile\""},
      {"type octile_unicost", "type octile_unicost\nheight 1\nwidth 1\nmap\n.\n",
       ":1:6: ", "map type \"octile_unicost\""},
      {"type unknown", "type Octile\nheight 1\nwidth 1\nmap\n.\n", ":1:6: ", "unknown map type \"Octile\""},
      {"long header line", "type octile\n" + std::string(1000, 'h') + "\nwidth 1\nmap\n.\n",
       ":2:1: ", "expected the header line \"height H\", got \"hhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhh...\""},
  };
  for (const BadMovingAi& c : cases) {
    const std::string path = dir.file("bad.map");
    write_bytes(path, c.text);
    const std::string err = movingai_error(path);
    EXPECT_THAT(err, StartsWith(path + c.place)) << c.name;
    EXPECT_THAT(err, HasSubstr(c.expected)) << c.name;
  }
}

// The largest side loads, either way round; one more is refused.
TEST(MovingAiMap, MaxSideIsTheLimit) {
  TempDir dir;
  write_bytes(dir.file("wide.map"), header(1, kMaxMapSide) + std::string(kMaxMapSide, '.') + "\n");
  EXPECT_EQ(load_map_movingai(dir.file("wide.map")).width(), kMaxMapSide);
  std::string tall = header(kMaxMapSide, 1);
  for (int y = 0; y < kMaxMapSide; ++y) tall += "@\n";
  write_bytes(dir.file("tall.map"), tall);
  const GridMap m = load_map_movingai(dir.file("tall.map"));
  EXPECT_EQ(m.height(), kMaxMapSide);
  EXPECT_EQ(m.free_count(), 0u);
  write_bytes(dir.file("wider.map"), header(1, kMaxMapSide + 1) + std::string(kMaxMapSide + 1, '.') + "\n");
  EXPECT_THAT(movingai_error(dir.file("wider.map")), HasSubstr("wider.map:3:7: width 8193 is above the limit"));
}

// A header claiming 8192 x 8192 cells over a few bytes of rows allocates nothing near the
// 64 MiB it claims before finding the rows missing.
TEST(MovingAiMap, ClaimedSizeIsNotAllocatedBeforeTheData) {
  TempDir dir;
  const std::string path = dir.file("claims.map");
  write_bytes(path, header(kMaxMapSide, kMaxMapSide) + std::string(kMaxMapSide, '.') + "\n");
  const test::LargestAllocation largest;
  EXPECT_THAT(movingai_error(path), HasSubstr("claims.map:6: the map ends after 1 row; the header says height 8192"));
  EXPECT_LT(largest.bytes(), std::size_t(1) << 20);
}

// A missing file, a folder, a device and a file above the size limit are errors, not hangs.
TEST(MovingAiMap, MissingFolderDeviceAndOversizedFile) {
  TempDir dir;
  EXPECT_THAT(movingai_error(dir.file("nope.map")), HasSubstr("nope.map: cannot open: No such file or directory"));
  EXPECT_THAT(movingai_error(dir.path().string()), HasSubstr(": not a regular file"));
  EXPECT_THAT(movingai_error("/dev/null"), HasSubstr("/dev/null: not a regular file"));
  const std::string big = dir.file("big.map");
  write_bytes(big, header(1, 1) + ".\n");
  std::filesystem::resize_file(big, kMaxMovingAiFileBytes + 1);  // sparse: no disk used
  EXPECT_THAT(movingai_error(big),
              HasSubstr("big.map: file is 134217729 bytes; a Moving AI map is read up to 128 MiB"));
}

// The same map as .map and as PNG gives identical GridMaps; load_map picks the reader by the
// name's ending, in any case, and reads anything else as PNG.
TEST(MovingAiMap, SameMapAsPngAndMovingAi) {
  TempDir dir;
  GridMap m(23, 11);
  for (int y = 0; y < 11; ++y)
    for (int x = 0; x < 23; ++x) m.set_blocked({x, y}, (x * 7 + y * 3) % 5 == 0 || x == 0 || y == 10);
  save_map_png(dir.file("pattern.png"), m);
  std::string text = header(11, 23);
  const char obstacles[] = "@OTW";
  const char free_chars[] = ".GS";
  for (int y = 0; y < 11; ++y) {
    for (int x = 0; x < 23; ++x) text += m.blocked({x, y}) ? obstacles[(x + y) % 4] : free_chars[(x + y) % 3];
    text += "\r\n";
  }
  write_bytes(dir.file("pattern.map"), text);
  write_bytes(dir.file("PATTERN.MAP"), text);
  const GridMap png = load_map(dir.file("pattern.png"));
  for (const char* name : {"pattern.map", "PATTERN.MAP"}) {
    const GridMap mai = load_map(dir.file(name));
    EXPECT_EQ(mai.width(), png.width()) << name;
    EXPECT_EQ(mai.height(), png.height()) << name;
    EXPECT_EQ(mai.cells(), png.cells()) << name;
  }
  EXPECT_EQ(png.cells(), m.cells());
  // Moving AI text under another name goes to the PNG reader, and a PNG named .map to this one.
  write_bytes(dir.file("pattern.txt"), text);
  try {
    load_map(dir.file("pattern.txt"));
    ADD_FAILURE() << "pattern.txt loaded";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("pattern.txt: not a PNG file"));
  }
  std::filesystem::copy_file(dir.file("pattern.png"), dir.file("png.map"));
  try {
    load_map(dir.file("png.map"));
    ADD_FAILURE() << "png.map loaded";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("png.map:1:1: expected the header line \"type octile\""));
  }
}

// End to end: a scenario file whose map.image is a .map, with map events whose images are a
// .map and a PNG, loads from disk like a PNG scenario; a bad .map is an error at map.image
// naming the map file, line and column.
TEST(MovingAiMap, ScenarioOnAMovingAiMap) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "maps");
  std::filesystem::create_directories(dir.path() / "scenarios");
  // 12 x 6 arena framed by trees, a pond (W) and a swamp (S) inside.
  const std::string arena = header(6, 12) +
                            "TTTTTTTTTTTT\n"
                            "T....SS....T\n"
                            "T..WW......T\n"
                            "T..WW..@@..T\n"
                            "T.......G..T\n"
                            "TTTTTTTTTTTT\n";
  write_bytes(dir.file("maps/arena.map"), arena);
  std::string blocked = arena;
  blocked.replace(blocked.find("T.......G"), 12, "T.....@@G..T");
  write_bytes(dir.file("maps/arena_blocked.map"), blocked);
  save_map_png(dir.file("maps/arena_open.png"), load_map_movingai(dir.file("maps/arena.map")));
  const std::string scenario = dir.file("scenarios/arena.yaml");
  write_bytes(scenario,
              "map:\n  image: ../maps/arena.map\n  agent_radius: 0.4\n"
              "  events: [{at: 5, image: ../maps/arena_blocked.map}, {at: 9, image: ../maps/arena_open.png}]\n"
              "agents: [[1.5, 1.5], [10.5, 4.5]]\n"
              "tasks: {initial: 3, points: [[5.5, 1.5], [8.5, 4.5]]}\n");
  const Scenario s = load_scenario(scenario);
  EXPECT_EQ(s.def.map.image, dir.file("maps/arena.map"));
  ASSERT_EQ(s.map.width(), 12);
  ASSERT_EQ(s.map.height(), 6);
  EXPECT_EQ(s.map.free_count(), 10u * 4 - 4 - 2);  // the inside less the pond and the rock
  EXPECT_TRUE(s.map.free({5, 1}));                 // swamp
  EXPECT_TRUE(s.map.blocked({3, 2}));              // water
  EXPECT_TRUE(s.map.free({8, 4}));                 // G
  ASSERT_EQ(s.map_changes.size(), 2u);             // a .map event, then a PNG one: the kinds mix
  EXPECT_EQ(s.map_changes[0].blocked, (std::vector<Cell>{{6, 4}, {7, 4}}));
  EXPECT_TRUE(s.map_changes[0].cleared.empty());
  EXPECT_TRUE(s.map_changes[1].blocked.empty());
  EXPECT_EQ(s.map_changes[1].cleared, (std::vector<Cell>{{6, 4}, {7, 4}}));

  // A task on the water, and a broken map, are errors at their places.
  write_bytes(scenario, "map: {image: ../maps/arena.map}\nagents: [[1.5, 1.5]]\ntasks: {points: [[3.5, 2.5]]}\n");
  try {
    load_scenario(scenario);
    ADD_FAILURE() << "a task on water loaded";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("tasks.points[0] (3.5, 2.5) is in an obstacle"));
  }
  std::string broken = arena;
  broken[broken.find("T..WW..@@")] = 'X';
  write_bytes(dir.file("maps/arena.map"), broken);
  write_bytes(scenario, "map: {image: ../maps/arena.map}\nagents: [[1.5, 1.5]]\n");
  try {
    load_scenario(scenario);
    ADD_FAILURE() << "a broken map loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), scenario + ":1:14: cannot load map: " + dir.file("maps/arena.map") +
                                         ":8:1: unknown character 'X' in map row 3 (a Moving AI map has . G S for "
                                         "passable terrain and @ O T W for obstacles)");
  }
}

}  // namespace
}  // namespace mrta::io
