#!/usr/bin/env bash
# Runs the cluster recipes of docs/studies.md as they stand, on a slice of the paper study,
# and checks that the merged shards equal one unsharded run byte for byte.
#
#   cluster_recipe_test.sh reference|slurm|parallel SOURCE_DIR MRTASIM WORK_DIR [--sanitized]
#
# reference: the unsharded study (one thread, so its rows are in the merged order) into
#            WORK_DIR/reference; the other two compare against it (a ctest fixture).
# slurm:     starts tools/local-slurm.sh's one-node cluster when none answers (and stops it
#            again at the end), runs the doc's `sbatch` block, waits for the merge job.
# parallel:  runs the doc's GNU parallel block with the host file `:` (this machine), 2 threads a shard.
# Exit 77 (ctest's skip) only under the sanitizers, or for slurm when not root and no cluster
# can be started.
set -euo pipefail

mode="$1" source="$2" mrtasim="$3" work="$4"
sanitized="${5:-}"
doc="$source/docs/studies.md"
study=tests/cluster/data/paper_slice.yaml # relative to $source, where the recipes run
shards=4
expected_runs=8 # the slice's 4 cells x 2 runs
wait_limit=180  # seconds for the Slurm jobs, queueing included

fail() {
  echo "FAIL: $*" >&2
  exit 1
}
skip() {
  echo "SKIPPED: $*"
  exit 77
}

if [ -n "$sanitized" ]; then
  skip "under the sanitizers: the recipes run the same mrtasim commands; the Release suite runs them"
fi

# The fenced bash block right after the line `<!-- MARKER -->` in the doc.
doc_block() {
  awk -v marker="<!-- $1 -->" '
    $0 == marker { f = 1; next }
    f == 1 && /^```bash$/ { f = 2; next }
    f == 2 && /^```$/ { found = 1; exit }
    f == 2 { print }
    END { if (!found) exit 1 }' "$doc" || fail "$doc has no \`\`\`bash block after <!-- $1 -->"
}

rows() { tail -n +2 "$1" | wc -l; }

# The recipe MARKER with the settings before it, written to a script that runs in $source.
recipe_script() {
  local marker="$1" settings="$2"
  local script="$work/$marker.sh"
  {
    echo "set -euo pipefail"
    echo "$settings"
    doc_block "recipe: $marker"
  } >"$script"
  echo "$script"
}

# The merged folder against the reference, and each shard holding its share.
check_merged() {
  local out="$1" f i total=0 n
  for f in runs.csv rounds.csv tasks.csv study.json; do
    [ -f "$out/$f" ] || fail "the merge wrote no $out/$f"
    cmp "$work/reference/$f" "$out/$f" || fail "$out/$f differs from the unsharded run's $work/reference/$f"
  done
  for i in $(seq 0 $((shards - 1))); do
    [ -f "$out.shards/$i/runs.csv" ] || fail "shard $i wrote no $out.shards/$i/runs.csv"
    n="$(rows "$out.shards/$i/runs.csv")"
    [ "$n" -gt 0 ] || fail "shard $i of $shards ran no run"
    total=$((total + n))
  done
  [ "$total" -eq "$expected_runs" ] || fail "the shards ran $total runs, the study has $expected_runs"
  echo "ok: $shards shards, $total runs; merged runs.csv, rounds.csv, tasks.csv and study.json equal the unsharded run's"
}

mkdir -p "$work"
cd "$source"

case "$mode" in
  reference)
    rm -rf "$work/reference"
    "$mrtasim" study "$study" --jobs 1 --no-timing --quiet --out "$work/reference"
    n="$(rows "$work/reference/runs.csv")"
    [ "$n" -eq "$expected_runs" ] || fail "the unsharded study ran $n runs, expected $expected_runs"
    echo "ok: reference study, $n runs"
    ;;

  slurm)
    [ -f "$work/reference/runs.csv" ] || fail "no reference run in $work/reference (the cluster_reference test)"
    doc_block "file: tools/study.sbatch" | diff - tools/study.sbatch ||
      fail "the tools/study.sbatch shown in docs/studies.md differs from the file (diff above)"
    local_slurm="$source/tools/local-slurm.sh"
    if ! bash "$local_slurm" status >/dev/null 2>&1; then
      if ! start_log="$(bash "$local_slurm" start 2>&1)"; then
        echo "$start_log" >&2
        if [ "$(id -u)" -ne 0 ]; then
          skip "not root, and tools/local-slurm.sh could not start a Slurm cluster (output above)"
        fi
        fail "tools/local-slurm.sh start failed as root (output above)"
      fi
      echo "$start_log"
      trap 'bash "$local_slurm" stop' EXIT
    fi
    eval "$(bash "$local_slurm" env)"
    out="$work/slurm"
    rm -rf "$out" "$out.shards"
    script="$(recipe_script slurm "$(printf 'mrtasim=%q study=%q out=%q\nshards=%q cpus=1 opts=(--no-timing)' \
      "$mrtasim" "$study" "$out" "$shards")")"
    bash "$script" >"$work/slurm.stdout" || fail "the recipe $script failed"
    merge_job="$(tail -n 1 "$work/slurm.stdout")"
    [[ "$merge_job" =~ ^[0-9]+$ ]] || fail "the recipe printed '$merge_job', not the merge job's id"
    # The merge job waits on the array: Dependency=afterok:ID_*(unfulfilled).
    array_job="$(scontrol show job "$merge_job" | grep -o 'afterok:[0-9]*' | cut -d: -f2 || true)"
    echo "submitted: array job ${array_job:-?} ($shards tasks), merge job $merge_job"
    state="" reason=""
    for _ in $(seq $((wait_limit * 2))); do
      job="$(scontrol show job "$merge_job" 2>&1 || true)"
      state="$(echo "$job" | grep -o 'JobState=[A-Z_]*' | cut -d= -f2 || true)"
      reason="$(echo "$job" | grep -o 'Reason=[A-Za-z_]*' | cut -d= -f2 || true)"
      case "$state" in PENDING | RUNNING | COMPLETING | CONFIGURING) ;; *) break ;; esac
      [ "$reason" = DependencyNeverSatisfied ] && break
      sleep 0.5
    done
    if [ "$state" != COMPLETED ]; then
      echo "---- squeue" >&2
      squeue >&2 || true
      echo "---- scontrol show job $merge_job" >&2
      scontrol show job "$merge_job" >&2 || true
      for f in "$out.shards"/slurm-*.txt; do
        [ -f "$f" ] && {
          echo "---- $f" >&2
          cat "$f" >&2
        }
      done
      scancel "$merge_job" ${array_job:+"$array_job"} 2>/dev/null || true
      fail "the merge job $merge_job ended as '$state' (reason '$reason') or not within $wait_limit s"
    fi
    check_merged "$out"
    ;;

  parallel)
    [ -f "$work/reference/runs.csv" ] || fail "no reference run in $work/reference (the cluster_reference test)"
    command -v parallel >/dev/null || fail "GNU parallel is not installed (tools/install-deps.sh installs it)"
    out="$work/parallel"
    rm -rf "$out" "$out.shards"
    echo ":" >"$work/hosts.txt"
    script="$(recipe_script parallel "$(printf 'mrtasim=%q study=%q out=%q\nshards=%q cpus=2 opts=(--no-timing) hosts=%q' \
      "$mrtasim" "$study" "$out" "$shards" "$work/hosts.txt")")"
    bash "$script" </dev/null || fail "the recipe $script failed"
    check_merged "$out"
    ;;

  *) fail "unknown mode '$mode' (reference, slurm or parallel)" ;;
esac
