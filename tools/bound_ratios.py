#!/usr/bin/env python3
"""Every method's scenario-1 makespan as a ratio to the best plan and to the lower bound.

Usage: bound_ratios.py MAP=BOUND_DIR:METHOD=RUN_DIR[,METHOD=RUN_DIR...] ...
Each BOUND_DIR holds bound.csv (`mrtasim bound`), each RUN_DIR runs.csv (`makespan_steps` of `mrtasim run` on the
same scenario and seed); rows pair by run index. A RUN_DIR may be a study folder with one cell picked
by its axis values: `FOLDER#map=a+variant=d6` takes the rows whose `cell` has map=a and variant=d6. Prints a Markdown table: per map and method,
the mean of the per-run ratios with a 95% percentile-bootstrap interval (figlib.stats).
"""

import csv
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from figlib import stats  # noqa: E402


def fail(message):
    """Bad input: the message on stderr, exit status 2."""
    print(message, file=sys.stderr)
    sys.exit(2)


def read(path, key, fields, pick=None):
    """{row[key]: (seed, the fields as floats)} of the csv at `path`; rows missing a field are
    left out, and with `pick` ({axis: value}) so are rows whose `cell` lacks a pair of it."""
    if not os.path.isfile(path):
        fail(f"error: {path}: no such file")
    with open(path, newline="") as f:
        return {int(r[key]): (r.get("seed"), tuple(float(r[x]) for x in fields)) for r in csv.DictReader(f)
                if all(r[x] for x in fields) and (pick is None or picked(r, pick, path))}


def picked(row, pick, path):
    if "cell" not in row:
        fail(f"error: {path}: a cell is picked but the file has no 'cell' column")
    axes = dict(part.partition("=")[::2] for part in row["cell"].split(","))
    return all(axes.get(k) == v for k, v in pick.items())


def run_source(spec):
    """(runs.csv path, pick) of a RUN_DIR argument, FOLDER or FOLDER#axis=value+axis=value."""
    folder, _, sel = spec.partition("#")
    pick = None
    if sel:
        pick = {}
        for part in sel.split("+"):
            k, eq, v = part.partition("=")
            if not eq or not k or not v:
                fail(f"error: {spec}: a pick is axis=value, got '{part}'")
            pick[k] = v
    return os.path.join(folder, "runs.csv"), pick


def mean_ci(values):
    a = np.asarray(values, dtype=float)
    if a.size == 0:
        return (math.nan, math.nan, math.nan)
    rng = np.random.Generator(np.random.PCG64(stats.BOOTSTRAP_SEED))
    picks = rng.integers(0, a.size, size=(stats.BOOTSTRAP_RESAMPLES, a.size))
    low, high = np.percentile(a[picks].mean(axis=1), [2.5, 97.5])
    return (float(a.mean()), float(low), float(high))


def cell(values):
    m, lo, hi = mean_ci(values)
    return f"{m:.3f} [{lo:.3f}, {hi:.3f}]"


def main(args):
    print("| map | plan | n | mean (steps) | makespan / best plan | makespan / lower bound |")
    print("|---|---|---|---|---|---|")
    for arg in args:
        head, _, methods = arg.partition(":")
        name, _, bound_dir = head.partition("=")
        seeds_and_bounds = read(os.path.join(bound_dir, "bound.csv"), "run", ["lower_bound", "best_makespan"])
        bound = {k: v[1] for k, v in seeds_and_bounds.items()}
        runs = sorted(bound)
        best = [bound[k][1] for k in runs]
        print(f"| {name} | best plan found | {len(runs)} | {np.mean(best):.1f} | 1 | "
              f"{cell([bound[k][1] / bound[k][0] for k in runs])} |")
        for spec in methods.split(","):
            method, _, run_dir = spec.partition("=")
            path, pick = run_source(run_dir)
            seeds_and_made = read(path, "run", ["makespan_steps"], pick)
            made = {k: v[1] for k, v in seeds_and_made.items()}
            ks = [k for k in runs if k in made]
            if not ks:
                fail(f"error: {run_dir}: no run shares a run index with {bound_dir}")
            for k in ks:
                if seeds_and_made[k][0] != seeds_and_bounds[k][0]:
                    fail(f"error: {path}: run {k} has seed {seeds_and_made[k][0]}, "
                             f"{bound_dir}/bound.csv {seeds_and_bounds[k][0]}: not the same task layout")
            print(f"| {name} | {method} | {len(ks)} | {np.mean([made[k][0] for k in ks]):.1f} | "
                  f"{cell([made[k][0] / bound[k][1] for k in ks])} | {cell([made[k][0] / bound[k][0] for k in ks])} |")


if __name__ == "__main__":
    main(sys.argv[1:])
