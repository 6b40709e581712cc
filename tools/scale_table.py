#!/usr/bin/python3
"""The scaling study (scenarios/studies/scale.yaml): runs its cells one process each and
turns the rounds into the table and log-log plot of docs/performance.md, "Scaling".

    /usr/bin/python3 tools/scale_table.py run STUDY.yaml --mrtasim build/app/mrtasim --out DIR
                                          [--jobs 2] [--threads T] [--cells REGEX] [--runs N]
    /usr/bin/python3 tools/scale_table.py table DIR... [--plot FILE.png]

`run` lists the study's cells (`mrtasim study --list`) and runs each as its own
`mrtasim run` under `/usr/bin/time`, so that each cell has its own peak resident memory,
into DIR/cells/<cell>/. It then writes a study-like folder: DIR/rounds.csv (the `cell` column
and the rounds.csv columns of docs/outputs.md) and DIR/resources.csv (per cell: peak RSS, user
and system CPU seconds, elapsed seconds). A cell already in DIR/resources.csv is skipped, so an
interrupted `run` continues where it stopped; a cell that fails (say, killed at a `ulimit -v`
memory cap) is reported on stderr, the others still run, and the exit status is 1. `--cells` keeps the cells whose name matches;
`--runs N` runs at most N runs of each cell (the first N, as the study would). `--threads T`
runs a cell's runs one after another, each bidding on T threads (`mrtasim run --jobs T
--threads T`), so that a round's times are those of one run with T cores; without it
`mrtasim run` splits the cores between the cell's runs (docs/performance.md, "Threads and
cores").

`table` reads DIR/rounds.csv of each DIR (their cells together) (a `mrtasim study` folder works too; it then has no memory
column unless DIR/resources.csv exists), prints the markdown table and the log-log slopes, and
with `--plot` draws time per round against tasks, one line per team size, first and later
rounds apart. Times are the rounds.csv wall ms multiplied by the cell's CPU / wall ratio
from resources.csv (an estimate of CPU ms on a loaded machine; `--wall` keeps wall ms). A
round is the rows of one (cell, run, time); a run's first round is its
earliest. Cell values are read from the cell name: `agents=N`, `tasks=N` and `map=M` (or
`part=M`).
"""

import argparse
import collections
import csv
import math
import os
import re
import shlex
import statistics
import subprocess
import sys
import threading

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

RESOURCES = "resources.csv"
RESOURCE_COLUMNS = ("cell", "max_rss_kib", "user_s", "sys_s", "elapsed_s")
# /usr/bin/time format: peak RSS in KiB, user and system CPU seconds, elapsed seconds.
TIME_FORMAT = "%M %U %S %e"


class InputError(Exception):
    """A missing or malformed input; the message names the file."""


# ---------------------------------------------------------------------------------------------
# Reading


def cell_values(cell):
    """{axis: value} of a cell name such as `part=a,agents=4,tasks=50`."""
    values = {}
    for item in cell.split(","):
        key, sep, value = item.partition("=")
        if sep:
            values[key] = value
    return values


def cell_key(cell, path):
    """(map, agents, tasks) of a cell; an InputError names the file when one is missing."""
    values = cell_values(cell)
    where = values.get("map", values.get("part"))
    try:
        return where or "", int(values["agents"]), int(values["tasks"])
    except (KeyError, ValueError):
        raise InputError(f"{path}: cell '{cell}' has no integer agents=N and tasks=N in its name") from None


def read_rounds(path):
    """{cell: {run: {time: [row, ...]}}} of a rounds.csv with a `cell` column."""
    need = ("cell", "run", "time", "agent", "bid_ms", "solve_ms", "status", "gap")
    cells = collections.defaultdict(lambda: collections.defaultdict(lambda: collections.defaultdict(list)))
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.DictReader(f)
            missing = [c for c in need if c not in (reader.fieldnames or ())]
            if missing:
                raise InputError(f"{path}: missing columns {', '.join(missing)}")
            for line, row in enumerate(reader, start=2):
                try:
                    cells[row["cell"]][int(row["run"])][int(row["time"])].append(row)
                except ValueError:
                    raise InputError(f"{path}:{line}: run and time must be integers") from None
    except OSError as e:
        raise InputError(f"{path}: {e.strerror}") from None
    return cells


def read_resources(path):
    """{cell: {column: float}} of a resources.csv, or {} when the file does not exist."""
    if not os.path.exists(path):
        return {}
    out = {}
    with open(path, newline="", encoding="utf-8") as f:
        for line, row in enumerate(csv.DictReader(f), start=2):
            try:
                out[row["cell"]] = {c: float(row[c]) for c in RESOURCE_COLUMNS[1:]}
            except (KeyError, TypeError, ValueError):
                raise InputError(f"{path}:{line}: expected {', '.join(RESOURCE_COLUMNS)}") from None
    return out


def _number(row, column, path):
    text = row.get(column, "")
    if text == "":
        return None
    try:
        return float(text)
    except ValueError:
        raise InputError(f"{path}: {column} '{text}' is not a number") from None


def round_stats(rows, path):
    """One round's stages: bidding summed and max over agents, winner determination, gap."""
    bids = [_number(r, "bid_ms", path) or 0.0 for r in rows]
    return {
        "bid_sum": sum(bids),
        "bid_max": max(bids),
        "solve": _number(rows[0], "solve_ms", path) or 0.0,
        "gap": _number(rows[0], "gap", path),
        "optimal": rows[0]["status"] == "optimal",
    }


def _median(values):
    return statistics.median(values) if values else math.nan


def cell_summary(runs, path):
    """Medians of one cell's first and later rounds over its runs."""
    first, later = [], []
    for by_time in runs.values():
        times = sorted(by_time)
        first.append(round_stats(by_time[times[0]], path))
        later.extend(round_stats(by_time[t], path) for t in times[1:])
    rounds = first + later
    gaps = [r["gap"] for r in rounds if r["gap"] is not None]

    def stage(rs, name):
        return _median([r[name] for r in rs])

    summary = {"runs": len(runs), "first_n": len(first), "later_n": len(later),
               "gap_median": _median(gaps), "gap_max": max(gaps) if gaps else math.nan,
               "optimal": sum(r["optimal"] for r in rounds) / len(rounds)}
    for prefix, rs in (("first", first), ("later", later)):
        for name in ("bid_sum", "bid_max", "solve"):
            summary[f"{prefix}_{name}"] = stage(rs, name)
        # A round on two cores with the agents' bidding split evenly between them, at best:
        # the larger of half the summed bidding and the slowest agent, then the solve.
        summary[f"{prefix}_round2"] = _median([max(r["bid_sum"] / 2, r["bid_max"]) + r["solve"] for r in rs])
    return summary


TIMES = ("bid_sum", "bid_max", "solve", "round2")


def load_corrected(summary, res):
    """Scales a summary's times (wall ms) by the cell's CPU / wall ratio: on a loaded machine a
    single-threaded run gets that share of a core, so this estimates the CPU ms each stage
    would take on a core of its own. No resources (or no elapsed time): unchanged."""
    if not res or res["elapsed_s"] <= 0:
        return summary
    factor = (res["user_s"] + res["sys_s"]) / res["elapsed_s"]
    out = dict(summary)
    for prefix in ("first", "later"):
        for name in TIMES:
            out[f"{prefix}_{name}"] = summary[f"{prefix}_{name}"] * factor
    return out


def summarize(*folders, wall=False):
    """[(key, cell, summary, resources or None)] of the folders' cells, sorted by (map, agents,
    tasks); times are load-corrected (load_corrected) unless `wall`. A cell in two folders is an
    error."""
    rows, seen, maps = [], {}, {}
    for folder in folders:
        path = os.path.join(folder, "rounds.csv")
        resources = read_resources(os.path.join(folder, RESOURCES))
        for cell, runs in read_rounds(path).items():
            if cell in seen:
                raise InputError(f"{path}: cell '{cell}' is also in {seen[cell]}")
            seen[cell] = path
            res = resources.get(cell)
            summary = cell_summary(runs, path)
            key = cell_key(cell, path)
            maps.setdefault(key[0], len(maps))
            rows.append((key, cell, summary if wall else load_corrected(summary, res), res))
    return sorted(rows, key=lambda r: (maps[r[0][0]],) + r[0][1:])  # maps in the order first seen


# ---------------------------------------------------------------------------------------------
# The table and the slopes


def _ms(x):
    if math.isnan(x):
        return "-"
    return f"{x:.0f}" if x >= 100 else f"{x:.1f}" if x >= 1 else f"{x:.2f}"


def _gap(x):
    return "-" if math.isnan(x) else "0" if x == 0 else f"{100 * x:.2g}%"


def table(rows):
    """The markdown table: one line per cell."""
    header = ("map", "agents", "tasks", "runs", "first: bid sum ms", "first: WD ms", "first: round on 2 cores ms",
              "later: bid sum ms", "later: bid max ms", "later: WD ms", "later: round on 2 cores ms",
              "gap median", "gap max", "optimal", "peak RSS MiB", "CPU / wall")
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for (where, agents, tasks), _, s, res in rows:
        rss = f"{res['max_rss_kib'] / 1024:.0f}" if res else "-"
        load = (f"{(res['user_s'] + res['sys_s']) / res['elapsed_s']:.2f}"
                if res and res["elapsed_s"] > 0 else "-")
        cols = (where, agents, tasks, s["runs"], _ms(s["first_bid_sum"]), _ms(s["first_solve"]),
                _ms(s["first_round2"]), _ms(s["later_bid_sum"]), _ms(s["later_bid_max"]), _ms(s["later_solve"]),
                _ms(s["later_round2"]), _gap(s["gap_median"]), _gap(s["gap_max"]), f"{100 * s['optimal']:.0f}%",
                rss, load)
        lines.append("| " + " | ".join(str(c) for c in cols) + " |")
    return "\n".join(lines) + "\n"


def slope(points):
    """Least-squares slope of log y against log x over the points with x, y > 0; nan if < 2."""
    pts = [(math.log(x), math.log(y)) for x, y in points if x > 0 and y > 0 and not math.isnan(y)]
    if len(pts) < 2 or len({p[0] for p in pts}) < 2:
        return math.nan
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / sum((p[0] - mx) ** 2 for p in pts)


STAGES = (("first_bid_sum", "first round, bidding summed"), ("later_bid_sum", "later rounds, bidding summed"),
          ("later_solve", "later rounds, winner determination"))


def slopes(rows):
    """{(map, stage): (slope in tasks at each team size, slope in agents at each task count)}."""
    out = {}
    for where in dict.fromkeys(k[0] for k, *_ in rows):
        mine = [(k, s) for k, _, s, _ in rows if k[0] == where]
        for stage, _ in STAGES:
            by_agents = collections.defaultdict(list)
            by_tasks = collections.defaultdict(list)
            for (_, agents, tasks), s in mine:
                by_agents[agents].append((tasks, s[stage]))
                by_tasks[tasks].append((agents, s[stage]))
            out[(where, stage)] = ({a: slope(p) for a, p in sorted(by_agents.items())},
                                   {t: slope(p) for t, p in sorted(by_tasks.items())})
    return out


def slope_text(rows):
    lines = []
    for (where, stage), (in_tasks, in_agents) in slopes(rows).items():
        label = dict(STAGES)[stage]

        def fmt(d):
            return ", ".join(f"{k}: {v:.2f}" for k, v in d.items() if not math.isnan(v)) or "-"

        lines.append(f"- map {where}, {label}: slope in tasks (per team size) {fmt(in_tasks)}; "
                     f"slope in agents (per task count) {fmt(in_agents)}")
    return "\n".join(lines) + "\n"


# ---------------------------------------------------------------------------------------------
# The plot


def plot(rows, path):
    """Log-log: time per round against tasks, one line per team size; a row of panels per map,
    first rounds (bidding summed + winner determination) and later rounds apart."""
    from figlib import output, plots  # matplotlib only when plotting

    plt = plots.plt
    plots.apply_style()
    maps = list(dict.fromkeys(k[0] for k, *_ in rows))
    teams = sorted({k[1] for k, *_ in rows})
    tasks = sorted({k[2] for k, *_ in rows})
    cmap = plt.get_cmap("viridis")
    colors = {a: cmap(0.85 * i / max(1, len(teams) - 1)) for i, a in enumerate(teams)}
    fig, axes = plt.subplots(len(maps), 2, figsize=(plots.DOUBLE_COLUMN, 2.4 * len(maps)), squeeze=False)
    for i, where in enumerate(maps):
        for j, prefix in enumerate(("first", "later")):
            ax = axes[i][j]
            for agents in teams:
                pts = sorted((k[2], s) for k, _, s, _ in rows if k[0] == where and k[1] == agents)
                if not pts:
                    continue
                xs = [t for t, _ in pts]
                ax.plot(xs, [s[f"{prefix}_bid_sum"] for _, s in pts], "-o", color=colors[agents], markersize=3,
                        label=f"{agents} agents")
                ax.plot(xs, [s[f"{prefix}_solve"] for _, s in pts], "--s", color=colors[agents], markersize=3)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xticks(tasks)
            ax.xaxis.set_major_formatter(plots.mticker.ScalarFormatter())
            ax.xaxis.set_minor_formatter(plots.mticker.NullFormatter())
            ax.set_title(f"map {where}, {'first round' if prefix == 'first' else 'later rounds (median)'}")
            ax.set_ylabel("ms per round")
            ax.grid(True, which="both", linewidth=0.3, alpha=0.5)
            if i == len(maps) - 1:
                ax.set_xlabel("tasks")
    handles = [plots.matplotlib.lines.Line2D([], [], color=colors[a], marker="o", markersize=3, label=f"{a} agents")
               for a in teams]
    handles += [plots.matplotlib.lines.Line2D([], [], color="black", linestyle="-", label="bidding, summed over agents"),
                plots.matplotlib.lines.Line2D([], [], color="black", linestyle="--", label="winner determination")]
    axes[0][1].legend(handles=handles, loc="upper left", bbox_to_anchor=(1.02, 1.0), frameon=False)
    fig.tight_layout()
    folder, name = os.path.split(os.path.abspath(path))
    stem = os.path.splitext(name)[0]
    output._write_atomically(path, lambda f: fig.savefig(f, format="png", dpi=150,
                                                         metadata=output.PNG_METADATA))
    plt.close(fig)
    return os.path.join(folder, stem + ".png")


# ---------------------------------------------------------------------------------------------
# Running the cells


def list_cells(mrtasim, study):
    """[(cell, scenario, [--set arguments], runs)] from `mrtasim study STUDY --list`."""
    out = subprocess.run([mrtasim, "study", study, "--list"], capture_output=True, text=True)
    if out.returncode != 0:
        raise InputError(out.stderr.strip() or f"{study}: mrtasim study --list failed")
    cells = []
    for line in out.stdout.splitlines():
        m = re.match(r"^\s*(\S+)\s+(\d+) runs?\s+(\S+)(?:\s+(.*))?$", line)
        if m:
            cells.append((m.group(1), m.group(3), shlex.split(m.group(4) or ""), int(m.group(2))))
    if not cells:
        raise InputError(f"{study}: no cells in `mrtasim study --list`:\n{out.stdout}")
    return cells


def _append(path, header, line):
    new = not os.path.exists(path)
    with open(path, "a", encoding="utf-8") as f:
        if new:
            f.write(header + "\n")
        f.write(line + "\n")


def run_cell(mrtasim, out, cell, scenario, overrides, runs, threads=None):
    """Runs one cell under /usr/bin/time; returns (resources line, rounds lines)."""
    folder = os.path.join(out, "cells", cell)
    os.makedirs(folder, exist_ok=True)
    timing = os.path.join(folder, "time.txt")
    cmd = ["/usr/bin/time", "-o", timing, "-f", TIME_FORMAT, mrtasim, "run", scenario, "--runs", str(runs),
           "--out", folder, "--force", "--no-render"] + overrides
    if threads:
        cmd += ["--jobs", str(threads), "--threads", str(threads)]
    done = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        raise InputError(f"cell {cell}: {' '.join(shlex.quote(c) for c in cmd)}\n{done.stderr.strip()}")
    with open(timing, encoding="utf-8") as f:
        rss, user, system, elapsed = f.read().split()[-4:]
    with open(os.path.join(folder, "rounds.csv"), encoding="utf-8") as f:
        header, *lines = f.read().splitlines()
    quoted = '"' + cell.replace('"', '""') + '"'
    return f"{quoted},{rss},{user},{system},{elapsed}", header, [quoted + "," + line for line in lines]


def run(args):
    cells = list_cells(args.mrtasim, args.study)
    if args.cells:
        cells = [c for c in cells if re.search(args.cells, c[0])]
    if args.runs:
        cells = [(name, scenario, sets, min(runs, args.runs)) for name, scenario, sets, runs in cells]
    os.makedirs(args.out, exist_ok=True)
    done = read_resources(os.path.join(args.out, RESOURCES))
    todo = [c for c in cells if c[0] not in done]
    lock = threading.Lock()
    errors = []

    def worker():
        while True:
            with lock:
                if not todo:
                    return
                cell = todo.pop(0)
            try:
                res, header, lines = run_cell(args.mrtasim, args.out, *cell, threads=args.threads)
            except InputError as e:  # e.g. killed at a memory limit: the other cells still run
                with lock:
                    errors.append(str(e))
                    print(f"error: {e}", file=sys.stderr, flush=True)
                continue
            with lock:  # rounds first: resources.csv is the record of what finished
                rounds = os.path.join(args.out, "rounds.csv")
                new = not os.path.exists(rounds)
                with open(rounds, "a", encoding="utf-8") as f:
                    f.write(("cell," + header + "\n" if new else "") + "\n".join(lines) + "\n")
                _append(os.path.join(args.out, RESOURCES), ",".join(RESOURCE_COLUMNS), res)
                rss, user, system, elapsed = res.rsplit(",", 4)[1:]
                print(f"{cell[0]}: peak RSS {int(rss) / 1024:.0f} MiB, CPU {float(user) + float(system):.1f} s, "
                      f"wall {elapsed} s", flush=True)

    threads = [threading.Thread(target=worker) for _ in range(max(1, args.jobs))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return 1 if errors else 0


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="run the study's cells, one process each")
    r.add_argument("study")
    r.add_argument("--mrtasim", required=True)
    r.add_argument("--out", required=True)
    r.add_argument("--jobs", type=int, default=1)
    r.add_argument("--cells", help="only the cells whose name matches this regular expression")
    r.add_argument("--runs", type=int, help="at most this many runs per cell")
    r.add_argument("--threads", type=int, help="one run at a time, bidding on this many threads")
    t = sub.add_parser("table", help="print the table and slopes of a folder")
    t.add_argument("folders", nargs="+")
    t.add_argument("--plot", help="write the log-log plot to this PNG")
    t.add_argument("--wall", action="store_true", help="wall ms as measured, not load-corrected")
    args = parser.parse_args(argv)
    try:
        if args.command == "run":
            return run(args)
        rows = summarize(*args.folders, wall=args.wall)
        if not rows:
            raise InputError(f"{args.folders[0]}/rounds.csv: no rounds")
        sys.stdout.write(table(rows) + "\n" + slope_text(rows))
        if args.plot:
            plot(rows, args.plot)
    except InputError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
