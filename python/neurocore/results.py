"""Simulation results as NumPy arrays, their metrics and their plots."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Dict, Optional

import numpy as np

from neurocore import _core
from neurocore.scenario import Scenario
from neurocore.status import STATUS_FLAGS  # noqa: F401  (the flag names, in bit order)


@dataclass
class SimResult:
    """One run, time-major: ``t`` (N,), ``q, qd, q_ref, qd_ref, tau, u1, u2, xhat, qbar``
    (N, 2), ``W`` (N, 2, 2), ``s`` (N,) dead-zone flag, ``status`` (N,) Status bits
    (``status & Status.torque_limited``; :func:`neurocore.status_names` and
    :func:`neurocore.status_counts` decode them).

    Row i is the true state at ``t[i]`` and what the controller applied over
    [t[i], t[i] + dt]; ``qbar`` is what the controller measured. ``xhat``/``W`` are NaN when
    no identifier ran.
    """

    scenario: Scenario
    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    q_ref: np.ndarray
    qd_ref: np.ndarray
    tau: np.ndarray
    u1: np.ndarray
    u2: np.ndarray
    xhat: np.ndarray
    qbar: np.ndarray
    W: np.ndarray
    s: np.ndarray
    status: np.ndarray
    #: ticks (not samples) that carried each Status flag
    flag_ticks: Dict[str, int] = field(default_factory=dict)
    ticks: int = 0
    diverged: bool = False
    #: Σ over every tick and joint of |τ_k - τ_(k-1)| [N m], the chattering measure
    torque_variation: float = 0.0
    wall_seconds: float = 0.0

    @classmethod
    def from_log(cls, scenario: Scenario, log: _core.SimLog) -> "SimResult":
        # the arrays are read-only views of the C++ buffers; the SimLog lives as their base
        names = ("t", "q", "qd", "q_ref", "qd_ref", "tau", "u1", "u2", "xhat", "qbar", "W", "s",
                 "status")
        return cls(
            scenario=scenario,
            **{n: getattr(log, n) for n in names},
            flag_ticks=dict(log.flag_ticks),
            ticks=log.ticks,
            diverged=log.diverged,
            torque_variation=log.torque_variation,
            wall_seconds=log.wall_seconds,
        )

    @property
    def tracking_error(self) -> np.ndarray:
        """e = q - q*, (N, 2) [rad]."""
        return self.q - self.q_ref

    @property
    def identification_error(self) -> np.ndarray:
        """Δ = x̂ - q̄, (N, 2)."""
        return self.xhat - self.qbar

    def metrics(self, settle_time: Optional[float] = None) -> Dict[str, object]:
        """Scalar summaries. Tracking and identification errors are taken over t >= settle_time
        (default: the scenario's); peaks and variation over the whole run. Norms are Euclidean
        over the two joints; unavailable values are None."""
        settle = self.scenario.settle_time if settle_time is None else settle_time
        after = self.t >= settle

        def rms(x: np.ndarray) -> Optional[float]:
            x = x[after]
            return float(np.sqrt(np.mean(np.sum(x**2, axis=1)))) if len(x) else None

        def peak(x: np.ndarray) -> Optional[float]:
            return float(np.max(np.abs(x))) if len(x) else None

        e = self.tracking_error
        has_identifier = bool(np.all(np.isfinite(self.xhat))) and len(self.t) > 0
        delta = self.identification_error
        w_norm = np.linalg.norm(self.W.reshape(len(self.t), 4), axis=1)
        return {
            "rms_tracking_error": rms(e),
            "max_tracking_error": peak(e[after]),
            "rms_tracking_error_per_joint": (
                [float(v) for v in np.sqrt(np.mean(e[after] ** 2, axis=0))] if after.any() else None
            ),
            "rms_identification_error": rms(delta) if has_identifier else None,
            "max_identification_error": (
                float(np.max(np.linalg.norm(delta, axis=1))) if has_identifier else None
            ),
            "peak_torque": peak(self.tau),
            "torque_variation": float(self.torque_variation),
            "max_weight_norm": float(np.max(w_norm)) if has_identifier else None,
            "final_weight_norm": float(w_norm[-1]) if has_identifier else None,
            "diverged": bool(self.diverged),
            "ticks": int(self.ticks),
            "fault_ticks": {k: int(v) for k, v in self.flag_ticks.items()},
            "settle_time": float(settle),
        }

    def plot(self, kind: str = "overview", fig=None, ax=None):
        """A matplotlib Figure: ``"overview"`` (tracking, torque, weights, identification),
        ``"tracking"``, ``"tracking_error"``, ``"torque"``, ``"weights"`` or
        ``"identification"``; drawn into ``fig``, or for the single-panel kinds into ``ax``,
        when given, else into a new pyplot figure (see :func:`neurocore.plotting.plot_result`).
        """
        from neurocore import plotting

        return plotting.plot_result(self, kind, fig=fig, ax=ax)


def simulate(scenario: Scenario) -> SimResult:
    """Run a scenario: the whole loop runs in C++ with the GIL released."""
    if not isinstance(scenario, Scenario):
        raise TypeError(f"simulate() takes a Scenario, got {type(scenario).__name__}")
    config, arm, controller, reference, observer = scenario.build()
    log = _core.simulate(config, arm, controller, reference, observer)
    return SimResult.from_log(scenario, log)
