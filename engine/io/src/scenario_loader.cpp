#include "mrta/io/scenario_loader.hpp"

#include "mrta/core/error.hpp"
#include "overrides.hpp"
#include "scenario_read.hpp"
#include "schema.hpp"
#include "yaml_document.hpp"

namespace mrta::io {

namespace {

// Scenario files are a few kilobytes; refusing huge ones keeps the parser's memory bounded.
constexpr DocumentKind kScenarioFile{"scenario", 16u << 20};

Scenario convert(YAML::Node root, const std::string& source, const std::vector<std::string>& overrides,
                 StopToken stop) {
  Reporter rep(source);
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) rep.fail(root, "a scenario must be a map of keys (name: ..., map: ...), got " + describe(root));
  apply_overrides(root, overrides, rep);
  check_keys(rep, root, "");
  ScenarioNodes nodes;
  Scenario s;
  s.def = read_scenario_def(rep, root, source, nodes);
  CheckedMap checked = check_against_map(rep, s.def, nodes, stop);
  s.map_changes = check_map_events(rep, s.def, nodes, checked.map, checked.inflated);
  s.map = std::move(checked.map);
  s.inflated = std::make_shared<const GridMap>(std::move(checked.inflated));
  return s;
}

}  // namespace

Scenario load_scenario_text(const std::string& text, const std::string& source,
                            const std::vector<std::string>& overrides, StopToken stop) {
  try {
    return convert(parse_document(text, source, kScenarioFile), source, overrides, stop);
  } catch (const YAML::Exception& e) {
    // A safety net: every expected case is reported by the readers with a clearer message.
    if (e.mark.is_null()) throw InputError(source, e.msg);
    throw InputError(source, e.mark.line + 1, e.mark.column + 1, e.msg);
  }
}

Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides, StopToken stop) {
  return load_scenario_text(read_document(path, kScenarioFile), path, overrides, stop);
}

}  // namespace mrta::io
