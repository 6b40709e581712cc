"""Groups the runs of any study into panels of variants, with labels from the columns that differ.

A variant is one (folder, study cell, method, depth, scenario, map) combination. Variants are
put in one group (a figure panel, a block of the comparison table) unless they differ in
`scenario` or `map` where some input folder holds several scenarios or maps (a study over
maps): then each scenario and map is a group of its own, because its runs are other problem
instances. Within a group, a variant's label is made of the fewest columns that tell its variants
apart (a study cell's axes, then method, depth, scenario, map, then the folder's name),
and the first variant (folders in command-line order, then cells in study.json order) is the
reference the others are compared with, run by run on the seeds both hold. `mrtasim compare`
uses the same rules.
"""

import dataclasses
import math
import os

from . import stats

DESCRIBING = ("method", "depth", "scenario", "map")
GROUPING = ("scenario", "map")
# Which way runs.csv's own metrics improve (True: lower is better); others need --better.
LOWER_IS_BETTER = {
    "tasks_completed": False, "cache_hits": False, "makespan_steps": True, "steps_simulated": True,
    "distance_travelled": True, "bid_ms": True, "solve_ms": True, "tasks_unreachable": True, "planner_calls": True,
    "solver_fallbacks": True, "liveness_rounds": True, "replans": True,
}


class MetricError(Exception):
    """An unknown metric column, a metric of unknown direction or a non-number; names the place."""


def cell_axes(cell):
    """[(axis, value)] of a study cell name "part=s1,map=a,variant=d3"; a bare item is ("cell", item)."""
    out = []
    for item in cell.split(",") if cell else []:
        axis, eq, value = item.partition("=")
        out.append((axis, value) if eq else ("cell", item))
    return out


def describe(run):
    """[(column, value)] telling a run's variant apart: folder, cell axes, method, depth, scenario, map."""
    return ([("folder", run.folder)] + cell_axes(run.cell) +
            [(c, run.columns.get(c, "")) for c in DESCRIBING])


@dataclasses.dataclass
class Variant:
    describe: list
    runs: list
    label: str = ""

    def value(self, column):
        return dict(self.describe).get(column, "")


@dataclasses.dataclass
class Group:
    key: list  # [(column, value)] of the grouping columns
    variants: list  # the reference first
    label_columns: list
    metric: str
    lower_is_better: bool

    @property
    def title(self):
        return ", ".join(f"{c}={v}" for c, v in self.key) if self.key else "all runs"


def grouping_columns(runs):
    """scenario and map, each when some input folder holds more than one value of it."""
    out = []
    for column in GROUPING:
        per_folder = {}
        for r in runs:
            per_folder.setdefault(r.folder, set()).add(r.columns.get(column, ""))
        if any(len(values) > 1 for values in per_folder.values()):
            out.append(column)
    return out


def variants_of(runs):
    """Variants in display order: folder order, then study.json cell order, then first appearance."""
    by_key, order = {}, []
    for r in sorted(runs, key=lambda r: r.order):
        key = tuple(describe(r))
        if key not in by_key:
            by_key[key] = Variant(list(key), [])
            order.append(key)
        by_key[key].runs.append(r)
    return [by_key[k] for k in order]


def label_columns(variants):
    """The fewest describing columns that tell the variants apart: in the order cell axes,
    method, depth, scenario, map, folder, a column is kept when it separates variants that
    the kept ones do not."""
    columns = []
    for v in variants:
        columns += [c for c, _ in v.describe if c != "folder" and c not in columns]
    kept, distinct = [], 1
    for c in columns + ["folder"]:
        n = len({tuple(v.value(k) for k in kept + [c]) for v in variants})
        if n > distinct:
            kept.append(c)
            distinct = n
    return kept


def _shown(variant, column):
    value = variant.value(column)
    return os.path.basename(os.path.normpath(value)) if column == "folder" else value or "-"


def label(variant, columns):
    """"6" when one column tells the variants apart, "depth=6, solver=NAME" when several do."""
    if len(columns) == 1:
        return _shown(variant, columns[0])
    return ", ".join(f"{c}={_shown(variant, c)}" for c in columns) or _shown(variant, "folder")


def metric_value(run, metric):
    """The run's value of a runs.csv column; None when empty."""
    if metric not in run.columns:
        raise MetricError(f"{run.folder}/runs.csv:1: no column {metric!r} (--metric)")
    text = run.columns[metric]
    if text == "":
        return None
    try:
        value = float(text)
    except ValueError:
        raise MetricError(f"{run.folder}/runs.csv: column {metric}: not a number: {text!r}") from None
    if not math.isfinite(value):
        raise MetricError(f"{run.folder}/runs.csv: column {metric}: not a finite number: {text!r}")
    return value


def default_metric(runs):
    """makespan_steps when every run finished with a makespan, else tasks_completed."""
    return "makespan_steps" if all(r.columns.get("makespan_steps", "") for r in runs) else "tasks_completed"


def direction(metric, better):
    """True when lower is better: from --better ("lower" / "higher") or the known columns."""
    if better:
        return better == "lower"
    if metric not in LOWER_IS_BETTER:
        raise MetricError(f"--metric: which way {metric!r} improves is not known: add --better lower or higher")
    return LOWER_IS_BETTER[metric]


def groups(runs, metric=None, better=None):
    """The Groups of `runs` (each with at least one variant), in first-seen order."""
    by = grouping_columns(runs)
    keyed, order = {}, []
    for v in variants_of(runs):
        key = tuple((c, v.value(c)) for c in by)
        if key not in keyed:
            keyed[key] = []
            order.append(key)
        keyed[key].append(v)
    out = []
    for key in order:
        members = keyed[key]
        columns = label_columns(members)
        for v in members:
            v.label = label(v, columns)
        group_runs = [r for v in members for r in v.runs]
        name = metric or default_metric(group_runs)
        for v in members:
            values(v, name)  # a bad column or value is an error before anything is drawn
        out.append(Group(list(key), members, columns, name, direction(name, better)))
    return out


def values(variant, metric):
    """The variant's metric values, empty ones left out."""
    return [x for x in (metric_value(r, metric) for r in variant.runs) if x is not None]


def paired(reference, variant, metric, lower_is_better):
    """(PairedComparison, unpaired runs, pairs left out for an empty value) on shared seeds."""
    ref = {r.seed: r for r in reference.runs if r.seed is not None}
    a, b, shared, missing = [], [], 0, 0
    for r in variant.runs:
        partner = ref.get(r.seed) if r.seed is not None else None
        if partner is None:
            continue
        shared += 1
        x, y = metric_value(partner, metric), metric_value(r, metric)
        if x is None or y is None:
            missing += 1
            continue
        a.append(x)
        b.append(y)
    unpaired = len(reference.runs) + len(variant.runs) - 2 * shared
    return stats.paired_comparison(a, b, lower_is_better), unpaired, missing
