# The command line's commands as a library (tests call them in-process), and the executable.
add_library(mrta_app STATIC
  src/bound_command.cpp
  src/commands.cpp
  src/compare.cpp
  src/compare_input.cpp
  src/compare_stats.cpp
  src/core_split.cpp
  src/interrupt.cpp
  src/output_folder.cpp
  src/peak_memory.cpp
  src/plugins_listing.cpp
  src/run_progress.cpp
  src/progress_heartbeat.cpp
  src/run_resume.cpp
  src/run_summary.cpp
  src/runner.cpp
  src/solve_command.cpp
  src/results_writer.cpp
  src/run_manifest.cpp
  src/steady_clock.cpp
  src/study.cpp
  src/study_manifest.cpp
  src/study_progress.cpp
  src/study_tables.cpp
  src/wiring.cpp
  src/work_pool.cpp
)
target_include_directories(mrta_app PUBLIC include PRIVATE src)
target_link_libraries(mrta_app PUBLIC mrta_sim mrta_io PRIVATE mrta_allocation mrta_planning mrta_render Threads::Threads yaml-cpp CLI11::CLI11)
mrta_module_options(mrta_app)

add_executable(mrtasim src/main.cpp src/cli_errors.cpp src/cli_values.cpp)
target_link_libraries(mrtasim PRIVATE mrta_app CLI11::CLI11)
mrta_module_options(mrtasim)
