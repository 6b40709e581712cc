#!/usr/bin/python3
"""Turns a Google Benchmark JSON report into the CSV that tools/bench.sh keeps.

    python3 tools/bench_csv.py REPORT.json OUT.csv

Google Benchmark's own CSV writer aborts when the benchmarks of one binary report different
user counters (`All counters must be present in each run`), as ours do: a planning benchmark
counts expanded cells, another the path cost. This writes one row per run with the columns
name, iterations, real_time, cpu_time, time_unit, error_occurred, error_message, then every
counter any run reports (sorted by name; empty where a run has none). The context (machine,
library build) goes to the lines before the header, as Google Benchmark's CSV has it.
Standard library only. Exit status 2 on a missing or malformed report, naming the file.
"""

import csv
import json
import os
import sys

FIXED = ("name", "iterations", "real_time", "cpu_time", "time_unit", "error_occurred", "error_message")
# Keys of a run that are not user counters.
NOT_COUNTERS = set(FIXED) | {
    "family_index", "per_family_instance_index", "run_name", "run_type", "repetitions", "repetition_index",
    "threads", "aggregate_name", "aggregate_unit", "label", "big_o", "rms", "complexity_n",
}


class InputError(Exception):
    pass


def load(path):
    try:
        with open(path, encoding="utf-8") as f:
            report = json.load(f)
    except OSError as e:
        raise InputError(f"{path}: cannot read: {e.strerror}") from e
    except json.JSONDecodeError as e:
        raise InputError(f"{path}: line {e.lineno}, column {e.colno}: not JSON: {e.msg}") from e
    if not isinstance(report, dict) or not isinstance(report.get("benchmarks"), list):
        raise InputError(f"{path}: not a Google Benchmark report (no 'benchmarks' list)")
    for i, run in enumerate(report["benchmarks"]):
        if not isinstance(run, dict) or "name" not in run:
            raise InputError(f"{path}: benchmarks[{i}]: a run without a 'name'")
    return report


def rows(report):
    """(header, [row dicts]) of a report: the fixed columns, then the union of the counters."""
    counters = sorted({k for run in report["benchmarks"] for k, v in run.items()
                       if k not in NOT_COUNTERS and isinstance(v, (int, float)) and not isinstance(v, bool)})
    out = []
    for run in report["benchmarks"]:
        row = {k: run.get(k, "") for k in FIXED}
        row["error_occurred"] = "true" if run.get("error_occurred") else "false"
        for c in counters:
            row[c] = run.get(c, "")
        out.append(row)
    return list(FIXED) + counters, out


def write(report, path):
    header, data = rows(report)
    context = report.get("context", {})
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8", newline="") as f:
        for key in ("date", "host_name", "executable", "num_cpus", "mhz_per_cpu", "library_build_type"):
            if key in context:
                f.write(f"{key}: {context[key]}\n")
        w = csv.DictWriter(f, fieldnames=header, lineterminator="\n")
        w.writeheader()
        w.writerows(data)
    os.replace(tmp, path)


def main(argv):
    if len(argv) != 2:
        print("usage: bench_csv.py REPORT.json OUT.csv", file=sys.stderr)
        return 2
    try:
        write(load(argv[0]), argv[1])
    except InputError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
