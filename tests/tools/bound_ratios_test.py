#!/usr/bin/python3
"""Tests of tools/bound_ratios.py on tiny synthetic folders: the per-run ratios, a study cell
picked by its axes, and the refusals (a seed that differs, a malformed pick, a missing file)."""

import os
import shutil
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "bound_ratios.py")


def write(path, lines):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")


def run(*args):
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True, check=False)


def rows(out):
    """{(map, plan): [n, mean, best-plan ratio cell, lower-bound ratio cell]} of the table."""
    table = {}
    for line in out.splitlines()[2:]:
        cells = [c.strip() for c in line.strip("|").split("|")]
        table[(cells[0], cells[1])] = cells[2:]
    return table


class BoundRatios(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="bound_ratios_test.")
        d = self.dir
        write(f"{d}/bound/bound.csv", ["run,seed,lower_bound,best_makespan,seconds,tasks,iterations,status",
                                       "0,11,80,100,1,5,10,budget", "1,22,100,200,1,5,10,budget"])
        write(f"{d}/single/runs.csv", ["run,seed,makespan_steps", "0,11,150", "1,22,300", "2,33,999"])
        cell = "cell,run,seed,makespan_steps"
        write(f"{d}/study/runs.csv", [cell, '"map=a,variant=x",0,11,120', '"map=a,variant=x",1,22,260',
                                      '"map=a,variant=y",0,11,500', '"map=b,variant=x",1,22,700'])

    def tearDown(self):
        shutil.rmtree(self.dir)

    def test_ratios_pair_runs_by_index(self):
        d = self.dir
        r = run(f"A={d}/bound:one={d}/single")
        self.assertEqual(r.returncode, 0, r.stderr)
        t = rows(r.stdout)
        self.assertEqual(t[("A", "best plan found")][:2], ["2", "150.0"])
        # Ratios 1.5 and 1.5 to the best plan; 150/80 = 1.875 and 300/100 = 3 to the bound.
        self.assertEqual(t[("A", "one")][0], "2")  # run 2 has no bound and is left out
        self.assertEqual(t[("A", "one")][1], "225.0")
        self.assertTrue(t[("A", "one")][2].startswith("1.500 [1.500, 1.500]"))
        self.assertTrue(t[("A", "one")][3].startswith("2.438 "))

    def test_a_study_cell_is_picked_by_its_axes(self):
        d = self.dir
        r = run(f"A={d}/bound:x={d}/study#map=a+variant=x,y={d}/study#variant=y")
        self.assertEqual(r.returncode, 0, r.stderr)
        t = rows(r.stdout)
        self.assertEqual(t[("A", "x")][:2], ["2", "190.0"])  # 120 and 260, not map b's 700
        self.assertTrue(t[("A", "x")][2].startswith("1.250 "))  # (1.2 + 1.3) / 2
        self.assertEqual(t[("A", "y")][:2], ["1", "500.0"])

    def test_refusals_name_the_place(self):
        d = self.dir
        write(f"{d}/other/runs.csv", ["run,seed,makespan_steps", "0,99,150"])
        for arg, message in [(f"A={d}/bound:o={d}/other", "run 0 has seed 99"),
                             (f"A={d}/bound:x={d}/study#variant", "a pick is axis=value"),
                             (f"A={d}/bound:x={d}/nowhere", "nowhere/runs.csv: no such file"),
                             (f"A={d}/bound:x={d}/study#map=c", "no run shares a run index")]:
            r = run(arg)
            self.assertEqual(r.returncode, 2, arg)
            self.assertIn(message, r.stderr)

if __name__ == "__main__":
    unittest.main()
