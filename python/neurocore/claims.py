"""The paper's claims as verdicts that can fail. Each claim is one function of measured runs,
with its threshold stated once here: the report, the tests and the README all use these. Each
verdict says what it measured; `holds` is False whenever the measurement does not show the
claim, and the tests run each claim on its ablation (the run without the ingredient the claim
is about) to show that it then comes out "no".
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Dict, Sequence

import numpy as np

from neurocore.results import SimResult

#: the hybrid controller's RMS tracking error must be this many times below PD's
HYBRID_OVER_PD = 100.0
#: learning must cut the RMS tracking error at least this many times against frozen W
LEARNING_GAIN = 2.0
#: "no training phase": from W(0) = ones, the learning loop must stay within TRAINING_TOLERANCE
#: × PD's RMS error from at most TRAINING_DEADLINE seconds on, and earlier than the same loop
#: without learning. 2 % (0.027 rad in the paper's setup) is an accuracy that only learning
#: reaches: with W frozen, or with the sliding term alone, the loop never stays within it.
TRAINING_TOLERANCE = 0.02
TRAINING_DEADLINE = 5.0
#: the sign law's torque variation must be this many times the boundary layer's
CHATTER_RATIO = 100.0
#: ... while the boundary layer's RMS tracking error stays within this factor of the sign law's
CLOSE_TRACKING = 5.0
#: a signal "stopped rising" over a long run when its max over the run's last quarter exceeds
#: its max between the start-up transient and that quarter by less than this fraction: the
#: test that both boundedness claims (‖W‖_F and ‖Δ‖) use
GROWTH_TOLERANCE = 0.01
#: the start-up transient excluded from those windows (it holds ‖Δ(0)‖) [s]
TRANSIENT = 30.0


@dataclass(frozen=True)
class Verdict:
    claim: str  # the paper's claim, in words
    measured: str  # what was measured, and how
    value: float  # the number the verdict rests on
    needs: str  # the condition the number must meet
    holds: bool
    note: str = ""  # what else the measurement says

    def as_dict(self) -> Dict[str, object]:
        d = asdict(self)
        d["value"] = None if not math.isfinite(self.value) else self.value
        return d


def _rms(r: SimResult) -> float:
    return float(r.metrics()["rms_tracking_error"])


def hybrid_beats_pd(pd: SimResult, hybrid: SimResult) -> Verdict:
    ratio = _rms(pd) / _rms(hybrid)
    return Verdict("the hybrid controller tracks far better than PD",
                   "PD RMS tracking error / hybrid RMS tracking error (norm, t >= settle time)",
                   ratio, f">= {HYBRID_OVER_PD:g}", ratio >= HYBRID_OVER_PD)


def learning_improves_tracking(learning: SimResult, frozen: SimResult) -> Verdict:
    ratio = _rms(frozen) / _rms(learning)
    return Verdict("the neural network (on-line learning) improves tracking",
                   "RMS tracking error with W frozen at W(0) / with learning",
                   ratio, f">= {LEARNING_GAIN:g}", ratio >= LEARNING_GAIN)


def time_within(r: SimResult, tolerance: float) -> float:
    """The first time from which ‖q - q*‖ stays below tolerance to the end; inf if never."""
    above = np.nonzero(np.linalg.norm(r.tracking_error, axis=1) >= tolerance)[0]
    if not len(above):
        return float(r.t[0])
    return float(r.t[above[-1] + 1]) if above[-1] + 1 < len(r.t) else math.inf


def no_training_phase(learning: SimResult, frozen: SimResult, pd: SimResult) -> Verdict:
    tolerance = TRAINING_TOLERANCE * _rms(pd)
    t_on, t_off = time_within(learning, tolerance), time_within(frozen, tolerance)
    holds = t_on <= TRAINING_DEADLINE and t_on < t_off
    off = "never" if math.isinf(t_off) else f"{t_off:.3g} s"
    return Verdict("no training phase is needed",
                   f"time from which ‖q - q*‖ stays below {TRAINING_TOLERANCE:g} × PD's RMS "
                   f"error ({tolerance:.3g} rad), learning from W(0) = ones [s]",
                   t_on, f"<= {TRAINING_DEADLINE:g} s and before the loop without learning",
                   holds, f"without learning: {off}")


def boundary_layer_removes_chattering(layer: SimResult, sign: SimResult) -> Verdict:
    ratio = sign.torque_variation / layer.torque_variation
    f_layer = max(layer.metrics()["switching_frequency"])
    f_sign = max(sign.metrics()["switching_frequency"])
    return Verdict("the boundary layer removes the chattering of the sign law",
                   "torque variation over every tick, sign law / boundary layer", ratio,
                   f">= {CHATTER_RATIO:g}", ratio >= CHATTER_RATIO,
                   f"switching frequency (sign changes of τ per second, the faster joint): "
                   f"sign law {f_sign:.3g} Hz, boundary layer {f_layer:.3g} Hz")


def layer_tracks_like_sign(layer: SimResult, sign: SimResult) -> Verdict:
    ratio = _rms(layer) / _rms(sign)
    return Verdict("... while tracking stays close to the sign law's",
                   "RMS tracking error, boundary layer / sign law", ratio,
                   f"<= {CLOSE_TRACKING:g}", ratio <= CLOSE_TRACKING)


def growth(t: np.ndarray, x: np.ndarray) -> Dict[str, float]:
    """max x over the run's last quarter / max x from TRANSIENT to that quarter, and both
    maxima. t (N,), x (N,)."""
    last = t >= t[0] + 0.75 * (t[-1] - t[0])
    middle = (t >= TRANSIENT) & ~last
    if not middle.any():
        raise ValueError(f"the run must last longer than {TRANSIENT / 0.75:g} s")
    before, after = float(x[middle].max()), float(x[last].max())
    return {"ratio": after / before, "before": before, "after": after,
            "from": float(t[last][0]), "to": float(t[-1])}


def _bounded(claim: str, what: str, t: np.ndarray, x: np.ndarray, unit: str) -> Verdict:
    g = growth(t, x)
    holds = g["ratio"] <= 1 + GROWTH_TOLERANCE
    span = f"{g['from']:.0f}-{g['to']:.0f} s"
    return Verdict(claim, f"max {what} over the last quarter ({span}) / its max over "
                          f"{TRANSIENT:g} s to {g['from']:.0f} s", g["ratio"],
                   f"<= {1 + GROWTH_TOLERANCE:g}", holds,
                   ("" if holds else "not shown: still rising. ") +
                   f"max {what} {g['before']:.3g} then {g['after']:.3g}{unit}")


def weight_norms_at(t: np.ndarray, W: np.ndarray, times: Sequence[float]) -> Dict[float, float]:
    """‖W‖_F at the logged sample nearest each time. W (N, n, n)."""
    w = np.linalg.norm(W.reshape(len(t), -1), axis=1)
    return {float(x): float(w[np.argmin(np.abs(t - x))]) for x in times}


def weights_bounded(t: np.ndarray, W: np.ndarray, label: str) -> Verdict:
    """Theorem 1's bounded weights, on a long run: ‖W‖_F must have stopped rising."""
    v = _bounded(f"the weights stay bounded ({label})", "‖W‖_F", t,
                 np.linalg.norm(W.reshape(len(t), -1), axis=1), "")
    marks = weight_norms_at(t, W, [t[-1] * f for f in (0.1, 0.25, 0.5, 0.75, 1.0)])
    note = v.note + "; ‖W‖_F at " + ", ".join(f"{x:.0f} s: {y:.3g}" for x, y in marks.items())
    return Verdict(v.claim, v.measured, v.value, v.needs, v.holds, note)


def identification_error_bounded(t: np.ndarray, delta: np.ndarray, label: str) -> Verdict:
    """Theorem 1's bounded identification error: ‖Δ‖ must have stopped rising after the
    start-up transient. delta (N, n)."""
    return _bounded(f"the identification error stays bounded ({label})", "‖Δ‖", t,
                    np.linalg.norm(delta, axis=1), " rad/s")
