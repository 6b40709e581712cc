# One test executable per module; data found through MRTA_TEST_DATA_DIR / MRTA_SOURCE_DIR.
# The test sources themselves are compiled with MRTA_TEST_OPTIMIZE (the libraries they test keep
# the build type's flags): the time of a test run is spent in the libraries, while GoogleTest's
# macros make test files the slowest to optimise. The sanitizer build uses -O0 here. An
# executable marked ORACLES spends its time in brute-force oracles of its own (a plain Dijkstra
# per query, exhaustive enumeration) and is always compiled at -O1.
set(MRTA_TEST_OPTIMIZE "-O1" CACHE STRING "Optimisation flag for the test sources only")
# Every test source parses GoogleTest, GoogleMock and the same standard headers; precompiling
# them once per test executable saves about a third of a test file's compile time. ccache
# cannot cache compiles that use a precompiled header, so the default is off with a launcher.
if(CMAKE_CXX_COMPILER_LAUNCHER)
  set(mrta_test_pch_default OFF)
else()
  set(mrta_test_pch_default ON)
endif()
option(MRTA_TEST_PCH "Precompile the headers every test source includes" ${mrta_test_pch_default})
# One precompiled header per optimisation level, shared by every test executable compiled at
# that level (a header compiled for one executable is valid for all: same headers, same flags;
# the executables' own -D definitions appear in none of these headers). Building it once
# instead of once per executable saves about 9 s of compile time an executable.
if(MRTA_TEST_PCH)
  set(mrta_pch_levels test)
  if(NOT MRTA_TEST_OPTIMIZE STREQUAL "-O1")
    list(APPEND mrta_pch_levels oracles)
  endif()
  foreach(level IN LISTS mrta_pch_levels)
    add_library(mrta_${level}_pch OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/support/pch_anchor.cpp)
    target_link_libraries(mrta_${level}_pch PRIVATE GTest::gtest GTest::gmock)
    mrta_module_options(mrta_${level}_pch)
    target_precompile_headers(mrta_${level}_pch PRIVATE <gtest/gtest.h> <gmock/gmock.h> <algorithm> <filesystem>
                              <fstream> <map> <set> <sstream> <string> <vector>)
  endforeach()
  target_compile_options(mrta_test_pch PRIVATE ${MRTA_TEST_OPTIMIZE})
  set(mrta_oracles_pch mrta_test_pch)
  if(TARGET mrta_oracles_pch)
    target_compile_options(mrta_oracles_pch PRIVATE -O1)
    set(mrta_oracles_pch mrta_oracles_pch)
  endif()
endif()
function(mrta_add_test name)
  cmake_parse_arguments(ARG "ORACLES" "COST" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    MRTA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MRTA_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    MRTASIM_EXE="$<TARGET_FILE:mrtasim>")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/support)
  mrta_module_options(${name})
  if(ARG_ORACLES)
    # Brute-force oracles written in the test code itself: their run time is the test's own.
    target_compile_options(${name} PRIVATE -O1)
  else()
    target_compile_options(${name} PRIVATE ${MRTA_TEST_OPTIMIZE})
  endif()
  if(MRTA_TEST_PCH AND ARG_ORACLES)
    target_precompile_headers(${name} REUSE_FROM ${mrta_oracles_pch})
  elseif(MRTA_TEST_PCH)
    target_precompile_headers(${name} REUSE_FROM mrta_test_pch)
  endif()
  # COST: ctest -j starts the costliest tests first. A fresh build has no timings of earlier
  # runs, so without it a long test that happens to be declared late ends the run alone.
  if(NOT ARG_COST)
    set(ARG_COST 0)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 COST ${ARG_COST})
endfunction()

add_subdirectory(core)
add_subdirectory(planning)
add_subdirectory(physics)
add_subdirectory(io)
add_subdirectory(sim)
add_subdirectory(allocation)
add_subdirectory(render)
add_subdirectory(app)
add_subdirectory(maps)
add_subdirectory(scenarios)
add_subdirectory(tools)
add_subdirectory(study)
add_subdirectory(behaviour)
add_subdirectory(cluster)
