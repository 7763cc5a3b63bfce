"""A benchmark with a fair reading (issue 19): seven controllers on three arms under five
conditions, every controller tuned with the same budget, and a plain reading of where the
paper's hybrid controller wins and where it loses, generated from the numbers.

**Controllers** (:data:`CONTROLLERS`): PD (eq. 36, no gravity term), PD + gravity, computed
torque, Slotine-Li (the three model-based baselines of docs/baselines.md), the paper's hybrid
with the model-based gain rule, the hybrid with a model-free gain rule, and the sliding-mode term
alone. The model-based baselines are built on a nominal model (``Scenario.model_errors``).

**Arms**: the paper's two-link arm (its sinusoid q* = (sin t, cos t), 20 s runs, metrics after
5 s), the UR5 and the Panda (Pinocchio; the robots study's reference, friction rule and effort
limits, 10 s runs, metrics after 2 s). Without Pinocchio the robots are skipped with a note.
Every run is at dt = 1e-4 s (RK4) and starts on the reference.

**Torque limits**, the same for every controller of an arm: the URDF effort limits (the UR5's,
the Panda's; for the two-link arm those of its shipped URDF, 100 N m per joint).

**Conditions** (:data:`CONDITIONS`), each a truth and what the model-based controllers believe:

- ``exact``: the truth is the nominal arm and the model is exact;
- ``masses +20 %``: the truth's link masses and inertias are 1.2 times the nominal arm's, the
  model keeps the nominal ones (``ModelErrors(mass_scale=1/1.2)``);
- ``payload``: the truth carries a point mass at the tip, 0.5 kg (two-link) or 1 kg (UR5,
  Panda), the model does not (``ModelErrors(payload_known=False)``);
- ``noise``: measurement noise, σ_q = 1e-3 rad and σ_q' = 1e-2 rad/s per joint;
- ``disturbance``: a torque of 5 % of each joint's limit as a sine at 3 rad/s, plus a step of
  10 % of the limit from half-way through the run.

Every controller of an arm sees the same noise and disturbance realizations (one seed).

**Fair tuning** (:func:`tune`): every controller gets the same budget, the best point of a 3 x 3
grid (:data:`GRID`: factors 0.5, 1, 2 on each of its two main gains around a starting rule),
scored by the RMS tracking error on the ``exact`` condition (a run that diverges scores worst),
then frozen for every condition. The starting rules, with ω = 10 rad/s the closed-loop bandwidth
and m = λmax(M(q_nom)) the heaviest inertia of the nominal model at the reference's centre (ω
lowered, as the robots study does, where kd would exceed 1 / (dt sup λmax(M⁻¹))):

- PD and PD + gravity: (kp, kd) = (ω² m, 2 ω m), critically damped at ω on the heaviest inertia;
- computed torque: (kp, kd) = (ω², 2 ω), the exact-model error dynamics e'' + kd e' + kp e = 0;
- Slotine-Li: (Λ, K) = (ω, ω m), so that s = e' + Λ e decays at K / m = ω and e follows s at Λ
  = ω; the adaptation gain Γ = 0.1 I is fixed (not tuned);
- hybrid, model-based rule: (k, δ) of the robots study's rule
  (:func:`neurocore.studies.robots.design`): k = 2 λmax(Pc) sup ‖d‖ (Theorem 2, d the torque
  the sliding term must supply along the reference, from the exact inverse dynamics) and
  δ = max(0.1, 2 δ_dt);
- hybrid, model-free rule (:func:`model_free_gains`): the sliding term gets half of each
  joint's torque limit and nothing else is assumed: Qc = diag(τmax_max / τmax_i), so
  Pc = Qc / (2 a) with the identifier's A = −a I, and k = ½ τmax_max / (2 a), which makes u2's
  bound k (Pc⁻¹)_ii = ½ τmax_i on every joint; δ = 0.1 (the paper's). Theorem 2 needs
  k > λmax(Pc) sup ‖d‖, a bound no model-free rule knows; the largest k the actuators can
  deliver is the best any rule can do, and half of it leaves the other half of the limit to u1
  (the reference's feed-forward and the neural term), so that u1 + u2 is rarely clipped;
- sliding only: the model-free rule's (k, δ, Qc) (it has no model either).

A, Λ and Qc of the hybrid family are the paper's (A = −2 I, Λ = I, Qc = I), except the
model-free rule's Qc above. Tuning runs are shorter than the benchmark's (:data:`TUNE_DURATION`).

**Metrics** per run (:func:`measure`, after the settle time unless said): RMS tracking error
per joint and its norm sqrt(mean ‖e‖²), peak abs(τ_i) (over the run) and its ratio to the limit,
the torque's total variation per second Σ_t Σ_i abs(τ_i,k − τ_i,k−1) / T over every tick, and
the switching frequency: sign changes of τ_i per second over every tick, the largest over the
joints.
"""

from __future__ import annotations

import os
import platform
import re
import time
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

from neurocore import _core, plotting, report
from neurocore.scenario import Scenario, nominal_model_of
from neurocore.studies import robots as robots_study
from neurocore.studies.common import StudyData, StudyResult
from neurocore.studies.gains import layer_limit
from neurocore.sweeps import sweep

#: (name, label, family): "free" controllers need no model of the arm, "model" ones are built on
#: a nominal model (Scenario kinds of the same name)
CONTROLLERS: Tuple[Tuple[str, str, str], ...] = (
    ("pd", "PD", "free"),
    ("pd_gravity", "PD + gravity", "model"),
    ("computed_torque", "computed torque", "model"),
    ("slotine_li", "Slotine-Li", "model"),
    ("hybrid_model", "hybrid (model rule)", "free"),
    ("hybrid_free", "hybrid (model-free rule)", "free"),
    ("sliding", "sliding only", "free"),
)
LABELS = {name: label for name, label, _ in CONTROLLERS}
MODEL_BASED = tuple(name for name, _, family in CONTROLLERS if family == "model")
#: the paper's controller, the one the reading is about
PAPER = "hybrid_model"

CONDITIONS = ("exact", "masses +20 %", "payload", "noise", "disturbance")
#: the condition the gains are tuned on
TUNING_CONDITION = "exact"
ARM_NAMES = ("two_link", "ur5", "panda")
ROBOT_ARMS = ("ur5", "panda")

#: factors on each of a controller's two main gains: a 3 x 3 grid around its starting rule
GRID = (0.5, 1.0, 2.0)
#: the closed-loop bandwidth of the starting rules [rad/s]
BANDWIDTH = 10.0
#: Slotine-Li's adaptation gain Γ = SLOTINE_GAMMA I, fixed
SLOTINE_GAMMA = 0.1
#: the model-free rule: the share of each joint's torque limit the sliding term may take
TORQUE_SHARE = 0.5
#: the model-free rule's boundary layer: the paper's
FREE_DELTA = 0.1

MASS_SCALE = 1.2
PAYLOAD = {"two_link": 0.5, "ur5": 1.0, "panda": 1.0}  # [kg]
NOISE_STD_Q, NOISE_STD_QD = 1e-3, 1e-2  # [rad], [rad/s]
DISTURBANCE_SINE, DISTURBANCE_FREQUENCY, DISTURBANCE_STEP = 0.05, 3.0, 0.10  # share, rad/s
SEED = 1

DT = 1e-4
DURATION = {"two_link": 20.0, "ur5": 10.0, "panda": 10.0}  # [s]
SETTLE = {"two_link": 5.0, "ur5": 2.0, "panda": 2.0}  # [s]
TUNE_DURATION = {"two_link": 10.0, "ur5": 4.0, "panda": 4.0}  # [s]
TUNE_SETTLE = {"two_link": 5.0, "ur5": 2.0, "panda": 2.0}  # [s]
#: ``quick=True`` (``neurocore study benchmark --quick``): every arm, controller and condition,
#: runs of 4 s measured after 2 s and tuning runs of 2 s measured after 1 s (overrides given
#: explicitly win). A look at the table in a fraction of the time, not the benchmark: its
#: output says so and :func:`publish` refuses it
QUICK = dict(duration=4.0, settle_time=2.0, tune_duration=2.0, tune_settle=1.0)
#: the line that marks a quick run's summary (publish() refuses a summary with it)
QUICK_MARK = "- quick run (`--quick`)"

#: the names of the benchmark's two progress bars: what each sweep runs
TUNING_LABEL = "benchmark 1/2: tuning gains (3 x 3 grid, exact model)"
RUNS_LABEL = "benchmark 2/2: controllers x conditions (gains frozen)"


@dataclass(frozen=True, eq=False)
class ArmSetup:
    """One arm of the benchmark: its design (reference, torque limits, the model-based rule's
    gains), the truth of each condition and the starting rule of every controller's gains."""

    name: str
    design: robots_study.RobotDesign
    truths: Dict[str, object]  # condition -> ArmParams or RobotArm
    parameter_count: int  # p of the nominal model (Slotine-Li's Γ is p x p)
    bandwidth: float  # ω of the starting rules, after the kd cap [rad/s]

    @property
    def n_joints(self) -> int:
        return self.design.n_joints

    @property
    def reference(self):
        d = self.design
        return _core.SinusoidReference(d.amplitude, d.frequency, d.phase, d.nominal)


# --- the rules --------------------------------------------------------------------------------

def model_free_gains(torque_limit, a: float = -robots_study.PAPER_A,
                     share: float = TORQUE_SHARE) -> Dict[str, object]:
    """The model-free rule of the hybrid's sliding term, from the torque limits alone:
    Qc = diag(τmax_max / τmax_i), k = share τmax_max / (2 a), δ = 0.1, so that u2's bound
    k (Pc⁻¹)_ii with Pc = Qc / (2 a) (A = −a I) is share · τmax_i on every joint."""
    limit = np.asarray(torque_limit, dtype=float)
    if limit.ndim != 1 or not np.all(np.isfinite(limit) & (limit > 0)):
        raise ValueError(f"torque_limit must be finite and positive per joint, got {limit}")
    if not (np.isfinite(a) and a > 0):
        raise ValueError(f"a (A = -a I) must be positive and finite, got {a!r}")
    if not 0 < share <= 1:
        raise ValueError(f"share must be in (0, 1], got {share!r}")
    top = float(limit.max())
    return {"k": share * top / (2 * a), "delta": FREE_DELTA, "Qc": np.diag(top / limit)}


def _bandwidth_rule(d: robots_study.RobotDesign) -> float:
    """ω = BANDWIDTH, lowered where kd = 2 ω m would pass 1 / (dt sup λmax(M⁻¹))."""
    return float(min(BANDWIDTH, 1.0 / (d.dt * d.m_inv_max) / (2 * d.m_heavy)))


def start_gains(setup: ArmSetup, controller: str) -> Tuple[str, str, float, float]:
    """The two main gains of ``controller`` and their starting values:
    (name 1, name 2, value 1, value 2), by the rules of the module docstring."""
    d, w = setup.design, setup.bandwidth
    if controller in ("pd", "pd_gravity"):
        return "kp", "kd", w**2 * d.m_heavy, 2 * w * d.m_heavy
    if controller == "computed_torque":
        return "kp", "kd", w**2, 2 * w
    if controller == "slotine_li":
        return "Lambda", "k", w, w * d.m_heavy
    if controller == "hybrid_model":
        return "k", "delta", d.k, d.delta
    if controller in ("hybrid_free", "sliding"):
        free = model_free_gains(d.torque_limit)
        return "k", "delta", free["k"], free["delta"]
    raise ValueError(f"controller must be one of {', '.join(LABELS)}, got {controller!r}")


def grid(setup: ArmSetup, controller: str) -> List[Dict[str, float]]:
    """The tuning grid of one controller: GRID's factors on each of its two main gains."""
    a, b, va, vb = start_gains(setup, controller)
    return [{a: fa * va, b: fb * vb} for fa in GRID for fb in GRID]


def controller_config(setup: ArmSetup, controller: str, gains: Dict[str, float]):
    """The n-joint config of ``controller`` with ``gains`` (its two main gains by name) and the
    arm's torque limits."""
    d, n = setup.design, setup.n_joints
    safety = _core.SafetyConfig(n, torque_limit=d.torque_limit)
    if controller == "pd":
        return _core.PDConfig(n, kp=gains["kp"], kd=gains["kd"], safety=safety)
    if controller == "pd_gravity":
        return _core.PDGravityConfig(n, kp=np.full(n, gains["kp"]), kd=np.full(n, gains["kd"]),
                                     safety=safety)
    if controller == "computed_torque":
        return _core.ComputedTorqueConfig(n, kp=np.full(n, gains["kp"]),
                                          kd=np.full(n, gains["kd"]), safety=safety)
    if controller == "slotine_li":
        return _core.SlotineLiConfig(n, Lambda=np.full(n, gains["Lambda"]),
                                     k=np.full(n, gains["k"]),
                                     Gamma=SLOTINE_GAMMA * np.eye(setup.parameter_count),
                                     safety=safety)
    if controller not in ("hybrid_model", "hybrid_free", "sliding"):
        raise ValueError(f"controller must be one of {', '.join(LABELS)}, got {controller!r}")
    Qc = d.Qc if controller == "hybrid_model" else model_free_gains(d.torque_limit)["Qc"]
    config = _core.HybridConfig(n, k=gains["k"], delta=gains["delta"], Qc=Qc,
                                neural_term=controller != "sliding", safety=safety)
    config.identifier.A = d.A
    config.identifier.Lambda = d.Lambda
    config.validate()
    return config


def model_errors(condition: str):
    """What a model-based controller believes under ``condition``, as ModelErrors."""
    if condition == "masses +20 %":
        return _core.ModelErrors(mass_scale=1 / MASS_SCALE)
    if condition == "payload":
        return _core.ModelErrors(payload_known=False)
    if condition in CONDITIONS:
        return _core.ModelErrors()
    raise ValueError(f"condition must be one of {', '.join(CONDITIONS)}, got {condition!r}")


# --- the arms ---------------------------------------------------------------------------------

def two_link_torque_limit() -> np.ndarray:
    """The effort limits of the shipped two-link URDF (data/two_link_arm.urdf), read from its
    text: no Pinocchio needed."""
    from neurocore.robots import urdf_path

    root = ET.parse(urdf_path("two_link")).getroot()
    return np.array([float(j.find("limit").get("effort")) for j in root.iter("joint")
                     if j.get("type") in ("revolute", "continuous")])


def two_link_design(arm: Optional[_core.ArmParams] = None, *, horizon: float = 20.0,
                    dt: float = DT, margin: float = 2.0, grid_step: float = 2e-3):
    """The robots study's rules applied to the paper's two-link arm along the paper's
    reference (not the mid-range one, which is the robots'): k = margin λmax(Pc) sup ‖d‖ on
    the exact model, δ = max(0.1, 2 δ_dt), the PD rule's m = λmax(M(q_nom))."""
    arm = _core.ArmParams() if arm is None else arm
    plant = _core.TwoLinkArm(arm)
    ref = _core.SinusoidReference.paper()
    nominal, amplitude = np.asarray(ref.offset, float), np.asarray(ref.amplitude, float)
    frequency, phase = np.asarray(ref.frequency, float), np.asarray(ref.phase, float)
    span = max(horizon, 2 * np.pi / frequency.min())
    t = np.linspace(0.0, span, int(np.ceil(span / grid_step)) + 1)
    q, qd, qdd = robots_study.reference_samples(nominal, amplitude, frequency, phase, t)
    n = 2
    A, Lambda, Qc = robots_study.PAPER_A * np.eye(n), np.full(n, robots_study.PAPER_LAMBDA), \
        np.eye(n)
    Pc = _core.solve_lyapunov(A, Qc)
    dm = robots_study.mismatch(plant, q, qd, qdd, A, Lambda)
    d_sup = float(np.linalg.norm(dm, axis=1).max())
    k = margin * float(np.linalg.eigvalsh(Pc).max()) * d_sup
    m_inv_max = float(max(1.0 / np.linalg.eigvalsh(plant.mass_matrix(x)).min() for x in q))
    delta_discrete = layer_limit(k, Pc, m_inv_max, dt)
    m_heavy = float(np.linalg.eigvalsh(plant.mass_matrix(nominal)).max())
    return robots_study.RobotDesign(
        robot="two_link", joint_names=("joint1", "joint2"), dt=dt, horizon=span,
        nominal=nominal, amplitude=amplitude, frequency=frequency, phase=phase,
        nu=np.asarray(arm.nu, float), kappa=np.asarray(arm.kappa, float),
        torque_limit=two_link_torque_limit(), A=A, Lambda=Lambda, Qc=Qc, Pc=Pc, d_sup=d_sup,
        d_sup_per_joint=np.abs(dm).max(axis=0),
        gravity_sup=float(max(np.linalg.norm(plant.gravity(x)) for x in q)),
        friction_sup=float(max(np.linalg.norm(plant.friction(v)) for v in qd)),
        margin=margin, k=k, m_inv_max=m_inv_max, delta_discrete=delta_discrete,
        delta_paper=robots_study.PAPER_DELTA,
        delta=max(robots_study.PAPER_DELTA, 2 * delta_discrete), m_heavy=m_heavy,
        pd_bandwidth=0.0, kp=0.0, kd=0.0)  # the robots' PD rule: not used here


def heavier_urdf(text: str, scale: float) -> str:
    """URDF text whose every link mass and inertia is ``scale`` times the given one."""
    def masses(m):
        return f'{m.group(1)}{float(m.group(2)) * scale!r}{m.group(3)}'

    text = re.sub(r'(<mass\s+value=")([^"]+)(")', masses, text)

    def inertia(m):
        return re.sub(r'(i[xyz]{2}=")([^"]+)(")', masses, m.group(0))

    return re.sub(r"<inertia\b[^>]*>", inertia, text)


def _robot_truths(name: str) -> Tuple[object, Dict[str, object]]:
    from neurocore import robots

    nominal = robots_study.load_robot(name)
    friction = robots_study.friction_rule(nominal.effort_limits)
    heavy = robots._extension().RobotArm.from_urdf_string(
        heavier_urdf(robots.urdf_path(name).read_text(), MASS_SCALE), friction=friction,
        locked_joints=list(robots.ROBOTS[name][1]))
    loaded = robots.load(name, friction=friction, payload=PAYLOAD[name])
    truths = {c: nominal for c in CONDITIONS}
    truths.update({"masses +20 %": heavy, "payload": loaded})
    return nominal, truths


def arm_setup(name: str, *, duration: Optional[float] = None) -> ArmSetup:
    """The benchmark's setup of the arm ``name`` (one of :data:`ARM_NAMES`)."""
    if name not in ARM_NAMES:
        raise ValueError(f"arm must be one of {', '.join(ARM_NAMES)}, got {name!r}")
    horizon = DURATION[name] if duration is None else duration
    if name == "two_link":
        nominal = _core.ArmParams()
        design = two_link_design(nominal, horizon=horizon)
        truths = {c: nominal for c in CONDITIONS}
        truths["masses +20 %"] = _core.ArmParams(m1=nominal.m1 * MASS_SCALE,
                                                 m2=nominal.m2 * MASS_SCALE)
        truths["payload"] = _core.ArmParams(m_load=PAYLOAD[name])
    else:
        nominal, truths = _robot_truths(name)
        design = robots_study.design(nominal, name, horizon=horizon, dt=DT)
    p = nominal_model_of(nominal).parameter_count
    return ArmSetup(name, design, truths, p, _bandwidth_rule(design))


# --- the runs ---------------------------------------------------------------------------------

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


def machine() -> str:
    """The machine a run was on, for the summary: CPU model and core count."""
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{cpu}, {os.cpu_count()} cores, Python {platform.python_version()}"


def _load() -> str:
    """The load average at the end of the run (other work on the machine slows the study)."""
    try:
        return ", ".join(f"{x:.1f}" for x in os.getloadavg())
    except OSError:
        return "n/a"


# --- the reading ------------------------------------------------------------------------------

def _by(rows, arm: str, condition: str) -> Dict[str, Dict]:
    return {r["controller"]: r for r in rows if r["arm"] == arm and r["condition"] == condition}


def _rank_key(r: Dict) -> Tuple[bool, float]:
    return (bool(r["diverged"]) or not np.isfinite(r["rms"]), r["rms"])


def _err(r: Dict) -> str:
    return "diverged" if r["diverged"] or not np.isfinite(r["rms"]) else f"{r['rms']:.3g} rad"


def reading(rows: Sequence[Dict], arms: Sequence[str], conditions: Sequence[str] = CONDITIONS,
            paper: str = PAPER) -> List[str]:
    """The plain reading, one paragraph per arm, every word chosen by the numbers of ``rows``:
    where the paper's hybrid (``paper``) tracks best, where it loses and to whom, how it fares
    against PD + gravity with the exact model and under model error, and the model-free rule
    against the model-based one."""
    out = []
    hybrid = "the " + LABELS.get(paper, paper)  # which hybrid: two gain rules are in the table
    for arm in arms:
        words = [f"**{arm}**:"]
        for condition in conditions:
            by = _by(rows, arm, condition)
            if paper not in by:
                continue
            hy = by[paper]
            ranked = sorted(by.values(), key=_rank_key)
            better = [r for r in ranked if _rank_key(r) < _rank_key(hy)]
            if not better:
                nxt = ranked[1] if len(ranked) > 1 else None
                words.append(f"{condition}: {hybrid} tracks best ({_err(hy)}"
                             + (f"; next {nxt['label']}, {_err(nxt)})." if nxt else ")."))
            else:
                words.append(f"{condition}: {hybrid} ({_err(hy)}) loses to "
                             + ", ".join(f"{r['label']} ({_err(r)})" for r in better) + ".")
        exact = _by(rows, arm, TUNING_CONDITION)
        if paper in exact and "pd_gravity" in exact:
            hy, pg = exact[paper], exact["pd_gravity"]
            if _rank_key(pg) < _rank_key(hy):
                words.append(f"With an exact model PD + gravity tracks better than {hybrid} "
                             f"({_err(pg)} vs {_err(hy)}).")
            else:
                words.append(f"With an exact model {hybrid} tracks better than PD + gravity "
                             f"({_err(hy)} vs {_err(pg)}).")
            wins = [c for c in ("masses +20 %", "payload") if c in conditions
                    and {paper, "pd_gravity"} <= set(_by(rows, arm, c))
                    and _rank_key(_by(rows, arm, c)[paper])
                    < _rank_key(_by(rows, arm, c)["pd_gravity"])]
            words.append(("Under model error it beats PD + gravity with " + " and with ".join(
                f"{c} ({_err(_by(rows, arm, c)[paper])} vs "
                f"{_err(_by(rows, arm, c)['pd_gravity'])})" for c in wins) + ".") if wins
                else "Under model error (masses, payload) it does not beat PD + gravity.")
        words += _why(rows, arm, conditions, paper)
        if {"hybrid_model", "hybrid_free"} <= set(exact):
            m, f = exact["hybrid_model"], exact["hybrid_free"]
            verdict = ("better than" if _rank_key(f) < _rank_key(m) else "no better than")
            words.append(f"The model-free rule's hybrid is {verdict} the model rule's on the "
                         f"exact model ({_err(f)} vs {_err(m)}).")
        out.append(" ".join(words))
    return out


def _why(rows, arm: str, conditions, paper: str) -> List[str]:
    """Why the ranking moves: how much model error (masses, payload) multiplies the error of
    the model-based baseline that tracks best on the exact model, against the hybrid's."""
    exact = _by(rows, arm, TUNING_CONDITION)
    based = [exact[c] for c in MODEL_BASED if c in exact]
    errors = [c for c in ("masses +20 %", "payload") if c in conditions]
    if paper not in exact or not based or not errors:
        return []
    best = min(based, key=_rank_key)
    hybrid = "the " + LABELS.get(paper, paper)

    def growth(controller: str) -> str:
        parts = []
        for c in errors:
            r = _by(rows, arm, c).get(controller)
            if r is None or _rank_key(r)[0] or _rank_key(exact[controller])[0]:
                parts.append(f"{c}: diverged" if r is not None and r["diverged"] else
                             f"{c}: n/a")
            else:
                parts.append(f"{c}: x {r['rms'] / exact[controller]['rms']:.3g}")
        return ", ".join(parts)

    return [f"Model error multiplies the error of {best['label']} (the best model-based "
            f"controller on the exact model) by {growth(best['controller'])}; {hybrid}'s by "
            f"{growth(paper)}."]


# --- writing ----------------------------------------------------------------------------------

README_START, README_END = "<!-- benchmark:", "<!-- end benchmark -->"


def summary_block(data: StudyData) -> str:
    """The README's benchmark block (also docs/benchmark/summary.md): the machine and time,
    the RMS tracking error of every controller (columns) per arm and condition (rows), the
    torque use of each on the exact model, and the reading."""
    cfg = data.settings
    lines = [_quick_line(cfg)] if cfg.get("quick") else []
    lines += [f"- machine: {cfg['machine']}",
             f"- load average (1, 5, 15 min) at the end: {cfg['load']}",
             f"- time: {cfg['seconds']:.0f} s wall, {cfg['cpu_seconds']:.0f} s of CPU, for the "
             f"whole study (tuning and benchmark, "
             f"{len(data.summary['tuning']) + len(data.rows)} runs), "
             f"`neurocore study benchmark{' --quick' if cfg.get('quick') else ''}`", ""]
    for note in cfg["notes"]:
        lines.append(f"- note: {note}")
    if cfg["notes"]:
        lines.append("")
    header = ["arm", "condition"] + [LABELS[c] for c in cfg["controllers"]]
    table = []
    for arm in cfg["arms"]:
        for condition in cfg["conditions"]:
            by = _by(data.rows, arm, condition)
            best = min(by.values(), key=_rank_key)
            table.append([arm, condition] + [
                (f"**{_err(by[c])}**" if by[c] is best else _err(by[c])).replace(" rad", "")
                for c in cfg["controllers"]])
    lines += ["RMS tracking error ‖e‖ [rad] after the settle time (bold: the lowest):", ""]
    lines += report.markdown_table(header, table)
    use = []
    for arm in cfg["arms"]:
        by = _by(data.rows, arm, TUNING_CONDITION)
        for key, what in TORQUE_USE:
            use.append([arm, what] + [by[c][key] for c in cfg["controllers"]])
    lines += ["", f"Torque use on the {TUNING_CONDITION} condition (every condition: "
              "benchmark.md):", ""]
    lines += report.markdown_table(["arm", "measure"] + header[2:], use)
    for paragraph in reading(data.rows, cfg["arms"], cfg["conditions"]):
        lines += ["", paragraph]
    return "\n".join(lines) + "\n"


def _quick_line(cfg) -> str:
    durations = sorted(set(cfg["durations"].values()))
    tuning = sorted(set(cfg["tune_durations"].values()))
    return (f"{QUICK_MARK}: runs of {', '.join(f'{d:g}' for d in durations)} s, tuning runs of "
            f"{', '.join(f'{d:g}' for d in tuning)} s, shorter than the benchmark's; a quick "
            "look, not the published benchmark (`make benchmark` runs that)")


#: the torque-use rows of the summary: (row key, what it is)
TORQUE_USE = (("peak_torque_over_limit", "peak abs(τ_i) / limit"),
              ("torque_variation_rate", "torque variation [N m/s]"),
              ("switching_frequency", "switching, max over joints [Hz]"))


def _figure(data: StudyData, arm: str):
    cfg = data.settings
    conditions, controllers = cfg["conditions"], cfg["controllers"]
    fig, ax = plotting.new_figure(2, 2, size=(14, 9))
    ax = ax.ravel()
    panels = (("rms", "RMS ‖e‖ [rad]", "log"), ("peak_torque_over_limit",
                                                 "peak abs(τ_i) / limit", "linear"),
              ("torque_variation_rate", "torque variation [N m/s]", "log"),
              ("switching_frequency", "sign changes of τ_i per second [Hz]", "symlog"))
    width = 0.8 / len(controllers)
    for a, (key, label, scale) in zip(ax, panels):
        for j, c in enumerate(controllers):
            values = [_by(data.rows, arm, cond)[c][key] for cond in conditions]
            a.bar(np.arange(len(conditions)) + (j - (len(controllers) - 1) / 2) * width,
                  values, width, label=LABELS[c], color=f"C{j}")
        a.set_xticks(np.arange(len(conditions)), conditions)
        a.set_ylabel(label)
        if scale == "symlog":
            a.set_yscale("symlog", linthresh=1.0)
        else:
            a.set_yscale(scale)
        a.grid(alpha=0.3, axis="y", which="both")
    ax[1].axhline(1.0, color="k", ls="--", lw=1)
    plotting.legend(ax[0])
    quick = "quick run (--quick), " if cfg.get("quick") else ""
    fig.suptitle(f"{quick}{arm}: {len(controllers)} controllers, gains tuned on the exact model "
                 f"(3 x 3 grid each) then frozen; {cfg['durations'][arm]:g} s runs, errors "
                 f"after {cfg['settle_times'][arm]:g} s")
    return fig


def write_benchmark(data: StudyData, out) -> Tuple[List, List[str]]:
    """benchmark_ARM.png per arm, benchmark.csv, benchmark_tuning.csv, benchmark.md (the full
    table, the chosen gains, the reading) and benchmark_summary.md (the README block) into
    ``out``; returns (files, notes)."""
    out = report.prepare(out)
    cfg = data.settings
    files = [report.save_figure(_figure(data, arm), out / f"benchmark_{arm}.png")
             for arm in cfg["arms"]]
    figures = list(files)
    files.append(report.write_csv(out / "benchmark.csv", data.rows))
    files.append(report.write_csv(out / "benchmark_tuning.csv", data.summary["tuning"]))
    notes = ([_quick_line(cfg)[2:]] if cfg.get("quick") else []) + list(cfg["notes"]) + [
        "Every controller gets the same tuning budget: the best RMS error of a 3 x 3 grid "
        "(factors 0.5, 1, 2) on its two main gains around a starting rule, on the exact "
        "model, frozen for every condition (rules: neurocore.studies.benchmark, "
        "docs/studies.md). Torque limits: the URDF effort limits, for every controller.",
    ]
    for arm in cfg["arms"]:
        chosen = ", ".join(
            f"{LABELS[c]} " + " ".join(f"{k} = {v:.3g}" for k, v in
                                       data.summary["gains"][(arm, c)].items())
            for c in cfg["controllers"])
        notes.append(f"Frozen gains on {arm}: {chosen}.")
    notes += reading(data.rows, cfg["arms"], cfg["conditions"])
    notes.append(f"The whole study took {cfg['seconds']:.0f} s wall ({cfg['cpu_seconds']:.0f} s "
                 f"of CPU) on {cfg['machine']}, load average {cfg['load']} at the end.")
    header = ["arm", "condition", "controller", "RMS ‖e‖ [rad]", "RMS per joint [rad]",
              "peak abs(τ) [N m]", "peak / limit", "torque variation [N m/s]",
              "switching max [Hz]", "diverged"]
    table = [[r["arm"], r["condition"], r["label"], r["rms"], r["rms_per_joint"],
              r["peak_torque"], r["peak_torque_over_limit"], r["torque_variation_rate"],
              r["switching_frequency"], r["diverged"]] for r in data.rows]
    files.append(report.write_markdown(out / "benchmark.md",
                                       "Study: a benchmark of every controller", notes, header,
                                       table, figures))
    summary = out / "benchmark_summary.md"
    summary.write_text(summary_block(data))
    files.append(summary)
    return files, notes


def benchmark_study(out, *, arms: Sequence[str] = ARM_NAMES,
                    controllers: Optional[Sequence[str]] = None,
                    conditions: Sequence[str] = CONDITIONS, duration: Optional[float] = None,
                    settle_time: Optional[float] = None, tune_duration: Optional[float] = None,
                    tune_settle: Optional[float] = None, quick: bool = False, executor=None,
                    progress: Optional[bool] = None) -> StudyResult:
    """:func:`run_benchmark`, then :func:`write_benchmark` into ``out``."""
    start = time.perf_counter()
    data = run_benchmark(arms=arms, controllers=controllers, conditions=conditions,
                         duration=duration, settle_time=settle_time,
                         tune_duration=tune_duration, tune_settle=tune_settle, quick=quick,
                         executor=executor, progress=progress)
    files, notes = write_benchmark(data, out)
    return StudyResult("benchmark", files, data.rows, data.summary,
                       time.perf_counter() - start, notes)


def update_readme(summary: str, readme) -> bool:
    """Put ``summary`` between the README's benchmark markers; False when it has none."""
    readme = Path(readme)
    text = readme.read_text()
    if README_START not in text:
        return False
    before, rest = text.split(README_START, 1)
    comment, rest = rest.split("\n", 1)
    after = rest.split(README_END, 1)[1]
    readme.write_text(f"{before}{README_START}{comment}\n{summary}{README_END}{after}")
    return True


def readme_headline(summary: str, link: str = "docs/benchmark/summary.md") -> str:
    """The README's benchmark block, a headline of ``summary`` (the text of
    benchmark_summary.md): its machine and time lines, and how many of the arm and condition
    rows of its RMS table each controller has the lowest error in (its bold cells), linking
    the whole summary (table, torque use, reading) at ``link``."""
    lines = summary.splitlines()
    keep = [x for x in lines if x.startswith(("- machine:", "- time:"))]
    table = next(t for t in _markdown_tables(lines))
    header = [c.strip() for c in table[0].strip("|").split("|")]
    wins: Dict[str, int] = {}
    for row in table[2:]:
        cells = [c.strip() for c in row.strip("|").split("|")]
        for name, cell in zip(header[2:], cells[2:]):
            if cell.startswith("**"):
                wins[name] = wins.get(name, 0) + 1
    ranked = sorted(wins.items(), key=lambda kv: (-kv[1], header.index(kv[0])))
    best = ", ".join(f"{name} in {count}" for name, count in ranked)
    return "\n".join(keep + [
        f"- lowest RMS tracking error, of {len(table) - 2} arm and condition rows: {best}",
        "",
        f"The whole table (every controller, arm and condition), the torque each uses and the "
        f"reading: [{link}]({link}).",
        ""])


def _markdown_tables(lines):
    current: list = []
    for line in lines + [""]:
        if line.startswith("|"):
            current.append(line)
        elif current:
            yield current
            current = []


def publish(out, docs="docs/benchmark/summary.md", readme="README.md") -> None:
    """Copy the summary a run wrote in ``out`` to its tracked place (``docs``) and its
    headline (:func:`readme_headline`) into the README's benchmark block (``make benchmark``
    calls this after the study)."""
    summary = (Path(out) / "benchmark_summary.md").read_text()
    if QUICK_MARK in summary:
        raise ValueError(f"{out} holds a quick run (--quick): the published benchmark is the "
                         "full one, `neurocore study benchmark` without --quick")
    Path(docs).write_text(summary)
    if not update_readme(readme_headline(summary), readme):
        raise ValueError(f"{readme} has no {README_START} ... {README_END} block")
