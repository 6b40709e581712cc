add_library(mrta_allocation
  # the registry of methods and the sealed-bid auction round
  src/method_registry.cpp
  src/agent_pool.cpp
  src/sealed_bid_auction.cpp
  src/bundle_reward.cpp
  # winner determination and the coordinator
  src/coordinator.cpp
  src/cbc_solver.cpp
  src/exact_solver.cpp
  src/solver_registry.cpp
  src/set_packing.cpp
  src/lagrangian.cpp
  src/lp_branch.cpp
  src/lp_relaxation.cpp
  src/clique_cuts.cpp
  src/local_search.cpp
  src/cluster_search.cpp
  src/group_bound.cpp
  src/group_search.cpp
  src/column_reduction.cpp
  src/memo_table.cpp
  # bidders
  src/bidding_rules.cpp
  src/bid_limits.cpp
  src/nearest_bidder.cpp
  src/candidate_tree.cpp
  src/neighbour_table.cpp
  src/task_grid.cpp
  src/cost_neighbours.cpp
  src/refinement.cpp
  src/segment_cache.cpp
  src/segment_slots.cpp
  src/selective_bidder.cpp
  # sequential single-item auctions
  src/ssi_agent.cpp
  src/ssi_auction.cpp
  # the consensus-based bundle algorithm
  src/cbba.cpp
  src/cbba_agent.cpp
  src/cbba_comm_graph.cpp
  src/cbba_consensus.cpp
  # the best plan possible of a static mission, as a reference
  src/reference_plan.cpp
  src/reference_lower_bound.cpp
  src/lns_state.cpp
  src/lns_local_search.cpp
  src/lns_repair.cpp
  src/lns_search.cpp
)
target_include_directories(mrta_allocation PUBLIC include PRIVATE src)
target_link_libraries(mrta_allocation PUBLIC mrta_core PRIVATE PkgConfig::CBC Threads::Threads)
mrta_module_options(mrta_allocation)
