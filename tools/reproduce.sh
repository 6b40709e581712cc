#!/usr/bin/env bash
# Reproduces the paper's evaluation end to end: the whole study (scenarios 1 and 2 on maps A,
# B and C with the baseline and the selective method at D_T = 3, 6, 9, 100 runs each, and the
# scenario-3 tunnel inspection), then every figure and the report beside the paper's claims.
# Killed or interrupted, run it again: finished runs are kept and skipped (--resume).
# Usage: bash tools/reproduce.sh [OUT]   (default out/paper; extra study flags via MRTA_STUDY_ARGS)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-out/paper}"
bash "$here/tools/install-deps.sh"
cmake -S "$here" -B "$here/build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$here/build" -j "$(nproc 2>/dev/null || echo 2)" --target mrtasim
cd "$here"
"$here/build/app/mrtasim" study scenarios/paper/study_paper.yaml --out "$out" --resume ${MRTA_STUDY_ARGS:-}
/usr/bin/python3 "$here/tools/figures" "$out" --out "$out"
echo "figures: $out/figures/   report: $out/report.md"
