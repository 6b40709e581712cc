add_library(mrta_physics
  src/merge_obstacles.cpp
  src/physics_world.cpp
)
target_include_directories(mrta_physics PUBLIC include PRIVATE src)
target_link_libraries(mrta_physics PUBLIC mrta_core PRIVATE box2d::box2d)
mrta_module_options(mrta_physics)
