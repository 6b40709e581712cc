# libFuzzer targets (docs/robustness.md), built by tools/fuzz.sh with clang and
# MRTA_SANITIZE=fuzzer-no-link,address,undefined so that the libraries are instrumented too.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MRTA_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++")
endif()

function(mrta_add_fuzzer name)
  add_executable(${name} ${name}.cpp fuzz_support.cpp)
  target_link_libraries(${name} PRIVATE mrta_io mrta_core)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  mrta_module_options(${name})
endfunction()

mrta_add_fuzzer(fuzz_scenario)
mrta_add_fuzzer(fuzz_map_png)
mrta_add_fuzzer(fuzz_map_movingai)
mrta_add_fuzzer(fuzz_study)
mrta_add_fuzzer(fuzz_round)
