"""The benchmark's setup: its controllers, arms and conditions, the starting rule of every
controller's gains and the one function that builds a controller's config from (setup,
controller, gains) (the method: :mod:`neurocore.studies.benchmark`)."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from functools import lru_cache
from typing import Dict, Optional, Tuple

import numpy as np

from neurocore import _core, registry
from neurocore.scenario import nominal_model_of
from neurocore.studies import robots as robots_study
from neurocore.studies.gains import layer_limit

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

#: the closed-loop bandwidth of the starting rules [rad/s]
BANDWIDTH = 10.0
#: Slotine-Li's adaptation gain Γ = SLOTINE_GAMMA I: its starting rule, the value of tuning
#: stages 1 and 2 (stage 3 tunes it: neurocore.studies.benchmark.tuning)
SLOTINE_GAMMA = 10.0
#: the model-free rule: the share of each joint's torque limit the sliding term may take
TORQUE_SHARE = 0.5
#: the model-free rule's boundary layer: the paper's
FREE_DELTA = 0.1

MASS_SCALE = 1.2
PAYLOAD = {"two_link": 0.5, "ur5": 1.0, "panda": 1.0}  # [kg]
NOISE_STD_Q, NOISE_STD_QD = 1e-3, 1e-2  # [rad], [rad/s]
DISTURBANCE_SINE, DISTURBANCE_FREQUENCY, DISTURBANCE_STEP = 0.05, 3.0, 0.10  # share, rad/s
SEED = 1
#: every benchmark cell runs on DRAWS draws of the arm (draw 0 the nominal one, the others
#: :func:`draw_factors`), each with its own noise seed SEED + draw
DRAWS = 5
DRAW_MASS, DRAW_FRICTION, DRAW_PAYLOAD = 0.1, 2.0, 0.5

DT = 1e-4
DURATION = {"two_link": 20.0, "ur5": 10.0, "panda": 10.0}  # [s]
SETTLE = {"two_link": 5.0, "ur5": 2.0, "panda": 2.0}  # [s]
#: tuning runs: measured after TUNE_SETTLE over at least one period of the reference (2π s on
#: every arm), TUNE_DURATION = TUNE_SETTLE + 2π rounded up to 0.5 s
TUNE_SETTLE = {"two_link": 5.0, "ur5": 1.0, "panda": 1.0}  # [s]
REFERENCE_PERIOD = 2 * np.pi  # [s]
TUNE_DURATION = {a: float(np.ceil(2 * (s + REFERENCE_PERIOD)) / 2)
                 for a, s in TUNE_SETTLE.items()}  # [s]: 11.5, 7.5, 7.5
#: ``quick=True`` (``neurocore study benchmark --quick``): every arm, controller and condition,
#: runs of 4 s measured after 2 s on 3 draws of each arm and tuning runs of 1 s measured after
#: 0.5 s, less than a period of the reference (overrides given
#: explicitly win). A look at the table in a fraction of the time, not the benchmark: its
#: output says so and :func:`publish` refuses it
QUICK = dict(duration=4.0, settle_time=2.0, tune_duration=1.0, tune_settle=0.5, draws=3)
#: the line that marks a quick run's summary (publish() refuses a summary with it)
QUICK_MARK = "- quick run (`--quick`)"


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


#: the registry's kind (neurocore.registry.KINDS) each benchmark controller is
KINDS = {"pd": "pd", "pd_gravity": "pd_gravity", "computed_torque": "computed_torque",
         "slotine_li": "slotine_li", "hybrid_model": "hybrid", "hybrid_free": "hybrid",
         "sliding": "sliding"}


def controller_config(setup: ArmSetup, controller: str, gains: Dict[str, float]):
    """The n-joint config of ``controller`` with ``gains`` (its two main gains by name, and
    Slotine-Li's ``Gamma`` when given, else :data:`SLOTINE_GAMMA`) and the arm's torque
    limits: the one place the benchmark builds a controller."""
    if controller not in KINDS:
        raise ValueError(f"controller must be one of {', '.join(LABELS)}, got {controller!r}")
    d, n = setup.design, setup.n_joints
    paper = registry.PaperSetup(n, _core.SafetyConfig(n, torque_limit=d.torque_limit),
                                _core.IdentifierConfig(n),
                                parameter_count=lambda: setup.parameter_count)
    config = registry.kind_config(KINDS[controller], paper, design=d)
    gains = dict(gains)
    if "Lambda" in gains:  # Slotine-Li: Γ = Gamma I, p x p
        gains["Gamma"] = gains.get("Gamma", SLOTINE_GAMMA) * np.eye(setup.parameter_count)
    if controller in ("hybrid_free", "sliding"):  # the model-free rule's Qc
        gains["Qc"] = model_free_gains(d.torque_limit)["Qc"]
    registry.set_gains(config, **gains)
    if not registry.type_of(config).model_based:  # a model-based one: by its model, when built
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
    (``exact``); ``masses +20 %`` is 1.2 times its masses, ``payload`` carries the drawn
    payload. Draw 0 is :func:`arm_setup`'s ``truths``."""
    f = draw_factors(draw)
    if name == "two_link":
        base = _core.ArmParams()
        arm = dict(nu=np.asarray(base.nu) * f["friction"],
                   kappa=np.asarray(base.kappa) * f["friction"])
        m1, m2 = base.m1 * f["mass"], base.m2 * f["mass"]
        truths = {c: _core.ArmParams(m1=m1, m2=m2, **arm) for c in CONDITIONS}
        truths["masses +20 %"] = _core.ArmParams(m1=m1 * MASS_SCALE, m2=m2 * MASS_SCALE, **arm)
        truths["payload"] = _core.ArmParams(m1=m1, m2=m2, m_load=PAYLOAD[name] * f["payload"],
                                            **arm)
        return truths
    if name not in ROBOT_ARMS:
        raise ValueError(f"arm must be one of {', '.join(ARM_NAMES)}, got {name!r}")
    if draw == 0:
        return _robot_truths(name)[1]
    from neurocore import robots

    text = robots.urdf_path(name).read_text()
    rule = robots_study.friction_rule(robots.load(name).effort_limits)
    friction = {k: [v * f["friction"] for v in vs] for k, vs in rule.items()}
    build = robots._extension().RobotArm.from_urdf_string
    locked = list(robots.ROBOTS[name][1])
    nominal = build(heavier_urdf(text, f["mass"]), friction=friction, locked_joints=locked)
    truths = {c: nominal for c in CONDITIONS}
    truths["masses +20 %"] = build(heavier_urdf(text, f["mass"] * MASS_SCALE),
                                   friction=friction, locked_joints=locked)
    truths["payload"] = build(heavier_urdf(text, f["mass"]), friction=friction,
                              payload=PAYLOAD[name] * f["payload"], locked_joints=locked)
    return truths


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

