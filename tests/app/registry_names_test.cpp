// A plug-in's name (and its own key paths, `auction.<name>...`) is written only in its own
// files and in the registration files: everything else reads names and defaults from the
// registries (docs/extending.md). The names come from the registries themselves, so a newly
// registered plug-in is checked too. A file is a plug-in's own when its name carries the
// plug-in's name as one of its `_`-separated words (nearest_bidder.cpp, distance_field.hpp);
// a registration file is a source file that builds a registry (calls `registry_of<`). A line that holds the
// same word with another meaning says so with the words "not a plug-in name".
#include "mrta/allocation/methods.hpp"
#include "mrta/allocation/winner_solver.hpp"
#include "mrta/core/registry.hpp"
#include "mrta/io/scenario_loader.hpp"
#include "mrta/planning/planners.hpp"

#include "cli_process.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace mrta {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> plugin_names() {
  std::vector<std::string> out;
  for (const auto& names : {allocation::methods().names(), allocation::solvers().names(), planning::planners().names()})
    out.insert(out.end(), names.begin(), names.end());
  return out;
}

// The `_`-separated words of the file's stem.
std::set<std::string> stem_words(const fs::path& file) {
  std::set<std::string> words;
  std::istringstream in(file.stem().string());
  for (std::string w; std::getline(in, w, '_');) words.insert(w);
  return words;
}

// The texts that name plug-in `name` in source: the name as a string literal, or one of its
// own key paths.
std::vector<std::string> spellings(const std::string& name) {
  return {"\"" + name + "\"", "'" + name + "'", "\"auction." + name + "\"", "\"auction." + name + "."};
}

TEST(RegistryNames, PluginNamesAppearOnlyInTheirOwnFilesAndTheRegistrations) {
  const std::vector<std::string> names = plugin_names();
  ASSERT_GE(names.size(), 3u);
  std::map<std::string, int> in_own_files;
  std::vector<std::string> misplaced;
  int registrations = 0;
  for (const char* dir : {"engine", "allocation", "render", "app", "tools"}) {
    for (const auto& item : fs::recursive_directory_iterator(fs::path(MRTA_SOURCE_DIR) / dir)) {
      const fs::path& file = item.path();
      const std::string ext = file.extension().string();
      if (!item.is_regular_file() || (ext != ".cpp" && ext != ".hpp" && ext != ".py")) continue;
      const std::string text = testing::slurp(file.string());
      const bool registration = ext == ".cpp" && text.find("registry_of<") != std::string::npos;
      registrations += registration ? 1 : 0;
      const std::set<std::string> words = stem_words(file);
      std::istringstream lines(text);
      int number = 0;
      for (std::string line; std::getline(lines, line);) {
        ++number;
        if (line.find("not a plug-in name") != std::string::npos) continue;
        for (const std::string& name : names)
          for (const std::string& s : spellings(name)) {
            if (line.find(s) == std::string::npos) continue;
            if (words.count(name) != 0)
              ++in_own_files[name];
            else if (!registration)
              misplaced.push_back(fs::relative(file, MRTA_SOURCE_DIR).string() + ":" + std::to_string(number) + ": " +
                                  s);
          }
      }
    }
  }
  EXPECT_EQ(registrations, 3) << "one registration file per plug point: methods, solvers, planners";
  for (const std::string& name : names) EXPECT_GT(in_own_files[name], 0) << name << ": its entry names it";
  std::string list;
  for (const std::string& m : misplaced) list += "\n  " + m;
  EXPECT_TRUE(misplaced.empty()) << "plug-in names outside their own files and the registrations:" << list;
}

struct Dummy {};

PlugEntry<Dummy> first() { return {"first", "the first", "", {}, {}, {}}; }
PlugEntry<Dummy> second() { return {"second", "the second", "", {}, {}, {}}; }
PlugEntry<Dummy> unlisted() { return {"unlisted", "not among the makers", "", {}, {}, {}}; }

// The default is declared at registration: it is one of the entries, and the empty name
// (a definition that names none) stands for it.
TEST(RegistryDefaults, TheRegistrationDeclaresTheDefault) {
  const auto r = registry_of<Dummy>("dummy", {&first, &second}, &second);
  EXPECT_EQ(r.default_name(), "second");
  EXPECT_EQ(r.at("").name, "second");
  EXPECT_EQ(r.at("first").name, "first");
  EXPECT_THROW(registry_of<Dummy>("dummy", {&first, &second}, &unlisted), std::logic_error);
  Registry<Dummy> none("dummy");
  none.add(first());
  EXPECT_THROW((void)none.default_name(), std::logic_error);
  EXPECT_THROW(none.set_default("second"), std::logic_error);
  EXPECT_THROW(none.add(PlugEntry<Dummy>{}), std::logic_error);  // no name
}

// Every plug point has a default, and a scenario that names no plug-in is loaded with the
// defaults' names written in; the fallback solver is registered.
TEST(RegistryDefaults, TheLoaderWritesTheDefaultsIn) {
  const io::Scenario s = io::load_scenario_text(
      "map: {image: " + std::string(MRTA_SOURCE_DIR) + "/tests/app/data/rooms.png}\nagents: [[3, 3]]\n", "d.yaml");
  EXPECT_EQ(s.def.auction.method, allocation::methods().default_name());
  EXPECT_EQ(s.def.auction.solver, allocation::solvers().default_name());
  EXPECT_EQ(s.def.auction.planner, planning::planners().default_name());
  EXPECT_NE(allocation::solvers().find(allocation::fallback_solver()), nullptr);
}

}  // namespace
}  // namespace mrta
