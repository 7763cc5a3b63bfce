"""DnnIdentifier bindings (theory §3): one Euler step against a hand-computed NumPy update,
the solved gains against the matrix equations, validation and faults."""

import math

import numpy as np
import pytest

from neurocore import _core

DT = 1e-3


def sigma(cfg, z):
    return np.asarray(cfg.sigma_a) / (1 + np.exp(-np.asarray(cfg.sigma_b) * z)) - cfg.sigma_c


def expected_step(cfg, xhat, W, qbar, u, dt, learn=True, K_bar=None):
    """x̂ += dt (A x̂ + W σ + u); W -= dt s K̄ Δ σᵀ (Erratum 2), s = [‖Δ‖ > sqrt(η̄/λmin(Q0))]."""
    K_bar = cfg.K_bar if K_bar is None else K_bar
    sig = sigma(cfg, xhat if cfg.structure == _core.IdentifierStructure.parallel else qbar)
    delta = xhat - qbar
    s = learn and np.linalg.norm(delta) > math.sqrt(cfg.eta_bar / np.linalg.eigvalsh(cfg.Q0).min())
    xhat_next = xhat + dt * (cfg.A @ xhat + W @ sig + u)
    W_next = W - dt * s * K_bar @ np.outer(delta, sig)
    if learn and cfg.leakage > 0:
        W_next = W_next - dt * cfg.leakage * K_bar @ W
    return xhat_next, W_next, delta, s


CONFIGS = {
    "paper": {},
    "series_parallel": dict(structure=_core.IdentifierStructure.series_parallel),
    "general": dict(A=[[-3.0, 1.0], [-0.5, -1.0]], sigma_a=[1.5, 3.0], sigma_b=[0.5, 4.0],
                    sigma_c=[0.2, 1.0], K_bar=[[5.0, 1.0], [1.0, 2.0]], Q0=[[2.0, 0.5], [0.5, 1.0]],
                    eta_bar=0.4, xhat0=[0.3, -0.7], W0=[[0.5, -1.0], [2.0, 0.1]], leakage=0.05),
}


@pytest.mark.parametrize("name", CONFIGS)
@pytest.mark.parametrize("learn", [True, False])
def test_steps_match_hand_computed_update(name, learn):
    cfg = _core.IdentifierConfig(**CONFIGS[name])
    ident = _core.DnnIdentifier(cfg)
    rng = np.random.default_rng(1)
    xhat, W = np.array(cfg.xhat0), np.array(cfg.W0)
    s_seen = set()
    for _ in range(20):  # far from and near to the measurement: both sides of the dead zone
        q = rng.normal(size=2)
        qbar = xhat + rng.normal(scale=1.5, size=2)
        qd = qbar - np.asarray(cfg.Lambda) * q  # the identifier forms q̄ = q' + Λ q itself
        u = rng.normal(scale=3.0, size=2)
        assert ident.measure(q, qd) == _core.Status.ok
        np.testing.assert_allclose(ident.qbar, qbar, rtol=1e-15, atol=1e-15)
        np.testing.assert_allclose(ident.qbar_of(q, qd), ident.qbar, rtol=0, atol=0)
        qbar = ident.qbar
        np.testing.assert_allclose(ident.neural_term(),
                                   W @ sigma(cfg, xhat if name != "series_parallel" else qbar),
                                   rtol=1e-14, atol=1e-14)
        assert ident.update(u, DT, learn) == _core.Status.ok
        xhat, W, delta, s = expected_step(cfg, xhat, W, qbar, u, DT, learn)
        np.testing.assert_allclose(ident.xhat, xhat, rtol=1e-13, atol=1e-14)
        np.testing.assert_allclose(ident.W, W, rtol=1e-13, atol=1e-14)
        np.testing.assert_allclose(ident.error, delta, rtol=1e-13, atol=1e-14)
        assert ident.learning_active == s
        s_seen.add(bool(s))
    assert s_seen == ({True, False} if learn else {False})
    if not learn and cfg.leakage == 0:
        np.testing.assert_array_equal(ident.W, cfg.W0)  # learn=False freezes W
    ident.reset()
    np.testing.assert_array_equal(ident.xhat, cfg.xhat0)
    np.testing.assert_array_equal(ident.W, cfg.W0)


def test_sigma_and_dead_zone_threshold():
    ident = _core.DnnIdentifier()
    z = np.array([-0.7, 2.0])
    np.testing.assert_allclose(ident.sigma(z), 2 / (1 + np.exp(-2 * z)) - 0.5, rtol=1e-15)
    np.testing.assert_allclose(ident.sigma([0.0, 0.0]), [0.5, 0.5])  # σ(0) = a/2 - c
    assert ident.dead_zone_threshold == 1.0
    cfg = _core.IdentifierConfig(eta_bar=0.5, Q0=np.diag([4.0, 2.0]))
    assert _core.DnnIdentifier(cfg).dead_zone_threshold == pytest.approx(math.sqrt(0.5 / 2.0))
    np.testing.assert_array_equal(ident.gain, 10 * np.eye(2))  # K̄ = diag(10, 10), direct


def test_w_max_projects_onto_the_frobenius_ball():
    cfg = _core.IdentifierConfig(w_max=2.5, W0=np.eye(2), K_bar=1e3 * np.eye(2))
    ident = _core.DnnIdentifier(cfg)
    xhat_next, W_next, _, s = expected_step(cfg, np.zeros(2), np.eye(2), np.array([5.0, -4.0]),
                                            np.zeros(2), DT, K_bar=1e3 * np.eye(2))
    assert s and np.linalg.norm(W_next) > 2.5
    ident.step([0.0, 0.0], [5.0, -4.0], [0.0, 0.0], DT)
    np.testing.assert_allclose(ident.W, W_next * 2.5 / np.linalg.norm(W_next), rtol=1e-13)
    np.testing.assert_allclose(ident.xhat, xhat_next, rtol=1e-13)


@pytest.mark.parametrize("structure", list(_core.IdentifierStructure.__members__.values()))
def test_solved_gain_is_K_times_the_matrix_equation_solution(structure):
    K = np.array([[2.0, 0.5], [0.5, 1.0]])
    cfg = _core.IdentifierConfig(structure=structure, gain_source=_core.GainSource.solved, K=K,
                                 W_bar=0.3 * np.eye(2), Lambda_f=np.diag([2.0, 4.0]),
                                 D_sigma=0.2 * np.eye(2), Q0=np.diag([1.0, 0.5]))
    ident = _core.DnnIdentifier(cfg)
    Q = cfg.Q0 + cfg.D_sigma
    if structure == _core.IdentifierStructure.parallel:  # Riccati, R = W̄ + Λf⁻¹ (A3)
        P = _core.solve_riccati(cfg.A, cfg.W_bar + np.linalg.inv(cfg.Lambda_f), Q)
        # diagonal case: 2 a p + r p² + q = 0, smaller root, per joint
        r = np.diag(cfg.W_bar + np.linalg.inv(cfg.Lambda_f))
        np.testing.assert_allclose(np.diag(P), (2 - np.sqrt(4 - r * np.diag(Q))) / r, rtol=1e-12)
    else:  # Lyapunov, Remark 2
        P = _core.solve_lyapunov(cfg.A, Q)
        np.testing.assert_allclose(np.diag(P), np.diag(Q) / 4, rtol=1e-14)
    np.testing.assert_allclose(ident.P, P, rtol=1e-14, atol=1e-16)
    np.testing.assert_allclose(ident.gain, K @ P, rtol=1e-14, atol=1e-16)


@pytest.mark.parametrize("kwargs,field", [
    (dict(A=[[1.0, 0.0], [0.0, -1.0]]), "IdentifierConfig.A"),
    (dict(A=[[0.0, 1.0], [-1.0, 0.0]]), "IdentifierConfig.A"),  # on the imaginary axis
    (dict(sigma_a=[0.0, 1.0]), "IdentifierConfig.sigma_a"),
    (dict(sigma_b=[1.0, -1.0]), "IdentifierConfig.sigma_b"),
    (dict(sigma_c=[math.nan, 0.0]), "IdentifierConfig.sigma_c"),
    (dict(Lambda=[0.0, 1.0]), "IdentifierConfig.Lambda"),
    (dict(K_bar=[[-1.0, 0.0], [0.0, 1.0]]), "IdentifierConfig.K_bar"),
    (dict(K_bar=[[math.inf, 0.0], [0.0, 1.0]]), "IdentifierConfig.K_bar"),
    (dict(gain_source=_core.GainSource.solved, K=[[1.0, 0.0], [0.0, 0.0]]), "IdentifierConfig.K"),
    (dict(gain_source=_core.GainSource.solved, Lambda_f=-np.eye(2)), "IdentifierConfig.Lambda_f"),
    (dict(Q0=[[1.0, 0.0], [0.0, -1.0]]), "IdentifierConfig.Q0"),
    (dict(eta_bar=-1.0), "IdentifierConfig.eta_bar"),
    (dict(xhat0=[math.inf, 0.0]), "IdentifierConfig.xhat0"),
    (dict(W0=[[math.nan, 0.0], [0.0, 0.0]]), "IdentifierConfig.W0"),
    (dict(leakage=-0.1), "IdentifierConfig.leakage"),
    (dict(w_max=0.0), "IdentifierConfig.w_max"),
    (dict(w_max=1.0), "IdentifierConfig.W0"),  # W(0) = ones has norm 2 > w_max
    (dict(xhat_bound=-1.0), "IdentifierConfig.xhat_bound"),
])
def test_bad_config_raises_value_error_naming_the_field(kwargs, field):
    with pytest.raises(ValueError, match=rf"{field}\b"):
        _core.IdentifierConfig(**kwargs)
    # the same values written as attributes (unchecked on write) are caught by the owner
    with pytest.raises(ValueError, match=rf"{field}\b"):
        _core.HybridConfig(identifier=_unchecked(kwargs))
    with pytest.raises(ValueError, match=rf"{field}\b"):
        _core.DnnIdentifier(_unchecked(kwargs))


def _unchecked(kwargs):
    cfg = _core.IdentifierConfig()
    for name, value in kwargs.items():
        setattr(cfg, name, value)
    return cfg


def test_wrong_shapes_and_types_raise_naming_the_field():
    with pytest.raises(ValueError, match=r"IdentifierConfig\.A: expected a 2x2 matrix, got shape"):
        _core.IdentifierConfig(A=[[1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])
    with pytest.raises(TypeError, match=r"IdentifierConfig\.structure: expected Identifier"):
        _core.IdentifierConfig(structure="parallel")
    with pytest.raises(ValueError, match=r"^q: expected 2 values, got 3$"):
        _core.DnnIdentifier().step([1.0, 2.0, 3.0], [0.0, 0.0], [0.0, 0.0], DT)


@pytest.mark.parametrize("q,qd,u,dt", [
    ([math.nan, 0.0], [0.0, 0.0], [0.0, 0.0], DT), ([0.0, 0.0], [0.0, -math.inf], [0.0, 0.0], DT),
    ([0.0, 0.0], [0.0, 0.0], [math.inf, 0.0], DT),
    ([0.0, 0.0], [0.0, 0.0], [0.0, 0.0], math.nan), ([0.0, 0.0], [0.0, 0.0], [0.0, 0.0], 0.0),
])
def test_non_finite_input_is_a_measurement_fault_and_keeps_the_state(q, qd, u, dt):
    ident = _core.DnnIdentifier()
    ident.step([0.0, 0.0], [3.0, 0.5], [1.0, -1.0], DT)
    xhat, W = ident.xhat.copy(), ident.W.copy()
    assert ident.step(q, qd, u, dt) == _core.Status.measurement_fault
    np.testing.assert_array_equal(ident.xhat, xhat)
    np.testing.assert_array_equal(ident.W, W)


def test_update_past_the_bounds_is_rejected_as_identifier_fault():
    ident = _core.DnnIdentifier(_core.IdentifierConfig(xhat_bound=1.0))
    assert ident.step([0.0, 0.0], [0.0, 0.0], [1e6, 0.0], DT) == _core.Status.identifier_fault
    np.testing.assert_array_equal(ident.xhat, [0.0, 0.0])
    np.testing.assert_array_equal(ident.W, np.ones((2, 2)))
    assert _core.is_fault(_core.Status.identifier_fault)
    assert not _core.is_fault(_core.Status.torque_limited)


def test_an_A_too_ill_conditioned_for_its_lyapunov_equation_is_refused_naming_it():
    # found by test_properties.py: solve_lyapunov's own error named no field
    for n in (2, 3):
        A = -np.eye(n)
        A[1, 0] = 1.15730323e157
        A[0, 0] = 0.0
        with pytest.raises(ValueError, match=r"^IdentifierConfig\.A must be .*solvable, got .*"
                                             r"solve_lyapunov: ill-conditioned"):
            _core.IdentifierConfig(n, A=A)
