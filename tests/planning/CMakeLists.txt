mrta_add_test(test_planning
  SOURCES planner_test.cpp travel_cost_contract_test.cpp asset_map_test.cpp field_repair_test.cpp field_cache_test.cpp field_store_test.cpp stoppable_travel_cost_test.cpp zeroed_array_test.cpp
  LIBS mrta_planning mrta_io)
