// The registered allocation methods: one line each in the list below, and the default (what
// a scenario without `auction.method` runs). A method's entry (name, description, parameters,
// telemetry columns, factory) lives in its own file.
#include "mrta/allocation/methods.hpp"

#include <stdexcept>

#define MRTA_ALLOCATION_METHODS(X) \
  X(nearest)                       \
  X(selective)                     \
  X(ssi)                           \
  X(cbba)

namespace mrta::allocation {

#define MRTA_DECLARE_ENTRY(name) MethodEntry name##_method_entry();
MRTA_ALLOCATION_METHODS(MRTA_DECLARE_ENTRY)
#undef MRTA_DECLARE_ENTRY

const MethodRegistry& methods() {
#define MRTA_ENTRY_MAKER(name) &name##_method_entry,
  static const auto registry = registry_of<MethodFactory>(
      "allocation method", {MRTA_ALLOCATION_METHODS(MRTA_ENTRY_MAKER)}, /* the default: */ &selective_method_entry);
#undef MRTA_ENTRY_MAKER
  return registry;
}

namespace {

const ParamSpec& spec(const MethodEntry& entry, const std::string& key) {
  for (const ParamSpec& p : entry.params)
    if (p.key == key) return p;
  throw std::invalid_argument("method '" + entry.name + "' has no parameter '" + key + "'");
}

}  // namespace

std::string param_text(const AuctionDef& def, const MethodEntry& entry, const std::string& key) {
  const ParamSpec& p = spec(entry, key);
  const auto it = def.params.find(key);
  return it != def.params.end() ? it->second : p.fallback;
}

double param_number(const AuctionDef& def, const MethodEntry& entry, const std::string& key) {
  return std::stod(param_text(def, entry, key));
}

bool param_bool(const AuctionDef& def, const MethodEntry& entry, const std::string& key) {
  return param_text(def, entry, key) == "true";
}

}  // namespace mrta::allocation
