#include "lns_local_search.hpp"
#include "lns_repair.hpp"
#include "lns_state.hpp"

#include "mrta/allocation/reference_lower_bound.hpp"
#include "mrta/allocation/reference_search.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mrta::allocation {

namespace {

// Simulated annealing from 5% of the first plan's makespan down to a hundredth of that.
constexpr double kStartTemperature = 0.05;
constexpr double kTemperatureDrop = 0.01;
// Each iteration removes from 2 tasks up to this share of them, and up to all of them on
// instances of at most 8 tasks, where removing them all is a fresh, noisy start.
constexpr double kLargestRemoval = 0.35;
constexpr int kAlwaysRemovable = 8;
// Noise on the values of places when inserting back.
constexpr double kInsertNoise = 0.3;

double temperature(double first_makespan, std::int64_t iteration, std::int64_t budget) {
  const double progress = budget > 0 ? static_cast<double>(iteration) / static_cast<double>(budget) : 1.0;
  return kStartTemperature * first_makespan * std::pow(kTemperatureDrop, progress);
}

int removal_size(int tasks, Rng& rng) {
  const int low = std::min(tasks, 2);
  const int high = std::max(std::min(tasks, kAlwaysRemovable), static_cast<int>(std::lround(kLargestRemoval * tasks)));
  return low + static_cast<int>(rng.below(static_cast<std::uint64_t>(high - low) + 1));
}

bool accept(const LnsScore& candidate, const LnsScore& current, double t, Rng& rng) {
  const double draw = rng.uniform();  // drawn every time, so the stream does not depend on scores
  if (lns_better(candidate, current)) return true;
  const double worse = candidate.makespan - current.makespan;
  return t > 0.0 && draw < std::exp(-worse / t);
}

bool meets(double makespan, double bound) { return makespan <= bound * (1.0 + 1e-9) + 1e-9; }

ReferencePlan plan_of(const LnsState& s) { return ReferencePlan{s.routes()}; }

}  // namespace

ReferenceSearchResult solve_reference(const ReferenceInstance& instance, const ReferenceSearchDef& def,
                                      const SearchCap& cap, StopToken stop) {
  ReferenceSearchResult result;
  result.lower_bound = reference_lower_bound(instance).value;
  Rng rng(def.seed);
  LnsState current(instance);
  std::vector<int> all(static_cast<std::size_t>(instance.tasks()));
  std::iota(all.begin(), all.end(), 0);
  lns_insert(current, all, InsertRule{2, 0.0}, rng);
  lns_local_search(current, stop);
  LnsState best = current;
  const double first = std::max(current.score().makespan, 1.0);
  result.status = ReferenceStatus::Budget;
  for (std::int64_t it = 0; it < def.iterations; ++it) {
    if (meets(best.score().makespan, result.lower_bound)) {
      result.status = ReferenceStatus::Optimal;
      break;
    }
    stop.throw_if_requested();
    if (cap && cap()) {
      result.status = ReferenceStatus::Capped;
      break;
    }
    LnsState candidate = current;
    std::vector<int> removed = lns_remove(candidate, removal_size(instance.tasks(), rng), rng);
    const int regret = static_cast<int>(rng.below(3));
    lns_insert(candidate, std::move(removed), InsertRule{regret, kInsertNoise}, rng);
    lns_local_search(candidate, stop);
    ++result.iterations;
    if (lns_better(candidate.score(), best.score())) best = candidate;
    if (accept(candidate.score(), current.score(), temperature(first, it, def.iterations), rng))
      current = std::move(candidate);
  }
  if (result.status == ReferenceStatus::Budget && meets(best.score().makespan, result.lower_bound))
    result.status = ReferenceStatus::Optimal;
  result.plan = plan_of(best);
  result.makespan = best.score().makespan;
  return result;
}

}  // namespace mrta::allocation
