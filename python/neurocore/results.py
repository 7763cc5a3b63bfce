"""Simulation results as NumPy arrays, their metrics and their plots."""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field
from typing import Dict, Optional, Tuple

import numpy as np

from neurocore import _core, data
from neurocore.data import UnbuiltScenario  # noqa: F401  (its documented home)
from neurocore.metrics import Metrics
from neurocore.scenario import Scenario
from neurocore.status import STATUS_FLAGS  # noqa: F401  (the flag names, in bit order)


@dataclass(repr=False)
class SimResult:
    """One run, time-major: ``t`` (N,), ``q, qd, q_ref, qd_ref, tau, u1, u2, xhat, qbar``
    (N, n), ``W`` (N, n, n), ``s`` (N,) dead-zone flag, ``status`` (N,) Status bits
    (``status & Status.torque_limited``; :func:`neurocore.status_names` and
    :func:`neurocore.status_counts` decode them), for the n joints of the arm (2 for the
    paper's).

    Row i is the true state at ``t[i]`` and what the controller applied over
    [t[i], t[i] + dt]; ``qbar`` is what the controller measured. ``xhat``/``W`` are NaN when
    no identifier ran.
    """

    #: the Scenario of the run. A result read by :func:`neurocore.load_result` whose arm is a
    #: robot (a RobotArm or MujocoArm: its file names a robot or a model file) builds it on
    #: first access, not on loading: reading a result file never opens the files it names
    #: (see :class:`UnbuiltScenario`)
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
    #: Σ over every tick and joint of abs(τ_k - τ_(k-1)) [N m], the chattering measure
    torque_variation: float = 0.0
    #: per joint, sign changes of τ_i between consecutive ticks (zeros skipped), every tick
    sign_changes: Tuple[int, ...] = (0, 0)
    wall_seconds: float = 0.0
    #: what the plant warned of during the run (MuJoCo's instability warnings), also raised
    #: as a RuntimeWarning by :func:`simulate`
    plant_warnings: Tuple[str, ...] = ()

    @property
    def scenario_name(self) -> str:
        """The scenario's name, without building an unbuilt scenario."""
        return self._scenario_info().name

    @property
    def scenario_toml(self) -> str:
        """The scenario as TOML text, without building an unbuilt scenario."""
        held = self.__dict__["_scenario"]
        return held.text if isinstance(held, UnbuiltScenario) else held.to_toml()

    @property
    def scenario_built(self) -> bool:
        """False while the scenario of a loaded robot result is still unbuilt (its model file
        not yet opened); True once :attr:`scenario` was read, and for every other result."""
        return not isinstance(self.__dict__["_scenario"], UnbuiltScenario)

    def _scenario_info(self):
        """What metrics, repr and plots read of the scenario (name, controller_type,
        settle_time, sim), from the scenario or, unbuilt, from its file's tables."""
        held = self.__dict__["_scenario"]
        if isinstance(held, UnbuiltScenario):
            return held
        return _ScenarioInfo(held.name, type(held.controller).__name__, held.settle_time,
                             held.sim)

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
            sign_changes=tuple(log.sign_changes),
            wall_seconds=log.wall_seconds,
        )

    @property
    def n_joints(self) -> int:
        """n, the joint count of the run."""
        return int(self.q.shape[1])

    @property
    def tracking_error(self) -> np.ndarray:
        """e = q - q*, (N, n) [rad]."""
        return self.q - self.q_ref

    @property
    def identification_error(self) -> np.ndarray:
        """Δ = x̂ - q̄, (N, n)."""
        return self.xhat - self.qbar

    def metrics(self, settle_time: Optional[float] = None) -> Metrics:
        """Scalar summaries, defined in docs/theory.md section 8. With e = q - q* and
        Δ = x̂ - q̄ over the N logged samples with t >= settle_time (default: the scenario's):

        - ``rms_tracking_error`` = sqrt(mean_k ‖e_k‖²) (Euclidean norm over the joints) and
          ``rms_tracking_error_per_joint`` [j] = sqrt(mean_k e_kj²); the norm equals
          sqrt(Σ_j rms_j²), i.e. √n times (for the paper's two joints √2 times) the
          pooled per-joint RMS most papers quote [rad];
        - ``max_tracking_error`` = max_k ‖e_k‖ and ``max_tracking_error_per_joint`` [j] =
          max_k abs(e_kj) [rad];
        - the same four for Δ (``*_identification_error*``) [rad/s], None without an identifier;
        - ``max_weight_norm`` and ``final_weight_norm``: ‖W‖_F (Frobenius), and
          ``max_weight_element`` = max abs(W_ij), over every logged sample [rad/s²] (σ is
          dimensionless);
        - ``peak_torque`` = max abs(τ_i) over the logged samples [N m];
        - ``torque_variation`` = Σ over every tick and joint of abs(τ_k - τ_(k-1)) [N m];
        - ``switching_frequency`` [i]: sign changes of τ_i between ticks, every tick, per second
          of the run [Hz].

        Raises ValueError when no sample lies at or after settle_time (saying so when the run
        diverged and stopped before it): the error metrics would be empty, and a silent None or
        NaN would pass unnoticed through sweeps and reports."""
        info = self._scenario_info()
        settle = info.settle_time if settle_time is None else settle_time
        after = self.t >= settle
        if not after.any():
            end = float(self.t[-1]) if len(self.t) else 0.0
            if self.diverged:  # the run stopped early: settle_time is not what went wrong
                raise ValueError(
                    f"the run diverged and stopped after {self.ticks} tick(s), at t = {end:g} s, "
                    f"before settle_time = {settle:g} s: there is nothing to measure (see "
                    f"fault_ticks {dict(self.flag_ticks)})"
                )
            raise ValueError(
                f"settle_time = {settle:g} s leaves no sample to measure (the run's last sample "
                f"is at {end:g} s): lower settle_time or lengthen the run"
            )

        def summary(x: np.ndarray, name: str) -> Dict[str, object]:
            x = x[after]
            norm = np.linalg.norm(x, axis=1)
            return {
                f"rms_{name}": float(np.sqrt(np.mean(norm**2))),
                f"rms_{name}_per_joint": [float(v) for v in np.sqrt(np.mean(x**2, axis=0))],
                f"max_{name}": float(np.max(norm)),
                f"max_{name}_per_joint": [float(v) for v in np.max(np.abs(x), axis=0)],
            }

        has_identifier = bool(np.all(np.isfinite(self.xhat))) and len(self.t) > 0
        out: Dict[str, object] = summary(self.tracking_error, "tracking_error")
        if has_identifier:
            out.update(summary(self.identification_error, "identification_error"))
        else:
            out.update({f"{k}_identification_error{j}": None
                        for k in ("rms", "max") for j in ("", "_per_joint")})
        w_norm = np.linalg.norm(self.W.reshape(len(self.t), -1), axis=1)
        duration = self.ticks * info.sim.dt
        out.update({
            "peak_torque": float(np.max(np.abs(self.tau))),
            "torque_variation": float(self.torque_variation),
            "switching_frequency": [c / duration for c in self.sign_changes],
            "max_weight_norm": float(np.max(w_norm)) if has_identifier else None,
            "max_weight_element": float(np.max(np.abs(self.W))) if has_identifier else None,
            "final_weight_norm": float(w_norm[-1]) if has_identifier else None,
            "diverged": bool(self.diverged),
            "ticks": int(self.ticks),
            "fault_ticks": {k: int(v) for k, v in self.flag_ticks.items()},
            "settle_time": float(settle),
        })
        return out  # type: ignore[return-value]  # its keys: tests/python/test_metrics_type.py

    def __repr__(self) -> str:
        # the arrays hold thousands of samples: a summary, not their contents
        n = len(self.t)
        span = float(self.t[-1] - self.t[0]) if n else 0.0
        try:
            rms = f"{self.metrics()['rms_tracking_error']:.3g} rad"
        except ValueError:  # no sample after settle_time
            rms = "n/a"
        info = self._scenario_info()
        return (f"SimResult({info.name!r}, {info.controller_type}, "
                f"{n} samples over {span:g} s, {self.ticks} ticks, diverged={self.diverged}, "
                f"rms_tracking_error={rms})")

    def to_pandas(self):
        """A time-indexed pandas DataFrame, columns ``q_1 ... q_n, qd_1, ..., tau_n, W_1_1 ...
        W_n_n, s, status`` (see :func:`neurocore.data.to_pandas`)."""
        return data.to_pandas(self)

    def to_xarray(self):
        """An xarray Dataset over time, joint and row/col (see :func:`neurocore.data.to_xarray`);
        ImportError naming xarray when it is not installed."""
        return data.to_xarray(self)

    def save(self, path):
        """Write the arrays, the scalars of the metrics and the scenario to a pickle-free
        ``.npz`` file; :func:`neurocore.load_result` reads it back. Returns the path."""
        return data.save(self, path)

    def plot(self, kind: str = "overview", fig=None, ax=None):
        """A matplotlib Figure: ``"overview"`` (per joint q against q* and e = q - q*; torque,
        weights, identification), ``"tracking"``, ``"tracking_error"``, ``"torque"``,
        ``"weights"`` or ``"identification"``; drawn into ``fig``, or for the single-panel kinds
        into ``ax``, when given, else into a new pyplot figure (see
        :func:`neurocore.plotting.plot_result`). Every axis is labelled with its unit.
        """
        from neurocore import plotting

        return plotting.plot_result(self, kind, fig=fig, ax=ax)


@dataclass(frozen=True)
class _ScenarioInfo:
    name: str
    controller_type: str
    settle_time: float
    sim: _core.SimConfig


def _get_scenario(self: SimResult) -> Scenario:
    held = self.__dict__["_scenario"]
    if isinstance(held, UnbuiltScenario):  # asked for: build it now, once
        held = held.build()
        self.__dict__["_scenario"] = held
    return held


def _set_scenario(self: SimResult, value) -> None:
    self.__dict__["_scenario"] = value


# after @dataclass: its __init__ assigns self.scenario, which goes through the setter
SimResult.scenario = property(  # type: ignore[assignment]
    _get_scenario, _set_scenario,
    doc="The Scenario of the run; a loaded robot result builds it on first access.")


def simulate(scenario: Scenario) -> SimResult:
    """Run a scenario and return its result.

    The whole loop runs in C++ with the GIL released (other Python threads run meanwhile;
    Ctrl-C stops it within a few ticks): the controller, the plant and the reference are
    built fresh from the scenario (:meth:`Scenario.build`), so a scenario can be run many
    times and from several threads at once.

    :param scenario: a :class:`neurocore.Scenario`, e.g. ``Scenario.paper("hybrid")`` (the
        paper's run), ``Scenario.paper("pd", arm=robot)`` for a RobotArm or MujocoArm, or
        ``Scenario.from_toml(path)``.
    :returns: a :class:`neurocore.SimResult`: the logged arrays (``t``, ``q``, ``tau``, ``W``,
        ..., one row every ``scenario.sim.log_every`` ticks), ``diverged``, the ticks per
        Status flag, and :meth:`SimResult.metrics` over ``t >= scenario.settle_time``. A run
        that diverges stops there and says so (``result.diverged``); it does not raise.
        MuJoCo's warnings during the run are raised as a RuntimeWarning and kept in
        ``result.plant_warnings``.
    :raises TypeError: the argument is not a Scenario.
    :raises ValueError: the scenario cannot be run as it stands (e.g. a ``sim.dt`` its plant
        cannot step).

    Example::

        import neurocore as nc

        result = nc.simulate(nc.Scenario.paper("hybrid", duration=10.0))
        print(result.metrics()["rms_tracking_error"])  # about 5e-3 rad, over t >= 5 s
    """
    if not isinstance(scenario, Scenario):
        raise TypeError(f"simulate() takes a Scenario, got {type(scenario).__name__}")
    config, arm, controller, reference, observer = scenario.build()
    warned = getattr(arm, "warning_count", 0)  # a MujocoArm counts MuJoCo's warnings
    log = _core.simulate(config, arm, controller, reference, observer)
    result = SimResult.from_log(scenario, log)
    if getattr(arm, "warning_count", 0) > warned:
        count = arm.warning_count - warned
        result.plant_warnings = (f"MuJoCo warned {count} time(s) in this run; the last: "
                                 f"{arm.last_warning}",)
        warnings.warn(result.plant_warnings[0], RuntimeWarning, stacklevel=2)
    return result


def load_result(path) -> SimResult:
    """The SimResult that :meth:`SimResult.save` wrote: equal arrays, an equal scenario, equal
    ``metrics()``. Refuses (ValueError, naming the member) a file that is no such archive: not
    a zip, truncated, a member missing, an array whose shape, dtype or size does not fit the
    header, the member's real size and the scenario (checked from each member's header before
    its data is read, so a member claiming gigabytes is refused before anything is
    allocated), a value out of range (``ticks`` < 0, a non-finite time or torque). Never
    unpickles, and never opens a file the result names: a robot's scenario (its arm a URDF or
    MJCF file, or a named robot) stays unbuilt until ``result.scenario`` is read
    (:class:`neurocore.results.UnbuiltScenario`); its metrics, repr and plots do not need it."""
    return SimResult(**data.read_result(path))
