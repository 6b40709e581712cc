#include "mrta/planning/astar.hpp"
#include "mrta/planning/distance_field.hpp"
#include "mrta/planning/field_store.hpp"
#include "mrta/planning/planners.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace mrta::planning {

FieldTravelCost::FieldTravelCost(std::shared_ptr<const GridMap> map, std::size_t memory_budget,
                                 std::shared_ptr<FieldStore> store)
    : map_(std::move(map)), store_(std::move(store)), budget_(memory_budget) {
  if (!map_) throw std::invalid_argument("FieldTravelCost: null map");
  if (store_ && store_->map() != map_)
    throw std::invalid_argument("FieldTravelCost: the field store is of another map instance");
  graph_ = store_ ? store_->graph() : std::make_shared<const GridGraph>(map_);
}

FieldTravelCost::~FieldTravelCost() = default;

namespace {

// Runs one query on the fallback A* and adds its searches to `stats`.
template <class Query>
auto counted(AStarTravelCost& astar, PlannerStats& stats, const Query& query) {
  const PlannerStats before = astar.stats();
  auto result = query(astar);
  stats.searches += astar.stats().searches - before.searches;
  stats.expanded_cells += astar.stats().expanded_cells - before.expanded_cells;
  return result;
}

}  // namespace

DistanceField::Reading FieldTravelCost::read(Cached& c, Cell from) {
  const DistanceField::Reading r = c.field->read(*graph_, graph_->index(from));
  if (r.expanded > c.charged) {
    stats_.expanded_cells += r.expanded - c.charged;
    c.charged = r.expanded;
  }
  // A field widens its storage in the rare case that a count outgrows 16 bits.
  if (const std::size_t bytes = c.field->memory_bytes(); bytes != c.bytes && &c != &transient_) {
    bytes_ = bytes_ - c.bytes + bytes;
    c.bytes = bytes;
    peak_bytes_ = std::max(peak_bytes_, bytes_);
  }
  return r;
}

CostResult FieldTravelCost::cost(Cell from, Cell to) {
  ++stats_.queries;
  if (const auto status = graph_->trivial(from, to)) return CostResult{*status, 0.0};
  Cached* c = field(to);
  if (c == nullptr) return counted(astar(), stats_, [&](AStarTravelCost& a) { return a.cost(from, to); });
  const std::optional<MoveCount> m = read(*c, from).moves;
  if (!m) return CostResult{PlanStatus::Unreachable, 0.0};  // not hit: same component
  return CostResult{PlanStatus::Exact, m->cost()};
}

PlanResult FieldTravelCost::plan(Cell from, Cell to) {
  ++stats_.queries;
  if (const auto status = graph_->trivial(from, to)) return trivial_plan(*status, from);
  Cached* c = field(to);
  if (c == nullptr) return counted(astar(), stats_, [&](AStarTravelCost& a) { return a.plan(from, to); });
  const std::optional<MoveCount> m = read(*c, from).moves;
  if (!m) return PlanResult{PlanStatus::Unreachable, 0.0, {}};
  return PlanResult{PlanStatus::Exact, m->cost(), c->field->descend(*graph_, from)};
}

bool FieldTravelCost::cached(Cell from, Cell to) const {
  return graph_->trivial(from, to).has_value() || fields_.contains(graph_->index(to));
}

void FieldTravelCost::release(Cell goal) {
  if (!graph_->map().in_bounds(goal)) return;
  const auto it = fields_.find(graph_->index(goal));
  if (it == fields_.end()) return;
  bytes_ -= it->second.bytes;
  uses_.erase(it->second.use);
  fields_.erase(it);
}

// Leaving the store: a shared field is copied before its repair, so the other holders keep
// theirs; the copy's labels, expanded count and storage equal the original's, so the repair
// and its counters are those of the field the planner would have built itself.
void FieldTravelCost::update_map(const MapUpdate& update) {
  transient_ = Cached{};
  store_.reset();
  auto after = std::make_shared<const GridGraph>(update.map);
  bytes_ = 0;
  for (auto& [goal, c] : fields_) {
    if (!c.own) {
      c.own = std::make_shared<DistanceField>(*c.field);
      c.field = c.own;
    }
    stats_.expanded_cells += c.own->repair(*graph_, *after, update.changed, scratch_);
    ++stats_.repairs;
    c.charged = 0;                    // a field that starts again charges its reads afresh
    c.bytes = c.own->memory_bytes();  // a repair may widen a field's storage
    bytes_ += c.bytes;
  }
  graph_ = std::move(after);
  map_ = update.map;
  if (astar_) astar_->update_map(update);
  if (budget_ > 0) evict_to(budget_);
  peak_bytes_ = std::max(peak_bytes_, bytes_);
}

// The field of `goal`, counted as a search whether it was made here or taken from the store.
FieldTravelCost::Cached* FieldTravelCost::field(Cell goal) {
  transient_ = Cached{};
  const std::uint32_t key = graph_->index(goal);
  if (const auto it = fields_.find(key); it != fields_.end()) {
    uses_.splice(uses_.begin(), uses_, it->second.use);
    return &it->second;
  }
  if (!fields_fit_) return nullptr;
  std::shared_ptr<DistanceField> own;
  std::shared_ptr<const DistanceField> f = build(goal, own);
  ++stats_.searches;
  const std::size_t bytes = f->memory_bytes();
  if (budget_ > 0 && bytes > budget_) {
    fields_fit_ = false;  // fields of this map do not fit: this query reads it once, then A*
    transient_ = Cached{std::move(f), std::move(own), {}, bytes, 0};
    return &transient_;
  }
  if (budget_ > 0) evict_to(budget_ - bytes);
  uses_.push_front(key);
  const auto it = fields_.emplace(key, Cached{std::move(f), std::move(own), uses_.begin(), bytes, 0}).first;
  bytes_ += bytes;
  peak_bytes_ = std::max(peak_bytes_, bytes_);
  return &it->second;
}

std::shared_ptr<const DistanceField> FieldTravelCost::build(Cell goal, std::shared_ptr<DistanceField>& own) {
  if (store_) return store_->get(goal);
  own = std::make_shared<DistanceField>(*graph_, goal, DistanceField::Lazy{});
  return own;
}

void FieldTravelCost::evict_to(std::size_t bytes) {
  while (bytes_ > bytes && !uses_.empty()) {
    const auto it = fields_.find(uses_.back());
    bytes_ -= it->second.bytes;
    fields_.erase(it);
    uses_.pop_back();
    ++evictions_;
  }
}

AStarTravelCost& FieldTravelCost::astar() {
  if (!astar_) astar_ = std::make_unique<AStarTravelCost>(map_);
  return *astar_;
}

namespace {

constexpr const char* kMemoryKey = "auction.field.memory_mb";
constexpr double kMaxMemoryMb = 1048576.0;  // 1 TiB
constexpr std::size_t kMiB = std::size_t{1} << 20;

}  // namespace

PlannerEntry field_planner_entry() {
  PlannerEntry e;
  e.name = "field";
  e.description = "one Dijkstra distance field per goal cell, reused by every query to that goal";
  e.params = {
      {kMemoryKey,
       ParamType::Integer,
       "0",
       0.0,
       kMaxMemoryMb,
       {},
       "MiB of distance fields each agent keeps, least recently used dropped first (A* when none fits); "
       "0: no limit"},
  };
  e.make = [](std::shared_ptr<const GridMap> map, const PlannerParams& params, const PlannerShared& shared) {
    const auto it = params.find(kMemoryKey);
    const std::size_t mb = it == params.end() ? 0 : static_cast<std::size_t>(std::stoull(it->second));
    std::shared_ptr<FieldStore> store = shared.fields && shared.fields->map() == map ? shared.fields : nullptr;
    return std::make_unique<FieldTravelCost>(std::move(map), mb * kMiB, std::move(store));
  };
  return e;
}

}  // namespace mrta::planning
