#!/usr/bin/python3
"""Tests of tools/bench_csv.py: runs with different counters in one report become one CSV
with the union of the counters, which tools/bench_compare.py reads; bad reports exit 2."""

import csv
import io
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

TOOLS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools")
sys.path.insert(0, TOOLS)
sys.dont_write_bytecode = True
import bench_compare  # noqa: E402

SCRIPT = os.path.join(TOOLS, "bench_csv.py")

REPORT = {
    "context": {"date": "2026-12-17T10:00:00+00:00", "num_cpus": 2, "library_build_type": "release"},
    "benchmarks": [
        {"name": "BM_Field/map_a", "run_name": "BM_Field/map_a", "run_type": "iteration", "iterations": 40,
         "real_time": 2.5, "cpu_time": 2.4, "time_unit": "ms", "expanded": 102400, "threads": 1},
        {"name": "BM_AStar/map_a", "run_name": "BM_AStar/map_a", "run_type": "iteration", "iterations": 900,
         "real_time": 120.0, "cpu_time": 119.0, "time_unit": "us", "cost": 311.5, "expanded": 5000, "threads": 1},
        {"name": "BM_Broken", "run_type": "iteration", "iterations": 0, "real_time": 0, "cpu_time": 0,
         "time_unit": "ns", "error_occurred": True, "error_message": "no map"},
    ],
}


class BenchCsv(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="bench_csv.")

    def tearDown(self):
        shutil.rmtree(self.dir)

    def run_tool(self, report_text):
        src = os.path.join(self.dir, "bench_x.json")
        out = os.path.join(self.dir, "bench_x.csv")
        with open(src, "w", encoding="utf-8") as f:
            f.write(report_text)
        done = subprocess.run([sys.executable, SCRIPT, src, out], capture_output=True, text=True, check=False)
        return done, out

    def test_counters_are_the_union_and_missing_ones_empty(self):
        done, out = self.run_tool(json.dumps(REPORT))
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(out, encoding="utf-8") as f:
            text = f.read()
        self.assertTrue(text.startswith("date: 2026-12-17"))
        table = list(csv.DictReader(io.StringIO(text[text.find("name,iterations"):])))
        self.assertEqual([r["name"] for r in table], ["BM_Field/map_a", "BM_AStar/map_a", "BM_Broken"])
        self.assertEqual(list(table[0].keys())[-2:], ["cost", "expanded"])
        self.assertEqual((table[0]["cost"], table[0]["expanded"]), ("", "102400"))
        self.assertEqual((table[1]["cost"], table[1]["time_unit"]), ("311.5", "us"))
        self.assertEqual((table[2]["error_occurred"], table[0]["error_occurred"]), ("true", "false"))
        # bench_compare reads it: times in ms, the failed run left out.
        self.assertEqual(bench_compare.google_benchmark_rows(out), {"BM_Field/map_a": 2.5, "BM_AStar/map_a": 0.12})

    def test_bad_reports_exit_two_naming_the_file(self):
        for text, what in (("{\"benchmarks\": [", "line 1"), ("[1, 2]", "no 'benchmarks' list"),
                           ("{\"benchmarks\": [{\"iterations\": 3}]}", "benchmarks[0]")):
            done, out = self.run_tool(text)
            self.assertEqual(done.returncode, 2, text)
            self.assertIn("bench_x.json", done.stderr)
            self.assertIn(what, done.stderr)
            self.assertFalse(os.path.exists(out))


if __name__ == "__main__":
    unittest.main()
