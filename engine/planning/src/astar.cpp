#include "mrta/planning/astar.hpp"
#include "mrta/planning/planners.hpp"

#include "open_list.hpp"

#include <algorithm>
#include <bit>

namespace mrta::planning {

AStarTravelCost::AStarTravelCost(std::shared_ptr<const GridMap> map)
    : graph_(std::move(map)), nodes_(graph_.size()), open_(std::make_unique<OpenList>(graph_.size())) {}

AStarTravelCost::~AStarTravelCost() = default;

CostResult AStarTravelCost::cost(Cell from, Cell to) {
  ++stats_.queries;
  if (const auto status = graph_.trivial(from, to)) return CostResult{*status, 0.0};
  const std::uint32_t goal = graph_.index(to);
  if (!search(graph_.index(from), goal)) return CostResult{PlanStatus::Unreachable, 0.0};
  return CostResult{PlanStatus::Exact, nodes_[goal].g.cost()};
}

PlanResult AStarTravelCost::plan(Cell from, Cell to) {
  ++stats_.queries;
  if (const auto status = graph_.trivial(from, to)) return trivial_plan(*status, from);
  const std::uint32_t start = graph_.index(from);
  const std::uint32_t goal = graph_.index(to);
  if (!search(start, goal)) return PlanResult{PlanStatus::Unreachable, 0.0, {}};
  return PlanResult{PlanStatus::Exact, nodes_[goal].g.cost(), trace(start, goal)};
}

bool AStarTravelCost::cached(Cell from, Cell to) const { return graph_.trivial(from, to).has_value(); }

void AStarTravelCost::update_map(const MapUpdate& update) { graph_ = GridGraph(update.map); }

bool AStarTravelCost::search(std::uint32_t start, std::uint32_t goal) {
  ++stats_.searches;
  next_stamp();
  open_->clear();
  const Cell goal_cell = graph_.cell(goal);
  nodes_[start] = Node{MoveCount{}, stamp_, 0, false};
  open(start, MoveCount{}, goal_cell, false);
  while (!open_->empty()) {
    const std::uint32_t i = open_->pop();
    Node& node = nodes_[i];
    node.closed = true;
    ++stats_.expanded_cells;
    if (i == goal) return true;
    relax_neighbours(i, node.g, goal_cell);
  }
  return false;
}

// A consistent heuristic never reopens a closed cell, so closed cells are left alone.
void AStarTravelCost::relax_neighbours(std::uint32_t i, MoveCount g, Cell goal) {
  const MoveCount via[2] = {{g.orthogonal + 1, g.diagonal}, {g.orthogonal, g.diagonal + 1}};
  for (unsigned mask = graph_.moves(i); mask != 0; mask &= mask - 1) {
    const int d = std::countr_zero(mask);
    const MoveCount& next = via[d >> 2];
    const auto n = static_cast<std::uint32_t>(static_cast<std::ptrdiff_t>(i) + graph_.offset(d));
    Node& node = nodes_[n];
    if (node.stamp != stamp_) {
      node = Node{next, stamp_, static_cast<std::uint8_t>(d), false};
      open(n, next, goal, false);
    } else if (!node.closed && next.cost() < node.g.cost()) {
      node.g = next;
      node.parent = static_cast<std::uint8_t>(d);
      open(n, next, goal, true);
    }
  }
}

// f = g + h is itself a move count, so its cost has the exact bits of octile_cost().
void AStarTravelCost::open(std::uint32_t i, MoveCount g, Cell goal, bool decrease) {
  const MoveCount h = octile_moves(graph_.cell(i), goal);
  const double f = MoveCount{g.orthogonal + h.orthogonal, g.diagonal + h.diagonal}.cost();
  const auto tie = static_cast<float>(h.cost());
  if (decrease)
    open_->decrease(i, f, tie);
  else
    open_->insert(i, f, tie);
}

void AStarTravelCost::next_stamp() {
  if (++stamp_ != 0) return;
  for (Node& node : nodes_) node.stamp = 0;  // stamps wrapped: forget every old search
  stamp_ = 1;
}

std::vector<Cell> AStarTravelCost::trace(std::uint32_t start, std::uint32_t goal) const {
  std::vector<Cell> path{graph_.cell(goal)};
  for (std::uint32_t i = goal; i != start;) {
    i = static_cast<std::uint32_t>(static_cast<std::ptrdiff_t>(i) - graph_.offset(nodes_[i].parent));
    path.push_back(graph_.cell(i));
  }
  std::reverse(path.begin(), path.end());
  return path;
}

PlannerEntry astar_planner_entry() {
  PlannerEntry e;
  e.name = "astar";
  e.description = "one A* search per query (octile heuristic, exact grid costs)";
  e.make = [](std::shared_ptr<const GridMap> map, const PlannerParams&, const PlannerShared&) {
    return std::make_unique<AStarTravelCost>(std::move(map));
  };
  return e;
}

}  // namespace mrta::planning
