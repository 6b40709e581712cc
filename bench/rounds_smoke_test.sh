#!/usr/bin/env bash
# bench_rounds on a run folder as tools/bench.sh makes it (`mrtasim run --dump-rounds`, which
# also writes run.json and other files): every dumped round is read and solved, none is
# skipped or misread, and the exact solver proves each optimal.
# Usage: rounds_smoke_test.sh MRTASIM BENCH_ROUNDS SOURCE_DIR WORK_DIR
set -euo pipefail
mrtasim="$1" bench="$2" src="$3" work="$4"
rm -rf "$work"
mkdir -p "$work"
"$mrtasim" run "$src/scenarios/paper/s1_map_a.yaml" --runs 1 --jobs 1 --dump-rounds --no-render --no-timing \
  --quiet --set mission.max_steps=30 --out "$work/4x50"
dumped=$(find "$work/4x50" -name 'round-*.json' | wc -l)
[ "$dumped" -ge 5 ] || { echo "expected at least 5 dumped rounds, got $dumped" >&2; exit 1; }
"$bench" --solvers exact --repeat 1 --out "$work/rounds.csv" "$work/4x50" >"$work/summary.csv"
cat "$work/summary.csv"
# workload,solver,rounds,median_ms,p95_ms,max_ms,optimal,max_gap,over_1pct
line=$(grep '^4x50,exact,' "$work/summary.csv")
rounds=$(echo "$line" | cut -d, -f3)
optimal=$(echo "$line" | cut -d, -f7)
[ "$rounds" = "$dumped" ] || { echo "solved $rounds rounds of $dumped" >&2; exit 1; }
[ "$optimal" = "$dumped" ] || { echo "$optimal of $dumped rounds proved optimal" >&2; exit 1; }
[ "$(($(wc -l <"$work/rounds.csv") - 1))" = "$dumped" ] || { echo "rounds.csv has not one row a round" >&2; exit 1; }
echo "ok: $dumped rounds"
