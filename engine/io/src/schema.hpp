#pragma once
// The scenario's key layout (docs/scenarios.md): which keys each section may hold.
#include "yaml_reader.hpp"

#include "mrta/core/registry.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace mrta::io {

/// A registered method's or planner's own section: `auction.<name>` and the parameters
/// written there.
struct MethodSection {
  std::string_view method;               ///< the method's (or planner's) name
  std::string path;                      ///< "auction.<name>"
  std::vector<const ParamSpec*> params;  ///< its parameters, in the registry's storage
};

/// The sections of every registered method, then planner, that has parameters under its own keys.
const std::vector<MethodSection>& method_sections();

/// The parameters registered methods and planners declare directly under `auction:` that are
/// not common keys (`auction.<key>`, read into AuctionDef::params), once each, in
/// registration order.
const std::vector<const ParamSpec*>& own_auction_params();

/// The keys allowed in the section at `path` ("" is the top level, "tasks.arrival" a nested
/// section), or nullptr when `path` is not a section.
const std::vector<std::string_view>* section_keys(std::string_view path);

/// The advice for an unknown `key` in section `path`: "; did you mean 'auction.depth'?" for a
/// close sibling, or for the same key in another section (`depth` at the top level), else
/// "; expected one of: ..." listing the section's keys.
std::string unknown_key_hint(const std::string& path, std::string_view key);

/// Checks the keys of `node` (the section at `path`) and of its nested sections: each must be
/// a known key, written once. Values are left to the converters; null values are noted in
/// `rep` so that errors about them point at their key.
void check_keys(Reporter& rep, const YAML::Node& node, const std::string& path);

}  // namespace mrta::io
