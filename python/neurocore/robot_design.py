"""The gain design rule for a robot of n joints: a reference it can follow and every controller
kind's gains, from the arm's own model (docs/robots.md, "Gains by rule"). ``Scenario.paper(kind,
arm=robot)`` uses it for a robot of n != 2 joints; :func:`design` gives it to you.

The rule, applied by :func:`design` to a ``RobotArm`` (anything with ``position_limits``,
``velocity_limits``, ``effort_limits``, ``mass_matrix``, ``inverse_dynamics``, ``gravity`` and
``friction``; a MujocoArm has no inverse dynamics here, so it keeps Scenario.paper's constant
hold):

- **Nominal pose**: the middle of each joint's position limits (0 for a joint without two
  finite ones, or 1 inside its one finite limit). The UR5's joints, limited to ±2π or ±π, sit
  at 0 (its zero pose, the arm stretched out level); the Panda's at
  (0, 0, 0, −1.57, 0, 1.87, 0).
- **Reference**: q*_i = q_nom,i + a_i sin(ω t + i π/2), the paper's (sin t, cos t) pattern
  continued over the joints, ω = 1 rad/s as in the paper, a_i = min(0.5 rad, f h_i, f v_i / ω)
  with h_i the distance to the nearer position limit, v_i the speed limit and f = 1/2, so that
  q* and q*' stay inside the limits with a factor 2 to spare.
- **Sliding gain** (Theorem 2): the paper's A = −2 I, Λ = I and Qc = I, Pc from
  Aᵀ Pc + Pc A = −Qc, and k = margin · λmax(Pc) · sup_t ‖d(t)‖ with margin 2, where
  d(t) = τ_ID(q*, q*', q*'') − (φ − A x*) is the torque the sliding term has to supply for the
  arm to follow q* exactly (inverse dynamics: inertia, Coriolis, gravity and the arm's friction,
  less the sliding-only u1), sampled along the reference over [0, horizon] (at least a period).
- **Boundary layer**: δ = max(0.1, 2 δ_dt), where δ_dt = k λmax(Pc⁻¹) sup λmax(M⁻¹) dt / 2 is
  the width below which the layer's gain is too fast for the control step (the gains study's
  discrete-time limit, with the arm's smallest inertia along the reference).
- **PD** (one kp and kd for every joint, as eq. (36) has): critically damped at
  ω_pd = 10 rad/s on the heaviest inertia m = λmax(M(q_nom)): kp = ω_pd² m, kd = 2 ω_pd m, with
  kd capped at 1 / (dt sup λmax(M⁻¹)), half its discrete-time limit, and ω_pd lowered to match.
- **The model-based baselines** at the same closed loop, a double pole at ω_pd
  (e'' + 2 ω_pd e' + ω_pd² e = 0 on the heaviest inertia): PD + gravity the PD gains (gravity
  compensated, the rest is that PD); computed torque kp = ω_pd², kd = 2 ω_pd on every joint (it
  cancels M, so its gains are accelerations); Slotine-Li Λ = ω_pd and k = ω_pd m, so that
  s = e' + Λ e decays at k / m = ω_pd and e follows s at Λ = ω_pd: the same double pole.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional, Tuple

import numpy as np

from neurocore import _core, registry

__all__ = ["RobotDesign", "SCENARIO_GRID_STEP", "design", "designable", "scenario_design",
           "layer_limit", "mismatch", "nominal_pose", "reference_amplitudes", "reference_samples",
           "sliding_u1", "PAPER_A", "PAPER_LAMBDA", "PAPER_DELTA"]

#: the paper's network and controller matrices, as multiples of the identity
PAPER_A = -2.0
PAPER_LAMBDA = 1.0
PAPER_DELTA = 0.1

#: [s] how finely :func:`scenario_design` samples the reference (design()'s grid_step)
SCENARIO_GRID_STEP = 2e-2

# what design() asks of an arm
_NEEDS = ("position_limits", "velocity_limits", "effort_limits", "mass_matrix",
          "inverse_dynamics", "gravity", "friction", "joint_names")


def designable(arm) -> bool:
    """Whether :func:`design` can size ``arm``: it has the limits and the model the rule reads
    (a RobotArm does; a MujocoArm, without inverse dynamics, and ArmParams do not)."""
    return all(hasattr(arm, name) for name in _NEEDS)


def u2_bound(k: float, Pc) -> np.ndarray:
    """The largest abs(u2_i) that u2 = -k Pc⁻¹ sw can give with every abs(sw_j) <= 1, per joint:
    k Σ_j abs((Pc⁻¹)_ij) [N m]; k / Pc_ii for a diagonal Pc (the paper's Pc = I/4: 4k). Here,
    below Scenario, so that the gain rule needs nothing of the paper's reproduction (which
    re-exports it as neurocore.reproduce.u2_bound)."""
    return k * np.abs(np.linalg.inv(np.asarray(Pc, dtype=float))).sum(axis=1)


@dataclass(frozen=True, eq=False)
class RobotDesign:
    """Everything :func:`design` chose for one robot, and the numbers it chose it from.
    Vectors are per joint (n,), matrices (n, n)."""

    robot: str
    joint_names: Tuple[str, ...]
    dt: float  # control and integration step [s]
    horizon: float  # the reference is examined over [0, horizon] [s]
    # reference q*_i = nominal_i + amplitude_i sin(frequency_i t + phase_i)
    nominal: np.ndarray
    amplitude: np.ndarray
    frequency: np.ndarray
    phase: np.ndarray
    # the plant
    nu: np.ndarray
    kappa: np.ndarray
    torque_limit: np.ndarray
    # sliding gain
    A: np.ndarray
    Lambda: np.ndarray  # the diagonal of Λ
    Qc: np.ndarray
    Pc: np.ndarray
    d_sup: float  # sup_t ‖d(t)‖ [N m]
    d_sup_per_joint: np.ndarray  # sup_t abs(d_i(t)) [N m]
    gravity_sup: float  # sup_t ‖G(q*(t))‖ [N m]
    friction_sup: float  # sup_t ‖F(q*'(t))‖ [N m]
    margin: float
    k: float
    # boundary layer
    m_inv_max: float  # sup_t λmax(M(q*(t))⁻¹) [1/(kg m²)]
    delta_discrete: float
    delta_paper: float  # the paper's layer, run beside the rule's
    delta: float
    # PD
    m_heavy: float  # λmax(M(q_nom)) [kg m²]
    pd_bandwidth: float  # ω_pd actually used [rad/s]
    kp: float
    kd: float

    @property
    def n_joints(self) -> int:
        return len(self.nominal)

    # the baselines at PD's closed loop (the module's docstring): derived, not chosen
    @property
    def computed_torque_kp(self) -> float:
        """ω_pd² [1/s²]: computed torque cancels M, so its gains are accelerations."""
        return self.pd_bandwidth**2

    @property
    def computed_torque_kd(self) -> float:
        """2 ω_pd [1/s]."""
        return 2 * self.pd_bandwidth

    @property
    def slotine_li_Lambda(self) -> float:
        """ω_pd [1/s]: e follows s = e' + Λ e at ω_pd."""
        return self.pd_bandwidth

    @property
    def slotine_li_k(self) -> float:
        """ω_pd m [N m s/rad]: s decays at k / m = ω_pd on the heaviest inertia."""
        return self.pd_bandwidth * self.m_heavy

    def reference(self, t) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
        """q*, q*', q*'' at the times t, each (len(t), n)."""
        return reference_samples(self.nominal, self.amplitude, self.frequency, self.phase, t)

    def sinusoid(self) -> _core.SinusoidReference:
        """The reference as the SinusoidReference a run follows."""
        return _core.SinusoidReference(self.amplitude, self.frequency, self.phase, self.nominal)

    def start(self) -> Tuple[np.ndarray, np.ndarray]:
        """(q0, qd0) = (q*(0), q*'(0)): a run that starts on the reference."""
        q, qd, _ = self.reference([0.0])
        return q[0], qd[0]

    def sliding_capacity(self) -> np.ndarray:
        """The largest abs(u2_i) the sliding term can give per joint [N m]
        (:func:`u2_bound`)."""
        return u2_bound(self.k, self.Pc)

    def apply(self, config) -> None:
        """Set the rule's gains on ``config`` in place, whichever controller type it is
        (any type of :data:`neurocore.registry.CONTROLLER_TYPES`, of n_joints joints: the
        type's ``design_gains`` says which gains): its safety, identifier, Gamma and presets
        are left as they are."""
        n = self.n_joints
        if config.n_joints != n:
            raise ValueError(f"the design is for {n} joints, the config has {config.n_joints}")
        try:
            ctype = registry.type_of(config)
        except TypeError:
            ctype = None
        if ctype is None or ctype.design_gains is None:
            raise TypeError(f"the design has no gains for a {type(config).__name__}")
        ctype.design_gains(self, config)


def nominal_pose(arm) -> np.ndarray:
    """The middle of each joint's position limits (n,). A joint without two finite limits (a
    continuous one has no middle) sits at 0, moved to 1 (rad or m) inside its finite limit if 0
    is not that far inside it, so that the reference has room."""
    limits = np.asarray(arm.position_limits, dtype=float)
    bounded = np.isfinite(limits).all(axis=1)
    pose = np.clip(0.0, limits[:, 0] + 1.0, limits[:, 1] - 1.0)
    pose[bounded] = (limits[bounded, 0] + limits[bounded, 1]) / 2
    return pose


def reference_amplitudes(arm, nominal: np.ndarray, frequency: np.ndarray, *,
                         amplitude: float = 0.5, limit_fraction: float = 0.5) -> np.ndarray:
    """a_i = min(amplitude, f h_i, f v_i / ω_i): h_i the distance from the nominal pose to the
    nearer position limit, v_i the speed limit, f = limit_fraction (n,)."""
    if not 0 < limit_fraction <= 1:
        raise ValueError(f"limit_fraction must be in (0, 1], got {limit_fraction!r}")
    if not (np.isfinite(amplitude) and amplitude > 0):
        raise ValueError(f"amplitude must be positive and finite, got {amplitude!r}")
    limits = np.asarray(arm.position_limits, dtype=float)
    room = np.minimum(nominal - limits[:, 0], limits[:, 1] - nominal)
    if np.any(room <= 0):
        raise ValueError(f"the nominal pose {nominal} is not inside the position limits")
    speed = np.asarray(arm.velocity_limits, dtype=float)
    return np.minimum(amplitude, limit_fraction * np.minimum(room, speed / frequency))


def reference_samples(offset, amplitude, frequency, phase, t):
    """q* = offset + a sin(ω t + φ) and its first two derivatives at the times t, each
    (len(t), n): sampled from the SinusoidReference the runs use."""
    reference = _core.SinusoidReference(amplitude, frequency, phase, offset)
    samples = [reference.sample(ti) for ti in np.atleast_1d(np.asarray(t, dtype=float))]
    return tuple(np.array([getattr(x, name) for x in samples]) for name in ("q", "qd", "qdd"))


def sliding_u1(q, qd, qdd, A: np.ndarray, Lambda: np.ndarray) -> np.ndarray:
    """u1 of the sliding-only controller on the reference, φ − A x* with x* = q*' + Λ q* and
    φ = q*'' + Λ q*' (docs/theory.md section 4), rows of (len(t), n): the C++ controller's u1,
    which does not depend on the measurement (the reference is passed as one)."""
    q, qd, qdd = (np.atleast_2d(np.asarray(x, dtype=float)) for x in (q, qd, qdd))
    n = q.shape[1]
    config = _core.HybridConfig(n, neural_term=False)
    config.identifier.A = A
    config.identifier.Lambda = Lambda
    controller = _core.HybridController(config)
    return np.array([controller.step(a, b, _core.ReferenceSample(n, q=a, qd=b, qdd=c), 1e-4).u1
                     for a, b, c in zip(q, qd, qdd)])


def mismatch(arm, q, qd, qdd, A: np.ndarray, Lambda: np.ndarray) -> np.ndarray:
    """d = τ_ID(q*, q*', q*'') − u1 along the reference, (len(t), n) [N m]: the torque the
    sliding term has to supply so that the arm follows q* exactly."""
    tau = np.array([arm.inverse_dynamics(a, b, c) for a, b, c in zip(q, qd, qdd)])
    return tau - sliding_u1(q, qd, qdd, A, Lambda)


def layer_limit(k: float, Pc: np.ndarray, m_inv_max: float, dt: float) -> float:
    """k λmax(Pc⁻¹) m_inv_max dt / 2: the δ below which the boundary layer's gain
    (k/δ) λmax(Pc⁻¹), acting through an inverse inertia up to m_inv_max = sup λmax(M⁻¹), is too
    fast for an explicit step of dt (see :func:`neurocore.studies.gains.discrete_gain_limit`)."""
    pc_inv = np.linalg.eigvalsh(np.linalg.inv(np.asarray(Pc, dtype=float))).max()
    return float(k * pc_inv * m_inv_max * dt / 2)


def design(arm, robot: Optional[str] = None, *, horizon: float = 10.0, dt: float = 1e-4,
           margin: float = 2.0, layer_margin: float = 2.0, delta_paper: float = PAPER_DELTA,
           pd_bandwidth: float = 10.0, amplitude: float = 0.5, frequency: float = 1.0,
           limit_fraction: float = 0.5, grid_step: float = 2e-3) -> RobotDesign:
    """The reference and gains for ``arm`` (a ``RobotArm``; see :func:`designable`) by the
    rule of this module's docstring, for a control step ``dt``; the reference is examined every
    ``grid_step`` seconds over ``[0, horizon]`` (at least one period). ``robot`` names it
    (default ``arm.name``). Every number is checked: ValueError naming the bad one."""
    for name, value in (("horizon", horizon), ("dt", dt), ("margin", margin),
                        ("layer_margin", layer_margin), ("delta_paper", delta_paper),
                        ("pd_bandwidth", pd_bandwidth), ("frequency", frequency),
                        ("grid_step", grid_step)):
        try:  # a string or None is a bad number too, named like the others
            good = np.isfinite(float(value)) and value > 0
        except (TypeError, ValueError):
            good = False
        if not good:
            raise ValueError(f"{name} must be positive and finite, got {value!r}")
    if not designable(arm):
        missing = [name for name in _NEEDS if not hasattr(arm, name)]
        raise ValueError(f"a {type(arm).__name__} cannot be designed for: it has no "
                         f"{', '.join(missing)} (the rule needs a RobotArm's model)")
    n = arm.n_joints
    nominal = nominal_pose(arm)
    omega = np.full(n, float(frequency))
    a = reference_amplitudes(arm, nominal, omega, amplitude=amplitude,
                             limit_fraction=limit_fraction)
    phase = np.arange(n) * np.pi / 2
    span = max(horizon, 2 * np.pi / omega.min())
    t = np.linspace(0.0, span, int(np.ceil(span / grid_step)) + 1)
    q, qd, qdd = reference_samples(nominal, a, omega, phase, t)

    A, Lambda, Qc = PAPER_A * np.eye(n), np.full(n, PAPER_LAMBDA), np.eye(n)
    Pc = _core.solve_lyapunov(A, Qc)
    d = mismatch(arm, q, qd, qdd, A, Lambda)
    _check_model(arm, "inverse dynamics along the reference", d)
    d_sup = float(np.linalg.norm(d, axis=1).max())
    k = margin * float(np.linalg.eigvalsh(Pc).max()) * d_sup

    m_inv_max = max(1.0 / _inertia_eigenvalues(arm, x).min() for x in q)
    delta_discrete = layer_limit(k, Pc, m_inv_max, dt)

    m_heavy = float(_inertia_eigenvalues(arm, nominal).max())
    omega_pd = min(pd_bandwidth, 1.0 / (dt * m_inv_max) / (2 * m_heavy))  # the kd cap
    config = getattr(arm, "config", None)
    return RobotDesign(
        robot=robot or getattr(arm, "name", type(arm).__name__),
        joint_names=tuple(arm.joint_names), dt=dt, horizon=span,
        nominal=nominal, amplitude=a, frequency=omega, phase=phase,
        nu=np.asarray(getattr(config, "nu", np.zeros(n)), dtype=float),
        kappa=np.asarray(getattr(config, "kappa", np.zeros(n)), dtype=float),
        torque_limit=np.asarray(arm.effort_limits, dtype=float),
        A=A, Lambda=Lambda, Qc=Qc, Pc=Pc, d_sup=d_sup, d_sup_per_joint=np.abs(d).max(axis=0),
        gravity_sup=float(max(np.linalg.norm(arm.gravity(x)) for x in q)),
        friction_sup=float(max(np.linalg.norm(arm.friction(v)) for v in qd)),
        margin=margin, k=k, m_inv_max=float(m_inv_max), delta_discrete=delta_discrete,
        delta_paper=delta_paper, delta=max(delta_paper, layer_margin * delta_discrete),
        m_heavy=m_heavy,
        pd_bandwidth=float(omega_pd), kp=float(omega_pd**2 * m_heavy),
        kd=float(2 * omega_pd * m_heavy))


#: a config value beyond this magnitude is named as a suspect when the model overflows
_ABSURD = 1e6


def _suspects(arm) -> str:
    """The fields of the arm's config with a non-finite or absurd (> 1e6) magnitude, as
    ``Type.field = value``; the fields to look at when its model is not finite."""
    config = getattr(arm, "config", None)
    state = getattr(config, "__getstate__", lambda: {})()
    found = []
    for name, value in (state.items() if isinstance(state, dict) else ()):
        try:
            values = np.asarray(value, dtype=float)
        except (TypeError, ValueError):
            continue
        if values.size and not np.all(np.abs(values[np.isfinite(values) | np.isnan(values)])
                                      <= _ABSURD):
            found.append(f"{type(config).__name__}.{name} = {np.asarray(value).tolist()}")
    return "; ".join(found)


def _check_model(arm, what: str, values, at=None) -> None:
    """ValueError naming the arm's suspect fields when its model gives non-finite ``values``
    (an absurd payload offset or mass overflows the inertias), instead of NumPy's LinAlgError
    or NaN gains further on."""
    if np.all(np.isfinite(values)):
        return
    suspects = _suspects(arm)
    where = "" if at is None else f" at q = {np.asarray(at).tolist()}"
    raise ValueError(
        f"design: the {type(arm).__name__}'s {what}{where} is not finite: "
        + (f"{suspects} is out of range (its model overflows)" if suspects else
           "a parameter of its model is out of range")
    )


def _inertia_eigenvalues(arm, q) -> np.ndarray:
    """The eigenvalues of M(q), checked: finite and positive (a mass matrix is positive
    definite), else ValueError naming the arm's suspect fields."""
    M = np.asarray(arm.mass_matrix(q), dtype=float)
    _check_model(arm, "mass matrix", M, at=q)
    eigenvalues = np.linalg.eigvalsh(M)
    if not np.all(np.isfinite(eigenvalues)) or eigenvalues.min() <= 0:
        suspects = _suspects(arm)
        raise ValueError(f"design: the {type(arm).__name__}'s mass matrix at q = "
                         f"{np.asarray(q).tolist()} is not positive definite"
                         + (f": {suspects} is out of range" if suspects else ""))
    return eigenvalues


def scenario_design(arm, dt: float = 1e-4) -> RobotDesign:
    """The design ``Scenario.paper(kind, arm=robot)`` uses for a control step ``dt``:
    :func:`design` over one period of the reference (it is periodic, ω = 1 rad/s: one period
    holds every value the sups can take, so the design does not depend on the run's duration),
    sampled every :data:`SCENARIO_GRID_STEP` = 0.02 s. That is 314 samples, a tenth of the
    study's 2 ms grid and ~0.07 s on the UR5; the sups (k, δ, the kd cap) are within 1e-5 of a
    100 times finer grid's on the UR5 and the Panda."""
    return design(arm, dt=dt, horizon=2 * np.pi, grid_step=SCENARIO_GRID_STEP)
