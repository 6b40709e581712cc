#!/usr/bin/env bash
# Static checks with the committed .clang-tidy (Debian's clang-tidy) over mrtasim's own sources
# (engine/, allocation/, render/, app/). Every finding is an error: the script exits 1 if any.
# Usage: bash tools/tidy.sh [build-dir] [file-regex]
#   build-dir   where the compile database is configured (default build-tidy; nothing is built)
#   file-regex  only check sources whose path matches, e.g. 'engine/io/' (default: all of them)
# MRTA_TIDY_JOBS sets the number of parallel clang-tidy processes (default 2).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build-tidy}"
filter="${2:-}"
jobs="${MRTA_TIDY_JOBS:-2}"
bash "$here/tools/install-deps.sh"

tidy="$(command -v clang-tidy-14 || command -v clang-tidy || true)"
runner="$(command -v run-clang-tidy-14 || command -v run-clang-tidy || true)"
if [ -z "$tidy" ]; then
  echo "tidy: clang-tidy not found (bash tools/install-deps.sh installs it)" >&2
  exit 2
fi

# Configuring only writes compile_commands.json (the project has no generated sources, so
# nothing is built), one entry per source (no unity batches); ccache is the launcher, as for our
# other builds, if it is installed.
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_EXPORT_COMPILE_COMMANDS=ON \
  -DMRTA_BUILD_TESTS=OFF -DMRTA_BUILD_BENCH=OFF -DCMAKE_UNITY_BUILD=OFF "${launcher[@]}" >/dev/null

cd "$here"
mapfile -t files < <(git ls-files 'engine/*.cpp' 'allocation/*.cpp' 'render/*.cpp' 'app/*.cpp' |
  grep -E -- "${filter:-.}" | sed "s|^|$here/|")
if [ ${#files[@]} -eq 0 ]; then
  echo "tidy: no source matches '$filter'" >&2
  exit 2
fi
echo "tidy: checking ${#files[@]} files with $jobs job(s)"

# The checks, the header filter and WarningsAsErrors all come from .clang-tidy.
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
status=0
start=$SECONDS
if [ -n "$runner" ]; then
  # run-clang-tidy takes regexes; anchored, escaped paths select exactly these files.
  regexes=()
  for f in "${files[@]}"; do regexes+=("^$(printf '%s' "$f" | sed 's/[.[\*^$+?(){}|]/\\&/g')\$"); done
  nice "$runner" -clang-tidy-binary "$tidy" -p "$build" -j "$jobs" -quiet "${regexes[@]}" >"$log" 2>&1 || status=$?
else
  printf '%s\n' "${files[@]}" | nice xargs -P "$jobs" -n 1 "$tidy" -p "$build" --quiet >"$log" 2>&1 || status=$?
fi
# Keep the findings, drop the runner's command lines, colours and "N warnings generated".
sed 's/\x1b\[[0-9;]*m//g' "$log" |
  grep -vE '^((/[^ ]*/)?clang-tidy(-[0-9]+)? |[0-9]+ warnings?( and [0-9]+ errors?)? generated\.$|$)' || true
# A finding in a header is reported once per file including it: count distinct places.
findings="$(sed 's/\x1b\[[0-9;]*m//g' "$log" | { grep -E ':[0-9]+:[0-9]+: (error|warning): ' || true; } | sort -u | wc -l)"
echo "tidy: ${#files[@]} files in $((SECONDS - start)) s, $findings finding(s)"
if [ "$status" -ne 0 ] || [ "$findings" -ne 0 ]; then
  echo "tidy: FAILED (docs/toolchain.md, Static checks, says which checks are on and why)" >&2
  exit 1
fi
