#!/usr/bin/env bash
# The README's test command: installs dependencies, builds, runs the whole suite under ctest.
# Usage: bash tools/test.sh [build-dir]   (extra CMake options via MRTA_CMAKE_ARGS)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build}"
bash "$here/tools/install-deps.sh"
jobs="$(nproc 2>/dev/null || echo 2)"
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release ${MRTA_CMAKE_ARGS:-}
cmake --build "$build" -j "$jobs"
cd "$build"
ctest --output-on-failure -j "$jobs" --timeout 900
