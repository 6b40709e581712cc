// The one source of the test suite's shared precompiled-header targets (tests/CMakeLists.txt):
// CMake builds a target's precompiled header with its first source.
