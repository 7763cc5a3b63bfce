"""The baselines' test oracle: PD + gravity, computed torque and Slotine-Li (docs/theory.md
section 11) written again in NumPy from the maths, not from the C++, for
tests/python/test_baselines_against_numpy.py.

The laws are evaluated on given plant states, vectorized over the K ticks of a run: arrays q,
qd, q_ref, qd_ref, qdd_ref of shape (K, 2). The C++ controller runs in neurocore's simulator,
the oracle on the states the simulator logged, so the two see the same plant states and must
agree to rounding.

Everything a nominal model is comes from theory.md section 2's printed formulas, with the
parameters of ArmParams (as a dict, with_errors() applying ModelErrors to it):

- M(q), the paper's V(q, q'), G(q), F(q') = ν q' + κ sign(q'), as theory.md prints them;
- the Christoffel Coriolis matrix C(q, q') (Ṁ - 2C skew, which Slotine-Li needs) from the
  analytic dM/dq2 of that M, c_ijk = ½ (∂M_ij/∂q_k + ∂M_ik/∂q_j - ∂M_jk/∂q_i);
- θ = (a, b, d, e, f, ν1, ν2, κ1, κ2) read off M and G at chosen angles (a = M11 at c2 = 0,
  b = M12(c2 = 1) - M12(c2 = 0), d = M22, f = G2 at c12 = 1, e = G1 - f at c1 = c12 = 1);
- the regressor Y column by column: Y e_j is the dynamics M(θ) q''r + C(θ) q'r + g(θ) + F(θ; q'r)
  of the parameter vector e_j, since they are linear in θ (no hand-written Y); the friction at
  the reference velocity q'r, as Slotine-Li compensates it;
- computed torque compensates the friction at the desired velocity, F̂(q*'), not the measured
  q' (theory.md section 11: κ sign(q') held over a tick makes a joint stick at a reversal).

Slotine-Li's adaptation: θ̂_{k+1} = Π(θ̂_k - dt Γ Y_kᵀ s_k), Π the clip to the box (if any),
after τ_k = Y_k θ̂_k - K s_k; θ̂_0 = the model's θ.
"""

from __future__ import annotations

import numpy as np

# ArmParams' defaults (theory.md section 2)
PAPER_ARM = dict(m1=0.8, m2=2.3, l1=1.0, l2=1.0, r1=0.5, r2=0.5, m_load=0.0, g=9.81,
                 nu=(0.4, 0.4), kappa=(0.8, 0.8))


def with_errors(truth: dict, mass_scale=1.0, payload_known=True, friction_scale=1.0) -> dict:
    """The parameters of a nominal model with these errors (ModelErrors' meaning)."""
    p = dict(truth)
    p["m1"] *= mass_scale
    p["m2"] *= mass_scale
    if not payload_known:
        p["m_load"] = 0.0
    p["nu"] = tuple(friction_scale * v for v in truth["nu"])
    p["kappa"] = tuple(friction_scale * v for v in truth["kappa"])
    return p


def _mass_entries(p: dict, c2):
    m1, m2, l1, l2, r1, r2, mL = (p[k] for k in ("m1", "m2", "l1", "l2", "r1", "r2", "m_load"))
    m11 = (m1 * (r1**2 / 4 + l1**2 / 3) + m2 * (l1**2 + r2**2 / 4 + l2**2 / 3 + l1 * l2 * c2)
           + mL * (l1**2 + l2**2 + 2 * l1 * l2 * c2))
    m12 = m2 * (r2**2 / 4 + l2**2 / 3 + l1 * l2 * c2 / 2) + mL * (l2**2 + l1 * l2 * c2)
    m22 = m2 * (r2**2 / 4 + l2**2 / 3) + mL * l2**2 + 0 * c2
    return m11, m12, m22


def _gravity_entries(p: dict, c1, c12):
    m1, m2, l1, l2, mL, g = (p[k] for k in ("m1", "m2", "l1", "l2", "m_load", "g"))
    g2 = (m2 / 2 + mL) * g * l2 * c12
    return (m1 / 2 + m2 + mL) * g * l1 * c1 + g2, g2


def _sym(a11, a12, a22):
    """(K, 2, 2) symmetric matrices from (K,) entries."""
    return np.stack([np.stack([a11, a12], -1), np.stack([a12, a22], -1)], -2)


def mass_matrix(p: dict, q: np.ndarray) -> np.ndarray:
    return _sym(*_mass_entries(p, np.cos(q[:, 1])))


def paper_V(p: dict, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
    """The paper's V(q, q') (theory.md section 2)."""
    vm = p["m2"] * p["l1"] * p["l2"] / 2 + p["m_load"] * p["l1"] * p["l2"]
    h = vm * np.sin(q[:, 1])
    zero = np.zeros_like(h)
    return np.stack([np.stack([-h * qd[:, 1], -h * (qd[:, 0] + qd[:, 1])], -1),
                     np.stack([h * qd[:, 0], zero], -1)], -2)


def gravity(p: dict, q: np.ndarray) -> np.ndarray:
    return np.stack(_gravity_entries(p, np.cos(q[:, 0]), np.cos(q[:, 0] + q[:, 1])), -1)


def friction(p: dict, qd: np.ndarray) -> np.ndarray:
    return np.asarray(p["nu"]) * qd + np.asarray(p["kappa"]) * np.sign(qd)  # sign(0) = 0


def _christoffel(dM_dq2: np.ndarray, qd: np.ndarray) -> np.ndarray:
    """C_ij = Σ_k c_ijk q'_k with c_ijk = ½ (∂_k M_ij + ∂_j M_ik - ∂_i M_jk), M a function of
    q2 only (∂_0 M = 0)."""
    K = qd.shape[0]
    dM = np.zeros((K, 2, 2, 2))  # dM[:, k] = ∂M/∂q_k
    dM[:, 1] = dM_dq2
    c = 0.5 * (np.einsum("zkij->zijk", dM) + np.einsum("zjik->zijk", dM)
               - np.einsum("zijk->zijk", dM))
    return np.einsum("zijk,zk->zij", c, qd)


def coriolis_matrix(p: dict, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
    """The Christoffel C(q, q') of the arm with parameters p, from dM/dq2 of mass_matrix."""
    s2 = np.sin(q[:, 1])
    l12 = p["l1"] * p["l2"]
    d11 = -s2 * (p["m2"] * l12 + 2 * p["m_load"] * l12)
    d12 = -s2 * (p["m2"] * l12 / 2 + p["m_load"] * l12)
    return _christoffel(_sym(d11, d12, 0 * s2), qd)


def theta_of(p: dict) -> np.ndarray:
    """θ = (a, b, d, e, f, ν1, ν2, κ1, κ2) read off M and G of the arm p."""
    m11_0, m12_0, m22 = _mass_entries(p, 0.0)  # c2 = 0
    _, m12_1, _ = _mass_entries(p, 1.0)  # c2 = 1
    g1, f = _gravity_entries(p, 1.0, 1.0)
    return np.array([m11_0, m12_1 - m12_0, m22, g1 - f, f, *p["nu"], *p["kappa"]])


def structured_dynamics(theta, q, qd, v, a) -> np.ndarray:
    """M(θ) a + C(θ; q, q') v + g(θ; q) + F(θ; v), (K, 2), with M = [a + 2b c2, d + b c2;
    d + b c2, d], g = (e c1 + f c12, f c12), F(v) = ν v + κ sign(v): the friction at v, the
    reference velocity (theory.md section 11)."""
    A, b, d, e, f, nu1, nu2, k1, k2 = theta
    c1, c2, s2 = np.cos(q[:, 0]), np.cos(q[:, 1]), np.sin(q[:, 1])
    c12 = np.cos(q[:, 0] + q[:, 1])
    M = _sym(A + 2 * b * c2, d + b * c2, d + 0 * c2)
    C = _christoffel(_sym(-2 * b * s2, -b * s2, 0 * s2), qd)
    g = np.stack([e * c1 + f * c12, f * c12], -1)
    F = np.array([nu1, nu2]) * v + np.array([k1, k2]) * np.sign(v)
    return np.einsum("zij,zj->zi", M, a) + np.einsum("zij,zj->zi", C, v) + g + F


def regressor(q, qd, qr_d, qr_dd) -> np.ndarray:
    """Y (K, 2, 9): column j is the structured dynamics of the unit parameter vector e_j."""
    return np.stack([structured_dynamics(e, q, qd, qr_d, qr_dd) for e in np.eye(9)], -1)


def pd_gravity(p, kp, kd, q, qd, q_ref, qd_ref) -> np.ndarray:
    """τ = -Kp e - Kd e' + ĝ(q)."""
    return -np.asarray(kp) * (q - q_ref) - np.asarray(kd) * (qd - qd_ref) + gravity(p, q)


def computed_torque(p, kp, kd, q, qd, q_ref, qd_ref, qdd_ref) -> np.ndarray:
    """τ = M̂ (q*'' - Kd e' - Kp e) + V̂ q' + Ĝ + F̂(q*') (the paper's V: V q' = C q'; the
    friction at the desired velocity)."""
    a = qdd_ref - np.asarray(kd) * (qd - qd_ref) - np.asarray(kp) * (q - q_ref)
    return (np.einsum("zij,zj->zi", mass_matrix(p, q), a)
            + np.einsum("zij,zj->zi", paper_V(p, q, qd), qd) + gravity(p, q)
            + friction(p, qd_ref))


def slotine_li(p, Lambda, k, Gamma, dt, q, qd, q_ref, qd_ref, qdd_ref,
               theta_min=None, theta_max=None):
    """(τ (K, 2), θ̂ (K + 1, 9), clipped: how many updates the box changed)."""
    Lambda, k, Gamma = np.asarray(Lambda), np.asarray(k), np.asarray(Gamma)
    e, ed = q - q_ref, qd - qd_ref
    qr_d = qd_ref - Lambda * e
    qr_dd = qdd_ref - Lambda * ed
    s = ed + Lambda * e
    Y = regressor(q, qd, qr_d, qr_dd)
    yts = np.einsum("zij,zi->zj", Y, s)
    theta = np.empty((len(q) + 1, 9))
    theta[0] = theta_of(p)
    clipped = 0
    for i in range(len(q)):
        nxt = theta[i] - dt * (Gamma @ yts[i])
        if theta_min is not None:
            boxed = np.minimum(np.maximum(nxt, theta_min), theta_max)
            clipped += bool(np.any(boxed != nxt))
            nxt = boxed
        theta[i + 1] = nxt
    tau = np.einsum("zij,zj->zi", Y, theta[:-1]) - k * s
    return tau, theta, clipped


def sinusoid_reference(t: np.ndarray):
    """The paper's q* = (sin t, cos t) and its derivatives, (K, 2) each."""
    s, c = np.sin(t), np.cos(t)
    return np.stack([s, c], -1), np.stack([c, -s], -1), np.stack([-s, -c], -1)
