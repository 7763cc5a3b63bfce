"""The paper's claims as verdicts that can fail. Each claim is one function of measured runs,
with its threshold stated once here: the report, the tests and the README all use these. Each
verdict says what it measured and against what; it is "yes" only when the measurement shows the
claim, "no" when it does not, and "not shown" when two measurements that should agree (the two
horizons of a boundedness claim) do not. Every claim also has an ablation, a different run
without the ingredient the claim is about, on which the same function must say "no"; a claim
that already says "no" has a control instead, a run on which the same function must say "yes"
(:class:`Checked` holds both; neurocore.reproduce_runs names the runs, the tests check each
flip).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, replace
from typing import Dict, NamedTuple, Sequence, Tuple

import numpy as np

from neurocore.results import SimResult

#: the hybrid controller's RMS tracking error must be this many times below PD's
HYBRID_OVER_PD = 100.0
#: learning must cut the RMS tracking error at least this many times against frozen W
LEARNING_GAIN = 2.0
#: "no training phase": the loop that learns from the untrained W(0) = ones must reach the
#: accuracy below (TRAINING_TOLERANCE × PD's RMS error, to stay) at most TRAINING_DELAY seconds
#: after the same loop started from the weights that run learned. Both runs share the start-up
#: transient of q'(0) = (3.14, 0.6) rad/s, so the difference is the time spent learning. 2 % of
#: PD's error is reached by the sign law with W frozen too (3.75 s): the accuracy alone says
#: nothing about learning, the delay against trained weights does.
TRAINING_TOLERANCE = 0.02
#: the longest delay that still counts as "no training phase" [s], a sixth of the reference's
#: 2π s period
TRAINING_DELAY = 1.0
#: the sign law's torque variation must be this many times the boundary layer's
CHATTER_RATIO = 100.0
#: ... while the boundary layer's RMS tracking error stays within this factor of the sign law's
CLOSE_TRACKING = 5.0
#: a signal counts as bounded on a run when its maximum over each period of the reference,
#: fitted by least squares against log10 t over the run's second half, rises by less than this
#: fraction of its mean level per decade (tenfold time). Logarithmic growth, a + b ln t, rises
#: by the same amount every decade; a bounded signal by ever less. At 5 % a decade a signal
#: takes 20 decades to double. Both boundedness claims (‖W‖_F and ‖Δ‖) use this.
GROWTH_PER_DECADE = 0.05
#: the identification error must also stay in range: the maximum of ‖Δ‖ over each period, on
#: average over the fitted half, at most this many times that of ‖q̄‖, the state the network
#: identifies. Since ‖Δ‖ = ‖x̂ - q̄‖ <= ‖x̂‖ + ‖q̄‖, a ratio above 2 means that in some period x̂
#: went further from the origin than q̄ ever did there: a bounded error that large identifies
#: nothing (x̂ = 0 would give a ratio of 1). A trend alone cannot see a network that does not
#: learn: with W frozen, ‖Δ‖ is flat too, at 8-13 times ‖q̄‖.
IDENTIFICATION_RANGE = 2.0
#: the period of the paper's reference q* = (sin t, cos t) [s]: the windows of the trend
PERIOD = 2 * math.pi
#: the fewest whole periods the second half of a run must hold for a trend
MIN_PERIODS = 8


def distinct(value: float, threshold: float, digits: int = 3) -> str:
    """value with at least ``digits`` significant digits and as many more as it takes to tell
    it from ``threshold`` on the right side (never "1.01 <= 1.01" for 1.0096 against 1.01)."""
    if not math.isfinite(value):
        return "inf" if value > 0 else ("-inf" if value < 0 else "n/a")
    text = f"{value:.{digits}g}"
    if not math.isfinite(threshold) or value == threshold:
        return text
    for d in range(digits, 18):
        text = f"{value:.{d}g}"
        shown = float(text)
        if shown != threshold and (shown > threshold) == (value > threshold):
            return text
    return text


@dataclass(frozen=True)
class Verdict:
    claim: str  # the paper's claim, in words
    measured: str  # what was measured, how, and against what
    value: float  # the number the verdict rests on
    needs: str  # the condition the number must meet
    holds: bool
    note: str = ""  # what else the measurement says
    threshold: float = math.nan  # the number `needs` compares `value` with
    decided: bool = True  # False: the measurements disagree, so the claim is "not shown"
    #: a second number the verdict rests on, NaN where there is none: the identification
    #: error's level against ‖q̄‖'s (the largest over the runs), with its bound
    level: float = math.nan
    level_threshold: float = math.nan

    @property
    def outcome(self) -> str:
        """"yes", "no" or "not shown"."""
        return "yes" if self.holds else ("no" if self.decided else "not shown")

    @property
    def value_text(self) -> str:
        """The value with the digits that tell it from the threshold."""
        return distinct(self.value, self.threshold)

    @property
    def text(self) -> str:
        """value_text, and the level with the digits that tell it from its bound where the
        verdict has one: "0.000288, level 7.92"."""
        if math.isnan(self.level):
            return self.value_text
        return f"{self.value_text}, level {distinct(self.level, self.level_threshold)}"

    def as_dict(self) -> Dict[str, object]:
        d = asdict(self)
        for key in ("value", "threshold", "level", "level_threshold"):
            d[key] = None if not math.isfinite(getattr(self, key)) else getattr(self, key)
        d["outcome"] = self.outcome
        d["value_text"] = self.value_text
        d["text"] = self.text
        return d


class Checked(NamedTuple):
    """A claim's verdict with the same claim measured on another run: its ablation (a run
    without the ingredient the claim is about), where it must come out "no", or, for a claim
    that already comes out "no", its control (a run where the claim holds by construction),
    where it must come out "yes". Either way the verdict is shown to answer the measurement,
    not to say the same thing on every run."""

    verdict: Verdict
    ablation: Verdict
    run: str  # what the ablation (or control) is, in words
    expected: str = "no"  # the outcome the ablation must have: "no", or "yes" for a control

    @property
    def flips(self) -> bool:
        """The ablation came out as it must, and differently from the verdict."""
        return self.ablation.outcome == self.expected != self.verdict.outcome


def _rms(r: SimResult) -> float:
    return float(r.metrics()["rms_tracking_error"])


def _at_least(claim: str, measured: str, value: float, threshold: float, note: str = ""):
    return Verdict(claim, measured, value, f">= {threshold:g}", value >= threshold, note,
                   threshold)


def _at_most(claim: str, measured: str, value: float, threshold: float, note: str = ""):
    return Verdict(claim, measured, value, f"<= {threshold:g}", value <= threshold, note,
                   threshold)


def hybrid_beats_pd(pd: SimResult, hybrid: SimResult) -> Verdict:
    return _at_least("the hybrid controller tracks far better than PD",
                     "PD RMS tracking error / hybrid RMS tracking error (norm, t >= settle time)",
                     _rms(pd) / _rms(hybrid), HYBRID_OVER_PD)


def learning_improves_tracking(learning: SimResult, frozen: SimResult) -> Verdict:
    return _at_least("the neural network (on-line learning) improves tracking",
                     "RMS tracking error with W frozen at W(0) / with learning",
                     _rms(frozen) / _rms(learning), LEARNING_GAIN)


def time_within(r: SimResult, tolerance: float) -> float:
    """The first time from which ‖q - q*‖ stays below tolerance to the end; inf if never."""
    above = np.nonzero(np.linalg.norm(r.tracking_error, axis=1) >= tolerance)[0]
    if not len(above):
        return float(r.t[0])
    return float(r.t[above[-1] + 1]) if above[-1] + 1 < len(r.t) else math.inf


def no_training_phase(untrained: SimResult, trained: SimResult, pd: SimResult) -> Verdict:
    """untrained: the loop learning from W(0) = ones; trained: the same loop started from the
    weights W the untrained run ended with; pd: the PD run that sets the accuracy."""
    tolerance = TRAINING_TOLERANCE * _rms(pd)
    t_untrained, t_trained = time_within(untrained, tolerance), time_within(trained, tolerance)
    delay = t_untrained - t_trained if math.isfinite(t_untrained) else math.inf
    trained_at = "never" if math.isinf(t_trained) else f"{t_trained:.4g} s"
    untrained_at = "never" if math.isinf(t_untrained) else f"{t_untrained:.4g} s"
    return _at_most("no training phase is needed",
                    f"delay [s] with which ‖q - q*‖ comes to stay below {TRAINING_TOLERANCE:g} × "
                    f"PD's RMS error ({tolerance:.3g} rad) learning from W(0) = ones, against "
                    "the same loop started from the weights it learned",
                    delay, TRAINING_DELAY,
                    f"from W(0) = ones: {untrained_at}; from the learned W: {trained_at}")


def boundary_layer_removes_chattering(layer: SimResult, sign: SimResult) -> Verdict:
    f_layer = max(layer.metrics()["switching_frequency"])
    f_sign = max(sign.metrics()["switching_frequency"])
    return _at_least("the boundary layer removes the chattering of the sign law",
                     "torque variation over every tick, sign law / boundary layer",
                     sign.torque_variation / layer.torque_variation, CHATTER_RATIO,
                     f"switching frequency (sign changes of τ per second, the faster joint): "
                     f"sign law {f_sign:.3g} Hz, boundary layer {f_layer:.3g} Hz")


def layer_tracks_like_sign(layer: SimResult, sign: SimResult) -> Verdict:
    return _at_most("... while tracking stays close to the sign law's",
                    "RMS tracking error, boundary layer / sign law", _rms(layer) / _rms(sign),
                    CLOSE_TRACKING)


def period_maxima(t: np.ndarray, x: np.ndarray,
                  period: float = PERIOD) -> Tuple[np.ndarray, np.ndarray]:
    """The midpoints and the maxima of x over each whole period [k P, (k+1) P) of the run.
    t (N,), x (N,)."""
    index = np.floor((t - t[0]) / period).astype(int)  # t increases: so does index
    whole = index < np.floor((t[-1] - t[0]) / period + 1e-9)  # the last, partial one is dropped
    periods, starts = np.unique(index[whole], return_index=True)
    return t[0] + (periods + 0.5) * period, np.maximum.reduceat(x[whole], starts)


def growth(t: np.ndarray, x: np.ndarray, period: float = PERIOD) -> Dict[str, float]:
    """The trend of x's per-period maximum over the run's second half: "per_decade", the
    least-squares slope against log10 t divided by the mean maximum there (a fraction of the
    level per tenfold time), "slope" [unit of x per decade], "level" (that mean), "from"/"to"
    [s] of the periods fitted, "periods", their number, and "horizon", the run's last time [s].
    t (N,), x (N,)."""
    mid, maxima = period_maxima(t, x, period)
    half = mid - period / 2 >= t[0] + (t[-1] - t[0]) / 2
    if np.count_nonzero(half) < MIN_PERIODS:
        raise ValueError(f"the run must last at least {2 * MIN_PERIODS} periods of "
                         f"{period:.4g} s for a trend, got {t[-1] - t[0]:g} s")
    slope = float(np.polyfit(np.log10(mid[half]), maxima[half], 1)[0])
    level = float(maxima[half].mean())
    return {"per_decade": slope / level, "slope": slope, "level": level, "horizon": float(t[-1]),
            "from": float(mid[half][0] - period / 2), "to": float(mid[half][-1] + period / 2),
            "periods": int(np.count_nonzero(half))}


#: the flags of a loop that stopped running its law: a signal the fault protocol holds shows
#: nothing about the law's bound
FAULTS = ("measurement_fault", "identifier_fault", "plant_fault", "fault_timeout")


def faults(r: SimResult) -> str:
    """"" for a run whose loop ran its law on every tick, else what stopped it."""
    found = [f"{name} on {r.flag_ticks[name]} ticks" for name in FAULTS
             if r.flag_ticks.get(name, 0)]
    return ", ".join((["diverged"] if r.diverged else []) + found)


def _bounded(claim: str, what: str, runs: Sequence[Tuple[np.ndarray, np.ndarray]],
             unit: str, faulted: Sequence[str] = (),
             scales: Sequence[np.ndarray] = (), scale_name: str = "") -> Verdict:
    """runs: (t, x) on two (or more) horizons, shortest first; faulted: faults() of each run;
    scales: for a level check, the signal of each run (same t) whose per-period maximum x's
    must stay within IDENTIFICATION_RANGE times, named scale_name. A horizon passes when x's
    growth per decade stays within GROWTH_PER_DECADE (and its level in range): "yes" when every
    horizon passes, "no" when none does or a run faulted, and "not shown" when they disagree.
    The value is the largest growth of them, the level the largest ratio."""
    if scales and len(scales) != len(runs):  # zip would drop a horizon's level check
        raise ValueError(f"bounded: {len(scales)} scales for {len(runs)} runs")
    found = [growth(t, x) for t, x in runs]
    rising = [g["per_decade"] > GROWTH_PER_DECADE for g in found]
    ratios = [g["level"] / growth(t, s)["level"] for g, (t, _), s in zip(found, runs, scales)]
    wide = [r > IDENTIFICATION_RANGE for r in ratios] or [False] * len(found)
    failed = [a or b for a, b in zip(rising, wide)]
    horizons = " and ".join(f"{g['horizon']:.0f} s" for g in found)
    value = max(g["per_decade"] for g in found)
    stopped = "; ".join(f"{g['horizon']:.0f} s: {f}" for g, f in zip(found, faulted) if f)
    if stopped:
        lead = f"the loop left its law (fault protocol: {stopped}). "
    elif not any(failed):
        lead = ""
    elif all(failed):
        lead = ("still rising at every horizon. " if all(rising) else "") + (
            f"out of range at every horizon: x̂ went further than {scale_name} did. "
            if all(wide) else "")
        lead = lead or "no horizon passes. "
    else:
        lead = "not shown: the horizons disagree. "
    per_run = "; ".join(
        f"{g['horizon']:.0f} s: {distinct(g['per_decade'], GROWTH_PER_DECADE)} a decade "
        f"(max {what} per period {g['level']:.4g}{unit} on average over {g['from']:.0f}-"
        f"{g['to']:.0f} s" + (f", {distinct(r, IDENTIFICATION_RANGE)} × {scale_name}'s"
                              if r is not None else "") + ")"
        for g, r in zip(found, ratios or [None] * len(found)))
    measured = (f"growth per decade of time of the max {what} per reference period (2π s), "
                f"fitted on ln t over the second half of {horizons} runs, as a fraction of its "
                "level: the larger")
    needs = f"<= {GROWTH_PER_DECADE:g} on both"
    if ratios:
        measured += (f"; level: that mean max as a multiple of {scale_name}'s, the larger")
        needs += f", level <= {IDENTIFICATION_RANGE:g}"
    return Verdict(claim, measured, value, needs, not any(failed) and not stopped,
                   lead + per_run, GROWTH_PER_DECADE,
                   decided=bool(stopped) or all(failed) or not any(failed),
                   level=max(ratios) if ratios else math.nan,
                   level_threshold=IDENTIFICATION_RANGE if ratios else math.nan)


def weight_norm(W: np.ndarray) -> np.ndarray:
    """‖W‖_F per logged sample. W (N, n, n)."""
    return np.linalg.norm(W.reshape(len(W), -1), axis=1)


def weight_norms_at(t: np.ndarray, W: np.ndarray, times: Sequence[float]) -> Dict[float, float]:
    """‖W‖_F at the logged sample nearest each time. W (N, n, n)."""
    w = weight_norm(W)
    return {float(x): float(w[np.argmin(np.abs(t - x))]) for x in times}


def weights_bounded(runs: Sequence[SimResult], label: str) -> Verdict:
    """Theorem 1's bounded weights: ‖W‖_F must stop rising, on each of the runs (the loop on
    two horizons, from two starts, shortest first)."""
    v = _bounded(f"the weights stay bounded ({label})", "‖W‖_F",
                 [(r.t, weight_norm(r.W)) for r in runs], "", [faults(r) for r in runs])
    r = runs[-1]
    marks = weight_norms_at(r.t, r.W, [r.t[-1] * f for f in (0.02, 0.1, 0.2, 0.5, 1.0)])
    note = v.note + "; ‖W‖_F at " + ", ".join(f"{x:.0f} s: {y:.3g}" for x, y in marks.items())
    return replace(v, note=note)


def identification_error_bounded(runs: Sequence[SimResult], label: str) -> Verdict:
    """Theorem 1's bounded identification error: ‖Δ‖ must stop rising, and stay in the range
    of ‖q̄‖ (IDENTIFICATION_RANGE), on each of the runs (the loop on two horizons, from two
    starts, shortest first)."""
    return _bounded(f"the identification error stays bounded ({label})", "‖Δ‖",
                    [(r.t, np.linalg.norm(r.identification_error, axis=1)) for r in runs],
                    " rad/s", [faults(r) for r in runs],
                    [np.linalg.norm(r.qbar, axis=1) for r in runs], "‖q̄‖")
