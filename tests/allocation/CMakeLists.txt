mrta_add_test(test_solvers SOURCES solver_contract_test.cpp coordinator_test.cpp column_reduction_test.cpp clique_cuts_test.cpp cluster_search_test.cpp group_bound_test.cpp group_search_test.cpp lp_branch_test.cpp quaternary_heap_test.cpp LIBS mrta_allocation)
target_include_directories(test_solvers PRIVATE ${PROJECT_SOURCE_DIR}/allocation/src)
# The Clp stop handler test drives Clp directly.
target_link_libraries(test_solvers PRIVATE PkgConfig::CBC)
mrta_add_test(test_bidders ORACLES SOURCES candidate_tree_test.cpp neighbour_table_test.cpp refinement_test.cpp nearest_bidder_test.cpp segment_cache_test.cpp segment_slots_test.cpp selective_bidder_test.cpp coupled_tree_test.cpp LIBS mrta_allocation mrta_planning mrta_io)
mrta_add_test(test_methods_ssi ORACLES SOURCES ssi_test.cpp LIBS mrta_allocation mrta_planning mrta_io)
mrta_add_test(test_methods_cbba ORACLES SOURCES cbba_test.cpp LIBS mrta_allocation mrta_planning mrta_io)
mrta_add_test(test_reference_plan ORACLES COST 50 SOURCES reference_plan_test.cpp LIBS mrta_allocation mrta_planning)
mrta_add_test(test_agent_pool SOURCES agent_pool_test.cpp LIBS mrta_allocation)
