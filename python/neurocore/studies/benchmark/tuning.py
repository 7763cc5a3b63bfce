"""The benchmark's tuning (issue 26): the same budget of runs for every controller, over
log-spaced ranges of two decades per gain around its starting rule, with ranges that extend
where the best point lies on their edge, and a torque-use constraint that is the same for every
controller (the method: :mod:`neurocore.studies.benchmark`).

Gains live here as their log10 factors on the starting rule (``exponents``): stage 1 is
:data:`COARSE` on each of the two main gains (a 5 x 5 grid over 10^-1 .. 10^1, half a decade
apart); stages 2 and 3 (:func:`next_exponents`) are 3 x 3 grids around the best eligible point
so far, which refine a gain (half the previous spacing) where that point lies inside the
explored range and extend it outwards (three more steps of the previous spacing, 1.5 decades
from stage 1) where it lies on an edge. Slotine-Li's stage 3 is its adaptation gain Γ instead
(:data:`GAMMA_EXPONENTS`, nine points at its stage-2 gains). Every controller thus runs
:data:`BUDGET` tuning runs.
"""

from __future__ import annotations

from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

from neurocore.studies.benchmark.setups import LOST_RMS, ArmSetup, Column, _column

#: stage 1: the log10 factors on each of the two main gains, a 5 x 5 grid over two decades (a
#: 7 x 7 one, 24 more runs per controller, took the full study past 15 minutes on 2 busy cores);
#: a gain whose registry entry spans another range (computed torque's kp: four decades) gets
#: the same five points over it (:func:`axis`)
COARSE = tuple(float(x) for x in np.linspace(-1.0, 1.0, 5))
#: stages 2 and 3: a 3 x 3 grid each
STAGE_POINTS = 3
#: Slotine-Li's stage 3: the log10 factors on Γ = SLOTINE_GAMMA I, nine points over four decades
GAMMA_EXPONENTS = tuple(float(x) for x in np.linspace(-2.0, 2.0, 9))
#: tuning runs per controller and arm: the same for every controller
BUDGET = len(COARSE) ** 2 + 2 * STAGE_POINTS ** 2
assert BUDGET == len(COARSE) ** 2 + STAGE_POINTS ** 2 + len(GAMMA_EXPONENTS)
#: the third stage is Γ for these controllers, a third 3 x 3 grid on their two gains for the rest
#: (the registry's entries say which: neurocore.registry.BenchmarkColumn.third)
THIRD_GAIN = {"slotine_li": "Gamma"}

#: the torque-use constraint of every tuning run: a run is eligible when its torque was clipped
#: on at most this share of its ticks ...
MAX_CLIPPED_SHARE = 0.01
#: ... and its torque's total variation per second over the arm's largest torque limit is at
#: most this [1/s]. Measured under the tuning condition's measurement noise, where it bounds
#: the noise a law passes to the torque, the same bound for every controller: 1000 /s is on
#: average a tenth of the limit per tick at 10 kHz (10 /s, the bound of noise-free tuning,
#: no law meets under noise); a law chattering at full amplitude at 1 kHz passes 10^4 /s
MAX_VARIATION_OVER_LIMIT = 1000.0

#: the names of the tuning sweeps' progress bars
TUNING_LABELS = (
    f"benchmark 1/4: tuning, stage 1 ({len(COARSE)} x {len(COARSE)} log grid, exact model "
    "under noise)",
    "benchmark 2/4: tuning, stage 2 (3 x 3: refine or extend)",
    "benchmark 3/4: tuning, stage 3 (3 x 3, or Slotine-Li's Γ)")
TUNING_LABEL = TUNING_LABELS[0]


def axis(gain) -> List[float]:
    """Stage 1's log10 factors on ``gain`` (a BenchmarkGain): five points over its range."""
    return [float(x) for x in np.linspace(gain.lo, gain.hi, len(COARSE))]


def third_exponents(column: Column) -> List[float]:
    """The last stage's log10 factors on a column's third gain: nine over its range."""
    return [float(x) for x in np.linspace(column.third.lo, column.third.hi, STAGE_POINTS ** 2)]


def gains_at(setup: ArmSetup, controller, exponents: Sequence[float]) -> Dict[str, float]:
    """The gains of ``controller`` (a column's name or a Column) at log10 factors
    ``exponents`` on its starting rule: two (its two main gains), or three (and its third
    gain, :attr:`neurocore.registry.BenchmarkColumn.third`)."""
    c = _column(controller)
    gains = {g.name: float(g.start(setup)) * 10.0 ** e for g, e in zip(c.gains, exponents)}
    if len(exponents) > 2:
        gains[c.third.name] = float(c.third.start(setup)) * 10.0 ** exponents[2]
    return gains


def coarse_exponents(controller: Optional[object] = None) -> List[Tuple[float, float]]:
    """Stage 1: every pair of its two gains' axes (:data:`COARSE` without ``controller``)."""
    if controller is None:
        return [(x, y) for x in COARSE for y in COARSE]
    a, b = (axis(g) for g in _column(controller).gains)
    return [(x, y) for x in a for y in b]


def first_steps(controller) -> List[float]:
    """The spacing of stage 1's axes, per gain."""
    return [float(np.diff(axis(g))[0]) for g in _column(controller).gains]


def grid(setup: ArmSetup, controller) -> List[Dict[str, float]]:
    """Stage 1's grid of one controller: the gains of :func:`coarse_exponents`."""
    return [gains_at(setup, controller, e) for e in coarse_exponents(controller)]


def next_exponents(best: Sequence[float], explored: Sequence[Sequence[float]],
                   steps: Sequence[float]) -> Tuple[List[Tuple[float, ...]], List[float]]:
    """The next 3 x 3 stage around ``best`` (its exponents), given every point explored so far
    and the spacing of each gain's last stage: per gain, where ``best`` lies inside the
    explored range, best + (−½, 0, ½) spacing (refine: the spacing halves); on the range's
    upper (lower) edge, best + (1, 2, 3) (−(1, 2, 3)) spacings (extend: the spacing stays).
    Returns the points and the new spacings."""
    axes, new_steps = [], []
    for i, (b, step) in enumerate(zip(best, steps)):
        values = [p[i] for p in explored]
        lo, hi = min(values), max(values)
        if np.isclose(b, hi) and not np.isclose(lo, hi):
            axes.append([b + k * step for k in (1, 2, 3)])
            new_steps.append(step)
        elif np.isclose(b, lo) and not np.isclose(lo, hi):
            axes.append([b - k * step for k in (1, 2, 3)])
            new_steps.append(step)
        else:
            axes.append([b - step / 2, b, b + step / 2])
            new_steps.append(step / 2)
    points = [tuple(p) for p in np.array(np.meshgrid(*axes, indexing="ij")).reshape(
        len(axes), -1).T.tolist()]
    return points, new_steps


def on_edge(chosen: Sequence[float], explored: Sequence[Sequence[float]]) -> List[bool]:
    """Per gain: whether ``chosen`` lies on the lower or upper edge of the explored range."""
    out = []
    for i, c in enumerate(chosen):
        values = [p[i] for p in explored]
        out.append(bool(np.isclose(c, min(values)) or np.isclose(c, max(values))))
    return out


def eligible(metrics: Dict[str, object], torque_limit) -> bool:
    """The torque-use constraint: torque clipped on at most :data:`MAX_CLIPPED_SHARE` of the
    ticks and a torque variation rate of at most :data:`MAX_VARIATION_OVER_LIMIT` times the
    largest torque limit per second. A failed or diverged run is not eligible."""
    if not metrics or "clipped_share" not in metrics or not np.isfinite(_score(metrics)):
        return False
    top = float(np.max(torque_limit))
    return bool(metrics["clipped_share"] <= MAX_CLIPPED_SHARE
                and metrics["torque_variation_rate"] / top <= MAX_VARIATION_OVER_LIMIT)


def _score(metrics: Dict[str, object]) -> float:
    """The tuning score: RMS tracking error, infinite for a run that diverged, failed or was
    lost (an RMS error above :data:`LOST_RMS`)."""
    rms = metrics.get("rms_tracking_error") if metrics else None
    if not metrics or metrics.get("diverged") or rms is None or not np.isfinite(rms) \
            or rms > LOST_RMS:
        return float("inf")
    return float(rms)


def _key(row: Dict[str, object]) -> Tuple[bool, float]:
    """Tuning rows rank eligible first (:func:`eligible`), then by score."""
    return (not row.get("eligible", True), float(row["score"]))


def best_rows(tuning_rows: Sequence[Dict[str, object]]) -> Dict[Tuple[str, str], Dict]:
    """(arm, controller) -> its tuning row ranked first: the lowest score among the eligible
    rows (diverged runs last), the lowest score overall when none is eligible."""
    best: Dict[Tuple[str, str], Dict[str, object]] = {}
    for row in tuning_rows:
        key = (row["arm"], row["controller"])
        if key not in best or _key(row) < _key(best[key]):
            best[key] = row
    return best


def tune(tuning_rows: Sequence[Dict[str, object]]) -> Dict[Tuple[str, str], Dict[str, float]]:
    """(arm, controller) -> the gains of its best tuning row (:func:`best_rows`): the frozen
    gains of every condition."""
    return {key: dict(row["gains"]) for key, row in best_rows(tuning_rows).items()}


def tuning_choices(rows: Sequence[Dict[str, object]]) -> Dict[Tuple[str, str], Dict]:
    """(arm, controller) -> what its tuning chose: the gains, their exponents, the score, how
    many runs it took, whether the point is eligible and which gains lie on the edge of their
    explored range (a flag: the optimum may lie beyond)."""
    out = {}
    for key, best in best_rows(rows).items():
        mine = [r for r in rows if (r["arm"], r["controller"]) == key]
        e = best["exponents"]
        edge = on_edge(e[:2], [r["exponents"][:2] for r in mine])
        names = list(best["gains"])
        if len(e) > 2:
            edge += on_edge(e[2:], [r["exponents"][2:] for r in mine if len(r["exponents"]) > 2])
        out[key] = {"gains": dict(best["gains"]), "exponents": list(e), "rms": best["rms"],
                    "eligible": bool(best["eligible"]), "runs": len(mine),
                    "on_edge": [n for n, flag in zip(names, edge) if flag],
                    "eligible_runs": sum(bool(r["eligible"]) for r in mine)}
    return out
