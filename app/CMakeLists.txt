# The command line's commands as a library (tests call them in-process), and the executable.
add_library(mrta_app STATIC
  commands.cpp
  interrupt.cpp
  runner.cpp
  results_writer.cpp
  study.cpp
  study_file.cpp
  study_manifest.cpp
  study_progress.cpp
  study_tables.cpp
  wiring.cpp
)
target_include_directories(mrta_app PUBLIC .)
target_link_libraries(mrta_app PUBLIC mrta_engine mrta_io PRIVATE mrta_allocation mrta_planning mrta_render Threads::Threads yaml-cpp)
mrta_module_options(mrta_app)

add_executable(mrtasim main.cpp)
target_link_libraries(mrtasim PRIVATE mrta_app CLI11::CLI11)
mrta_module_options(mrtasim)
