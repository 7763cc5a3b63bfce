"""The test oracle: two independent re-implementations of neurocore's closed loop, written from
SPEC.md.

They exist to check the C++ simulator (tests/python/test_against_numpy.py, which imports this module
from its own folder) and to measure what the C++ core buys (bench/compare.py). Both use the
discretization of SPEC section 4 as neurocore's simulator does: at tick k (t_k = k dt) the
controller sees the state at t_k; the torque is held over [t_k, t_k + dt] while the plant advances
by one classic RK4 step; the identifier advances by one explicit-Euler step on q̄(t_k) and the
applied torque; the logged x̂, W are those at t_k, before the tick advances them. Coulomb friction
is κ sign(q') with sign(0) = 0. Paper defaults only: SPEC sections 1-4 (no noise, no disturbance, no
torque limits, no measurement-fault handling).

    numpy_loop(controller="hybrid", switching="boundary_layer", duration=1.0, dt=1e-4,
               log_every=1, k=10.0, delta=0.1) -> dict
    python_loop(...same arguments...) -> dict

controller: "hybrid" (SPEC section 3: u = u1 + u2 with the controller's own parallel identifier)
    or "pd" (τ = -10 (q - q*) - 5 (q' - q*') with the parallel identifier run on the side, u = τ:
    the paper's identification experiment).
switching: "boundary_layer" (sat(Δ*/δ), eq. 35) or "sign" (sign(Δ*), eq. 34); hybrid only.
k, delta: the sliding-mode gain and the boundary-layer width.

The returned dict holds NumPy arrays named like neurocore's SimLog, one row per logged tick:
t (N,), q, qd, q_ref, qd_ref, tau, u1, u2, xhat, qbar (N, 2), W (N, 2, 2), s (N,), and the float
torque_variation (Σ over every tick of Σ_i |τ_i(t_k) - τ_i(t_k-1)|). u1 = u2 = 0 under PD.

numpy_loop keeps vectors and matrices in NumPy arrays and loops over ticks in Python;
python_loop uses only Python floats and `math` (NumPy only to pack the result).
"""

from __future__ import annotations

import math

import numpy as np

# SPEC section 1, paper values; the payload m_L is zero in the paper but kept in the formulas.
M1, M2, L1, L2, R1, R2, M_L, GRAV = 0.8, 2.3, 1.0, 1.0, 0.5, 0.5, 0.0, 9.81
NU = (0.4, 0.4)
KAPPA = (0.8, 0.8)
# SPEC sections 2-4
A_DIAG = (-2.0, -2.0)  # A = diag(-2, -2)
SIG_A, SIG_B, SIG_C = 2.0, 2.0, 0.5
LAM = (1.0, 1.0)  # Λ = I
K_BAR = 10.0  # K̄ = diag(10, 10)
DEAD_ZONE = math.sqrt(1.0 / 1.0)  # sqrt(η̄ / λmin(Q0)), η̄ = λmin(Q0) = 1
W0 = ((1.0, 1.0), (1.0, 1.0))
KP, KD = 10.0, 5.0
Q0_INIT, QD0_INIT = (0.0, 0.0), (3.14, 0.6)
# Aᵀ Pc + Pc A = -Qc with A = diag(a) and Qc = I: Pc = diag(-1 / (2 a_i)), so Pc⁻¹ = diag(-2 a_i).
PC_INV_DIAG = (-2.0 * A_DIAG[0], -2.0 * A_DIAG[1])


def _check(controller: str, switching: str, duration: float, dt: float, log_every: int) -> int:
    if controller not in ("hybrid", "pd"):
        raise ValueError(f"controller must be 'hybrid' or 'pd', got {controller!r}")
    if switching not in ("boundary_layer", "sign"):
        raise ValueError(f"switching must be 'boundary_layer' or 'sign', got {switching!r}")
    if not (dt > 0 and duration > 0 and log_every >= 1):
        raise ValueError("need dt > 0, duration > 0, log_every >= 1")
    return int(round(duration / dt))


def _sign(x: float) -> float:
    return 1.0 if x > 0 else (-1.0 if x < 0 else 0.0)


# ---------------------------------------------------------------------------------------------
# NumPy version


_NU, _KAPPA = np.array(NU), np.array(KAPPA)


def _np_accel(q: np.ndarray, qd: np.ndarray, tau: np.ndarray) -> np.ndarray:
    """q'' = M⁻¹ (τ - V q' - G - F), SPEC section 1."""
    c2, s2 = math.cos(q[1]), math.sin(q[1])  # scalars: math is faster than NumPy here
    m11 = (M1 * (R1**2 / 4 + L1**2 / 3) + M2 * (L1**2 + R2**2 / 4 + L2**2 / 3 + L1 * L2 * c2)
           + M_L * (L1**2 + L2**2 + 2 * L1 * L2 * c2))
    m12 = M2 * (R2**2 / 4 + L2**2 / 3 + L1 * L2 * c2 / 2) + M_L * (L2**2 + L1 * L2 * c2)
    m22 = M2 * (R2**2 / 4 + L2**2 / 3) + M_L * L2**2
    M = np.array([[m11, m12], [m12, m22]])
    vm = M2 * L1 * L2 / 2 + M_L * L1 * L2
    V = np.array([[-vm * qd[1] * s2, -vm * s2 * (qd[0] + qd[1])], [vm * qd[0] * s2, 0.0]])
    c12 = math.cos(q[0] + q[1])
    g2 = (M2 / 2 + M_L) * GRAV * L2 * c12
    G = np.array([(M1 / 2 + M2 + M_L) * GRAV * L1 * math.cos(q[0]) + g2, g2])
    F = _NU * qd + _KAPPA * np.sign(qd)  # np.sign(0) = 0
    return np.linalg.solve(M, tau - V @ qd - G - F)


def _np_rk4(q: np.ndarray, qd: np.ndarray, tau: np.ndarray, dt: float):
    """One classic RK4 step of x' = (q', q''(x, τ)) with τ held."""
    def f(x):
        return np.concatenate([x[2:], _np_accel(x[:2], x[2:], tau)])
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


def numpy_loop(controller: str = "hybrid", switching: str = "boundary_layer",
               duration: float = 1.0, dt: float = 1e-4, log_every: int = 1,
               k: float = 10.0, delta: float = 0.1) -> dict:
    steps = _check(controller, switching, duration, dt, log_every)
    rows = (steps + log_every - 1) // log_every
    log = {name: np.zeros((rows, 2)) for name in
           ("q", "qd", "q_ref", "qd_ref", "tau", "u1", "u2", "xhat", "qbar")}
    log.update(t=np.zeros(rows), s=np.zeros(rows), W=np.zeros((rows, 2, 2)))

    A = np.diag(A_DIAG)
    lam = np.asarray(LAM)
    K_bar = K_BAR * np.eye(2)
    k_pc_inv = k * np.diag(PC_INV_DIAG)
    q, qd = np.asarray(Q0_INIT, float), np.asarray(QD0_INIT, float)
    xhat, W = np.zeros(2), np.array(W0)
    last_tau, variation = np.zeros(2), 0.0

    for i in range(steps):
        t = i * dt
        qs, qsd, qsdd = _np_reference(t)
        qbar = qd + lam * q
        sig = SIG_A / (1 + np.exp(-SIG_B * xhat)) - SIG_C  # parallel structure: σ(x̂)
        u1 = u2 = np.zeros(2)
        if controller == "hybrid":
            x_star = qsd + lam * qs
            phi = qsdd + lam * qsd
            u1 = phi - A @ x_star - W @ sig
            z = (qbar - x_star) / delta if switching == "boundary_layer" else qbar - x_star
            u2 = -k_pc_inv @ (np.clip(z, -1, 1) if switching == "boundary_layer" else np.sign(z))
            tau = u1 + u2
        else:
            tau = -KP * (q - qs) - KD * (qd - qsd)
        err = xhat - qbar
        s = float(np.linalg.norm(err) > DEAD_ZONE)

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
        q, qd = _np_rk4(q, qd, tau, dt)
    log["torque_variation"] = variation
    return log


# ---------------------------------------------------------------------------------------------
# Pure-Python version: every vector as two floats, every matrix as four


def _py_accel(q1, q2, v1, v2, t1, t2):
    c2, s2 = math.cos(q2), math.sin(q2)
    m22 = M2 * (R2 * R2 / 4 + L2 * L2 / 3) + M_L * L2 * L2
    m12 = M2 * (R2 * R2 / 4 + L2 * L2 / 3 + L1 * L2 * c2 / 2) + M_L * (L2 * L2 + L1 * L2 * c2)
    m11 = (M1 * (R1 * R1 / 4 + L1 * L1 / 3)
           + M2 * (L1 * L1 + R2 * R2 / 4 + L2 * L2 / 3 + L1 * L2 * c2)
           + M_L * (L1 * L1 + L2 * L2 + 2 * L1 * L2 * c2))
    h = (M2 * L1 * L2 / 2 + M_L * L1 * L2) * s2
    c12 = math.cos(q1 + q2)
    g2 = (M2 / 2 + M_L) * GRAV * L2 * c12
    g1 = (M1 / 2 + M2 + M_L) * GRAV * L1 * math.cos(q1) + g2
    # right-hand side τ - V q' - G - F
    b1 = t1 - (-h * v2 * v1 - h * (v1 + v2) * v2) - g1 - (NU[0] * v1 + KAPPA[0] * _sign(v1))
    b2 = t2 - (h * v1 * v1) - g2 - (NU[1] * v2 + KAPPA[1] * _sign(v2))
    det = m11 * m22 - m12 * m12  # Cramer's rule on the 2x2 SPD system
    return (m22 * b1 - m12 * b2) / det, (m11 * b2 - m12 * b1) / det


def _py_rk4(x, t1, t2, dt):
    def f(s):
        a1, a2 = _py_accel(s[0], s[1], s[2], s[3], t1, t2)
        return (s[2], s[3], a1, a2)
    k1 = f(x)
    k2 = f(tuple(xi + dt / 2 * ki for xi, ki in zip(x, k1)))
    k3 = f(tuple(xi + dt / 2 * ki for xi, ki in zip(x, k2)))
    k4 = f(tuple(xi + dt * ki for xi, ki in zip(x, k3)))
    return tuple(xi + dt / 6 * (a + 2 * b + 2 * c + d)
                 for xi, a, b, c, d in zip(x, k1, k2, k3, k4))


def python_loop(controller: str = "hybrid", switching: str = "boundary_layer",
                duration: float = 1.0, dt: float = 1e-4, log_every: int = 1,
                k: float = 10.0, delta: float = 0.1) -> dict:
    steps = _check(controller, switching, duration, dt, log_every)
    a1, a2 = A_DIAG
    l1, l2 = LAM
    g1, g2 = k * PC_INV_DIAG[0], k * PC_INV_DIAG[1]  # k Pc⁻¹, diagonal
    x = (*Q0_INIT, *QD0_INIT)
    xh1 = xh2 = 0.0
    w11, w12 = W0[0]
    w21, w22 = W0[1]
    last, variation = (0.0, 0.0), 0.0
    rows = []

    def sat(z):
        return z if abs(z) < 1 else _sign(z)

    for i in range(steps):
        t = i * dt
        st, ct = math.sin(t), math.cos(t)
        r1, r2, rd1, rd2, rdd1, rdd2 = st, ct, ct, -st, -st, -ct
        qb1, qb2 = x[2] + l1 * x[0], x[3] + l2 * x[1]
        s1 = SIG_A / (1 + math.exp(-SIG_B * xh1)) - SIG_C
        s2 = SIG_A / (1 + math.exp(-SIG_B * xh2)) - SIG_C
        ws1, ws2 = w11 * s1 + w12 * s2, w21 * s1 + w22 * s2
        if controller == "hybrid":
            xs1, xs2 = rd1 + l1 * r1, rd2 + l2 * r2
            u11 = rdd1 + l1 * rd1 - a1 * xs1 - ws1
            u12 = rdd2 + l2 * rd2 - a2 * xs2 - ws2
            d1, d2 = qb1 - xs1, qb2 - xs2
            if switching == "boundary_layer":
                u21, u22 = -g1 * sat(d1 / delta), -g2 * sat(d2 / delta)
            else:
                u21, u22 = -g1 * _sign(d1), -g2 * _sign(d2)
            tau = (u11 + u21, u12 + u22)
        else:
            u11 = u12 = u21 = u22 = 0.0
            tau = (-KP * (x[0] - r1) - KD * (x[2] - rd1), -KP * (x[1] - r2) - KD * (x[3] - rd2))
        e1, e2 = xh1 - qb1, xh2 - qb2
        s = 1.0 if math.hypot(e1, e2) > DEAD_ZONE else 0.0

        if i % log_every == 0:
            rows.append((t, x[0], x[1], x[2], x[3], r1, r2, rd1, rd2, tau[0], tau[1], u11, u12,
                         u21, u22, xh1, xh2, qb1, qb2, w11, w12, w21, w22, s))
        if i > 0:
            variation += abs(tau[0] - last[0]) + abs(tau[1] - last[1])
        last = tau

        xh1, xh2 = xh1 + dt * (a1 * xh1 + ws1 + tau[0]), xh2 + dt * (a2 * xh2 + ws2 + tau[1])
        gain = dt * s * K_BAR  # K̄ = K_BAR I, so K̄ Δ σᵀ = K_BAR (e_i s_j)
        w11, w12 = w11 - gain * e1 * s1, w12 - gain * e1 * s2
        w21, w22 = w21 - gain * e2 * s1, w22 - gain * e2 * s2
        x = _py_rk4(x, tau[0], tau[1], dt)

    a = np.array(rows, dtype=float).reshape(-1, 24)
    return {"t": a[:, 0], "q": a[:, 1:3], "qd": a[:, 3:5], "q_ref": a[:, 5:7],
            "qd_ref": a[:, 7:9], "tau": a[:, 9:11], "u1": a[:, 11:13], "u2": a[:, 13:15],
            "xhat": a[:, 15:17], "qbar": a[:, 17:19], "W": a[:, 19:23].reshape(-1, 2, 2),
            "s": a[:, 23], "torque_variation": variation}
