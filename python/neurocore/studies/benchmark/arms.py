"""The benchmark's arms: the paper's two-link arm and the robots, the truth of every condition
on every draw of the arm, and :func:`arm_setup` (the method: :mod:`neurocore.studies.benchmark`)."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from functools import lru_cache
from typing import Dict, Optional, Tuple

import numpy as np

from neurocore import _core
from neurocore.scenario import nominal_model_of
from neurocore.studies import robots as robots_study
from neurocore.studies.benchmark.setups import (
    ARM_NAMES,
    BANDWIDTH,
    CONDITIONS,
    DRAW_FRICTION,
    DRAW_MASS,
    DRAW_PAYLOAD,
    DT,
    DURATION,
    FRICTION_SCALE,
    MASS_SCALE,
    PAYLOAD,
    REFERENCE_PERIOD,
    SEED,
    ArmSetup,
    _bandwidth_rule,
    model_free_gains,
)
from neurocore.studies.gains import layer_limit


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


def truth_factors(condition: str) -> Tuple[float, float, bool]:
    """What ``condition`` does to the truth (the arm the model-based controllers know):
    (its masses' and inertias' factor, its friction's factor, whether it carries the
    payload)."""
    if condition not in CONDITIONS:
        raise ValueError(f"condition must be one of {', '.join(CONDITIONS)}, got {condition!r}")
    heavy = condition in ("masses +20 %", "combined")
    rough = condition in ("friction x2", "combined")
    return (MASS_SCALE if heavy else 1.0, FRICTION_SCALE if rough else 1.0,
            condition in ("payload", "combined"))


def _robot_truths(name: str, f: Dict[str, float], nominal=None) -> Dict[str, object]:
    """The truths of the robot ``name`` on a draw of factors ``f`` (:func:`draw_factors`);
    ``nominal``: the exact arm when it is already built (draw 0)."""
    from neurocore import robots

    text = robots.urdf_path(name).read_text()
    rule = robots_study.friction_rule(robots.load(name).effort_limits)
    build = robots._extension().RobotArm.from_urdf_string
    locked = list(robots.ROBOTS[name][1])
    built: Dict[Tuple[float, float, bool], object] = {}
    if nominal is not None:
        built[(1.0, 1.0, False)] = nominal
    truths = {}
    for condition in CONDITIONS:
        key = truth_factors(condition)
        if key not in built:
            mass, friction, payload = key
            scale = friction * f["friction"]
            extra = {"payload": PAYLOAD[name] * f["payload"]} if payload else {}
            built[key] = build(heavier_urdf(text, mass * f["mass"]),
                               friction={k: [v * scale for v in vs] for k, vs in rule.items()},
                               locked_joints=locked, **extra)
        truths[condition] = built[key]
    return truths


def _two_link_truths(f: Dict[str, float]) -> Dict[str, object]:
    base = _core.ArmParams()
    truths = {}
    for condition in CONDITIONS:
        mass, friction, payload = truth_factors(condition)
        truths[condition] = _core.ArmParams(
            m1=base.m1 * f["mass"] * mass, m2=base.m2 * f["mass"] * mass,
            nu=np.asarray(base.nu) * f["friction"] * friction,
            kappa=np.asarray(base.kappa) * f["friction"] * friction,
            **({"m_load": PAYLOAD["two_link"] * f["payload"]} if payload else {}))
    return truths


def draw_factors(draw: int) -> Dict[str, float]:
    """The arm of benchmark draw ``draw``: factors on the nominal arm's link masses and
    inertias (uniform in 1 ± DRAW_MASS), its friction (log-uniform in DRAW_FRICTION^±1) and the
    payload condition's mass (uniform in 1 ± DRAW_PAYLOAD), drawn from the seed SEED + draw;
    draw 0 is the nominal arm (every factor 1)."""
    if draw < 0:
        raise ValueError(f"draw must be >= 0, got {draw!r}")
    if draw == 0:
        return {"mass": 1.0, "friction": 1.0, "payload": 1.0}
    rng = np.random.default_rng(SEED + draw)
    return {"mass": float(rng.uniform(1 - DRAW_MASS, 1 + DRAW_MASS)),
            "friction": float(DRAW_FRICTION ** rng.uniform(-1.0, 1.0)),
            "payload": float(rng.uniform(1 - DRAW_PAYLOAD, 1 + DRAW_PAYLOAD))}


@lru_cache(maxsize=None)
def draw_truths(name: str, draw: int) -> Dict[str, object]:
    """The truth of every condition on draw ``draw`` of the arm ``name``
    (:func:`draw_factors`): the drawn arm is what the model-based controllers know
    (``exact``); each condition changes it by :func:`truth_factors` (``masses +20 %`` 1.2
    times its masses, ``payload`` the drawn payload, ``friction x2`` twice its friction,
    ``combined`` all three). Draw 0 is :func:`arm_setup`'s ``truths``."""
    if name not in ARM_NAMES:
        raise ValueError(f"arm must be one of {', '.join(ARM_NAMES)}, got {name!r}")
    f = draw_factors(draw)
    if name == "two_link":
        return _two_link_truths(f)
    return _robot_truths(name, f, robots_study.load_robot(name) if draw == 0 else None)


def reference_torque(nominal, design, samples: int = 400) -> np.ndarray:
    """sup over a period of the reference of abs(τ*_i), τ* the inverse dynamics of
    ``nominal`` along the reference (friction at the reference velocity), per joint."""
    t = np.linspace(0.0, REFERENCE_PERIOD, samples)
    q, qd, qdd = design.reference(t)
    model = nominal_model_of(nominal)
    tau = np.array([model.inverse_dynamics(a, b, c) for a, b, c in zip(q, qd, qdd)])
    return np.abs(tau).max(axis=0)


def sliding_reach(setup: ArmSetup, config, condition: str,
                  samples: int = 400) -> Optional[Tuple[np.ndarray, np.ndarray]]:
    """Whether a controller without a neural term can hold the arm on the reference of
    ``condition``: (need, reach) per joint [N m], ``need`` the sup over a period of
    abs(τ*_i − u1_i) (τ* the inverse dynamics of the condition's truth, draw 0, along its
    reference; u1 the controller's own, which does not depend on the measurement) and ``reach``
    the most its u2 = −k Pc⁻¹ sat(·) can give, k Σ_j abs((Pc⁻¹)_ij). Where need > reach the
    sliding term cannot supply what the reference takes: the arm leaves it. None for a config
    with a neural term (its W σ adds to u1 + u2: no bound from the gains alone) or no Pc."""
    if not isinstance(config, _core.HybridConfig) or config.neural_term:
        return None
    reference = setup.reference_for(condition)
    period = (2 * (reference.move_time + reference.hold_time)
              if isinstance(reference, _core.PointToPointReference) else REFERENCE_PERIOD)
    ticks = [reference.sample(float(t)) for t in np.linspace(0.0, period, samples)]
    q, qd, qdd = (np.array([getattr(s, part) for s in ticks]) for part in ("q", "qd", "qdd"))
    # the gain rule's own d = τ* − u1 (robot_design.mismatch), on the condition's truth
    d = robots_study.mismatch(nominal_model_of(setup.truths[condition]), q, qd, qdd,
                              np.asarray(config.identifier.A), np.asarray(config.identifier.Lambda))
    Pc = np.asarray(_core.HybridController(config).Pc)
    return np.abs(d).max(axis=0), config.k * np.abs(np.linalg.inv(Pc)).sum(axis=1)


def arm_setup(name: str, *, duration: Optional[float] = None) -> ArmSetup:
    """The benchmark's setup of the arm ``name`` (one of :data:`ARM_NAMES`)."""
    if name not in ARM_NAMES:
        raise ValueError(f"arm must be one of {', '.join(ARM_NAMES)}, got {name!r}")
    horizon = DURATION[name] if duration is None else duration
    truths = draw_truths(name, 0)
    nominal = truths["exact"]
    if name == "two_link":
        design = two_link_design(nominal, horizon=horizon)
    else:
        design = robots_study.design(nominal, name, horizon=horizon, dt=DT)
    p = nominal_model_of(nominal).parameter_count
    return ArmSetup(name, design, truths, p, _bandwidth_rule(design),
                    acceleration_bandwidth=BANDWIDTH,
                    free_gains=model_free_gains(design.torque_limit),
                    reference_torque=reference_torque(nominal, design))
