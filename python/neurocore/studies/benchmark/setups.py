"""The benchmark's setup: its controllers, arms and conditions, the starting rule of every
controller's gains and the one function that builds a controller's config from (setup,
controller, gains) (the method: :mod:`neurocore.studies.benchmark`)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np

from neurocore import _core, registry
from neurocore.studies import robots as robots_study

#: the columns of the table come from the registry (neurocore.registry: each kind's
#: ``benchmark`` entries, :func:`columns`); these are its columns when this module was imported
CONTROLLERS: Tuple[Tuple[str, str, str], ...] = tuple(
    (name, column.label,
     "model" if registry.CONTROLLER_TYPES[registry.KINDS[kind].type].model_based else "free")
    for name, (kind, column) in registry.benchmark_columns().items())
LABELS = {name: label for name, label, _ in CONTROLLERS}
MODEL_BASED = tuple(name for name, _, family in CONTROLLERS if family == "model")
#: the paper's controller, the one the reading is about
PAPER = next(name for name, (_, c) in registry.benchmark_columns().items() if c.paper)

CONDITIONS = ("exact", "masses +20 %", "payload", "friction x2", "noise", "disturbance",
              "combined", "actuator", "point-to-point")
#: the condition on the second reference: the exact arm, model and sensor, the point-to-point
#: move of :meth:`ArmSetup.reference_for` instead of the sinusoid the gains are tuned on
POINT_TO_POINT = "point-to-point"
#: its move: from centre - amplitude to centre + amplitude of each joint's sinusoid (the same
#: swing) by a minimum-jerk profile in POINT_TO_POINT_MOVE (half the sinusoid's period), a
#: hold of POINT_TO_POINT_HOLD at each end, and back  [s]
POINT_TO_POINT_MOVE, POINT_TO_POINT_HOLD = np.pi, 1.0
#: the condition the gains are tuned on: the exact model under the measurement noise (a
#: noise-free plant rewards gains no sensor allows: PD's kp reached 4.6e6 on the UR5)
TUNING_CONDITION = "noise"
#: the condition of the ideal plant, sensor and actuator, which the reading compares with
EXACT = "exact"
#: the conditions whose truth differs from the model-based controllers' model
MODEL_ERROR_CONDITIONS = ("masses +20 %", "payload", "friction x2", "combined")
ARM_NAMES = ("two_link", "ur5", "panda")
ROBOT_ARMS = ("ur5", "panda")

#: the closed-loop bandwidth of the starting rules [rad/s]
BANDWIDTH = 10.0
#: Slotine-Li's adaptation gain Γ = SLOTINE_GAMMA I: its starting rule, the value of tuning
#: stages 1 and 2 (stage 3 tunes it: neurocore.studies.benchmark.tuning)
SLOTINE_GAMMA = float(registry.KINDS["slotine_li"].benchmark[0].third.start(None))
#: the model-free rule: the share of each joint's torque limit the sliding term may take
TORQUE_SHARE = 0.5
#: the model-free rule's boundary layer: the paper's
FREE_DELTA = 0.1

MASS_SCALE = 1.2
#: friction x2: the truth's viscous and Coulomb friction are FRICTION_SCALE times the model's
FRICTION_SCALE = 2.0
PAYLOAD = {"two_link": 0.5, "ur5": 1.0, "panda": 1.0}  # [kg]
NOISE_STD_Q, NOISE_STD_QD = 1e-3, 1e-2  # [rad], [rad/s]
#: the disturbance: a sine of DISTURBANCE_SINE times each joint's peak reference torque
#: (:attr:`ArmSetup.reference_torque`) at DISTURBANCE_FREQUENCY, plus a step of
#: DISTURBANCE_STEP times it from half-way through the run: sized by what the joint carries,
#: not by its torque limit (10 % of the limit was 164-180 rad/s² on the light wrists)
DISTURBANCE_SINE, DISTURBANCE_FREQUENCY, DISTURBANCE_STEP = 0.1, 3.0, 0.2  # share, rad/s
#: actuator: a real actuator and sensor: the controller runs every CONTROL_EVERY plant steps
#: (1 kHz over the 10 kHz plant), its torque through a first-order lag of ACTUATOR_BANDWIDTH,
#: the angles from an encoder of ENCODER_COUNTS per turn and the velocities their finite
#: differences
CONTROL_EVERY = 10
ACTUATOR_BANDWIDTH = 200.0  # [Hz]
ENCODER_COUNTS = 2**17  # [counts/turn]
#: a run is lost (shown "diverged", ranked last, in the tuning too) when it diverges or its
#: RMS tracking error exceeds this [rad]
LOST_RMS = 1.0
SEED = 1
#: every benchmark cell runs on DRAWS draws of the arm (draw 0 the nominal one, the others
#: :func:`draw_factors`), each with its own noise seed SEED + draw
DRAWS = 20
DRAW_MASS, DRAW_FRICTION, DRAW_PAYLOAD = 0.1, 2.0, 0.5

DT = 1e-4
#: the benchmark's runs [s]: on the robots 8.5 s, 6.5 s measured after the settle time, more
#: than a period of the reference (2π s), which keeps the whole study under 15 min on 2 cores
DURATION = {"two_link": 20.0, "ur5": 8.5, "panda": 8.5}  # [s]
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
    gains), the truth of each condition and what the starting rules of the gains read
    (:class:`neurocore.registry.BenchmarkGain`)."""

    name: str
    design: robots_study.RobotDesign
    truths: Dict[str, object]  # condition -> ArmParams or RobotArm
    parameter_count: int  # p of the nominal model (Slotine-Li's Γ is p x p)
    bandwidth: float  # ω of the PD rules, after the kd cap [rad/s]
    #: computed torque's ω: BANDWIDTH, no kd cap (its kd acts through M_hat) [rad/s]
    acceleration_bandwidth: float = BANDWIDTH
    #: the model-free rule's k, δ and Qc (:func:`model_free_gains`)
    free_gains: Optional[Dict[str, object]] = None
    #: sup over a period of the reference of abs(τ*_i), the nominal arm's inverse dynamics
    #: along the reference, per joint: the disturbance's scale [N m]
    reference_torque: Optional[np.ndarray] = None

    @property
    def n_joints(self) -> int:
        return self.design.n_joints

    @property
    def reference(self):
        """The sinusoid every condition but :data:`POINT_TO_POINT` follows (and the tuning)."""
        d = self.design
        return _core.SinusoidReference(d.amplitude, d.frequency, d.phase, d.nominal)

    def reference_for(self, condition: str):
        """The reference of a run of ``condition``: the point-to-point move for
        :data:`POINT_TO_POINT`, the sinusoid otherwise."""
        if condition != POINT_TO_POINT:
            return self.reference
        d = self.design
        return _core.PointToPointReference(d.nominal - d.amplitude, d.nominal + d.amplitude,
                                           POINT_TO_POINT_MOVE, POINT_TO_POINT_HOLD)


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


@dataclass(frozen=True)
class Column:
    """A column of the table: a registry kind's benchmark entry (``kind``), or a user's
    factory (``factory``, :mod:`neurocore.studies.benchmark.factories`). ``gains``: the two
    the tuning's grid spans (none: run untuned), ``third`` tuned alone in the last stage."""

    name: str
    label: str
    gains: Tuple[registry.BenchmarkGain, ...]
    third: Optional[registry.BenchmarkGain] = None
    kind: Optional[str] = None
    fields: Optional[Callable] = None
    factory: Optional[Callable] = None
    model_based: bool = False
    paper: bool = False

    @property
    def tuned(self) -> bool:
        return bool(self.gains)


def columns(factories: Sequence[Column] = ()) -> Dict[str, Column]:
    """Every column of the table, by name: the registry's
    (:func:`neurocore.registry.benchmark_columns`, read now: a kind registered with a
    benchmark entry is a column), then ``factories``' (the users' controllers)."""
    out = {}
    for name, (kind, c) in registry.benchmark_columns().items():
        ctype = registry.CONTROLLER_TYPES[registry.KINDS[kind].type]
        out[name] = Column(name, c.label, tuple(c.gains), c.third, kind=kind, fields=c.fields,
                           model_based=ctype.model_based, paper=c.paper)
    for f in factories:
        if f.name in out:
            raise ValueError(f"--controller {f.name!r}: a column of that name exists")
        out[f.name] = f
    return out


def _column(controller) -> Column:
    if isinstance(controller, Column):
        return controller
    known = columns()
    if controller not in known:
        raise ValueError(f"controller must be one of {', '.join(known)}, got {controller!r}")
    return known[controller]


def start_gains(setup: ArmSetup, controller) -> Tuple[str, str, float, float]:
    """The two main gains of ``controller`` (a column's name, or a :class:`Column`) and their
    starting values: (name 1, name 2, value 1, value 2), by its registry entry's rules."""
    c = _column(controller)
    if len(c.gains) != 2:
        raise ValueError(f"{c.label} tunes no gains")
    (a, b) = c.gains
    return a.name, b.name, float(a.start(setup)), float(b.start(setup))


def controller_config(setup: ArmSetup, controller, gains: Dict[str, float]):
    """The n-joint config of the registry column ``controller`` with ``gains`` (its tuned
    gains by name; its entry's ``fields`` make the config's fields of them, Slotine-Li's
    Γ = Gamma I and the model-free rule's Qc) and the arm's torque limits: the one place the
    benchmark builds a built-in controller."""
    c = _column(controller)
    if c.kind is None:
        raise ValueError(f"{c.label} is a user's factory: its controller is built by "
                         "neurocore.studies.benchmark.factories")
    d, n = setup.design, setup.n_joints
    paper = registry.PaperSetup(n, _core.SafetyConfig(n, torque_limit=d.torque_limit),
                                _core.IdentifierConfig(n),
                                parameter_count=lambda: setup.parameter_count)
    config = registry.kind_config(c.kind, paper, design=d)
    gains = dict(gains)
    registry.set_gains(config, **(c.fields(setup, gains) if c.fields is not None else gains))
    if not registry.type_of(config).model_based:  # a model-based one: by its model, when built
        config.validate()
    return config


def model_errors(condition: str):
    """What a model-based controller believes under ``condition``, as ModelErrors."""
    if condition == "masses +20 %":
        return _core.ModelErrors(mass_scale=1 / MASS_SCALE)
    if condition == "payload":
        return _core.ModelErrors(payload_known=False)
    if condition == "friction x2":
        return _core.ModelErrors(friction_scale=1 / FRICTION_SCALE)
    if condition == "combined":
        return _core.ModelErrors(mass_scale=1 / MASS_SCALE, payload_known=False,
                                 friction_scale=1 / FRICTION_SCALE)
    if condition in CONDITIONS:
        return _core.ModelErrors()
    raise ValueError(f"condition must be one of {', '.join(CONDITIONS)}, got {condition!r}")


def _payloads() -> str:
    """PAYLOAD in words: "0.5 kg two-link, 1 kg robots" (each robot's where they differ)."""
    robots = {arm: kg for arm, kg in PAYLOAD.items() if arm != "two_link"}
    words = [f"{PAYLOAD['two_link']:g} kg two-link"]
    if len(set(robots.values())) == 1:
        words.append(f"{next(iter(robots.values())):g} kg robots")
    else:
        words += [f"{kg:g} kg {arm}" for arm, kg in robots.items()]
    return ", ".join(words)


def condition_lines(conditions: Sequence[str] = CONDITIONS) -> List[str]:
    """What each of ``conditions`` is, in one line (the summary's)."""
    what = {
        "exact": "the drawn arm, the model exact, an ideal sensor and actuator",
        "masses +20 %": f"the truth's link masses and inertias {MASS_SCALE:g} times the model's",
        "payload": f"a tip payload the model does not know ({_payloads()})",
        "friction x2": f"the truth's friction {FRICTION_SCALE:g} times the model's",
        "noise": f"measurement noise σ_q = {NOISE_STD_Q:g} rad, σ_q' = {NOISE_STD_QD:g} rad/s",
        "disturbance": f"a torque of {DISTURBANCE_SINE:.0%} of each joint's peak reference "
                       f"torque as a sine at {DISTURBANCE_FREQUENCY:g} rad/s plus a step of "
                       f"{DISTURBANCE_STEP:.0%} of it from half-way",
        "combined": "masses +20 %, the payload, friction x2 and the noise at once",
        "actuator": f"a real actuator: control at {1 / (CONTROL_EVERY * DT):g} Hz over the "
                    f"{1 / DT:g} Hz plant, a first-order torque lag of {ACTUATOR_BANDWIDTH:g} "
                    f"Hz, a {ENCODER_COUNTS.bit_length() - 1}-bit encoder and velocities from "
                    "its finite differences",
        POINT_TO_POINT: "the exact arm on a second reference: a minimum-jerk move over each "
                        "joint's swing (centre ± amplitude) in "
                        f"{POINT_TO_POINT_MOVE:.3g} s, a hold of {POINT_TO_POINT_HOLD:g} s, "
                        "and back, from rest at its start",
    }
    return ["conditions: " + "; ".join(f"{c} ({what[c]})" for c in conditions)]
