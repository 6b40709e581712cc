// docs/scenarios.md lists the methods, solvers and planners from the registries, not from a
// hand-kept list: its generated section equals `mrtasim methods --markdown` (regenerate it
// with that command after registering something), and the plain listing names every entry.
#include "mrta/allocation/methods.hpp"
#include "mrta/app/plugins_listing.hpp"

#include "cli_process.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace mrta {
namespace {

TEST(RegistryDocs, ScenariosDocHoldsTheGeneratedTables) {
  const std::string doc = testing::slurp(std::string(MRTA_SOURCE_DIR) + "/docs/scenarios.md");
  const std::string begin = "<!-- registry:begin -->\n", end = "<!-- registry:end -->";
  const std::size_t b = doc.find(begin), e = doc.find(end);
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(e, std::string::npos);
  EXPECT_EQ(doc.substr(b + begin.size(), e - b - begin.size()), app::plugins_listing(true))
      << "regenerate the section with: mrtasim methods --markdown";
}

// Every row of the generated tables has as many cells as its header: a `|` inside a cell (an
// enum's choices) is escaped.
TEST(RegistryDocs, GeneratedRowsHaveTheirHeadersCells) {
  std::istringstream in(app::plugins_listing(true));
  const auto cells = [](const std::string& line) {
    int n = 0;
    for (std::size_t i = 0; i < line.size(); ++i) n += line[i] == '|' && (i == 0 || line[i - 1] != '\\') ? 1 : 0;
    return n;
  };
  int header = -1;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] != '|') {
      header = -1;
      continue;
    }
    if (header < 0) header = cells(line);
    EXPECT_EQ(cells(line), header) << line;
  }
}

TEST(RegistryDocs, MethodsCommandListsEveryEntry) {
  const testing::Output out = testing::run("methods");
  ASSERT_EQ(out.status, 0) << out.text;
  for (const auto& e : allocation::methods().entries()) {
    EXPECT_NE(out.text.find("  " + e.name + "  " + e.description), std::string::npos) << e.name;
    for (const ParamSpec& p : e.params) EXPECT_NE(out.text.find(p.key), std::string::npos) << p.key;
  }
  for (const char* solver : {"cbc", "exact"})
    EXPECT_NE(out.text.find(std::string("  ") + solver + "  "), std::string::npos);
  for (const char* planner : {"astar", "field"})
    EXPECT_NE(out.text.find(std::string("  ") + planner + "  "), std::string::npos);
}

}  // namespace
}  // namespace mrta
