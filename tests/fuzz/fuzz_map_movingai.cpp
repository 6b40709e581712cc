// libFuzzer target for the Moving AI map reader: the input is a .map file's bytes.
// movingai_map.hpp has no in-memory entry point, so each input goes to a scratch file named
// *.map and is read through load_map, which picks that reader by the name.
// Any exception but mrta::InputError aborts; so does an accepted map outside 1..kMaxMapSide,
// one whose cells differ from the input's rows read by the plain rule below (line 5 + y of the
// input, one '\r' before its '\n' dropped, is row y; @ O T W are obstacles), or one that does
// not read back the same from its own text (checked up to kMaxRoundTripCells).
#include "fuzz_support.hpp"
#include "mrta/io/map_loader.hpp"
#include "mrta/io/movingai_map.hpp"

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace {

constexpr std::size_t kMaxRoundTripCells = std::size_t(1) << 20;

void check(bool ok, const std::string& what) {
  if (!ok) mrta::fuzz::die("fuzz_map_movingai", what);
}

// The input's rows against the map: every accepted map must be its header's rows, cell by cell.
void check_cells(const mrta::GridMap& map, std::string_view text) {
  std::size_t at = 0;
  for (int skip = 0; skip < 4; ++skip) {
    at = text.find('\n', at);
    check(at != std::string_view::npos, "accepted a map whose header has fewer than four lines");
    ++at;
  }
  for (int y = 0; y < map.height(); ++y) {
    std::size_t end = text.find('\n', at);
    if (end == std::string_view::npos) end = text.size();
    std::string_view row = text.substr(at, end - at);
    if (!row.empty() && row.back() == '\r') row.remove_suffix(1);
    check(row.size() == std::size_t(map.width()), "accepted map row " + std::to_string(y) + " of " +
                                                      std::to_string(row.size()) + " characters for width " +
                                                      std::to_string(map.width()));
    for (int x = 0; x < map.width(); ++x)
      check(map.blocked({x, y}) == (std::strchr("@OTW", row[x]) != nullptr && row[x] != '\0'),
            "cell (" + std::to_string(x) + ", " + std::to_string(y) + ") does not follow its character");
    at = end + 1;
  }
}

void check_map(const mrta::GridMap& map, std::string_view text, const std::string& copy) {
  const int side = mrta::io::kMaxMapSide;
  check(map.width() >= 1 && map.height() >= 1 && map.width() <= side && map.height() <= side,
        "accepted a map of " + std::to_string(map.width()) + "x" + std::to_string(map.height()) + " cells");
  check(map.size() == std::size_t(map.width()) * std::size_t(map.height()), "cell count is not width * height");
  check_cells(map, text);
  if (map.size() > kMaxRoundTripCells) return;
  std::string again =
      "type octile\nheight " + std::to_string(map.height()) + "\nwidth " + std::to_string(map.width()) + "\nmap\n";
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) again += map.blocked({x, y}) ? '@' : '.';
    again += '\n';
  }
  mrta::fuzz::write_bytes(copy, again.data(), again.size());
  const mrta::GridMap back = mrta::io::load_map_movingai(copy);
  check(back.width() == map.width() && back.height() == map.height() && back.cells() == map.cells(),
        "the map's own text reads back differently");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = mrta::fuzz::scratch_dir() + "/input.map";
  static const std::string copy = mrta::fuzz::scratch_dir() + "/copy.map";
  mrta::fuzz::write_bytes(path, data, size);
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  mrta::fuzz::expect_input_error_only("fuzz_map_movingai", [&] { check_map(mrta::io::load_map(path), text, copy); });
  return 0;
}
