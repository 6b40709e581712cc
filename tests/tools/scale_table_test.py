#!/usr/bin/python3
"""Tests of tools/scale_table.py: the per-cell medians, slopes and table on a tiny synthetic
study folder, the plot, bad input, and (with --mrtasim) `run` on a two-cell study."""

import argparse
import contextlib
import io
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

sys.dont_write_bytecode = True
TOOLS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools")
sys.path.insert(0, TOOLS)

import scale_table  # noqa: E402

MRTASIM = None
HEADER = "cell,run,time,agent,bids,bid_ms,solve_ms,status,gap"


def rows_of(cell, run, time, bids, solve, status="optimal", gap="0"):
    """rounds.csv lines of one round: one per agent, with its bid_ms."""
    return [f'"{cell}",{run},{time},{a},10,{b},{solve},{status},{gap}' for a, b in enumerate(bids)]


def write(folder, name, lines):
    with open(os.path.join(folder, name), "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")


class SyntheticFolder(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="scale_table_test.")
        lines = [HEADER]
        # Cell 2 agents x 10 tasks: run 0 rounds at 0, 5, 10; run 1 at 0, 5.
        c = "map=a,agents=2,tasks=10"
        lines += rows_of(c, 0, 0, [30, 10], 4)  # first: sum 40, round on 2 cores max(20, 30) + 4 = 34
        lines += rows_of(c, 0, 5, [2, 2], 1, "feasible", "0.02")
        lines += rows_of(c, 0, 10, [3, 5], 2)
        lines += rows_of(c, 1, 0, [20, 20], 6)  # first: sum 40, round 20 + 6 = 26
        lines += rows_of(c, 1, 5, [4, 4], 3)
        # Cell 2 agents x 100 tasks: ten times the bidding, a hundred times the solve.
        d = "map=a,agents=2,tasks=100"
        lines += rows_of(d, 0, 0, [300, 100], 400)
        lines += rows_of(d, 0, 5, [30, 50], 200)
        write(self.dir, "rounds.csv", lines)
        write(self.dir, "resources.csv", ["cell,max_rss_kib,user_s,sys_s,elapsed_s",
                                          f'"{c}",20480,1.5,0.5,4', f'"{d}",102400,3,1,4'])

    def tearDown(self):
        shutil.rmtree(self.dir)

    def test_first_and_later_rounds_apart(self):
        rows = scale_table.summarize(self.dir, wall=True)
        self.assertEqual([r[0] for r in rows], [("a", 2, 10), ("a", 2, 100)])
        s = rows[0][2]
        self.assertEqual((s["runs"], s["first_n"], s["later_n"]), (2, 2, 3))
        self.assertEqual(s["first_bid_sum"], 40)
        self.assertEqual(s["first_solve"], 5)  # median of 4 and 6
        self.assertEqual(s["first_round2"], 30)  # median of 34 and 26
        self.assertEqual(s["later_bid_sum"], 8)  # median of 4, 8, 8
        self.assertEqual(s["later_bid_max"], 4)  # median of 2, 5, 4
        self.assertEqual(s["later_solve"], 2)
        self.assertEqual(s["gap_median"], 0)
        self.assertAlmostEqual(s["gap_max"], 0.02)
        self.assertAlmostEqual(s["optimal"], 4 / 5)

    def test_load_correction_scales_by_cpu_over_wall(self):
        # Cell c: (1.5 + 0.5) s CPU over 4 s wall, so every time is halved; the gap is not a time.
        s = scale_table.summarize(self.dir)[0][2]
        self.assertEqual((s["first_bid_sum"], s["first_round2"], s["later_solve"]), (20, 15, 1))
        self.assertEqual(s["gap_max"], 0.02)

    def test_slopes_on_log_log(self):
        rows = scale_table.summarize(self.dir, wall=True)
        by = scale_table.slopes(rows)
        in_tasks, _ = by[("a", "first_bid_sum")]
        self.assertAlmostEqual(in_tasks[2], 1.0)  # 40 -> 400 over 10 -> 100 tasks
        self.assertAlmostEqual(by[("a", "later_solve")][0][2], 2.0)  # 2 -> 200
        self.assertTrue(math.isnan(scale_table.slope([(10, 1.0)])))

    def test_table_has_memory_and_load(self):
        text = scale_table.table(scale_table.summarize(self.dir))
        lines = text.splitlines()
        self.assertEqual(len(lines), 4)
        first = [c.strip() for c in lines[2].strip("|").split("|")]
        self.assertEqual(first[:4], ["a", "2", "10", "2"])
        self.assertEqual(first[-4:], ["2%", "80%", "20", "0.50"])  # gap max, optimal, MiB, CPU/wall

    def test_cli_prints_table_and_draws_plot(self):
        png = os.path.join(self.dir, "scale.png")
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            self.assertEqual(scale_table.main(["table", self.dir, "--wall", "--plot", png]), 0)
        self.assertIn("| a | 2 | 100 | 1 |", out.getvalue())
        self.assertIn("slope in tasks (per team size) 2: 1.00", out.getvalue())
        with open(png, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")

    def test_bad_input_is_an_error_naming_the_file(self):
        write(self.dir, "rounds.csv", [HEADER, '"map=a,tasks=10",0,0,0,1,2,3,optimal,0'])
        err = io.StringIO()
        with contextlib.redirect_stderr(err):
            self.assertEqual(scale_table.main(["table", self.dir]), 2)
        self.assertIn("rounds.csv: cell 'map=a,tasks=10' has no integer agents=N and tasks=N", err.getvalue())
        write(self.dir, "rounds.csv", ["cell,run,time", '"x",0,0'])
        with contextlib.redirect_stderr(err):
            self.assertEqual(scale_table.main(["table", self.dir]), 2)
        self.assertIn("missing columns agent, bid_ms", err.getvalue())


@unittest.skipIf(not any(a.startswith("--mrtasim") for a in sys.argv), "needs --mrtasim")
class RunCells(unittest.TestCase):
    def test_run_writes_rounds_and_resources_per_cell(self):
        work = tempfile.mkdtemp(prefix="scale_table_run.")
        try:
            root = os.path.join(TOOLS, "..")
            with open(os.path.join(work, "base.yaml"), "w", encoding="utf-8") as f:
                f.write("name: tiny\nseed: 3\nruns: 2\n"
                        f"map: {{image: {os.path.join(root, 'assets/maps/map_a.png')}}}\n"
                        "agents: [[18, 16]]\ntasks: {initial: 5}\nmission: {max_steps: 12}\n"
                        "auction: {solver: exact, depth: 3}\n")
            with open(os.path.join(work, "study.yaml"), "w", encoding="utf-8") as f:
                f.write("name: tiny\nscenario: base.yaml\naxes:\n  map: {a: {}}\n"
                        "  agents:\n    '1': {}\n    '2': {set: ['agents=[[18,16],[300,20]]']}\n"
                        "  tasks:\n    '5': {}\n    '9': {set: [tasks.initial=9]}\n")

            def run_two_agent_cells(out, *options):
                with contextlib.redirect_stdout(io.StringIO()):
                    self.assertEqual(scale_table.main(["run", os.path.join(work, "study.yaml"), "--mrtasim", MRTASIM,
                                                       "--out", out, *options, "--cells", "agents=2"]), 0)
                rows = scale_table.summarize(out)
                self.assertEqual([r[0] for r in rows], [("a", 2, 5), ("a", 2, 9)])
                for _, _, s, res in rows:
                    # Steps 0..11 with period 5: rounds at 0, 5 and 10 in each of the two runs.
                    self.assertEqual((s["runs"], s["first_n"], s["later_n"]), (2, 2, 4))
                    self.assertGreater(res["max_rss_kib"], 1000)

            out = os.path.join(work, "out")
            run_two_agent_cells(out, "--jobs", "2")
            # A second `run` skips the cells already done and adds no rows.
            with open(os.path.join(out, "rounds.csv"), encoding="utf-8") as f:
                before = f.read()
            with contextlib.redirect_stdout(io.StringIO()):
                scale_table.main(["run", os.path.join(work, "study.yaml"), "--mrtasim", MRTASIM, "--out", out,
                                  "--cells", "agents=2"])
            with open(os.path.join(out, "rounds.csv"), encoding="utf-8") as f:
                self.assertEqual(f.read(), before)
            # --threads: the runs one after another on two bidding threads; the same rounds.
            run_two_agent_cells(os.path.join(work, "out2"), "--threads", "2")
        finally:
            shutil.rmtree(work)


if __name__ == "__main__":
    parser = argparse.ArgumentParser()
    parser.add_argument("--mrtasim")
    known, rest = parser.parse_known_args()
    MRTASIM = known.mrtasim
    unittest.main(argv=[sys.argv[0]] + rest)
