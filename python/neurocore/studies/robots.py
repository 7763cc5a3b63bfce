"""Does the paper's method carry over to a 6- and a 7-joint arm? PD, sliding-only and hybrid
control of the UR5 and the Panda (``neurocore.robots``, Pinocchio) tracking a joint-space
sinusoid around a nominal pose, every gain from a rule written down here, none tuned per robot.

The rules, applied by :func:`design` to any ``RobotArm``:

- **Nominal pose**: the middle of each joint's position limits (the UR5's joints, limited to
  ±2π or ±π, sit at 0: its zero pose, the arm stretched out level; the Panda's at
  (0, 0, 0, −1.57, 0, 1.87, 0), near its usual ready pose).
- **Reference**: q*_i = q_nom,i + a_i sin(ω t + i π/2), the paper's (sin t, cos t) pattern
  continued over the joints, ω = 1 rad/s as in the paper, a_i = min(0.5 rad, f h_i, f v_i / ω)
  with h_i the half range of the position limits, v_i the speed limit and f = 1/2, so that q*
  and q*' stay inside the limits with a factor 2 to spare.
- **Friction** (the URDFs give none: zero on the UR5, damping 0.003 on the Panda): per joint
  ν_i = 0.01 s/rad · τmax_i viscous and κ_i = 0.02 τmax_i Coulomb, τmax_i the effort limit.
- **Torque limits**: the URDF effort limits, for every controller.
- **Sliding gain** (Theorem 2): the paper's A = −2 I, Λ = I and Qc = I, Pc from
  Aᵀ Pc + Pc A = −Qc, and k = margin · λmax(Pc) · sup_t ‖d(t)‖ with margin 2, where
  d(t) = τ_ID(q*, q*', q*'') − (φ − A x*) is the torque the sliding term has to supply for the
  arm to follow q* exactly (inverse dynamics: inertia, Coriolis, gravity and friction, less
  the sliding-only u1), evaluated along the reference over the run.
- **Boundary layer**: δ = max(0.1, 2 δ_dt), where δ_dt = k λmax(Pc⁻¹) sup λmax(M⁻¹) dt / 2 is
  the width below which the layer's gain is too fast for the control step (the gains study's
  discrete-time limit, with the arm's smallest inertia along the reference). The paper's
  δ = 0.1 is run too, to show what happens below that limit.
- **PD** (one kp and kd for every joint, as eq. (36) has): critically damped at
  ω_pd = 10 rad/s on the heaviest inertia m = λmax(M(q_nom)): kp = ω_pd² m, kd = 2 ω_pd m, with
  kd capped at 1 / (dt sup λmax(M⁻¹)), half its discrete-time limit, and ω_pd lowered to match.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Dict, Optional, Sequence, Tuple

import numpy as np

from neurocore import _core
from neurocore.studies.gains import layer_limit

#: the robots of the default run (names of :data:`neurocore.robots.ROBOTS`)
ROBOT_NAMES = ("ur5", "panda")

#: friction per unit of effort limit: viscous ν_i [N m s/rad] and Coulomb κ_i [N m] per N m
VISCOUS_PER_EFFORT = 0.01
COULOMB_PER_EFFORT = 0.02

#: the paper's network and controller matrices, as multiples of the identity
PAPER_A = -2.0
PAPER_LAMBDA = 1.0
PAPER_DELTA = 0.1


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

    def reference(self, t) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
        """q*, q*', q*'' at the times t, each (len(t), n)."""
        return reference_samples(self.nominal, self.amplitude, self.frequency, self.phase, t)

    def sliding_capacity(self) -> np.ndarray:
        """The largest abs(u2_i) the sliding term can give, k (Pc⁻¹)_ii per joint [N m]."""
        return self.k * np.diag(np.linalg.inv(self.Pc))


def nominal_pose(arm) -> np.ndarray:
    """The middle of each joint's position limits (n,)."""
    limits = np.asarray(arm.position_limits, dtype=float)
    return (limits[:, 0] + limits[:, 1]) / 2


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
    (len(t), n): the design's view of the SinusoidReference the runs use."""
    t = np.atleast_1d(np.asarray(t, dtype=float))[:, None]
    angle = frequency * t + phase
    s, c = np.sin(angle), np.cos(angle)
    return offset + amplitude * s, amplitude * frequency * c, -amplitude * frequency**2 * s


def sliding_u1(q, qd, qdd, A: np.ndarray, Lambda: np.ndarray) -> np.ndarray:
    """u1 of the sliding-only controller on the reference, φ − A x* with x* = q*' + Λ q* and
    φ = q*'' + Λ q*' (docs/theory.md section 4), rows of (len(t), n)."""
    x_star = qd + Lambda * q
    phi = qdd + Lambda * qd
    return phi - x_star @ np.asarray(A).T


def mismatch(arm, q, qd, qdd, A: np.ndarray, Lambda: np.ndarray) -> np.ndarray:
    """d = τ_ID(q*, q*', q*'') − u1 along the reference, (len(t), n) [N m]: the torque the
    sliding term has to supply so that the arm follows q* exactly."""
    tau = np.array([arm.inverse_dynamics(a, b, c) for a, b, c in zip(q, qd, qdd)])
    return tau - sliding_u1(q, qd, qdd, A, Lambda)


def friction_rule(effort_limits) -> Dict[str, list]:
    """The study's friction for a robot with these effort limits, as ``robots.load`` takes it."""
    effort = np.asarray(effort_limits, dtype=float)
    return dict(nu=list(VISCOUS_PER_EFFORT * effort), kappa=list(COULOMB_PER_EFFORT * effort))


def load_robot(name: str):
    """The named robot of :mod:`neurocore.robots` with the study's friction."""
    from neurocore import robots

    return robots.load(name, friction=friction_rule(robots.load(name).effort_limits))


def design(arm, robot: Optional[str] = None, *, horizon: float = 10.0, dt: float = 1e-4,
           margin: float = 2.0, layer_margin: float = 2.0, delta_paper: float = PAPER_DELTA,
           pd_bandwidth: float = 10.0, amplitude: float = 0.5, frequency: float = 1.0,
           limit_fraction: float = 0.5, grid_step: float = 2e-3) -> RobotDesign:
    """The study's reference and gains for ``arm`` (a ``RobotArm``), by the rules of this
    module's docstring; the reference is examined every ``grid_step`` seconds over
    ``[0, horizon]`` (at least one period)."""
    for name, value in (("horizon", horizon), ("dt", dt), ("margin", margin),
                        ("layer_margin", layer_margin), ("delta_paper", delta_paper),
                        ("pd_bandwidth", pd_bandwidth), ("frequency", frequency),
                        ("grid_step", grid_step)):
        if not (np.isfinite(value) and value > 0):
            raise ValueError(f"{name} must be positive and finite, got {value!r}")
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
    d_sup = float(np.linalg.norm(d, axis=1).max())
    k = margin * float(np.linalg.eigvalsh(Pc).max()) * d_sup

    m_inv_max = max(1.0 / np.linalg.eigvalsh(arm.mass_matrix(x)).min() for x in q)
    delta_discrete = layer_limit(k, Pc, m_inv_max, dt)

    m_heavy = float(np.linalg.eigvalsh(arm.mass_matrix(nominal)).max())
    omega_pd = min(pd_bandwidth, 1.0 / (dt * m_inv_max) / (2 * m_heavy))  # the kd cap
    return RobotDesign(
        robot=robot or arm.name, joint_names=tuple(arm.joint_names), dt=dt, horizon=span,
        nominal=nominal, amplitude=a, frequency=omega, phase=phase,
        nu=np.asarray(arm.config.nu, dtype=float), kappa=np.asarray(arm.config.kappa, dtype=float),
        torque_limit=np.asarray(arm.effort_limits, dtype=float),
        A=A, Lambda=Lambda, Qc=Qc, Pc=Pc, d_sup=d_sup, d_sup_per_joint=np.abs(d).max(axis=0),
        gravity_sup=float(max(np.linalg.norm(arm.gravity(x)) for x in q)),
        friction_sup=float(max(np.linalg.norm(arm.friction(v)) for v in qd)),
        margin=margin, k=k, m_inv_max=float(m_inv_max), delta_discrete=delta_discrete,
        delta_paper=delta_paper, delta=max(delta_paper, layer_margin * delta_discrete),
        m_heavy=m_heavy,
        pd_bandwidth=float(omega_pd), kp=float(omega_pd**2 * m_heavy),
        kd=float(2 * omega_pd * m_heavy))


def design_notes(d: RobotDesign) -> Sequence[str]:
    """What :func:`design` chose for one robot, in words and numbers, for the summary."""
    return [
        f"**{d.robot}** ({d.n_joints} joints): nominal pose {_vec(d.nominal)} rad, amplitudes "
        f"{_vec(d.amplitude)} rad at {d.frequency[0]:g} rad/s; effort limits "
        f"{_vec(d.torque_limit)} N m; friction ν = {_vec(d.nu)} N m s/rad, "
        f"κ = {_vec(d.kappa)} N m.",
        f"Along the reference: sup ‖d‖ = {d.d_sup:.3g} N m (per joint {_vec(d.d_sup_per_joint)}),"
        f" of which gravity sup ‖G‖ = {d.gravity_sup:.3g} N m and friction sup ‖F‖ = "
        f"{d.friction_sup:.3g} N m; λmax(Pc) = {np.linalg.eigvalsh(d.Pc).max():.3g}, so "
        f"k = {d.margin:g} · λmax(Pc) · sup ‖d‖ = {d.k:.3g} (abs(u2_i) up to "
        f"{d.sliding_capacity().max():.3g} N m).",
        f"sup λmax(M⁻¹) = {d.m_inv_max:.3g} /(kg m²): the layer needs δ > δ_dt = "
        f"{d.delta_discrete:.3g} at dt = {d.dt:g} s, so δ = {d.delta:.3g} (the paper's "
        f"{d.delta_paper:g} is {'above' if d.delta_paper > d.delta_discrete else 'below'} "
        f"δ_dt). PD: kp = {d.kp:.3g}, "
        f"kd = {d.kd:.3g} (ω_pd = {d.pd_bandwidth:.3g} rad/s on λmax(M(q_nom)) = "
        f"{d.m_heavy:.3g} kg m²).",
    ]


def _vec(v) -> str:
    return "(" + ", ".join(f"{x:.3g}" for x in np.asarray(v).ravel()) + ")"
