"""The benchmark's runs: one scenario per (arm, controller, condition, gains), the numbers
of each run, and :func:`run_benchmark`, which tunes then runs everything."""

from __future__ import annotations

import time
from typing import Dict, List, Optional, Sequence, Tuple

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
    DRAWS,
    arm_setup,
    controller_config,
    draw_truths,
    model_errors,
)
from neurocore.studies.benchmark.tuning import (
    COARSE,
    GAMMA_EXPONENTS,
    THIRD_GAIN,
    TUNING_LABELS,
    _score,
    best_rows,
    coarse_exponents,
    eligible,
    gains_at,
    next_exponents,
    on_edge,
    tune,
)
from neurocore.studies.common import StudyData
from neurocore.sweeps import sweep

#: the name of the second sweep's progress bar
RUNS_LABEL = "benchmark 4/4: controllers x conditions (gains frozen)"


def scenario(setup: ArmSetup, controller: str, condition: str, gains: Dict[str, float], *,
             duration: float, settle_time: float, log_every: int = 10,
             seed: Optional[int] = None, draw: int = 0) -> Scenario:
    """One run of the benchmark: ``controller`` with ``gains`` on the truth of ``condition``
    on draw ``draw`` of the arm (0: the nominal arm, :func:`draw_truths`), the arm's
    reference from on it, the condition's noise (seed SEED + draw unless ``seed``) and
    disturbance."""
    seed = SEED + draw if seed is None else seed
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
    truth = setup.truths[condition] if draw == 0 else draw_truths(setup.name, draw)[condition]
    return Scenario(name=f"{setup.name}/{condition}/{controller}"
                    + (f"/draw {draw}" if draw else ""),
                    controller=controller_config(setup, controller, gains),
                    arm=truth, reference=setup.reference, sim=sim,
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


def clipped_share(metrics: Dict[str, object]) -> float:
    """The share of a run's ticks on which the safety layer clipped the torque (NaN for a
    failed run)."""
    if not metrics or not metrics.get("ticks"):
        return float("nan")
    return float(metrics["fault_ticks"]["torque_limited"]) / float(metrics["ticks"])


def _row(arm: str, controller: str, condition: str, gains, m: Dict[str, object]) -> Dict:
    if not m:  # the run failed (on_error="keep"): its numbers are NaN
        nan = float("nan")
        return {"arm": arm, "condition": condition, "controller": controller,
                "label": LABELS[controller], "gains": dict(gains), "rms": nan,
                "rms_per_joint": [], "peak_torque": nan, "peak_torque_over_limit": nan,
                "torque_variation_rate": nan, "switching_frequency": nan,
                "clipped_share": nan, "diverged": True}
    return {"arm": arm, "condition": condition, "controller": controller,
            "label": LABELS[controller], "gains": dict(gains),
            "rms": float(m["rms_tracking_error"]),
            "rms_per_joint": [float(v) for v in m["rms_tracking_error_per_joint"]],
            "peak_torque": float(m["peak_torque"]),
            "peak_torque_over_limit": float(m["peak_torque_over_limit"]),
            "torque_variation_rate": float(m["torque_variation_rate"]),
            "switching_frequency": float(max(m["switching_frequency"])),
            "clipped_share": clipped_share(m), "diverged": bool(m["diverged"])}


def _tuning_rows(setups, keys, runs) -> List[Dict[str, object]]:
    rows = []
    for (a, c, e), it in zip(keys, runs):
        m = dict(it.metrics)
        if m:
            m["clipped_share"] = clipped_share(m)
        limit = setups[a].design.torque_limit
        rows.append({"arm": a, "controller": c, "exponents": tuple(e),
                     "gains": gains_at(setups[a], c, e), "score": _score(m),
                     "eligible": eligible(m, limit),
                     "rms": m.get("rms_tracking_error", float("nan")),
                     "clipped_share": m.get("clipped_share", float("nan")),
                     "torque_variation_over_limit": m.get("torque_variation_rate", float("nan"))
                     / float(np.max(limit)),
                     "diverged": bool(m.get("diverged", True))})
    return rows


def run_tuning(setups: Dict[str, ArmSetup], controllers: Sequence[str], *, duration,
               settle_time, executor=None, progress=None):
    """The three tuning stages of every controller on every arm (each stage one sweep over
    every arm and controller, on the tuning condition): stage 1 the 5 x 5 log grid, stages 2
    and 3 the 3 x 3 grids of :func:`~neurocore.studies.benchmark.tuning.next_exponents` around
    the best eligible point so far (Slotine-Li's stage 3: Γ at its best (Λ, K)). ``duration``
    and ``settle_time`` map each arm to its tuning runs'. Returns (every tuning row, the
    frozen gains by (arm, controller))."""
    rows: List[Dict[str, object]] = []
    steps = {(a, c): [COARSE[1] - COARSE[0]] * 2 for a in setups for c in controllers}
    for stage, label in enumerate(TUNING_LABELS):
        keys = []
        if stage == 0:
            keys = [(a, c, e) for a in setups for c in controllers for e in coarse_exponents()]
        else:
            best = best_rows(rows)
            for a in setups:
                for c in controllers:
                    b = best[(a, c)]["exponents"]
                    if stage == 2 and c in THIRD_GAIN:
                        keys += [(a, c, (b[0], b[1], g)) for g in GAMMA_EXPONENTS]
                        continue
                    explored = [r["exponents"] for r in rows
                                if (r["arm"], r["controller"]) == (a, c)]
                    points, steps[(a, c)] = next_exponents(b[:2], explored, steps[(a, c)])
                    keys += [(a, c, p) for p in points]
        scenarios = [scenario(setups[a], c, TUNING_CONDITION, gains_at(setups[a], c, e),
                              duration=duration[a], settle_time=settle_time[a])
                     for a, c, e in keys]
        runs = sweep(scenarios, executor, progress=progress, measure=measure,
                     on_error="keep", label=label)
        rows += _tuning_rows(setups, keys, runs)
    return rows, tune(rows)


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
            edge.append(bool(np.isclose(e[2], min(GAMMA_EXPONENTS))
                             or np.isclose(e[2], max(GAMMA_EXPONENTS))))
        out[key] = {"gains": dict(best["gains"]), "exponents": list(e), "rms": best["rms"],
                    "eligible": bool(best["eligible"]), "runs": len(mine),
                    "on_edge": [n for n, flag in zip(names, edge) if flag],
                    "eligible_runs": sum(bool(r["eligible"]) for r in mine)}
    return out


#: the numbers of a row that :func:`aggregate` takes the median of over the draws
_MEDIANS = ("peak_torque", "peak_torque_over_limit", "torque_variation_rate",
            "switching_frequency", "clipped_share")


def _quantiles(values: Sequence[float]) -> Tuple[float, float, float]:
    """(25 %, 50 %, 75 %) of ``values`` without interpolation (an infinite value, a
    diverged draw, stays one)."""
    q = np.percentile(np.asarray(values, float), [25, 50, 75], method="nearest")
    return float(q[0]), float(q[1]), float(q[2])


def aggregate(draw_rows: Sequence[Dict[str, object]]) -> List[Dict[str, object]]:
    """One row per (arm, condition, controller) from its rows of every draw: ``rms`` the
    median of the RMS errors (a diverged draw counts as infinite), ``rms_q25`` and
    ``rms_q75`` their quartiles, ``rms_draws`` each draw's, ``diverged`` whether the median
    diverged and ``diverged_draws`` how many did; the other numbers are medians."""
    groups: Dict[Tuple[str, str, str], List[Dict[str, object]]] = {}
    for r in draw_rows:
        groups.setdefault((r["arm"], r["condition"], r["controller"]), []).append(r)
    out = []
    for group in groups.values():
        first = group[0]
        rms = [float("inf") if r["diverged"] or not np.isfinite(r["rms"]) else float(r["rms"])
               for r in group]
        q25, q50, q75 = _quantiles(rms)
        row = {k: first[k] for k in ("arm", "condition", "controller", "label", "gains")}
        row.update(rms=q50 if np.isfinite(q50) else float("nan"), rms_q25=q25, rms_q75=q75,
                   rms_draws=[float(r["rms"]) for r in group],
                   diverged=not np.isfinite(q50),
                   diverged_draws=sum(bool(r["diverged"]) for r in group), draws=len(group))
        joints = [r["rms_per_joint"] for r in group if len(r["rms_per_joint"])]
        row["rms_per_joint"] = ([float(v) for v in np.median(np.array(joints), axis=0)]
                                if joints else [])
        for key in _MEDIANS:
            values = [float(r[key]) for r in group if np.isfinite(r[key])]
            row[key] = float(np.median(values)) if values else float("nan")
        out.append(row)
    return out


def unavailable_arms(arms: Sequence[str]) -> Dict[str, str]:
    """The robots of ``arms`` that cannot run here, with why (no Pinocchio or no URDFs)."""
    why = robots_study.unavailable_reason()
    return {} if why is None else {a: why for a in arms if a in ROBOT_ARMS}


def run_benchmark(*, arms: Sequence[str] = ARM_NAMES, controllers: Optional[Sequence[str]] = None,
                  conditions: Sequence[str] = CONDITIONS, duration: Optional[float] = None,
                  settle_time: Optional[float] = None, tune_duration: Optional[float] = None,
                  tune_settle: Optional[float] = None, quick: bool = False,
                  draws: Optional[int] = None, executor=None,
                  progress: Optional[bool] = None) -> StudyData:
    """Tune every controller on every arm (:func:`run_tuning`: three sweeps on the exact
    condition, the nominal arm), then run every controller x condition x arm x draw of the arm
    with the frozen gains (a fourth sweep; ``draws`` draws, default :data:`DRAWS`, or
    QUICK's for a quick run).
    ``duration`` and the others override the per-arm defaults (:data:`DURATION`, ...) for
    every arm; ``quick=True`` sets those left out to :data:`QUICK`'s shorter runs (a quick
    run, labelled so in everything it writes, never published). ``rows`` holds one row per
    arm, condition and controller: the median over the draws of each number and the RMS
    error's quartiles (:func:`aggregate`); ``summary["draw_rows"]`` the runs, one per draw,
    ``summary["tuning"]`` the tuning runs, ``summary["gains"]`` the frozen gains by (arm,
    controller) and ``summary["choices"]`` what the tuning chose (:func:`tuning_choices`)."""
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

    draws = (QUICK["draws"] if quick else DRAWS) if draws is None else draws
    if not (isinstance(draws, (int, np.integer)) and draws >= 1):
        raise ValueError(f"draws must be an integer >= 1, got {draws!r}")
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

    tuning, gains = run_tuning(setups, chosen, executor=executor, progress=progress,
                               duration={a: pick(TUNE_DURATION, tune_duration, a) for a in arms},
                               settle_time={a: pick(TUNE_SETTLE, tune_settle, a)
                                            for a in arms})

    keys, scenarios = [], []
    for a, s in setups.items():
        for draw in range(draws):
            for condition in conditions:
                for c in chosen:
                    keys.append((a, c, condition, draw))
                    scenarios.append(scenario(s, c, condition, gains[(a, c)],
                                              duration=pick(DURATION, duration, a),
                                              settle_time=pick(SETTLE, settle_time, a),
                                              draw=draw))
    runs = sweep(scenarios, executor, progress=progress, measure=measure, on_error="keep",
                 label=RUNS_LABEL)
    draw_rows = [dict(_row(a, c, condition, gains[(a, c)], it.metrics), draw=draw)
                 for (a, c, condition, draw), it in zip(keys, runs)]
    rows = aggregate(draw_rows)
    for it in runs.failures:
        notes.append(f"{it.scenario.name} failed: {it.error}")
    seconds, cpu = time.perf_counter() - start, time.process_time() - cpu
    settings = dict(arms=arms, controllers=chosen, conditions=list(conditions),
                    durations={a: pick(DURATION, duration, a) for a in arms},
                    settle_times={a: pick(SETTLE, settle_time, a) for a in arms},
                    tune_durations={a: pick(TUNE_DURATION, tune_duration, a) for a in arms},
                    tune_settle_times={a: pick(TUNE_SETTLE, tune_settle, a) for a in arms},
                    draws=int(draws), seconds=seconds, cpu_seconds=cpu, machine=machine(),
                    load=_load(),
                    notes=notes, quick=bool(quick))
    return StudyData(rows, {"tuning": tuning, "gains": gains, "setups": setups,
                            "choices": tuning_choices(tuning), "draw_rows": draw_rows},
                     settings)
