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

import time
from dataclasses import dataclass
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

from neurocore import _core, plotting, report
from neurocore.reproduce import u2_bound
from neurocore.scenario import Scenario
from neurocore.studies.common import StudyData, StudyResult
from neurocore.studies.gains import layer_limit
from neurocore.sweeps import sweep

#: the robots of the default run (names of :data:`neurocore.robots.ROBOTS`)
ROBOT_NAMES = ("ur5", "panda")

#: friction per unit of effort limit: viscous ν_i [N m s/rad] and Coulomb κ_i [N m] per N m
VISCOUS_PER_EFFORT = 0.01
COULOMB_PER_EFFORT = 0.02

#: the paper's network and controller matrices, as multiples of the identity
PAPER_A = -2.0
PAPER_LAMBDA = 1.0
PAPER_DELTA = 0.1


class StudyUnavailable(RuntimeError):
    """The robots study needs a RobotArm (Pinocchio) and the robots' URDFs; the message says
    which is missing."""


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
        """The largest abs(u2_i) the sliding term can give per joint [N m] (:func:`u2_bound`)."""
        return u2_bound(self.k, self.Pc)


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


# --- the runs -----------------------------------------------------------------------------------

#: what runs on each robot: (label, controller kind, boundary layer: the rule's or the paper's)
CASES = (
    ("pd", "pd", None),
    ("sliding", "sliding", "rule"),
    ("hybrid", "hybrid", "rule"),
    ("sliding, δ 0.1", "sliding", "paper"),
    ("hybrid, δ 0.1", "hybrid", "paper"),
)


def unavailable_reason() -> Optional[str]:
    """Why this study cannot run here (no RobotArm, no robot data), or None when it can."""
    from neurocore import robots

    try:
        robots._extension()
        robots.urdf_path(ROBOT_NAMES[0])
    except (robots.RobotSupportUnavailable, robots.RobotDataUnavailable) as err:
        return str(err)
    return None


def controller_config(d: RobotDesign, kind: str, layer: Optional[str] = None):
    """The n-joint controller config of one case: ``kind`` "pd", "sliding" or "hybrid",
    ``layer`` "rule" (δ of the design) or "paper" (δ = 0.1) for the sliding-mode ones; torque
    limits from the effort limits for every kind."""
    n = d.n_joints
    safety = _core.SafetyConfig(n, torque_limit=d.torque_limit)
    if kind == "pd":
        return _core.PDConfig(n, kp=d.kp, kd=d.kd, safety=safety)
    if kind not in ("sliding", "hybrid") or layer not in ("rule", "paper"):
        raise ValueError(f"no such case: kind {kind!r}, layer {layer!r}")
    config = _core.HybridConfig(n, k=d.k, delta=d.delta if layer == "rule" else d.delta_paper,
                             Qc=d.Qc, neural_term=kind == "hybrid", safety=safety)
    config.identifier.A = d.A
    config.identifier.Lambda = d.Lambda
    config.validate()
    return config


def measure(result) -> Dict[str, object]:
    """This study's numbers of one run beside SimResult.metrics(): per joint the peak abs(τ_i)
    over the logged samples, the share of ticks the torque limits clipped, and ‖W‖_F and
    ‖e‖ over time (every 10th logged sample), for the figures, and ‖W‖_F half-way through."""
    ticks = max(int(result.ticks), 1)
    step = 10
    w_norm = np.linalg.norm(result.W.reshape(len(result.t), -1), axis=1)
    return {
        "half_weight_norm": float(w_norm[len(w_norm) // 2]),  # to tell a plateau from a drift
        "peak_torque_per_joint": [float(v) for v in np.max(np.abs(result.tau), axis=0)],
        "torque_limited_share": result.flag_ticks.get("torque_limited", 0) / ticks,
        "series_t": result.t[::step].copy(),
        "series_w_norm": w_norm[::step],
        "series_e_norm": np.linalg.norm(result.q - result.q_ref, axis=1)[::step],
    }


def _row(robot: str, label: str, kind: str, d: RobotDesign, delta, m: Dict[str, object],
         duration: float) -> Dict[str, object]:
    peak = np.asarray(m["peak_torque_per_joint"]) / d.torque_limit
    switching = np.asarray(m["switching_frequency"], dtype=float)
    return {
        "robot": robot, "case": label, "controller": kind,
        "k": None if kind == "pd" else d.k, "delta": delta,
        "kp": d.kp if kind == "pd" else None, "kd": d.kd if kind == "pd" else None,
        "rms_tracking_error": m["rms_tracking_error"],
        "rms_per_joint": [float(v) for v in m["rms_tracking_error_per_joint"]],
        "max_tracking_error": m["max_tracking_error"],
        "peak_torque_over_limit": [float(v) for v in peak],
        "peak_torque_over_limit_max": float(peak.max()),
        "torque_limited_share": float(m["torque_limited_share"]),
        "switching_frequency": [float(v) for v in switching],
        "switching_frequency_max": float(switching.max()),
        "chattering": m["torque_variation"] / duration,
        "max_weight_norm": None if kind == "pd" else m["max_weight_norm"],
        "half_weight_norm": None if kind == "pd" else m["half_weight_norm"],
        "final_weight_norm": None if kind == "pd" else m["final_weight_norm"],
        "diverged": bool(m["diverged"]),
    }


def findings(rows, designs: Dict[str, RobotDesign]) -> list:
    """The finding for each robot, as the numbers of ``rows`` say it, good or bad for the
    paper's method."""
    out = []
    for robot, d in designs.items():
        by = {r["case"]: r for r in rows if r["robot"] == robot}
        pd_, sl, hy = by["pd"], by["sliding"], by["hybrid"]
        ranked = sorted(by.values(), key=lambda r: (r["diverged"], r["rms_tracking_error"]))
        words = [f"**{robot}**: lowest RMS error {ranked[0]['rms_tracking_error']:.3g} rad "
                 f"({ranked[0]['case']})."]
        ratio = hy["rms_tracking_error"] / pd_["rms_tracking_error"]
        words.append(f"Hybrid {hy['rms_tracking_error']:.3g} rad against PD "
                     f"{pd_['rms_tracking_error']:.3g} rad: "
                     + (f"{1 / ratio:.3g} times better." if ratio < 1 else
                        f"{ratio:.3g} times worse: here the paper's method does worse than PD."))
        alone = sl["rms_tracking_error"] / pd_["rms_tracking_error"]
        words.append(f"The sliding term alone ({sl['rms_tracking_error']:.3g} rad) is "
                     + (f"{1 / alone:.3g} times better than PD." if alone < 1 else
                        f"{alone:.3g} times worse than PD."))
        gain = sl["rms_tracking_error"] / hy["rms_tracking_error"]
        words.append(f"The neural term {'lowers' if gain > 1 else 'raises'} the sliding-only "
                     f"error by a factor {max(gain, 1 / gain):.3g} "
                     f"({sl['rms_tracking_error']:.3g} → {hy['rms_tracking_error']:.3g} rad).")
        bound = d.delta / d.Lambda.min()
        worst = hy["max_tracking_error"]  # max ‖e‖ after settling, ≥ every abs(e_i)
        verdict = "holds" if worst <= bound else "is exceeded"
        words.append(f"The layer's ultimate bound abs(e_i) ≤ δ/λ = {bound:.3g} rad {verdict}: "
                     f"the hybrid's max ‖e‖ after settling is {worst:.3g} rad.")
        paper = by["hybrid, δ 0.1"]
        words.append(
            f"With the paper's δ = {d.delta_paper:g} (below δ_dt = {d.delta_discrete:.3g}) the "
            f"hybrid's torque switches up to {paper['switching_frequency_max']:.3g} Hz (rule's "
            f"δ: {hy['switching_frequency_max']:.3g} Hz), chattering "
            f"{paper['chattering']:.3g} against {hy['chattering']:.3g} N m/s, RMS "
            f"{paper['rms_tracking_error']:.3g} rad"
            + (", and the run diverged." if paper["diverged"] else "."))
        limited = [r["case"] for r in by.values() if r["torque_limited_share"] > 0.01]
        if limited:
            words.append("Torque limits clip more than 1 % of the ticks for: "
                         + ", ".join(limited) + ".")
        if hy["max_weight_norm"] is not None:
            half, end = hy["half_weight_norm"], hy["final_weight_norm"]
            trend = ("still rising: the weight drift of the printed law (theory §7)"
                     if end > 1.05 * half else "level over the second half")
            words.append(f"‖W‖_F of the hybrid: from {d.n_joints} (W(0) = ones) to at most "
                         f"{hy['max_weight_norm']:.3g}, {half:.3g} half-way and {end:.3g} at the "
                         f"end, {trend}.")
        diverged = [r["case"] for r in by.values() if r["diverged"]]
        if diverged:
            words.append("Diverged: " + ", ".join(diverged) + ".")
        out.append(" ".join(words))
    return out


def _bars(ax, rows, robot: str, key: str, cases) -> None:
    """Grouped bars of a per-joint quantity: joints on x, one bar per case."""
    by = {r["case"]: r for r in rows if r["robot"] == robot}
    n = len(next(iter(by.values()))[key])
    width = 0.8 / len(cases)
    for j, case in enumerate(cases):
        ax.bar(np.arange(n) + (j - (len(cases) - 1) / 2) * width, by[case][key], width,
               label=case, color=f"C{j}")
    ax.set_xticks(np.arange(n), [f"{i + 1}" for i in range(n)])
    ax.set_xlabel("joint")
    ax.grid(alpha=0.3, axis="y", which="both")


def _figure(data: StudyData):
    rows, cfg = data.rows, data.settings
    names, cases = cfg["robots"], [c[0] for c in cfg["cases"]]
    fig, ax = plotting.new_figure(3, len(names), size=(6.5 * len(names), 11))
    ax = ax.reshape(3, len(names))
    for col, robot in enumerate(names):
        d = data.summary["designs"][robot]
        _bars(ax[0, col], rows, robot, "rms_per_joint", cases)
        ax[0, col].set_yscale("log")
        ax[0, col].axhline(d.delta / d.Lambda.min(), color="k", ls=":", lw=1,
                           label="δ/λ (rule's layer)")
        ax[0, col].set_ylabel("RMS tracking error [rad]")
        ax[0, col].set_title(f"{robot} ({d.n_joints} joints)")
        _bars(ax[1, col], rows, robot, "peak_torque_over_limit", cases)
        ax[1, col].axhline(1.0, color="k", ls="--", lw=1, label="effort limit")
        ax[1, col].set_ylabel("peak abs(τ_i) / effort limit")
        _bars(ax[2, col], rows, robot, "switching_frequency", cases)
        ax[2, col].set_yscale("symlog", linthresh=1.0)
        ax[2, col].set_ylabel("sign changes of τ_i per second [Hz]")
    for r in range(3):
        plotting.legend(ax[r, -1])
    fig.suptitle(f"PD, sliding-only and hybrid on {', '.join(names)}: gains by rule, "
                 f"{cfg['duration']:g} s runs, errors over t >= {cfg['settle_time']:g} s")
    return fig


def _series_figure(data: StudyData):
    cfg, series = data.settings, data.summary["series"]
    names, cases = cfg["robots"], [c for c in cfg["cases"]]
    fig, ax = plotting.new_figure(2, len(names), size=(6.5 * len(names), 7.5))
    ax = ax.reshape(2, len(names))
    for col, robot in enumerate(names):
        for j, (case, kind, _) in enumerate(cases):
            s = series[robot][case]
            ax[0, col].semilogy(s["t"], np.maximum(s["e_norm"], 1e-9), color=f"C{j}", lw=1,
                                label=case)
            if kind != "pd":
                ax[1, col].plot(s["t"], s["w_norm"], color=f"C{j}", lw=1,
                                ls="-" if kind == "hybrid" else "--", label=case)
        # the runs start on the reference: show the errors after settling, not the first ticks'
        after = [s["e_norm"][s["t"] >= cfg["settle_time"]] for s in series[robot].values()]
        low = min((a.min() for a in after if a.size), default=None)
        if low is not None:
            ax[0, col].set_ylim(bottom=max(low, 1e-12) / 3)
        ax[0, col].set_title(robot)
        ax[0, col].set_ylabel("‖q - q*‖ [rad]")
        ax[1, col].set_ylabel("‖W‖_F [rad/s²] (sliding: its identifier, unused)")
        ax[1, col].set_xlabel("t [s]")
        for a in ax[:, col]:
            a.grid(alpha=0.3, which="both")
    plotting.legend(ax[0, -1])
    plotting.legend(ax[1, -1])
    fig.suptitle("Tracking error and network weights over time")
    return fig


def write_robots(data: StudyData, out) -> Tuple[List, List[str]]:
    """robots.png, robots_time.png, robots.csv and robots.md into ``out``; returns
    (files, notes)."""
    out = report.prepare(out)
    cfg, designs = data.settings, data.summary["designs"]
    files = [report.save_figure(_figure(data), out / "robots.png"),
             report.save_figure(_series_figure(data), out / "robots_time.png"),
             report.write_csv(out / "robots.csv", data.rows)]
    notes = [
        f"{cfg['duration']:g} s runs at dt = {cfg['dt']:g} s (RK4), starting on the reference; "
        f"errors over t >= {cfg['settle_time']:g} s. Every gain comes from the rules below "
        "(neurocore.studies.robots), none tuned per robot: the reference is the mid-range pose "
        "plus 0.5 rad (at most half the room to the limits and half the speed limit) at 1 rad/s "
        "with phases i π/2; friction ν_i = 0.01 s/rad · τmax_i, κ_i = 0.02 τmax_i; torque "
        "limits = URDF effort limits; A = −2 I, Λ = I, Qc = I as in the paper; "
        f"k = {cfg['margin']:g} · λmax(Pc) · sup ‖d‖ (Theorem 2) with d = τ_ID(q*, q*', q*'') "
        "− (φ − A x*) along the reference; δ = max(0.1, 2 δ_dt), δ_dt = k λmax(Pc⁻¹) "
        "sup λmax(M⁻¹) dt / 2 the narrowest layer the step can carry; PD critically damped at "
        "10 rad/s on λmax(M(q_nom)), kd capped at 1/(dt sup λmax(M⁻¹)).",
    ]
    for d in designs.values():
        notes += list(design_notes(d))
    notes += findings(data.rows, designs)
    header = ["robot", "case", "δ", "RMS ‖e‖ [rad]", "RMS per joint [rad]",
              "peak abs(τ)/limit", "limited ticks", "switching max [Hz]", "chattering [N m/s]",
              "max ‖W‖_F", "diverged"]
    table = [[r["robot"], r["case"], r["delta"], r["rms_tracking_error"], r["rms_per_joint"],
              r["peak_torque_over_limit_max"], f"{100 * r['torque_limited_share']:.3g} %",
              r["switching_frequency_max"], r["chattering"], r["max_weight_norm"],
              r["diverged"]] for r in data.rows]
    files.append(report.write_markdown(out / "robots.md",
                                       "Study: the method on a 6- and a 7-joint arm", notes,
                                       header, table, files[:2]))
    return files, notes


def run_robots(*, robots: Sequence[str] = ROBOT_NAMES, duration: float = 10.0,
               settle_time: float = 2.0, dt: float = 1e-4, margin: float = 2.0,
               executor=None, progress: Optional[bool] = None) -> StudyData:
    """Every case of :data:`CASES` on every robot, gains by :func:`design`. Runs start on the
    reference (q(0) = q*(0), q'(0) = q*'(0)). ``summary["designs"]`` holds each robot's
    :class:`RobotDesign`, ``summary["series"][robot][case]`` its ‖e‖ and ‖W‖_F over time."""
    if not 0 <= settle_time < duration:
        raise ValueError(f"settle_time must be in [0, duration), got {settle_time!r}")
    robots = list(robots)
    if not robots:
        raise ValueError("robots must name at least one robot")
    reason = unavailable_reason()
    if reason is not None:
        raise StudyUnavailable(f"the robots study cannot run here: {reason}")
    designs, scenarios, keys = {}, [], []
    for robot in robots:
        arm = load_robot(robot)
        d = designs[robot] = design(arm, robot, horizon=duration, dt=dt, margin=margin)
        reference = _core.SinusoidReference(d.amplitude, d.frequency, d.phase, d.nominal)
        q0, qd0, _ = d.reference([0.0])
        for label, kind, layer in CASES:
            sim = _core.SimConfig(d.n_joints, dt=dt, duration=duration, log_every=10,
                               q0=q0[0], qd0=qd0[0])
            scenarios.append(Scenario(name=f"{robot}/{label}",
                                      controller=controller_config(d, kind, layer), arm=arm,
                                      reference=reference, sim=sim, settle_time=settle_time))
            keys.append((robot, label, kind, layer))
    runs = sweep(scenarios, executor, progress=progress, measure=measure)
    rows, series = [], {robot: {} for robot in robots}
    for (robot, label, kind, layer), it in zip(keys, runs):
        d = designs[robot]
        delta = None if kind == "pd" else (d.delta if layer == "rule" else d.delta_paper)
        rows.append(_row(robot, label, kind, d, delta, it.metrics, duration))
        series[robot][label] = {"t": it.metrics["series_t"], "e_norm": it.metrics["series_e_norm"],
                                "w_norm": it.metrics["series_w_norm"]}
    settings = dict(robots=robots, cases=CASES, duration=duration, settle_time=settle_time,
                    dt=dt, margin=margin)
    return StudyData(rows, {"designs": designs, "series": series}, settings)


def robots_study(out, *, robots: Sequence[str] = ROBOT_NAMES, duration: float = 10.0,
                 settle_time: float = 2.0, dt: float = 1e-4, margin: float = 2.0,
                 executor=None, progress: Optional[bool] = None) -> StudyResult:
    """:func:`run_robots`, then :func:`write_robots` into ``out``."""
    start = time.perf_counter()
    data = run_robots(robots=robots, duration=duration, settle_time=settle_time, dt=dt,
                      margin=margin, executor=executor, progress=progress)
    files, notes = write_robots(data, out)
    return StudyResult("robots", files, data.rows, data.summary, time.perf_counter() - start,
                       notes)
