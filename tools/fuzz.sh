#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, -fsanitize=fuzzer,address,undefined) in build-fuzz and
# runs each for a bounded time on a scratch copy of the committed seed corpus.
# Usage: bash tools/fuzz.sh [seconds-per-target, default 60] [target ...]
#   targets: fuzz_scenario fuzz_map_png fuzz_map_movingai fuzz_study fuzz_round (default all); extra libFuzzer flags via MRTA_FUZZ_ARGS
# Exits non-zero when a target crashes, printing the input that did it (kept under
# build-fuzz/run/crashes/; replay with: build-fuzz/tests/fuzz/TARGET FILE).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_scenario fuzz_map_png fuzz_map_movingai fuzz_study fuzz_round)
build="$here/build-fuzz"
jobs="$(nproc 2>/dev/null || echo 2)"

# The test suite needs neither clang nor its sanitizer runtimes: only this script installs them.
bash "$here/tools/install-deps.sh"
fuzz_packages=(clang libclang-rt-14-dev)
missing=()
for p in "${fuzz_packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  echo "fuzz: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# fuzzer-no-link instruments the libraries for coverage; the targets add -fsanitize=fuzzer.
CC=clang CXX=clang++ cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DMRTA_FUZZ=ON -DMRTA_BUILD_TESTS=OFF -DMRTA_BUILD_BENCH=OFF \
  -DMRTA_SANITIZE=fuzzer-no-link,address,undefined >/dev/null
cmake --build "$build" -j "$jobs" --target "${targets[@]}"

# A scratch copy of the corpus, so that runs never change the committed one.
run="$build/run"
rm -rf "$run"
mkdir -p "$run/tmp" "$run/crashes"
export TMPDIR="$run/tmp"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:allocator_may_return_null=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

status=0
for t in "${targets[@]}"; do
  kind="${t#fuzz_}"; [ "$kind" = map_png ] && kind=png
  cp -r "$here/tests/fuzz/corpus/$kind" "$run/corpus-$kind"
  seeds="$(ls "$run/corpus-$kind" | wc -l)"
  echo "fuzz: $t for ${seconds}s on $seeds seeds"
  rc=0
  "$build/tests/fuzz/$t" "$run/corpus-$kind" -max_total_time="$seconds" -rss_limit_mb=2048 -malloc_limit_mb=1024 \
    -timeout=10 -max_len=8192 -dict="$here/tests/fuzz/$kind.dict" -artifact_prefix="$run/crashes/$t-" \
    -print_final_stats=1 ${MRTA_FUZZ_ARGS:-} >"$run/$t.log" 2>&1 || rc=$?
  grep -E '^stat::(number_of_executed_units|peak_rss_mb)|^#[0-9]+.*DONE' "$run/$t.log" | sed "s/^/fuzz: $t: /" || true
  echo "fuzz: $t: corpus $seeds -> $(ls "$run/corpus-$kind" | wc -l) inputs"
  if [ "$rc" -ne 0 ]; then
    status=1
    echo "fuzz: $t FAILED (exit $rc); log: $run/$t.log"
    grep -E 'ERROR|SUMMARY|unexpected|documented limit|changed the map|==[0-9]+==' "$run/$t.log" | head -20 || true
    for f in "$run/crashes/$t-"*; do [ -e "$f" ] && echo "fuzz: crash input: $f"; done
  fi
done
[ "$status" -eq 0 ] && echo "fuzz: no crashes (${#targets[@]} targets, ${seconds}s each)"
exit "$status"
