add_library(mrta_planning
  src/grid_graph.cpp
  src/astar.cpp
  src/distance_field.cpp
  src/field_store.cpp
  src/field_travel_cost.cpp
  src/planner_registry.cpp
  src/stoppable_travel_cost.cpp
)
target_include_directories(mrta_planning PUBLIC include PRIVATE src)
target_link_libraries(mrta_planning PUBLIC mrta_core)
mrta_module_options(mrta_planning)
