add_library(mrta_io
  src/map_loader.cpp
  src/scenario_loader.cpp
  src/atomic_file.cpp
)
target_include_directories(mrta_io PUBLIC include PRIVATE src)
target_link_libraries(mrta_io PUBLIC mrta_core PRIVATE PNG::PNG yaml-cpp)
mrta_module_options(mrta_io)
