"""The test oracle: two independent re-implementations of neurocore's closed loop, written from
the maths of docs/theory.md (sections 2-5 and 9.2), not from the C++.

They exist to check the C++ simulator (tests/python/test_against_numpy.py, which imports this
module from its own folder) and to measure what the C++ core buys (bench/compare.py). Everything
is computed here: M, V, G, F of the arm (section 2), σ and the identifier with its learning law
and dead zone (section 3), the Riccati solution P from the stable invariant subspace of the
Hamiltonian (SciPy's ordered Schur form), the Lyapunov solutions (Remark 2's P and the
controller's Pc, SciPy), the hybrid and PD laws (section 4).

Discretization (section 9.2, as neurocore's simulator does it): at tick k (t_k = k dt)

1. q̄_k = q'_k + Λ q_k from the true state (no noise here), reference sample q*(t_k);
2. the controller computes its torque from the state at t_k (hybrid: u1 with W_k σ_k, u2) and
   clips it to ±torque_limit: τ_k. u1 and u2 are logged as computed, τ_k after clipping;
3. the identifier (the hybrid controller's own, or the observer beside PD) takes one explicit-
   Euler step on q̄_k and the applied (clipped) τ_k, learning gated by the dead zone s_k;
4. the plant advances by one classic RK4 step with τ_k + d(t_k) held over [t_k, t_k + dt]: the
   external disturbance d is evaluated once, at t_k, and the identifier never sees it.

The logged q, q', x̂, W are those at t_k, before the tick advances them. Coulomb friction is
κ sign(q') with sign(0) = 0. Series-parallel structure: σ = σ(q̄_k) in the identifier, and in
the controller's u1 = φ - A x* - W_k σ(q̄_k) by default (u1_regressor "identifier"), or
u1 = φ - A x* - W_k σ(x̂_k) as theory.md section 4 prints it (u1_regressor "xhat"); for the
parallel structure both are σ(x̂_k).

Not covered: measurement noise, the random disturbance, measurement faults and the fault
torque, leakage and the weight cap, the smooth friction model, the semi-implicit integrator.

    numpy_loop(duration=1.0, dt=1e-4, log_every=1, **params) -> dict
    python_loop(duration=1.0, dt=1e-4, log_every=1, **params) -> dict
    design(**params) -> Design  (the solved matrices a run uses: P, K̄, Pc, k Pc⁻¹, threshold)

params are the fields of Params (all keyword, all optional; the defaults are the paper's):

    controller   "hybrid" (u = u1 + u2 with the controller's own identifier) or "pd"
                 (τ = -kp (q - q*) - kd (q' - q*') with the identifier observing on the side:
                 the paper's identification experiment)
    switching    "boundary_layer" (sat(Δ*/δ), eq. 35) or "sign" (sign(Δ*), eq. 34); hybrid only
    structure    "parallel" (σ(x̂)) or "series_parallel" (σ(q̄))
    u1_regressor "identifier" (u1's W σ with the identifier's σ) or "xhat" (W σ(x̂) always)
    gain_source  "direct" (K̄ = K_bar) or "solved" (K̄ = K P, P from the Riccati equation
                 Aᵀ P + P A + P R P + Q = 0 (parallel) or Aᵀ P + P A = -Q (series-parallel),
                 R = W̄ + Λf⁻¹, Q = Q0 + Dσ)
    neural_term  False: u1 = φ - A x* (the sliding-mode compensator alone)
    k, delta     sliding-mode gain and boundary-layer width; Qc: Aᵀ Pc + Pc A = -Qc
    kp, kd       the PD gains
    m_load       point payload at the tip of link 2 [kg]
    torque_limit |τ_i| ≤ torque_limit_i (a scalar or a pair; inf is off)
    disturbance  a Disturbance (or a dict of its fields): constant, sine_amplitude ∘
                 sin(sine_frequency t), step from step_time on
    A, Lambda, K_bar, K, W_bar, Lambda_f, D_sigma, Q0, eta_bar, xhat0, W0   the identifier's

The returned dict holds NumPy arrays named like neurocore's SimLog, one row per logged tick:
t (N,), q, qd, q_ref, qd_ref, tau, u1, u2, xhat, qbar (N, 2), W (N, 2, 2), s (N,), and the float
torque_variation (Σ over every tick of Σ_i |τ_i(t_k) - τ_i(t_k-1)|). u1 = u2 = 0 under PD.

numpy_loop keeps vectors and matrices in NumPy arrays (M q'' = b by np.linalg.solve, the terms
of M, V, G as printed in theory.md) and loops over ticks in Python; python_loop uses only Python
floats and `math` (Cramer's rule, the constant parts of M folded once per run), NumPy only to
set up and to pack the result. python_loop is over ten times faster (about 15-20 µs a tick).
"""

from __future__ import annotations

import math
from array import array
from dataclasses import dataclass, field
from typing import Tuple, Union

import numpy as np
import scipy.linalg

# theory.md section 2, the paper's arm (ArmParams defaults); the payload m_L is a parameter
M1, M2, L1, L2, R1, R2, GRAV = 0.8, 2.3, 1.0, 1.0, 0.5, 0.5, 9.81
NU = (0.4, 0.4)
KAPPA = (0.8, 0.8)
SIG_A, SIG_B, SIG_C = 2.0, 2.0, 0.5  # σ of eq. (6), a = b = 2, c = 0.5
Q0_INIT, QD0_INIT = (0.0, 0.0), (3.14, 0.6)  # section 5, q(0) and q'(0)

Pair = Tuple[float, float]
Mat = Tuple[Pair, Pair]


def _diag(a: float, b: float) -> Mat:
    return ((a, 0.0), (0.0, b))


@dataclass(frozen=True)
class Disturbance:
    """d(t) = constant + sine_amplitude ∘ sin(sine_frequency t) + [t ≥ step_time] step [N m],
    added to the applied torque at the plant only (theory.md section 9.2)."""

    constant: Pair = (0.0, 0.0)
    sine_amplitude: Pair = (0.0, 0.0)
    sine_frequency: Pair = (1.0, 1.0)  # [rad/s]
    step: Pair = (0.0, 0.0)
    step_time: float = 0.0

    def at(self, t: float) -> Pair:
        on = t >= self.step_time
        return tuple(c + a * math.sin(w * t) + (s if on else 0.0) for c, a, w, s in
                     zip(self.constant, self.sine_amplitude, self.sine_frequency, self.step))

    @property
    def active(self) -> bool:
        return any(v != 0.0 for v in (*self.constant, *self.sine_amplitude, *self.step))


@dataclass(frozen=True)
class Params:
    """One closed-loop run's set-up; the defaults are the paper's (theory.md sections 3-5)."""

    controller: str = "hybrid"
    switching: str = "boundary_layer"
    structure: str = "parallel"
    u1_regressor: str = "identifier"
    gain_source: str = "direct"
    neural_term: bool = True
    k: float = 10.0
    delta: float = 0.1
    Qc: Mat = _diag(1.0, 1.0)
    kp: float = 10.0
    kd: float = 5.0
    m_load: float = 0.0
    torque_limit: Union[float, Pair] = math.inf
    disturbance: Disturbance = field(default_factory=Disturbance)
    # the identifier (IdentifierConfig)
    A: Mat = _diag(-2.0, -2.0)
    Lambda: Pair = (1.0, 1.0)
    K_bar: Mat = _diag(10.0, 10.0)
    K: Mat = _diag(1.0, 1.0)
    W_bar: Mat = _diag(0.5, 0.5)
    Lambda_f: Mat = _diag(2.0, 2.0)
    D_sigma: Mat = _diag(0.5, 0.5)
    Q0: Mat = _diag(1.0, 1.0)
    eta_bar: float = 1.0
    xhat0: Pair = (0.0, 0.0)
    W0: Mat = ((1.0, 1.0), (1.0, 1.0))

    def __post_init__(self):
        choices = {"controller": ("hybrid", "pd"), "switching": ("boundary_layer", "sign"),
                   "structure": ("parallel", "series_parallel"),
                   "u1_regressor": ("identifier", "xhat"),
                   "gain_source": ("direct", "solved")}
        for name, allowed in choices.items():
            if getattr(self, name) not in allowed:
                raise ValueError(f"{name} must be one of {allowed}, got {getattr(self, name)!r}")
        if isinstance(self.disturbance, dict):
            object.__setattr__(self, "disturbance", Disturbance(**self.disturbance))
        limit = self.torque_limit
        if np.ndim(limit) == 0:
            limit = (limit, limit)
        object.__setattr__(self, "torque_limit", tuple(float(v) for v in limit))


# ---------------------------------------------------------------------------------------------
# The solved matrices (theory.md sections 3.3, 3.4, 4), from SciPy


def riccati(A: np.ndarray, R: np.ndarray, Q: np.ndarray) -> np.ndarray:
    """The stabilizing solution of Aᵀ P + P A + P R P + Q = 0 (eq. 11): the stable invariant
    subspace [X1; X2] of H = [[A, R], [-Q, -Aᵀ]], P = X2 X1⁻¹ (H [I; P] = [I; P] (A + R P))."""
    n = A.shape[0]
    H = np.block([[A, R], [-Q, -A.T]])
    _, Z, stable = scipy.linalg.schur(H, output="real", sort="lhp")
    if stable != n:
        raise ValueError(f"the Hamiltonian has {stable} stable eigenvalues, not {n}")
    X1, X2 = Z[:n, :n], Z[n:, :n]
    P = np.linalg.solve(X1.T, X2.T).T  # X2 X1⁻¹
    P = (P + P.T) / 2
    residual = A.T @ P + P @ A + P @ R @ P + Q
    scale = 2 * np.linalg.norm(A.T @ P) + np.linalg.norm(P @ R @ P) + np.linalg.norm(Q)
    assert np.linalg.norm(residual) <= 1e-12 * scale, "Riccati residual"
    assert np.all(np.linalg.eigvals(A + R @ P).real < 0), "A + R P is not Hurwitz"
    assert np.all(np.linalg.eigvalsh(P) > 0), "P is not positive definite"
    return P


def lyapunov(A: np.ndarray, Q: np.ndarray) -> np.ndarray:
    """Aᵀ P + P A = -Q. SciPy solves a X + X aᴴ = q, so a = Aᵀ, q = -Q."""
    P = scipy.linalg.solve_continuous_lyapunov(A.T, -Q)
    return (P + P.T) / 2


@dataclass(frozen=True)
class Design:
    """What a run derives from its Params once, before the loop."""

    P: np.ndarray  # Riccati / Lyapunov solution (zeros for the direct gain)
    K_bar: np.ndarray  # the learning gain in use
    Pc: np.ndarray  # Aᵀ Pc + Pc A = -Qc
    k_Pc_inv: np.ndarray  # k Pc⁻¹ of u2
    threshold: float  # dead zone sqrt(η̄ / λmin(Q0)) (Erratum 3)


def design(params: Params | None = None, **kwargs) -> Design:
    p = params if params is not None else Params(**kwargs)
    A = np.array(p.A, float)
    Q = np.array(p.Q0, float) + np.array(p.D_sigma, float)  # Q of A3
    if p.gain_source == "direct":
        P = np.zeros((2, 2))
        K_bar = np.array(p.K_bar, float)
    else:
        if p.structure == "parallel":
            R = np.array(p.W_bar, float) + np.linalg.inv(np.array(p.Lambda_f, float))
            P = riccati(A, R, Q)
        else:
            P = lyapunov(A, Q)  # Remark 2
        K_bar = np.array(p.K, float) @ P
    Pc = lyapunov(A, np.array(p.Qc, float))
    threshold = math.sqrt(p.eta_bar / np.linalg.eigvalsh(np.array(p.Q0, float)).min())
    return Design(P=P, K_bar=K_bar, Pc=Pc, k_Pc_inv=p.k * np.linalg.inv(Pc), threshold=threshold)


def _steps(duration: float, dt: float, log_every: int) -> int:
    if not (dt > 0 and duration > 0 and log_every >= 1):
        raise ValueError("need dt > 0, duration > 0, log_every >= 1")
    return int(round(duration / dt))


def _sign(x: float) -> float:
    return 1.0 if x > 0 else (-1.0 if x < 0 else 0.0)


# ---------------------------------------------------------------------------------------------
# NumPy version


def _np_accel(q: np.ndarray, qd: np.ndarray, tau: np.ndarray, mL: float) -> np.ndarray:
    """q'' = M⁻¹ (τ - V q' - G - F), theory.md section 2, term by term as printed."""
    c2, s2 = math.cos(q[1]), math.sin(q[1])  # scalars: math is faster than NumPy here
    m11 = (M1 * (R1**2 / 4 + L1**2 / 3) + M2 * (L1**2 + R2**2 / 4 + L2**2 / 3 + L1 * L2 * c2)
           + mL * (L1**2 + L2**2 + 2 * L1 * L2 * c2))
    m12 = M2 * (R2**2 / 4 + L2**2 / 3 + L1 * L2 * c2 / 2) + mL * (L2**2 + L1 * L2 * c2)
    m22 = M2 * (R2**2 / 4 + L2**2 / 3) + mL * L2**2
    M = np.array([[m11, m12], [m12, m22]])
    vm = M2 * L1 * L2 / 2 + mL * L1 * L2
    V = np.array([[-vm * s2 * qd[1], -vm * s2 * (qd[0] + qd[1])], [vm * s2 * qd[0], 0.0]])
    c12 = math.cos(q[0] + q[1])
    g2 = (M2 / 2 + mL) * GRAV * L2 * c12
    G = np.array([(M1 / 2 + M2 + mL) * GRAV * L1 * math.cos(q[0]) + g2, g2])
    F = np.array(NU) * qd + np.array(KAPPA) * np.sign(qd)  # np.sign(0) = 0
    return np.linalg.solve(M, tau - V @ qd - G - F)


def _np_rk4(q: np.ndarray, qd: np.ndarray, tau: np.ndarray, dt: float, mL: float):
    """One classic RK4 step of x' = (q', q''(x, τ)) with τ held."""
    def f(x):
        return np.concatenate([x[2:], _np_accel(x[:2], x[2:], tau, mL)])
    x = np.concatenate([q, qd])
    k1 = f(x)
    k2 = f(x + dt / 2 * k1)
    k3 = f(x + dt / 2 * k2)
    k4 = f(x + dt * k3)
    x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return x[:2], x[2:]


def _np_reference(t: float):
    """q* = (sin t, cos t) with its first and second derivatives."""
    s, c = math.sin(t), math.cos(t)
    return np.array([s, c]), np.array([c, -s]), np.array([-s, -c])


def _np_sigma(z: np.ndarray) -> np.ndarray:
    return SIG_A / (1 + np.exp(-SIG_B * z)) - SIG_C


def numpy_loop(duration: float = 1.0, dt: float = 1e-4, log_every: int = 1,
               **params) -> dict:
    p = Params(**params)
    steps = _steps(duration, dt, log_every)
    des = design(p)
    rows = (steps + log_every - 1) // log_every
    log = {name: np.zeros((rows, 2)) for name in
           ("q", "qd", "q_ref", "qd_ref", "tau", "u1", "u2", "xhat", "qbar")}
    log.update(t=np.zeros(rows), s=np.zeros(rows), W=np.zeros((rows, 2, 2)))

    A, lam = np.array(p.A, float), np.array(p.Lambda, float)
    K_bar, k_pc_inv = des.K_bar, des.k_Pc_inv
    limit = np.array(p.torque_limit)
    dist, disturbed = p.disturbance, p.disturbance.active
    series = p.structure == "series_parallel"
    u1_xhat = p.u1_regressor == "xhat"
    q, qd = np.array(Q0_INIT, float), np.array(QD0_INIT, float)
    xhat, W = np.array(p.xhat0, float), np.array(p.W0, float)
    last_tau, variation = np.zeros(2), 0.0

    for i in range(steps):
        t = i * dt
        qs, qsd, qsdd = _np_reference(t)
        qbar = qd + lam * q  # eq. (3)
        sig = _np_sigma(qbar if series else xhat)
        u1 = u2 = np.zeros(2)
        if p.controller == "hybrid":
            x_star = qsd + lam * qs
            phi = qsdd + lam * qsd
            sig_u1 = _np_sigma(xhat) if u1_xhat else sig  # σ of u1's neural term
            u1 = phi - A @ x_star - (W @ sig_u1 if p.neural_term else 0.0)  # eq. (28)
            z = qbar - x_star  # Δ* (Erratum 5)
            u2 = -k_pc_inv @ (np.clip(z / p.delta, -1, 1) if p.switching == "boundary_layer"
                              else np.sign(z))
            raw = u1 + u2
        else:
            raw = -p.kp * (q - qs) - p.kd * (qd - qsd)  # eq. (36)
        tau = np.clip(raw, -limit, limit)  # the torque limits; the identifier sees this τ
        err = xhat - qbar
        s = float(np.linalg.norm(err) > des.threshold)

        if i % log_every == 0:
            r = i // log_every
            log["t"][r], log["s"][r], log["W"][r] = t, s, W
            for name, v in (("q", q), ("qd", qd), ("q_ref", qs), ("qd_ref", qsd), ("tau", tau),
                            ("u1", u1), ("u2", u2), ("xhat", xhat), ("qbar", qbar)):
                log[name][r] = v
        if i > 0:
            variation += float(np.abs(tau - last_tau).sum())
        last_tau = tau

        # explicit Euler for the identifier (eqs. 5, 12 with Erratum 2: Δ σᵀ)
        xhat, W = (xhat + dt * (A @ xhat + W @ sig + tau),
                   W - dt * s * K_bar @ np.outer(err, sig))
        plant_tau = tau + np.array(dist.at(t)) if disturbed else tau
        q, qd = _np_rk4(q, qd, plant_tau, dt, p.m_load)
    log["torque_variation"] = variation
    return log


# ---------------------------------------------------------------------------------------------
# Pure-Python version: every vector as two floats, every matrix as four


def _py_arm(mL: float):
    """q''(q, q', τ) with the constant parts of M, V, G folded once (theory.md section 2)."""
    sin, cos = math.sin, math.cos
    inertia2 = M2 * (R2 * R2 / 4 + L2 * L2 / 3)  # link 2 about joint 2
    m22 = inertia2 + mL * L2 * L2
    m11_0 = M1 * (R1 * R1 / 4 + L1 * L1 / 3) + M2 * L1 * L1 + inertia2 + mL * (L1 * L1 + L2 * L2)
    m11_c = M2 * L1 * L2 + 2 * mL * L1 * L2  # coefficient of cos q2
    m12_0, m12_c = m22, M2 * L1 * L2 / 2 + mL * L1 * L2
    vm = M2 * L1 * L2 / 2 + mL * L1 * L2
    g1c = (M1 / 2 + M2 + mL) * GRAV * L1
    g2c = (M2 / 2 + mL) * GRAV * L2
    nu1, nu2 = NU
    ka1, ka2 = KAPPA

    def accel(q1, q2, v1, v2, t1, t2):
        c2 = cos(q2)
        m11, m12 = m11_0 + m11_c * c2, m12_0 + m12_c * c2
        h = vm * sin(q2)
        g2 = g2c * cos(q1 + q2)
        g1 = g1c * cos(q1) + g2
        f1 = nu1 * v1 + (ka1 if v1 > 0 else (-ka1 if v1 < 0 else 0.0))
        f2 = nu2 * v2 + (ka2 if v2 > 0 else (-ka2 if v2 < 0 else 0.0))
        # b = τ - V q' - G - F with V q' = (-h q2' q1' - h (q1' + q2') q2', h q1'²)
        b1 = t1 + h * v2 * v1 + h * (v1 + v2) * v2 - g1 - f1
        b2 = t2 - h * v1 * v1 - g2 - f2
        det = m11 * m22 - m12 * m12  # Cramer's rule on the 2x2 SPD system
        return (m22 * b1 - m12 * b2) / det, (m11 * b2 - m12 * b1) / det

    return accel


def python_loop(duration: float = 1.0, dt: float = 1e-4, log_every: int = 1,
                **params) -> dict:
    p = Params(**params)
    steps = _steps(duration, dt, log_every)
    des = design(p)
    accel = _py_arm(p.m_load)
    exp, sin, cos, sqrt = math.exp, math.sin, math.cos, math.sqrt
    (a11, a12), (a21, a22) = (tuple(float(v) for v in row) for row in p.A)
    l1, l2 = p.Lambda
    (k11, k12), (k21, k22) = des.K_bar.tolist()
    (g11, g12), (g21, g22) = des.k_Pc_inv.tolist()  # k Pc⁻¹
    threshold, delta = des.threshold, p.delta
    lim1, lim2 = p.torque_limit
    hybrid, boundary = p.controller == "hybrid", p.switching == "boundary_layer"
    series, neural = p.structure == "series_parallel", p.neural_term
    u1_xhat = p.u1_regressor == "xhat"
    kp, kd = p.kp, p.kd
    dist, disturbed = p.disturbance, p.disturbance.active
    h_dt, s_dt = dt / 2, dt / 6

    q1, q2 = Q0_INIT
    v1, v2 = QD0_INIT
    xh1, xh2 = p.xhat0
    (w11, w12), (w21, w22) = p.W0
    last1 = last2 = 0.0
    variation = 0.0
    out = array("d")
    record = out.extend

    def sig(z):
        return SIG_A / (1 + exp(-SIG_B * z)) - SIG_C

    def sw(z):  # sat(z/δ) of eq. (35), or sign(z) of eq. (34)
        if boundary:
            r = z / delta
            return r if abs(r) < 1 else _sign(r)
        return _sign(z)

    for i in range(steps):
        t = i * dt
        st, ct = sin(t), cos(t)
        r1, r2, rd1, rd2, rdd1, rdd2 = st, ct, ct, -st, -st, -ct  # q* = (sin t, cos t)
        qb1, qb2 = v1 + l1 * q1, v2 + l2 * q2
        s1, s2 = (sig(qb1), sig(qb2)) if series else (sig(xh1), sig(xh2))
        ws1, ws2 = w11 * s1 + w12 * s2, w21 * s1 + w22 * s2
        if hybrid:
            xs1, xs2 = rd1 + l1 * r1, rd2 + l2 * r2
            u11 = rdd1 + l1 * rd1 - (a11 * xs1 + a12 * xs2)
            u12 = rdd2 + l2 * rd2 - (a21 * xs1 + a22 * xs2)
            if neural:
                if u1_xhat:  # W σ(x̂) in u1 (the identifier keeps its own σ)
                    x1, x2 = sig(xh1), sig(xh2)
                    u11 -= w11 * x1 + w12 * x2
                    u12 -= w21 * x1 + w22 * x2
                else:
                    u11, u12 = u11 - ws1, u12 - ws2
            z1, z2 = sw(qb1 - xs1), sw(qb2 - xs2)
            u21, u22 = -(g11 * z1 + g12 * z2), -(g21 * z1 + g22 * z2)
            tau1, tau2 = u11 + u21, u12 + u22
        else:
            u11 = u12 = u21 = u22 = 0.0
            tau1, tau2 = -kp * (q1 - r1) - kd * (v1 - rd1), -kp * (q2 - r2) - kd * (v2 - rd2)
        tau1 = min(max(tau1, -lim1), lim1)
        tau2 = min(max(tau2, -lim2), lim2)
        e1, e2 = xh1 - qb1, xh2 - qb2
        s = 1.0 if sqrt(e1 * e1 + e2 * e2) > threshold else 0.0

        if i % log_every == 0:
            record((t, q1, q2, v1, v2, r1, r2, rd1, rd2, tau1, tau2, u11, u12, u21, u22,
                    xh1, xh2, qb1, qb2, w11, w12, w21, w22, s))
        if i > 0:
            variation += abs(tau1 - last1) + abs(tau2 - last2)
        last1, last2 = tau1, tau2

        # identifier: explicit Euler, W' = -s K̄ Δ σᵀ
        xh1, xh2 = (xh1 + dt * (a11 * xh1 + a12 * xh2 + ws1 + tau1),
                    xh2 + dt * (a21 * xh1 + a22 * xh2 + ws2 + tau2))
        if s:
            c1, c2 = dt * (k11 * e1 + k12 * e2), dt * (k21 * e1 + k22 * e2)  # dt K̄ Δ
            w11, w12, w21, w22 = w11 - c1 * s1, w12 - c1 * s2, w21 - c2 * s1, w22 - c2 * s2

        # plant: RK4 with τ + d(t_k) held
        p1, p2 = (tau1, tau2) if not disturbed else tuple(
            a + b for a, b in zip((tau1, tau2), dist.at(t)))
        a1, b1 = accel(q1, q2, v1, v2, p1, p2)
        kv1, kv2 = v1 + h_dt * a1, v2 + h_dt * b1
        a2, b2 = accel(q1 + h_dt * v1, q2 + h_dt * v2, kv1, kv2, p1, p2)
        lv1, lv2 = v1 + h_dt * a2, v2 + h_dt * b2
        a3, b3 = accel(q1 + h_dt * kv1, q2 + h_dt * kv2, lv1, lv2, p1, p2)
        mv1, mv2 = v1 + dt * a3, v2 + dt * b3
        a4, b4 = accel(q1 + dt * lv1, q2 + dt * lv2, mv1, mv2, p1, p2)
        q1, q2 = (q1 + s_dt * (v1 + 2 * kv1 + 2 * lv1 + mv1),
                  q2 + s_dt * (v2 + 2 * kv2 + 2 * lv2 + mv2))
        v1, v2 = v1 + s_dt * (a1 + 2 * a2 + 2 * a3 + a4), v2 + s_dt * (b1 + 2 * b2 + 2 * b3 + b4)

    a = np.frombuffer(out, dtype=float).reshape(-1, 24).copy()
    return {"t": a[:, 0], "q": a[:, 1:3], "qd": a[:, 3:5], "q_ref": a[:, 5:7],
            "qd_ref": a[:, 7:9], "tau": a[:, 9:11], "u1": a[:, 11:13], "u2": a[:, 13:15],
            "xhat": a[:, 15:17], "qbar": a[:, 17:19], "W": a[:, 19:23].reshape(-1, 2, 2),
            "s": a[:, 23], "torque_variation": variation}

