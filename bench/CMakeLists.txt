# Google Benchmark targets, one per module: `build/bench/bench_<module>`.
function(mrta_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark_main)
  target_compile_definitions(${name} PRIVATE MRTA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  mrta_module_options(${name})
endfunction()

mrta_add_bench(bench_planning SOURCES bench_planning.cpp LIBS mrta_planning mrta_io)
mrta_add_bench(bench_solvers SOURCES bench_solvers.cpp LIBS mrta_allocation)
mrta_add_bench(bench_bidding SOURCES bench_bidding.cpp LIBS mrta_app mrta_allocation mrta_planning mrta_io)
mrta_add_bench(bench_render SOURCES bench_render.cpp LIBS mrta_render mrta_io)
mrta_add_bench(bench_sim SOURCES bench_sim.cpp LIBS mrta_app mrta_sim mrta_io)
mrta_add_bench(bench_physics SOURCES bench_physics.cpp LIBS mrta_physics)
target_include_directories(bench_physics PRIVATE ${PROJECT_SOURCE_DIR}/tests/physics)
mrta_add_bench(bench_methods_ssi SOURCES bench_methods_ssi.cpp LIBS mrta_app mrta_allocation mrta_planning mrta_io)
# Not a Google Benchmark: it re-solves dumped rounds and reports per-round quantiles.
add_executable(bench_rounds bench_rounds.cpp)
target_link_libraries(bench_rounds PRIVATE mrta_app mrta_allocation mrta_io)
mrta_module_options(bench_rounds)
# Not a Google Benchmark: whole rounds of one run, with N bidding threads, and the peak memory.
add_executable(bench_parallel bench_parallel.cpp)
target_link_libraries(bench_parallel PRIVATE mrta_app mrta_io)
mrta_module_options(bench_parallel)
if(MRTA_BUILD_TESTS)
  # tools/bench.sh's real-round step on a folder as `mrtasim run --dump-rounds` writes it.
  add_test(NAME bench_rounds_reads_a_run_folder
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rounds_smoke_test.sh $<TARGET_FILE:mrtasim>
                   $<TARGET_FILE:bench_rounds> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/rounds_smoke)
  set_tests_properties(bench_rounds_reads_a_run_folder PROPERTIES TIMEOUT 120)
  # tools/bench.sh --quick on this build (short Google Benchmark runs, the 4-agent rounds).
  add_test(NAME bench_sh_quick
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench_sh_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/bench_sh_quick)
  set_tests_properties(bench_sh_quick PROPERTIES TIMEOUT 600 COST 40)
endif()
