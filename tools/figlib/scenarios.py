"""What each scenario kind measures and what the paper claims about it (section "Discussion")."""

import dataclasses

import numpy as np


@dataclasses.dataclass(frozen=True)
class Metric:
    """The outcome of one scenario kind, with the paper's claimed improvement over the baseline."""

    kind: str
    what: str  # table heading
    unit: str
    axis_label: str
    lower_is_better: bool
    claim: str
    claimed_range: tuple  # percent improvement, (low, high)

    def values(self, runs):
        """The metric of each run; scenario 1 skips runs that did not finish all tasks."""
        if self.kind == "s1":
            return [r.makespan for r in runs if r.makespan is not None]
        return [r.completed for r in runs]


S1 = Metric("s1", "time to finish all tasks", "steps", "time to finish all tasks (steps)", True,
            "Scenario 1: all tasks finished ~14-18% sooner than the baseline", (14.0, 18.0))
S2 = Metric("s2", "tasks completed before the abort", "tasks", "completed before the abort (tasks)", False,
            "Scenario 2: ~10-17% more tasks completed than the baseline", (10.0, 17.0))
METRICS = (S1, S2)
SIMILAR_CLAIM = "Scenario 1: computation time similar to the baseline"


def run_mean_round_ms(runs):
    """Per run, the mean over its rounds of the computation per round (mean agent bid + solve)."""
    return [float(np.mean(r.round_ms)) for r in runs if r.round_ms]
