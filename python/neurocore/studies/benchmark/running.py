"""The benchmark's runs: one scenario per (arm, controller, condition, gains), the numbers
of each run, and :func:`run_benchmark`, which tunes then runs everything."""

from __future__ import annotations

import time
from typing import Dict, List, Optional, Sequence

import numpy as np

from neurocore import _core, registry
from neurocore.scenario import Scenario
from neurocore.studies.benchmark import factories as _factories
from neurocore.studies import robots as robots_study
from neurocore.studies.benchmark.machine import _load, machine
from neurocore.studies.benchmark.reading import aggregate
from neurocore.studies.benchmark.setups import (
    ACTUATOR_BANDWIDTH,
    ARM_NAMES,
    CONDITIONS,
    CONTROL_EVERY,
    DISTURBANCE_FREQUENCY,
    DISTURBANCE_SINE,
    DISTURBANCE_STEP,
    DRAWS,
    DURATION,
    ENCODER_COUNTS,
    EXACT,
    LOST_RMS,
    NOISE_STD_Q,
    NOISE_STD_QD,
    POINT_TO_POINT,
    QUICK,
    ROBOT_ARMS,
    SEED,
    SETTLE,
    TUNE_DURATION,
    TUNE_SETTLE,
    TUNING_CONDITION,
    ArmSetup,
    Column,
    _column,
    columns,
    controller_config,
    model_errors,
)
from neurocore.studies.benchmark.arms import arm_setup, draw_truths, sliding_reach
from neurocore.studies.benchmark.tuning import (
    TUNING_LABELS,
    _score,
    best_rows,
    coarse_exponents,
    eligible,
    first_steps,
    gains_at,
    next_exponents,
    third_exponents,
    tune,
    tuning_choices,
)
from neurocore.studies.common import StudyData
from neurocore.studies.gains import layer_limit
from neurocore.sweeps import _sends_by_pickle, sweep

#: the name of the second sweep's progress bar
RUNS_LABEL = "benchmark 4/4: controllers x conditions (gains frozen)"


def _sim(setup: ArmSetup, condition: str, *, duration: float, log_every: int, seed: int):
    """The SimConfig of a run of ``condition``: the noise of ``noise`` and ``combined``, the
    disturbance of ``disturbance``, the real actuator and encoder of ``actuator``."""
    n, d = setup.n_joints, setup.design
    if condition == POINT_TO_POINT:  # on the move's start, at rest
        start = setup.reference_for(condition).sample(0.0)
        q0, qd0 = start.q, start.qd
    else:
        q, qd, _ = d.reference([0.0])
        q0, qd0 = q[0], qd[0]
    sim = _core.SimConfig(n, dt=d.dt, duration=duration, log_every=log_every, q0=q0,
                          qd0=qd0, seed=seed)
    if condition in ("noise", "combined"):
        sim.noise_std_q = np.full(n, NOISE_STD_Q)
        sim.noise_std_qd = np.full(n, NOISE_STD_QD)
    if condition == "disturbance":
        scale = np.asarray(setup.reference_torque, float)
        sim.disturbance = _core.Disturbance(
            n, sine_amplitude=DISTURBANCE_SINE * scale,
            sine_frequency=np.full(n, DISTURBANCE_FREQUENCY),
            step=DISTURBANCE_STEP * scale, step_time=duration / 2)
    if condition == "actuator":
        sim.control_every = CONTROL_EVERY
        sim.actuator_time_constant = 1.0 / (2 * np.pi * ACTUATOR_BANDWIDTH)
        sim.encoder_resolution = 2 * np.pi / ENCODER_COUNTS
    return sim


def scenario(setup: ArmSetup, controller, condition: str, gains: Dict[str, float], *,
             duration: float, settle_time: float, log_every: int = 10,
             seed: Optional[int] = None, draw: int = 0) -> Scenario:
    """One run of the benchmark: ``controller`` (a column's name or a Column) with ``gains``
    on the truth of ``condition`` on draw ``draw`` of the arm (0: the nominal arm,
    :func:`draw_truths`), the arm's reference from on it, the condition's noise (seed
    SEED + draw unless ``seed``), disturbance and actuator."""
    c = _column(controller)
    seed = SEED + draw if seed is None else seed
    sim = _sim(setup, condition, duration=duration, log_every=log_every, seed=seed)
    truth = setup.truths[condition] if draw == 0 else draw_truths(setup.name, draw)[condition]
    errors = model_errors(condition)
    if c.factory is not None:
        built = _factories.build(c, setup, gains, _factories.model_of(truth, errors))
        model_based = not registry.type_of(built).holds_object and \
            _factories.is_model_based(built)
    else:
        built, model_based = controller_config(setup, c, gains), c.model_based
    extra = {"model_errors": errors} if model_based else {}
    return Scenario(name=f"{setup.name}/{condition}/{c.name}"
                    + (f"/draw {draw}" if draw else ""),
                    controller=built, arm=truth, reference=setup.reference_for(condition),
                    sim=sim,
                    settle_time=settle_time, **extra)


def _sweep(scenarios: List[Scenario], executor, notes: List[str], **kwargs):
    """sweep() of ``scenarios``; where ``executor`` sends its runs to other processes (a
    process pool, Dask), the runs of a PythonController (code of this process) go to a thread
    pool here instead, and ``notes`` says so. Returns the items in input order and the
    failures."""
    python = [i for i, s in enumerate(scenarios)
              if registry.type_of(s.controller).holds_object]
    if executor is None or not python or not _sends_by_pickle(executor):
        runs = sweep(scenarios, executor, **kwargs)
        return list(runs), [it for it in runs if getattr(it, "failed", False)]
    note = ("a PythonController cannot be sent to another process (a process pool, Dask): "
            "its runs ran on a thread pool here")
    if note not in notes:
        notes.append(note)
    others = [i for i in range(len(scenarios)) if i not in set(python)]
    items: List[object] = [None] * len(scenarios)
    failures: List[object] = []
    for part, pool in ((others, executor), (python, None)):
        if not part:
            continue
        runs = sweep([scenarios[i] for i in part], pool, **kwargs)
        for i, it in zip(part, runs):
            items[i] = it
        failures += [it for it in runs if it.failed]
    return items, failures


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


def _label(controller) -> str:
    try:
        return _column(controller).label
    except ValueError:  # a name no column has (the tests' rows): the name
        return str(controller)


def lost(m: Dict[str, object]) -> bool:
    """The run diverged (the loop stopped it) or lost the reference: its RMS tracking error
    above :data:`LOST_RMS` (the table shows it "diverged", not as a number)."""
    rms = m.get("rms_tracking_error")
    return bool(m["diverged"]) or rms is None or not np.isfinite(rms) or rms > LOST_RMS


def _row(arm: str, controller, condition: str, gains, m: Dict[str, object]) -> Dict:
    name = controller.name if isinstance(controller, Column) else controller
    label = controller.label if isinstance(controller, Column) else _label(controller)
    if not m:  # the run failed (on_error="keep"): its numbers are NaN
        nan = float("nan")
        return {"arm": arm, "condition": condition, "controller": name,
                "label": label, "gains": dict(gains), "rms": nan,
                "rms_per_joint": [], "peak_torque": nan, "peak_torque_over_limit": nan,
                "torque_variation_rate": nan, "switching_frequency": nan,
                "clipped_share": nan, "diverged": True}
    return {"arm": arm, "condition": condition, "controller": name,
            "label": label, "gains": dict(gains),
            "rms": float(m["rms_tracking_error"]),
            "rms_per_joint": [float(v) for v in m["rms_tracking_error_per_joint"]],
            "peak_torque": float(m["peak_torque"]),
            "peak_torque_over_limit": float(m["peak_torque_over_limit"]),
            "torque_variation_rate": float(m["torque_variation_rate"]),
            "switching_frequency": float(max(m["switching_frequency"])),
            "clipped_share": clipped_share(m), "diverged": lost(m)}


def sliding_checks(setups, cols, gains, conditions) -> List[Dict[str, object]]:
    """What the frozen gains of the built-in columns with a sliding term cannot do, per arm and
    condition, as rows (arm, controller, label, condition, check, ...):

    - ``check="reach"``, a column without a neural term (sliding only) and a joint where u2
      cannot supply what the reference takes
      (:func:`~neurocore.studies.benchmark.arms.sliding_reach`): joint (0-based), need and
      reach [N m];
    - ``check="layer"``, any column with a sliding term whose boundary layer δ is below its
      discrete-time limit at a control period (the layer's gain k/δ too fast for that rate: u2
      chatters; :func:`neurocore.studies.gains.layer_limit` with the arm's sup λmax(M⁻¹) along
      the reference, so one limit per rate): delta, limit, rate [Hz] and the conditions run
      at that rate (the row's ``condition``: the first of them)."""
    out = []
    for a, setup in setups.items():
        for c in cols:
            if c.kind is None:
                continue
            config = controller_config(setup, c, gains[(a, c.name)])
            if not isinstance(config, _core.HybridConfig):
                continue
            row = {"arm": a, "controller": c.name, "label": c.label}
            Pc = np.asarray(_core.HybridController(config).Pc)
            by_rate: Dict[float, List[str]] = {}
            for condition in conditions:
                every = CONTROL_EVERY if condition == "actuator" else 1
                by_rate.setdefault(setup.design.dt * every, []).append(condition)
            for control_dt, at in by_rate.items():
                limit = layer_limit(config.k, Pc, setup.design.m_inv_max, control_dt)
                if config.delta < limit:
                    out.append(dict(row, condition=at[0], conditions=at, check="layer",
                                    delta=float(config.delta), limit=limit,
                                    rate=float(1 / control_dt)))
            for condition in conditions:
                found = sliding_reach(setup, config, condition)
                if found is None:
                    continue
                need, reach = found
                out += [dict(row, condition=condition, check="reach", joint=int(j),
                             need=float(need[j]), reach=float(reach[j]))
                        for j in np.flatnonzero(need > reach)]
    return out


def _tuning_rows(setups, cols, keys, runs) -> List[Dict[str, object]]:
    rows = []
    for (a, c, e), it in zip(keys, runs):
        m = dict(it.metrics)
        if m:
            m["clipped_share"] = clipped_share(m)
        limit = setups[a].design.torque_limit
        rows.append({"arm": a, "controller": c, "exponents": tuple(e),
                     "gains": gains_at(setups[a], cols[c], e), "score": _score(m),
                     "eligible": eligible(m, limit),
                     "rms": m.get("rms_tracking_error", float("nan")),
                     "clipped_share": m.get("clipped_share", float("nan")),
                     "torque_variation_over_limit": m.get("torque_variation_rate", float("nan"))
                     / float(np.max(limit)),
                     "diverged": lost(m) if m else True})
    return rows


def run_tuning(setups: Dict[str, ArmSetup], controllers: Sequence, *, duration,
               settle_time, executor=None, progress=None, notes: Optional[List[str]] = None):
    """The three tuning stages of every controller (a column's name or a Column; one that
    tunes no gains is left out) on every arm (each stage one sweep over every arm and
    controller, on the tuning condition): stage 1 the 5 x 5 log grid, stages 2
    and 3 the 3 x 3 grids of :func:`~neurocore.studies.benchmark.tuning.next_exponents` around
    the best eligible point so far (a column with a third gain, Slotine-Li's Γ: nine values of
    it at its best pair). ``duration`` and ``settle_time`` map each arm to its tuning runs'.
    Returns (every tuning row, the frozen gains by (arm, controller))."""
    notes = [] if notes is None else notes
    cols = {col.name: col for col in (_column(c) for c in controllers) if col.tuned}
    rows: List[Dict[str, object]] = []
    steps = {(a, c): first_steps(col) for a in setups for c, col in cols.items()}
    for stage, label in enumerate(TUNING_LABELS):
        keys = []
        if stage == 0:
            keys = [(a, c, e) for a in setups for c, col in cols.items()
                    for e in coarse_exponents(col)]
        else:
            best = best_rows(rows)
            for a in setups:
                for c, col in cols.items():
                    b = best[(a, c)]["exponents"]
                    if stage == 2 and col.third is not None:
                        keys += [(a, c, (b[0], b[1], g)) for g in third_exponents(col)]
                        continue
                    explored = [r["exponents"] for r in rows
                                if (r["arm"], r["controller"]) == (a, c)]
                    points, steps[(a, c)] = next_exponents(b[:2], explored, steps[(a, c)])
                    keys += [(a, c, p) for p in points]
        scenarios = [scenario(setups[a], cols[c], TUNING_CONDITION,
                              gains_at(setups[a], cols[c], e),
                              duration=duration[a], settle_time=settle_time[a])
                     for a, c, e in keys]
        runs, _ = _sweep(scenarios, executor, notes, progress=progress, measure=measure,
                         on_error="keep", label=label)
        rows += _tuning_rows(setups, cols, keys, runs)
    return rows, tune(rows)


def unavailable_arms(arms: Sequence[str]) -> Dict[str, str]:
    """The robots of ``arms`` that cannot run here, with why (no Pinocchio or no URDFs)."""
    why = robots_study.unavailable_reason()
    return {} if why is None else {a: why for a in arms if a in ROBOT_ARMS}


def run_benchmark(*, arms: Sequence[str] = ARM_NAMES, controllers: Optional[Sequence[str]] = None,
                  conditions: Sequence[str] = CONDITIONS, duration: Optional[float] = None,
                  settle_time: Optional[float] = None, tune_duration: Optional[float] = None,
                  tune_settle: Optional[float] = None, quick: bool = False,
                  draws: Optional[int] = None, factories: Sequence = (), executor=None,
                  progress: Optional[bool] = None) -> StudyData:
    """Tune every controller on every arm (:func:`run_tuning`: three sweeps on the tuning
    condition, the nominal arm), then run every controller x condition x arm x draw of the arm
    with the frozen gains (a fourth sweep; ``draws`` draws, default :data:`DRAWS`, or
    QUICK's for a quick run). ``controllers``: the registry's columns to run (default every
    one, :func:`~neurocore.studies.benchmark.setups.columns`); ``factories``: users'
    controllers, each ``"package.module:make"`` or the function itself, a column each
    (:mod:`neurocore.studies.benchmark.factories`), tuned when it declares its gains.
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
    if any(c not in CONDITIONS for c in conditions) or EXACT not in conditions:
        raise ValueError(f"conditions must be some of {', '.join(CONDITIONS)} including "
                         f"{EXACT!r}, got {list(conditions)!r}")
    notes: List[str] = []
    known = columns()
    chosen = list(known) if controllers is None else list(controllers)
    if any(c not in known for c in chosen) or (not chosen and not factories):
        raise ValueError(f"controllers must name some of {', '.join(known)}, got {chosen!r}")
    for f in factories:  # the path's errors before anything runs
        _factories.load(f)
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
    if isinstance(draws, bool) or not (isinstance(draws, (int, np.integer)) and draws >= 1):
        raise ValueError(f"draws must be an integer >= 1, got {draws!r}")
    # a run of no time is the duration's fault, not the settle time's
    for name, value, least in (("duration", duration, "> 0"), ("settle_time", settle_time, ">= 0"),
                               ("tune_duration", tune_duration, "> 0"),
                               ("tune_settle", tune_settle, ">= 0")):
        if value is not None and not (np.isfinite(value) and (value > 0 if least == "> 0"
                                                              else value >= 0)):
            raise ValueError(f"{name} must be finite and {least}, got {value!r}")
    setups = {a: arm_setup(a, duration=pick(DURATION, duration, a)) for a in arms}
    for a in arms:
        settle, horizon = pick(SETTLE, settle_time, a), pick(DURATION, duration, a)
        if not 0 <= settle < horizon:
            raise ValueError(f"settle_time must be in [0, duration) for {a}, got {settle!r} "
                             f"with duration {horizon!r}")
        settle, horizon = pick(TUNE_SETTLE, tune_settle, a), pick(TUNE_DURATION, tune_duration, a)
        if not 0 <= settle < horizon:
            raise ValueError(f"tune_settle must be in [0, tune_duration) for {a}, got "
                             f"{settle!r} with tune_duration {horizon!r}")
    cols = [known[c] for c in chosen] + [_factories.column(f, setups) for f in factories]
    if len({c.name for c in cols}) != len(cols):
        raise ValueError(f"two columns have the same name: {[c.name for c in cols]}")
    for c in cols:
        if not c.tuned:
            notes.append(f"{c.label}: its factory declares no gains, so it ran untuned")

    tuning, gains = run_tuning(setups, cols, executor=executor, progress=progress, notes=notes,
                               duration={a: pick(TUNE_DURATION, tune_duration, a) for a in arms},
                               settle_time={a: pick(TUNE_SETTLE, tune_settle, a)
                                            for a in arms})
    for a in arms:
        for c in cols:
            gains.setdefault((a, c.name), {})  # an untuned column: its factory's own
    checks = sliding_checks(setups, cols, gains, conditions)

    keys, scenarios = [], []
    for a, s in setups.items():
        for draw in range(draws):
            for condition in conditions:
                for c in cols:
                    keys.append((a, c, condition, draw))
                    scenarios.append(scenario(s, c, condition, gains[(a, c.name)],
                                              duration=pick(DURATION, duration, a),
                                              settle_time=pick(SETTLE, settle_time, a),
                                              draw=draw))
    runs, failures = _sweep(scenarios, executor, notes, progress=progress, measure=measure,
                            on_error="keep", label=RUNS_LABEL)
    draw_rows = [dict(_row(a, c, condition, gains[(a, c.name)], it.metrics), draw=draw)
                 for (a, c, condition, draw), it in zip(keys, runs)]
    rows = aggregate(draw_rows)
    for it in failures:
        notes.append(f"{it.scenario.name} failed: {it.error}")
    seconds, cpu = time.perf_counter() - start, time.process_time() - cpu
    settings = dict(arms=arms, controllers=[c.name for c in cols],
                    labels={c.name: c.label for c in cols},
                    untuned=[c.name for c in cols if not c.tuned],
                    conditions=list(conditions),
                    durations={a: pick(DURATION, duration, a) for a in arms},
                    settle_times={a: pick(SETTLE, settle_time, a) for a in arms},
                    tune_durations={a: pick(TUNE_DURATION, tune_duration, a) for a in arms},
                    tune_settle_times={a: pick(TUNE_SETTLE, tune_settle, a) for a in arms},
                    draws=int(draws), seconds=seconds, cpu_seconds=cpu, machine=machine(),
                    sliding_checks=checks,
                    load=_load(),
                    notes=notes, quick=bool(quick))
    return StudyData(rows, {"tuning": tuning, "gains": gains, "setups": setups,
                            "choices": tuning_choices(tuning), "draw_rows": draw_rows},
                     settings)
