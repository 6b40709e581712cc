add_library(mrta_io
  src/png_codec.cpp
  src/map_loader.cpp
  src/movingai_map.cpp
  src/scenario_loader.cpp
  src/scenario_read.cpp
  src/scenario_checks.cpp
  src/map_event_read.cpp
  src/schema.cpp
  src/overrides.cpp
  src/study_loader.cpp
  src/cats_reader.cpp
  src/round_reader.cpp
  src/json_document.cpp
  src/yaml_document.cpp
  src/yaml_reader.cpp
  src/did_you_mean.cpp
  src/seed_text.cpp
  src/atomic_file.cpp
  src/text_format.cpp
  src/json_writer.cpp
)
target_include_directories(mrta_io PUBLIC include PRIVATE src)
# The scenario validator takes method, solver and planner names and parameters from their
# registries, so io links the modules that register them.
target_link_libraries(mrta_io PUBLIC mrta_core PRIVATE mrta_allocation mrta_planning PNG::PNG yaml-cpp)
mrta_module_options(mrta_io)
