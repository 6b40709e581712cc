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
mrta_add_bench(bench_bidding SOURCES bench_bidding.cpp LIBS mrta_allocation mrta_planning mrta_io)
mrta_add_bench(bench_render SOURCES bench_render.cpp LIBS mrta_render mrta_io)
mrta_add_bench(bench_sim SOURCES bench_sim.cpp LIBS mrta_engine mrta_allocation mrta_planning mrta_io)
