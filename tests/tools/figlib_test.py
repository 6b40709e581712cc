#!/usr/bin/python3
"""Unit tests of tools/figlib: statistics, verdicts and the two CSV layouts, on tiny inputs."""

import math
import os
import sys
import tempfile
import unittest

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))

from figlib import report, stats, tables  # noqa: E402

RUNS_HEADER = ("scenario,map,method,depth,run,seed,agents,tasks_total,tasks_completed,makespan_steps,"
               "steps_simulated,aborted,distance_travelled,rounds,bid_ms,solve_ms,tasks_unreachable,"
               "planner_calls,cache_hits,solver_fallbacks,liveness_rounds,replans,state_hash")
ROUNDS_HEADER = ("run,time,agent,bids,tree_ms,refine_ms,solve_ms,planner_calls,cache_hits,expanded_cells,"
                 "tree_nodes,bid_ms,assigned_tasks,objective,status,solver,fallback,liveness")


def runs_row(scenario, method, depth, run, completed, makespan, aborted="false"):
    return (f"{scenario},map_a,{method},{depth},{run},1,2,12,{completed},{makespan},80,{aborted},1.5,16,0.1,0.2,"
            "0,5,5,0,0,0,abc")


def rounds_row(run, time, agent, tree, refine, solve, bid):
    return f"{run},{time},{agent},3,{tree},{refine},{solve},1,0,10,5,{bid},1,10.5,optimal,exact,false,false"


def write(folder, name, lines):
    with open(os.path.join(folder, name), "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")


class StatsTest(unittest.TestCase):
    def test_summary_of_one_to_four(self):
        # 1, 2, 3, 4: mean 2.5, sample sd sqrt(5/3) = 1.2910, median 2.5.
        s = stats.summarize([1, 2, 3, 4])
        self.assertEqual(s.n, 4)
        self.assertAlmostEqual(s.mean, 2.5)
        self.assertAlmostEqual(s.sd, math.sqrt(5 / 3))
        self.assertAlmostEqual(s.median, 2.5)

    def test_summary_of_one_value_has_no_sd(self):
        s = stats.summarize([7])
        self.assertEqual((s.n, s.mean, s.median), (1, 7.0, 7.0))
        self.assertTrue(math.isnan(s.sd))

    def test_constant_groups_give_an_exact_interval(self):
        # Baseline always 10 steps, variant always 8: 20% fewer steps, every resample agrees.
        self.assertEqual(stats.improvement_ci([10, 10, 10], [8, 8, 8], lower_is_better=True), (20.0, 20.0, 20.0))
        # Completions 10 -> 12 are 20% more (higher is better).
        self.assertEqual(stats.improvement_ci([10, 10], [12, 12], lower_is_better=False), (20.0, 20.0, 20.0))
        self.assertEqual(stats.ratio_ci([2, 2], [3, 3]), (1.5, 1.5, 1.5))

    def test_bootstrap_is_seeded_and_brackets_the_point(self):
        # Baseline mean 100, variant mean 85: 15% better; the interval must contain 15.
        base, variant = [90, 100, 110, 95, 105], [80, 85, 90, 82, 88]
        first = stats.improvement_ci(base, variant, lower_is_better=True)
        self.assertEqual(first, stats.improvement_ci(base, variant, lower_is_better=True))
        point, low, high = first
        self.assertAlmostEqual(point, 15.0)
        self.assertLess(low, point)
        self.assertGreater(high, point)
        self.assertGreater(low, 0)  # every variant value beats the baseline mean

    def test_zero_baseline_mean_is_undefined(self):
        self.assertTrue(all(math.isnan(x) for x in stats.improvement_ci([0, 0], [1, 1], lower_is_better=False)))

    def test_improvement_verdicts_against_a_14_to_18_claim(self):
        cases = {(15.0, 20.0): "holds", (10.0, 14.5): "holds", (2.0, 8.0): "partly (smaller than claimed)",
                 (19.0, 25.0): "partly (larger than claimed)", (-3.0, 16.0): "partly (inconclusive: the CI includes 0)",
                 (-10.0, 5.0): "does not hold", (-20.0, -5.0): "does not hold"}
        for (low, high), verdict in cases.items():
            self.assertEqual(stats.improvement_verdict(low, high, 14.0, 18.0), verdict, (low, high))

    def test_similar_verdicts_within_a_factor_of_two(self):
        self.assertEqual(stats.similar_verdict(0.8, 1.3), "holds")
        self.assertEqual(stats.similar_verdict(1.5, 2.6), "partly")
        self.assertEqual(stats.similar_verdict(2.1, 3.0), "does not hold")
        self.assertEqual(stats.similar_verdict(0.1, 0.4), "does not hold")


class TablesTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.folder = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def test_plain_folder_groups_and_round_totals(self):
        # One baseline run; its round at t = 5 has agents with bid_ms 1 and 3 and solve_ms 2:
        # the round's computation is mean(1, 3) + 2 = 4 ms; solve_ms is counted once per round.
        write(self.folder, "runs.csv", [RUNS_HEADER, runs_row("s1-map-a", "nearest", "", 0, 12, 70)])
        write(self.folder, "rounds.csv", [ROUNDS_HEADER, rounds_row(0, 5, 0, 0.5, 0.25, 2, 1),
                                          rounds_row(0, 5, 1, 1.5, 1.25, 2, 3)])
        runs, notes = tables.load_folders([self.folder])
        self.assertEqual(notes, [])
        (run,) = runs
        self.assertEqual((run.kind, run.map, run.variant, run.makespan, run.completed),
                         ("s1", "map_a", "baseline", 70, 12))
        self.assertEqual(run.tree_ms, [0.5, 1.5])
        self.assertEqual(run.refine_ms, [0.25, 1.25])
        self.assertEqual(run.solve_ms, [2.0])
        self.assertEqual(run.round_ms, [4.0])

    def test_study_folder_attributes_rounds_by_cell_and_run(self):
        # Two cells, each with its own run 0: the rounds of cell "d=3" must reach the D_T=3 run.
        write(self.folder, "runs.csv", ["cell," + RUNS_HEADER,
                                        '"map=a,nearest",' + runs_row("s2-map-a", "nearest", "", 0, 10, ""),
                                        "d=3," + runs_row("s2-map-a", "selective", 3, 0, 12, "", "true")])
        write(self.folder, "rounds.csv", ["cell," + ROUNDS_HEADER, "d=3," + rounds_row(0, 5, 0, 9, 9, 9, 9),
                                          '"map=a,nearest",' + rounds_row(0, 5, 0, 1, 1, 1, 1)])
        runs, _ = tables.load_folders([self.folder])
        by_variant = {r.variant: r for r in runs}
        self.assertEqual(sorted(by_variant), ["D_T=3", "baseline"])
        self.assertEqual(by_variant["D_T=3"].tree_ms, [9.0])
        self.assertEqual(by_variant["baseline"].tree_ms, [1.0])
        self.assertIsNone(by_variant["D_T=3"].makespan)
        self.assertTrue(by_variant["D_T=3"].aborted)

    def test_malformed_number_names_file_and_line(self):
        write(self.folder, "runs.csv", [RUNS_HEADER, runs_row("s1-map-a", "nearest", "", 0, "twelve", 70)])
        with self.assertRaisesRegex(tables.InputError, r"runs\.csv:2: column tasks_completed: not a number"):
            tables.load_folders([self.folder])

    def test_wrong_field_count_and_missing_column(self):
        write(self.folder, "runs.csv", [RUNS_HEADER, "s1-map-a,map_a"])
        with self.assertRaisesRegex(tables.InputError, r"runs\.csv:2: 2 fields, the header has 23"):
            tables.load_folders([self.folder])
        write(self.folder, "runs.csv", ["scenario,map,run", "s1-map-a,map_a,0"])
        with self.assertRaisesRegex(tables.InputError, r"runs\.csv:1: missing column\(s\) method, depth"):
            tables.load_folders([self.folder])

    def test_layout_mismatch_and_duplicate_run(self):
        write(self.folder, "runs.csv", [RUNS_HEADER, runs_row("s1-map-a", "nearest", "", 0, 12, 70)])
        write(self.folder, "rounds.csv", ["cell," + ROUNDS_HEADER, "x," + rounds_row(0, 5, 0, 1, 1, 1, 1)])
        with self.assertRaisesRegex(tables.InputError, r"rounds\.csv:1: the cell column is present"):
            tables.load_folders([self.folder])
        write(self.folder, "runs.csv", [RUNS_HEADER] + [runs_row("s1-map-a", "nearest", "", 0, 12, 70)] * 2)
        with self.assertRaisesRegex(tables.InputError, r"runs\.csv:3: run 0 appears twice"):
            tables.load_folders([self.folder])

    def test_missing_runs_csv_is_an_error_and_missing_rounds_a_note(self):
        with self.assertRaisesRegex(tables.InputError, r"runs\.csv: cannot read"):
            tables.load_folders([self.folder])
        write(self.folder, "runs.csv", [RUNS_HEADER, runs_row("small", "selective", 3, 0, 12, 70)])
        runs, notes = tables.load_folders([self.folder])
        self.assertEqual(runs[0].kind, "")
        self.assertTrue(any("rounds.csv is absent" in n for n in notes))
        self.assertTrue(any("small" in n and "ignored" in n for n in notes))


def s1_run(variant, run, makespan, round_ms):
    return tables.Run(folder="f", cell="", run=run, scenario="s1-map-a", kind="s1", map="map_a", variant=variant,
                      makespan=makespan, completed=12, aborted=False, tree_ms=[0.0], refine_ms=[0.0],
                      solve_ms=list(round_ms), round_ms=list(round_ms))


class ReportTest(unittest.TestCase):
    def test_claims_rows_for_a_tiny_scenario_1(self):
        # Baseline makespans 100 and 100, D_T=3 makespans 85 and 85: 15% sooner, inside 14-18,
        # so "holds". Computation per round 4 ms against 6 ms: ratio 1.50, within 0.5-2: "holds".
        runs = [s1_run("baseline", 0, 100, [4.0]), s1_run("baseline", 1, 100, [4.0]),
                s1_run("D_T=3", 0, 85, [6.0]), s1_run("D_T=3", 1, 85, [6.0])]
        text = report.build_report(runs, [], [], [])
        self.assertIn("| Map A | D_T=3 | 2 | 85.0 | 0.0 | 85.0 | 15.0 | [15.0, 15.0] |", text)
        self.assertIn("| Map A | D_T=3 | 14 to 18 % | 15.0 % | [15.0, 15.0] | holds |", text)
        self.assertIn("| Map A | D_T=3 | ratio 0.5 to 2 | 1.50 x | [1.50, 1.50] | holds |", text)
        self.assertIn("| Map A | D_T=3 | total per round | 2 | 6 | 0 | 6 |", text)

    def test_zero_timings_give_no_computation_claim(self):
        runs = [s1_run("baseline", 0, 100, [0.0]), s1_run("D_T=3", 0, 90, [0.0])]
        text = report.build_report(runs, [], [], [])
        self.assertIn("Every timing in rounds.csv is 0", text)
        self.assertNotIn("computation time similar to the baseline |", text)
        self.assertIn("| Map A | D_T=3 | 14 to 18 % | 10.0 % | [10.0, 10.0] | partly (smaller than claimed) |", text)


if __name__ == "__main__":
    unittest.main()
