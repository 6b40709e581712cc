#pragma once
// Plug points registered once: each implementation (an allocation method, a winner solver,
// a path planner) is an entry with its name, a one-line description, its parameters and its
// factory. Everything that lists names (the scenario validator, `mrtasim methods`, the docs
// tables, output writers) reads them from the registry, never from a list kept by hand.
#include "mrta/core/telemetry.hpp"

#include <algorithm>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace mrta {

/// The type of a plug-in parameter as scenario files write it.
enum class ParamType {
  Integer,  ///< a whole number in [lo, hi]
  Real,     ///< a finite number in [lo, hi]
  Boolean,  ///< true / false
  Choice,   ///< one of `choices`
};

/// One parameter of a plug-in: where it is written, its type, default, range and meaning.
struct ParamSpec {
  std::string key;                   ///< key path in a scenario, e.g. "auction.<name>.objective"
  ParamType type = ParamType::Real;  ///< how it is read
  std::string fallback;              ///< the default, as a scenario would write it
  double lo = 0.0;                   ///< Integer / Real: smallest allowed value
  double hi = 0.0;                   ///< Integer / Real: largest allowed value
  std::vector<std::string> choices;  ///< Choice: the allowed values
  std::string doc;                   ///< one line: meaning and unit
};

/// One registered implementation of a plug point.
template <class Factory>
struct PlugEntry {
  std::string name;                 ///< what scenarios write (`auction.method: <name>`)
  std::string description;          ///< one line for `mrtasim methods` and the docs
  std::string label;                ///< what tables and figures call it (e.g. "baseline"); empty: its name
  std::vector<ParamSpec> params;    ///< its parameters (keys it alone reads)
  std::vector<ColumnSpec> columns;  ///< the telemetry it reports (rounds.csv columns)
  Factory make;                     ///< builds an instance

  /// True when one of its parameters is written at `key`.
  bool has_param(const std::string& key) const {
    return std::any_of(params.begin(), params.end(), [&](const ParamSpec& p) { return p.key == key; });
  }
};

/// The registered implementations of one plug point, in registration order, one of them the
/// default (what a scenario that names none gets).
template <class Factory>
class Registry {
 public:
  /// `kind` names the plug point in messages, e.g. "allocation method".
  explicit Registry(std::string kind) : kind_(std::move(kind)) {}

  /// Registers an entry; a second entry of the same name, or an empty name (which stands for
  /// the default), is a programming error.
  void add(PlugEntry<Factory> entry) {
    if (entry.name.empty()) throw std::logic_error("a " + kind_ + " needs a name");
    if (find(entry.name) != nullptr) throw std::logic_error(kind_ + " '" + entry.name + "' is registered twice");
    entries_.push_back(std::move(entry));
  }
  /// The entry of that name, or null.
  const PlugEntry<Factory>* find(const std::string& name) const {
    for (const auto& e : entries_)
      if (e.name == name) return &e;
    return nullptr;
  }
  /// Makes the registered entry `name` the default; an unknown name is a programming error.
  void set_default(const std::string& name) {
    if (find(name) == nullptr)
      throw std::logic_error(kind_ + " '" + name + "' is not registered; it cannot be the default");
    default_ = name;
  }
  /// The default entry's name (a registry without one is a programming error).
  const std::string& default_name() const {
    if (default_.empty()) throw std::logic_error("no default " + kind_ + " is registered");
    return default_;
  }
  /// The entry of that name, the default for an empty name (a definition that names none);
  /// throws std::invalid_argument listing the registered names.
  const PlugEntry<Factory>& at(const std::string& name) const {
    if (name.empty()) return *find(default_name());
    if (const auto* e = find(name)) return *e;
    throw std::invalid_argument("unknown " + kind_ + " '" + name + "' (registered: " + joined_names() + ")");
  }
  /// Every entry, in registration order.
  const std::vector<PlugEntry<Factory>>& entries() const { return entries_; }
  /// Every name, in registration order.
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& e : entries_) out.push_back(e.name);
    return out;
  }
  /// "a, b, c".
  std::string joined_names() const {
    std::string out;
    for (const auto& e : entries_) out += (out.empty() ? "" : ", ") + e.name;
    return out;
  }
  /// What is registered here, e.g. "allocation method".
  const std::string& kind() const { return kind_; }

 private:
  std::string kind_;
  std::vector<PlugEntry<Factory>> entries_;
  std::string default_;
};

/// A registry of `kind` holding the entries that `makers` build, in that order, the one
/// `default_maker` builds (one of `makers`) its default; for the one static registry of a
/// plug point (`static const auto r = registry_of<F>(kind, {...}, &default_entry);`).
template <class Factory>
Registry<Factory> registry_of(std::string kind, std::initializer_list<PlugEntry<Factory> (*)()> makers,
                              PlugEntry<Factory> (*default_maker)()) {
  Registry<Factory> r(std::move(kind));
  for (auto make : makers) {
    r.add(make());
    if (make == default_maker) r.set_default(r.entries().back().name);
  }
  r.default_name();  // the default must be one of `makers`
  return r;
}

}  // namespace mrta
