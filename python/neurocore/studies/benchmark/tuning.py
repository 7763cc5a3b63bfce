"""The benchmark's tuning: every controller's grid around its starting rule and the pick of
its frozen gains (the method: :mod:`neurocore.studies.benchmark`)."""

from __future__ import annotations

from typing import Dict, List, Sequence, Tuple

import numpy as np

from neurocore.studies.benchmark.setups import ArmSetup, start_gains

#: factors on each of a controller's two main gains: a 3 x 3 grid around its starting rule
GRID = (0.5, 1.0, 2.0)
#: the name of the tuning sweep's progress bar
TUNING_LABEL = "benchmark 1/2: tuning gains (3 x 3 grid, exact model)"


def grid(setup: ArmSetup, controller: str) -> List[Dict[str, float]]:
    """The tuning grid of one controller: GRID's factors on each of its two main gains."""
    a, b, va, vb = start_gains(setup, controller)
    return [{a: fa * va, b: fb * vb} for fa in GRID for fb in GRID]



def _score(metrics: Dict[str, object]) -> float:
    """The tuning score: RMS tracking error, infinite for a run that diverged or failed."""
    rms = metrics.get("rms_tracking_error")
    if not metrics or metrics.get("diverged") or rms is None or not np.isfinite(rms):
        return float("inf")
    return float(rms)


def tune(tuning_rows: Sequence[Dict[str, object]]) -> Dict[Tuple[str, str], Dict[str, float]]:
    """(arm, controller) -> the gains of its tuning row with the lowest score (RMS error;
    diverged runs last): the frozen gains of every condition."""
    best: Dict[Tuple[str, str], Dict[str, object]] = {}
    for row in tuning_rows:
        key = (row["arm"], row["controller"])
        if key not in best or row["score"] < best[key]["score"]:
            best[key] = row
    return {key: dict(row["gains"]) for key, row in best.items()}

