#pragma once
// The command line's `--set key.path=value`, applied to the parsed document before it is read.
#include "yaml_reader.hpp"

#include <string>
#include <vector>

namespace mrta::io {

/// Applies each "key.path=value" to `root` (a map): the value is parsed as YAML and replaces
/// the key, creating missing sections on the way. Throws mrta::InputError naming the
/// override ("--set auction.dpeth=6: unknown key ...") for a malformed text, an unknown key
/// (with a did-you-mean) or a value that is not YAML. The placed values are noted in `rep`
/// so that later errors in them name the override too.
void apply_overrides(YAML::Node& root, const std::vector<std::string>& overrides, Reporter& rep);

}  // namespace mrta::io
