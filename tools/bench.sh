#!/usr/bin/env bash
# Runs every benchmark and writes CSV (docs/performance.md, "Benchmarks"):
#   OUT/<target>.csv        each Google Benchmark target (bench/bench_*.cpp), its CSV output
#   OUT/rounds.csv          winner determination per real 4x50 round: exact and CBC on the same rounds
#   OUT/rounds_large.csv    the same for the 16x200 and 50x500 rounds (exact; a 20000-node budget)
#   OUT/rounds_large_gap.csv the 16x200 rounds at the default budget with a 1% gap tolerance (exact)
#   OUT/rounds_auctions.csv the same for combinatorial auctions in the CATS format (exact and CBC)
#   OUT/rounds_summary.csv  per workload and solver: median, p95, max ms, optimal rounds, worst gap
#   OUT/machine.txt         what it ran on (cores, CPU, commit)
# Usage: bash tools/bench.sh [--build DIR] [--out DIR] [--quick] [--no-build] [--rounds DIR]
#   --quick: short Google Benchmark runs and only the first 20 of the 4-agent rounds (a smoke
#            test, not a reference).
#   --rounds DIR: keep the dumped rounds in DIR/<workload>; a workload already there is solved
#            again instead of dumped. The runs that dump rounds take the solver's own answers,
#            so after a solver change the later rounds differ: compare solvers on kept rounds.
#   MRTA_BENCH_FILTER=F: a Google Benchmark filter for every target (`-REGEX` leaves out matches).
# Compare two result folders with: python3 tools/bench_compare.py OLD_DIR NEW_DIR
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$here/build"
out="$here/out/bench"
quick=0
compile=1
keep=""
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --quick) quick=1; shift ;;
    --no-build) compile=0; shift ;;
    --rounds) keep="$2"; shift 2 ;;
    *) echo "error: tools/bench.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
mkdir -p "$out"
out="$(cd "$out" && pwd)"

# The Google Benchmark targets, as bench/CMakeLists.txt declares them.
targets=$(sed -n 's/^mrta_add_bench(\([a-z_]*\) .*/\1/p' "$here/bench/CMakeLists.txt")
if [ "$compile" = 1 ]; then
  # shellcheck disable=SC2086
  cmake --build "$build" -j "$(nproc 2>/dev/null || echo 2)" --target $targets bench_rounds mrtasim
fi

scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
rounds="$scratch/rounds"
if [ -n "$keep" ]; then
  mkdir -p "$keep"
  rounds="$(cd "$keep" && pwd)"
fi
min_time=""
[ "$quick" = 1 ] && min_time="--benchmark_min_time=0.01"
filter=()
[ -n "${MRTA_BENCH_FILTER:-}" ] && filter=("--benchmark_filter=$MRTA_BENCH_FILTER")
# Each target writes JSON, which tools/bench_csv.py turns into CSV: Google Benchmark's own CSV
# writer aborts when one binary's benchmarks report different counters, as ours do.
for t in $targets; do
  echo "== $t" >&2
  # shellcheck disable=SC2086
  "$build/bench/$t" --benchmark_out="$scratch/$t.json" --benchmark_out_format=json $min_time "${filter[@]}" >/dev/null
  /usr/bin/python3 "$here/tools/bench_csv.py" "$scratch/$t.json" "$out/$t.csv"
done

# Real rounds: dump the rounds of the workloads, then solve each with every solver in one
# process. 4x50 is the paper's scenario 1 on map A (one run); the larger ones live in
# bench/scenarios/ (16x200: four runs, 50x500: one).
dump() {  # NAME RUNS SCENARIO [--set ...]
  local name="$1" runs="$2" scenario="$3"
  shift 3
  if [ -n "$keep" ] && [ -d "$rounds/$name/rounds" ]; then
    echo "== rounds $name (kept, in $rounds/$name)" >&2
    return
  fi
  echo "== rounds $name" >&2
  "$build/app/mrtasim" run "$scenario" --runs "$runs" --jobs 2 --dump-rounds --no-render --no-timing --quiet \
    --out "$rounds/$name" "$@"
}
quick_steps=()
[ "$quick" = 1 ] && quick_steps=(--set mission.max_steps=100)
dump 4x50 1 "$here/scenarios/paper/s1_map_a.yaml" "${quick_steps[@]}"
"$build/bench/bench_rounds" --solvers exact,cbc --out "$out/rounds.csv" "$rounds/4x50" >"$out/rounds_summary.csv"
# Combinatorial auctions in the CATS format (tools/cats_legacy.py): the legacy distributions
# at 100 goods and 500 bids, single bids and bidders of 4 bids, exact and CBC on each.
auctions="$rounds/auctions"
if [ ! -d "$auctions" ]; then
  count=2
  [ "$quick" = 1 ] && count=1
  /usr/bin/python3 "$here/tools/cats_legacy.py" --out "$auctions" --goods 100 --bids 500 --count "$count"
  /usr/bin/python3 "$here/tools/cats_legacy.py" --out "$auctions" --goods 100 --bids 500 --count "$count" \
    --per-bidder 4 --dist L3,L4,L6
fi
"$build/bench/bench_rounds" --solvers exact,cbc --out "$out/rounds_auctions.csv" "$auctions" |
  tail -n +2 >>"$out/rounds_summary.csv"
if [ "$quick" = 0 ]; then
  # The large rounds with the bench scenarios' budget (20000 nodes). CBC needs minutes per
  # such round (docs/performance.md); MRTA_BENCH_CBC_LARGE=1 includes it anyway.
  # Four runs of 16x200 (other task draws): one run's 20 rounds can be a lucky sample.
  dump 16x200 4 "$here/bench/scenarios/wdp_16x200.yaml"
  dump 50x500 1 "$here/bench/scenarios/wdp_50x500.yaml"
  large="exact"
  [ "${MRTA_BENCH_CBC_LARGE:-0}" = 1 ] && large="exact,cbc"
  "$build/bench/bench_rounds" --solvers "$large" --budget 20000 --out "$out/rounds_large.csv" \
    "$rounds/16x200" "$rounds/50x500" | tail -n +2 >>"$out/rounds_summary.csv"
  # The 16x200 rounds again at the default budget with a gap tolerance of 1%
  # (`auction.solve_gap: 0.01`): the summary's workload is 16x200-gap0.01.
  "$build/bench/bench_rounds" --solvers exact --gap 0.01 --out "$out/rounds_large_gap.csv" "$rounds/16x200" |
    tail -n +2 | sed 's/^16x200,/16x200-gap0.01,/' >>"$out/rounds_summary.csv"
fi

{
  echo "cores: $(nproc 2>/dev/null || echo '?')"
  echo "cpu: $(sed -n 's/^model name[^:]*: //p' /proc/cpuinfo 2>/dev/null | head -1)"
  echo "memory: $(free -g 2>/dev/null | awk '/^Mem:/ {print $2 " GiB"}')"
  echo "commit: $(git -C "$here" rev-parse --short HEAD 2>/dev/null || echo '?')"
  echo "date: $(date -u +%Y-%m-%dT%H:%MZ)"
  echo "quick: $quick"
} >"$out/machine.txt"
cat "$out/rounds_summary.csv"
echo "results in $out" >&2
