#!/usr/bin/env bash
# tools/bench.sh --quick on a built tree: every Google Benchmark target leaves a CSV with its
# runs (none failed), the 4-agent rounds are solved by both solvers and proved optimal, the
# CATS auctions by both, agreeing where both prove the optimum, and
# machine.txt says what ran; with --rounds the dumped rounds stay, and solving them again gives
# the same rounds, every one optimal.
# Usage: bench_sh_test.sh SOURCE_DIR BUILD_DIR WORK_DIR
set -euo pipefail
src="$1" build="$2" work="$3"
rm -rf "$work" "$work.rounds"
# The whole-mission benchmarks (a run of a paper scenario per iteration, fixed iteration
# counts) are left out but one, and the 16-agent SSI rounds, so that the test stays short.
MRTA_BENCH_FILTER='-^S1MapA|^S1MapC|Selective9|Mission|/16/200' bash "$src/tools/bench.sh" --quick --no-build --build "$build" --out "$work" --rounds "$work.rounds" >"$work.log" 2>&1 ||
  { cat "$work.log" >&2; echo "tools/bench.sh failed" >&2; exit 1; }
targets=$(sed -n 's/^mrta_add_bench(\([a-z_]*\) .*/\1/p' "$src/bench/CMakeLists.txt")
[ -n "$targets" ] || { echo "no bench targets found" >&2; exit 1; }
for t in $targets; do
  csv="$work/$t.csv"
  [ -s "$csv" ] || { echo "$t: no CSV" >&2; exit 1; }
  runs=$(sed -n '/^name,iterations/,$p' "$csv" | tail -n +2 | wc -l)
  [ "$runs" -ge 1 ] || { echo "$t: no runs in its CSV" >&2; exit 1; }
  failed=$(sed -n '/^name,iterations/,$p' "$csv" | tail -n +2 | awk -F, '$6 == "true"' | wc -l)
  [ "$failed" = 0 ] || { echo "$t: $failed runs failed" >&2; exit 1; }
  echo "$t: $runs runs"
done
for solver in exact cbc; do
  line=$(grep "^4x50,$solver," "$work/rounds_summary.csv") || { echo "no 4x50 $solver summary" >&2; exit 1; }
  rounds=$(echo "$line" | cut -d, -f3)
  optimal=$(echo "$line" | cut -d, -f7)
  [ "$rounds" -ge 15 ] && [ "$optimal" = "$rounds" ] ||
    { echo "4x50 $solver: $optimal of $rounds rounds optimal" >&2; exit 1; }
done
kept=$(find "$work.rounds/4x50/rounds" -name 'round-*.json' | wc -l)
exact_rounds=$(grep "^4x50,exact," "$work/rounds_summary.csv" | cut -d, -f3)
[ "$kept" = "$exact_rounds" ] || { echo "kept $kept round files, solved $exact_rounds" >&2; exit 1; }
again=$("$build/bench/bench_rounds" --solvers exact --out "$work/again.csv" "$work.rounds/4x50" | grep "^4x50,exact,")
[ "$(echo "$again" | cut -d, -f3)" = "$exact_rounds" ] && [ "$(echo "$again" | cut -d, -f7)" = "$exact_rounds" ] ||
  { echo "kept rounds solved again: $again" >&2; exit 1; }
# The CATS auctions (tools/cats_legacy.py): 8 in a quick run, each solved by both solvers;
# where both prove the optimum they agree on it.
for solver in exact cbc; do
  line=$(grep "^auctions,$solver," "$work/rounds_summary.csv") || { echo "no auctions $solver summary" >&2; exit 1; }
  [ "$(echo "$line" | cut -d, -f3)" = 8 ] || { echo "auctions $solver: $line" >&2; exit 1; }
done
disagree=$(awk -F, 'NR > 1 && $14 == "optimal" { v[$2] = v[$2] " " $11; n[$2]++ }
  END { for (r in n) if (n[r] == 2) { split(v[r], a, " "); d = a[1] - a[2]; if (d < 0) d = -d;
        if (d > 1e-6 * (a[2] < 0 ? -a[2] : a[2]) + 1e-9) print r } }' "$work/rounds_auctions.csv")
[ -z "$disagree" ] || { echo "exact and CBC prove different optima on: $disagree" >&2; exit 1; }
proved=$(awk -F, 'NR > 1 && $14 == "optimal"' "$work/rounds_auctions.csv" | wc -l)
[ "$proved" -ge 8 ] || { echo "only $proved auction solves proved optimal" >&2; exit 1; }
grep -q '^commit: ' "$work/machine.txt" || { echo "machine.txt has no commit" >&2; exit 1; }
echo "ok"
