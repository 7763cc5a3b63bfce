"""The benchmark's runs: one scenario per (arm, controller, condition, gains), the numbers
of each run, and :func:`run_benchmark`, which tunes then runs everything."""

from __future__ import annotations

import time
from typing import Dict, Optional, Sequence

import numpy as np

from neurocore import _core
from neurocore.scenario import Scenario
from neurocore.studies import robots as robots_study
from neurocore.studies.benchmark.machine import _load, machine
from neurocore.studies.benchmark.setups import (
    ARM_NAMES,
    CONDITIONS,
    DISTURBANCE_FREQUENCY,
    DISTURBANCE_SINE,
    DISTURBANCE_STEP,
    DURATION,
    LABELS,
    MODEL_BASED,
    NOISE_STD_Q,
    NOISE_STD_QD,
    QUICK,
    ROBOT_ARMS,
    SEED,
    SETTLE,
    TUNE_DURATION,
    TUNE_SETTLE,
    TUNING_CONDITION,
    ArmSetup,
    arm_setup,
    controller_config,
    model_errors,
)
from neurocore.studies.benchmark.tuning import TUNING_LABEL, _score, grid, tune
from neurocore.studies.common import StudyData
from neurocore.sweeps import sweep

#: the name of the second sweep's progress bar
RUNS_LABEL = "benchmark 2/2: controllers x conditions (gains frozen)"


def scenario(setup: ArmSetup, controller: str, condition: str, gains: Dict[str, float], *,
             duration: float, settle_time: float, log_every: int = 10,
             seed: int = SEED) -> Scenario:
    """One run of the benchmark: ``controller`` with ``gains`` on the truth of ``condition``,
    the arm's reference from on it, the condition's noise and disturbance."""
    n, d = setup.n_joints, setup.design
    q0, qd0, _ = d.reference([0.0])
    sim = _core.SimConfig(n, dt=d.dt, duration=duration, log_every=log_every, q0=q0[0],
                          qd0=qd0[0], seed=seed)
    if condition == "noise":
        sim.noise_std_q = np.full(n, NOISE_STD_Q)
        sim.noise_std_qd = np.full(n, NOISE_STD_QD)
    if condition == "disturbance":
        sim.disturbance = _core.Disturbance(
            n, sine_amplitude=DISTURBANCE_SINE * d.torque_limit,
            sine_frequency=np.full(n, DISTURBANCE_FREQUENCY),
            step=DISTURBANCE_STEP * d.torque_limit, step_time=duration / 2)
    extra = {"model_errors": model_errors(condition)} if controller in MODEL_BASED else {}
    return Scenario(name=f"{setup.name}/{condition}/{controller}",
                    controller=controller_config(setup, controller, gains),
                    arm=setup.truths[condition], reference=setup.reference, sim=sim,
                    settle_time=settle_time, **extra)


def measure(result) -> Dict[str, object]:
    """The benchmark's numbers of one run beside SimResult.metrics(): peak abs(τ_i) over the
    run, per joint and over the torque limit, and the torque's total variation per second."""
    limit = np.asarray(result.scenario.controller.safety.torque_limit, dtype=float)
    peak = np.max(np.abs(result.tau), axis=0)
    seconds = result.ticks * result.scenario.sim.dt
    return {"peak_torque_per_joint": [float(v) for v in peak],
            "peak_torque_over_limit": float(np.max(peak / limit)),
            "torque_variation_rate": float(result.torque_variation / seconds)}



def _row(arm: str, controller: str, condition: str, gains, m: Dict[str, object]) -> Dict:
    if not m:  # the run failed (on_error="keep"): its numbers are NaN
        nan = float("nan")
        return {"arm": arm, "condition": condition, "controller": controller,
                "label": LABELS[controller], "gains": dict(gains), "rms": nan,
                "rms_per_joint": [], "peak_torque": nan, "peak_torque_over_limit": nan,
                "torque_variation_rate": nan, "switching_frequency": nan, "diverged": True}
    return {"arm": arm, "condition": condition, "controller": controller,
            "label": LABELS[controller], "gains": dict(gains),
            "rms": float(m["rms_tracking_error"]),
            "rms_per_joint": [float(v) for v in m["rms_tracking_error_per_joint"]],
            "peak_torque": float(m["peak_torque"]),
            "peak_torque_over_limit": float(m["peak_torque_over_limit"]),
            "torque_variation_rate": float(m["torque_variation_rate"]),
            "switching_frequency": float(max(m["switching_frequency"])),
            "diverged": bool(m["diverged"])}


def unavailable_arms(arms: Sequence[str]) -> Dict[str, str]:
    """The robots of ``arms`` that cannot run here, with why (no Pinocchio or no URDFs)."""
    why = robots_study.unavailable_reason()
    return {} if why is None else {a: why for a in arms if a in ROBOT_ARMS}


def run_benchmark(*, arms: Sequence[str] = ARM_NAMES, controllers: Optional[Sequence[str]] = None,
                  conditions: Sequence[str] = CONDITIONS, duration: Optional[float] = None,
                  settle_time: Optional[float] = None, tune_duration: Optional[float] = None,
                  tune_settle: Optional[float] = None, quick: bool = False, executor=None,
                  progress: Optional[bool] = None) -> StudyData:
    """Tune every controller on every arm (one sweep of the grids on the exact condition), then
    run every controller x condition x arm with the frozen gains (a second sweep).
    ``duration`` and the others override the per-arm defaults (:data:`DURATION`, ...) for
    every arm; ``quick=True`` sets those left out to :data:`QUICK`'s shorter runs (a quick
    run, labelled so in everything it writes, never published). ``rows`` holds the
    benchmark's runs, ``summary["tuning"]`` the tuning runs and
    ``summary["gains"]`` the frozen gains by (arm, controller)."""
    start, cpu = time.perf_counter(), time.process_time()
    if quick:
        duration, settle_time, tune_duration, tune_settle = (
            QUICK[name] if value is None else value for name, value in (
                ("duration", duration), ("settle_time", settle_time),
                ("tune_duration", tune_duration), ("tune_settle", tune_settle)))
    arms = list(arms)
    if not arms or any(a not in ARM_NAMES for a in arms):
        raise ValueError(f"arms must name some of {', '.join(ARM_NAMES)}, got {arms!r}")
    if any(c not in CONDITIONS for c in conditions) or TUNING_CONDITION not in conditions:
        raise ValueError(f"conditions must be some of {', '.join(CONDITIONS)} including "
                         f"{TUNING_CONDITION!r}, got {list(conditions)!r}")
    notes = []
    chosen = list(LABELS) if controllers is None else list(controllers)
    if any(c not in LABELS for c in chosen) or not chosen:
        raise ValueError(f"controllers must name some of {', '.join(LABELS)}, got {chosen!r}")
    skipped = unavailable_arms(arms)
    for arm, reason in skipped.items():
        notes.append(f"{arm}: skipped, {reason}")
    arms = [a for a in arms if a not in skipped]
    if not arms:
        raise robots_study.StudyUnavailable("no arm of the benchmark can run here: "
                                            + "; ".join(notes))

    def pick(table, override, arm):
        return table[arm] if override is None else float(override)

    for name, value in (("duration", duration), ("settle_time", settle_time),
                        ("tune_duration", tune_duration), ("tune_settle", tune_settle)):
        if value is not None and not (np.isfinite(value) and value >= 0):
            raise ValueError(f"{name} must be finite and >= 0, got {value!r}")
    setups = {a: arm_setup(a, duration=pick(DURATION, duration, a)) for a in arms}
    for a in arms:
        if not 0 <= pick(SETTLE, settle_time, a) < pick(DURATION, duration, a):
            raise ValueError(f"settle_time must be in [0, duration) for {a}")
        if not 0 <= pick(TUNE_SETTLE, tune_settle, a) < pick(TUNE_DURATION, tune_duration, a):
            raise ValueError(f"tune_settle must be in [0, tune_duration) for {a}")

    keys, scenarios = [], []
    for a, s in setups.items():
        for c in chosen:
            for g in grid(s, c):
                keys.append((a, c, g))
                scenarios.append(scenario(s, c, TUNING_CONDITION, g,
                                          duration=pick(TUNE_DURATION, tune_duration, a),
                                          settle_time=pick(TUNE_SETTLE, tune_settle, a)))
    runs = sweep(scenarios, executor, progress=progress, measure=measure, on_error="keep",
                 label=TUNING_LABEL)
    tuning = [{"arm": a, "controller": c, "gains": g, "score": _score(it.metrics),
               "rms": it.metrics.get("rms_tracking_error", float("nan")),
               "diverged": bool(it.metrics.get("diverged", True))}
              for (a, c, g), it in zip(keys, runs)]
    gains = tune(tuning)

    keys, scenarios = [], []
    for a, s in setups.items():
        for condition in conditions:
            for c in chosen:
                keys.append((a, c, condition))
                scenarios.append(scenario(s, c, condition, gains[(a, c)],
                                          duration=pick(DURATION, duration, a),
                                          settle_time=pick(SETTLE, settle_time, a)))
    runs = sweep(scenarios, executor, progress=progress, measure=measure, on_error="keep",
                 label=RUNS_LABEL)
    rows = [_row(a, c, condition, gains[(a, c)], it.metrics)
            for (a, c, condition), it in zip(keys, runs)]
    for it in runs.failures:
        notes.append(f"{it.scenario.name} failed: {it.error}")
    seconds, cpu = time.perf_counter() - start, time.process_time() - cpu
    settings = dict(arms=arms, controllers=chosen, conditions=list(conditions),
                    durations={a: pick(DURATION, duration, a) for a in arms},
                    settle_times={a: pick(SETTLE, settle_time, a) for a in arms},
                    tune_durations={a: pick(TUNE_DURATION, tune_duration, a) for a in arms},
                    seconds=seconds, cpu_seconds=cpu, machine=machine(), load=_load(),
                    notes=notes, quick=bool(quick))
    return StudyData(rows, {"tuning": tuning, "gains": gains, "setups": setups}, settings)
