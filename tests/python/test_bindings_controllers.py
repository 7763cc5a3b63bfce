"""Controller, reference and simulator-config bindings (theory §4): one step against a
hand-computed NumPy control law, validation naming the field, measurement faults."""

import math

import numpy as np
import pytest

from neurocore import _core

DT = 1e-4
REF = _core.ReferenceSample(q=[0.3, -0.2], qd=[1.0, 0.5], qdd=[-0.4, 2.0])
Q, QD = np.array([0.5, 0.1]), np.array([0.2, -0.3])


def sat(z):
    return np.where(np.abs(z) < 1, z, np.sign(z))


def expected_hybrid(cfg, ident_cfg, xhat, W, q, qd, ref):
    """u1 = φ - A x* - W σ, u2 = -k Pc⁻¹ sat(Δ*/δ) or sign(Δ*), docs/theory.md section 4, with σ
    the identifier's (σ(x̂) parallel, σ(q̄) series-parallel) or, for u1_regressor = xhat, σ(x̂).
    Returns u1, u2, Δ*, q̄ and the identifier's σ."""
    lam = np.asarray(ident_cfg.Lambda)
    A = ident_cfg.A
    qbar = qd + lam * q
    x_star = ref.qd + lam * ref.q
    phi = ref.qdd + lam * ref.qd

    def sigma(z):
        return np.asarray(ident_cfg.sigma_a) / (1 + np.exp(-np.asarray(ident_cfg.sigma_b) * z)) \
            - ident_cfg.sigma_c

    series = ident_cfg.structure == _core.IdentifierStructure.series_parallel
    sig = sigma(qbar) if series else sigma(xhat)
    sig_u1 = sigma(xhat) if cfg.u1_regressor == _core.U1Regressor.xhat else sig
    u1 = phi - A @ x_star - (W @ sig_u1 if cfg.neural_term else 0)
    d_star = qbar - x_star
    Pc = _core.solve_lyapunov(A, cfg.Qc)
    switch = sat(d_star / cfg.delta) if cfg.switching == _core.SwitchingLaw.boundary_layer \
        else np.sign(d_star)
    u2 = -cfg.k * np.linalg.inv(Pc) @ switch
    return u1, u2, d_star, qbar, sig


# x̂(0) away from q̄, so that σ(x̂) and σ(q̄) differ from the first tick
SERIES_PARALLEL = _core.IdentifierConfig(structure=_core.IdentifierStructure.series_parallel,
                                         xhat0=[1.5, -2.0])


def test_pd_step_is_eq_36():
    out = _core.PDController().step(Q, QD, REF, DT)
    np.testing.assert_allclose(out.tau, -10 * (Q - REF.q) - 5 * (QD - REF.qd), rtol=1e-15)
    assert out.status == _core.Status.ok
    np.testing.assert_array_equal(out.u1, [0, 0])
    pd = _core.PDController(_core.PDConfig(kp=3.0, kd=0.5))
    np.testing.assert_allclose(pd.step(Q, QD, REF, DT).tau, -3 * (Q - REF.q) - 0.5 * (QD - REF.qd))


@pytest.mark.parametrize("kwargs", [
    {}, dict(switching=_core.SwitchingLaw.sign), dict(neural_term=False), dict(learning=False),
    dict(k=3.0, delta=0.5, Qc=[[2.0, 0.3], [0.3, 1.0]],
         identifier=_core.IdentifierConfig(A=[[-3.0, 0.5], [0.0, -1.0]], Lambda=[2.0, 0.5])),
    dict(identifier=SERIES_PARALLEL),
    dict(identifier=SERIES_PARALLEL, u1_regressor=_core.U1Regressor.xhat),
    dict(u1_regressor=_core.U1Regressor.xhat),
], ids=["paper", "sign", "no_neural_term", "no_learning", "general", "series_parallel",
        "series_parallel_u1_xhat", "parallel_u1_xhat"])
def test_hybrid_steps_match_hand_computed_law(kwargs):
    cfg = _core.HybridConfig(**kwargs)
    ctl = _core.HybridController(cfg)
    ic = cfg.identifier
    np.testing.assert_allclose(ctl.Pc, _core.solve_lyapunov(ic.A, cfg.Qc), rtol=1e-15)
    xhat, W = np.array(ic.xhat0), np.array(ic.W0)
    rng = np.random.default_rng(2)
    lam = np.asarray(ic.Lambda)
    for i in range(10):
        # Δ* = q̄ - x* alternately inside and outside the boundary layer
        q = Q + 0.1 * rng.normal(size=2)
        qd = REF.qd + lam * (REF.q - q) + rng.normal(scale=[0.03, 0.5][i % 2], size=2)
        u1, u2, d_star, qbar, sig = expected_hybrid(cfg, ic, xhat, W, q, qd, REF)
        out = ctl.step(q, qd, REF, DT)
        assert out.status == _core.Status.ok
        np.testing.assert_allclose(out.u1, u1, rtol=1e-13, atol=1e-13)
        np.testing.assert_allclose(out.u2, u2, rtol=1e-13, atol=1e-13)
        np.testing.assert_allclose(out.delta_star, d_star, rtol=1e-13, atol=1e-15)
        np.testing.assert_allclose(out.tau, u1 + u2, rtol=1e-13, atol=1e-13)
        # the controller's identifier advanced by one Euler step on q̄ with u = τ
        delta = xhat - qbar
        s = cfg.learning and np.linalg.norm(delta) > 1.0
        xhat = xhat + DT * (ic.A @ xhat + W @ sig + out.tau)
        W = W - DT * s * ic.K_bar @ np.outer(delta, sig)
        np.testing.assert_allclose(ctl.identifier.xhat, xhat, rtol=1e-13, atol=1e-15)
        np.testing.assert_allclose(ctl.identifier.W, W, rtol=1e-13, atol=1e-15)
    if not cfg.learning:
        np.testing.assert_array_equal(ctl.identifier.W, ic.W0)
    ctl.reset()
    np.testing.assert_array_equal(ctl.identifier.xhat, ic.xhat0)


def test_boundary_layer_is_linear_inside_and_saturates_outside():
    ctl = _core.HybridController()
    ref = _core.ReferenceSample()  # x* = 0, so Δ* = q̄ = q' at q = 0
    for qd, expected in (([0.05, -0.02], [-40 * 0.5, 40 * 0.2]), ([0.3, -7.0], [-40, 40]),
                         ([0.0, 0.0], [0.0, 0.0])):
        out = ctl.step([0.0, 0.0], qd, ref, DT)  # k Pc⁻¹ = 10 · 4 I
        np.testing.assert_allclose(out.u2, expected, rtol=1e-12)
    sign = _core.HybridController(_core.HybridConfig(switching=_core.SwitchingLaw.sign))
    np.testing.assert_array_equal(sign.step([0.0, 0.0], [1e-9, 0.0], ref, DT).u2, [-40, 0])


def test_torque_limit_clips_and_flags():
    safety = _core.SafetyConfig(torque_limit=[1.0, 2.0])
    pd = _core.PDController(_core.PDConfig(safety=safety))
    out = pd.step([1.0, -1.0], [0.0, 0.0], _core.ReferenceSample(), DT)  # raw τ = (-10, 10)
    np.testing.assert_array_equal(out.tau, [-1.0, 2.0])
    assert out.status == _core.Status.torque_limited and not _core.is_fault(out.status)
    hybrid = _core.HybridController(_core.HybridConfig(safety=safety))
    out = hybrid.step(Q, [5.0, 5.0], REF, DT)
    assert np.all(np.abs(out.tau) <= [1.0, 2.0]) and out.status == _core.Status.torque_limited
    assert np.any(np.abs(out.u1 + out.u2) > [1.0, 2.0])  # the logged parts stay unclipped


BAD_MEASUREMENTS = [math.nan, math.inf, -math.inf, 1e300, 1e3 + 1]


@pytest.mark.parametrize("make", [
    lambda fault: _core.PDController(_core.PDConfig(safety=_core.SafetyConfig(fault_torque=fault))),
    lambda fault: _core.HybridController(
        _core.HybridConfig(safety=_core.SafetyConfig(fault_torque=fault))),
], ids=["pd", "hybrid"])
@pytest.mark.parametrize("fault", [_core.FaultTorque.hold_last, _core.FaultTorque.zero])
def test_bad_measurements_give_measurement_fault_and_a_finite_torque(make, fault):
    ctl = make(fault)
    good = ctl.step(Q, QD, REF, DT)
    ident = getattr(ctl, "identifier", None)
    frozen = None if ident is None else (ident.xhat.copy(), ident.W.copy())
    expected = good.tau if fault == _core.FaultTorque.hold_last else np.zeros(2)
    for bad in BAD_MEASUREMENTS:
        for q, qd in (([bad, 0.0], QD), (Q, [0.0, bad])):
            out = ctl.step(q, qd, REF, DT)
            assert out.status == _core.Status.measurement_fault
            assert np.all(np.isfinite(out.tau))
            np.testing.assert_array_equal(out.tau, expected)
    bad_ref = _core.ReferenceSample(q=[math.nan, 0.0])
    assert ctl.step(Q, QD, bad_ref, DT).status == _core.Status.measurement_fault
    for dt in (math.nan, 0.0, -DT):
        assert ctl.step(Q, QD, REF, dt).status == _core.Status.measurement_fault
    if ident is not None:  # learning frozen and x̂ held on fault ticks
        np.testing.assert_array_equal(ident.xhat, frozen[0])
        np.testing.assert_array_equal(ident.W, frozen[1])
    assert ctl.step(Q, QD, REF, DT).status == _core.Status.ok  # recovers on good data


@pytest.mark.parametrize("make,field", [
    (lambda: _core.HybridConfig(delta=0), "HybridConfig.delta"),
    (lambda: _core.HybridConfig(delta=-0.1), "HybridConfig.delta"),
    (lambda: _core.HybridConfig(k=-1.0), "HybridConfig.k"),
    (lambda: _core.HybridConfig(k=math.nan), "HybridConfig.k"),
    (lambda: _core.HybridConfig(Qc=[[1.0, 0.0], [0.0, -1.0]]), "HybridConfig.Qc"),
    (lambda: _core.HybridConfig(safety=_unvalidated_safety(torque_limit=[0.0, 1.0])),
     "HybridConfig.safety.torque_limit"),
    (lambda: _core.HybridConfig(safety=_unvalidated_safety(torque_limit=[5.0, -1.0])),
     "HybridConfig.safety.torque_limit"),
    (lambda: _core.HybridConfig(safety=_unvalidated_safety(measurement_bound=0.0)),
     "HybridConfig.safety.measurement_bound"),
    (lambda: _core.PDConfig(kp=-1.0), "PDConfig.kp"),
    (lambda: _core.PDConfig(kd=math.inf), "PDConfig.kd"),
    (lambda: _core.PDConfig(safety=_unvalidated_safety(torque_limit=[0.0, 0.0])),
     "PDConfig.safety.torque_limit"),
    (lambda: _core.SimConfig(dt=0), "SimConfig.dt"),
    (lambda: _core.SimConfig(dt=-1e-4), "SimConfig.dt"),
    (lambda: _core.SimConfig(dt=0.1), "SimConfig.dt"),  # beyond the integrator's limit
    (lambda: _core.SimConfig(duration=0), "SimConfig.duration"),
    (lambda: _core.SimConfig(duration=math.inf), "SimConfig.duration"),
    (lambda: _core.SimConfig(log_every=0), "SimConfig.log_every"),
    (lambda: _core.SimConfig(q0=[math.nan, 0.0]), "SimConfig.q0"),
    (lambda: _core.SimConfig(noise_std_qd=[-1.0, 0.0]), "SimConfig.noise_std_qd"),
    (lambda: _core.SimConfig(disturbance=_core.Disturbance(random_bandwidth=0.0)),
     "Disturbance.random_bandwidth"),
    (lambda: _core.Disturbance(random_std=[-0.1, 0.0]), "Disturbance.random_std"),
    (lambda: _core.SampledReference([0.0, 2.0, 1.0], np.zeros((3, 2))), "SampledReference.t"),
    (lambda: _core.SampledReference([0.0, 1.0, 1.0], np.zeros((3, 2))), "SampledReference.t"),
    (lambda: _core.SampledReference([0.0], np.zeros((1, 2))), "SampledReference.t"),
    (lambda: _core.SampledReference([0.0, math.nan], np.zeros((2, 2))), r"SampledReference.t\[1\]"),
    (lambda: _core.SampledReference([0.0, 1.0], [[0.0, 0.0], [math.inf, 0.0]]),
     r"SampledReference.q\[1\]"),
    (lambda: _core.SampledReference([0.0, 1.0, 2.0], np.zeros((2, 2))), "SampledReference.q"),
    (lambda: _core.SinusoidReference([1.0, math.nan], [1, 1], [0, 0], [0, 0]),
     "SinusoidReference.amplitude"),
    (lambda: _core.ConstantReference([math.inf, 0.0]), "ConstantReference.q"),
])
def test_bad_config_raises_value_error_naming_the_field(make, field):
    with pytest.raises(ValueError, match=field):
        make()


def test_controllers_recheck_configs_changed_after_construction():
    cfg = _core.HybridConfig()
    cfg.delta = 0.0
    with pytest.raises(ValueError, match=r"HybridConfig\.delta"):
        _core.HybridController(cfg)
    sim = _core.SimConfig()
    sim.dt = 0.0
    with pytest.raises(ValueError, match=r"SimConfig\.dt"):
        _core.simulate(sim, _core.TwoLinkArm(), _core.PDController(),
                       _core.SinusoidReference.paper())


def _unvalidated_safety(**fields):
    """A bad SafetyConfig built field by field (writes are not checked), so that the owner's
    validation is what catches it and names itself."""
    safety = _core.SafetyConfig()
    for name, value in fields.items():
        setattr(safety, name, value)
    return safety


def test_safety_config_validates_on_construction():
    with pytest.raises(ValueError, match="torque_limit"):
        _core.SafetyConfig(torque_limit=[0.0, 1.0])


def test_wrong_types_and_shapes_raise():
    # (config fields name themselves in their errors: test_field_types.py)
    ctl = _core.HybridController()
    with pytest.raises(ValueError, match=r"^q: expected 2 values, got 3$"):
        ctl.step([0.0, 0.0, 0.0], QD, REF, DT)
    with pytest.raises(TypeError):
        ctl.step(Q, QD, "ref", DT)
    with pytest.raises(TypeError, match=r"HybridConfig\.switching: expected SwitchingLaw"):
        _core.HybridConfig(switching="sign")
    with pytest.raises(TypeError, match=r"HybridConfig\.u1_regressor: expected U1Regressor"):
        _core.HybridConfig(u1_regressor="xhat")
    with pytest.raises(ValueError, match=r"U1Regressor\(2\): not a value of U1Regressor"):
        _core.HybridConfig(u1_regressor=_core.U1Regressor(2))
    with pytest.raises(ValueError, match=r"HybridConfig\.Qc: expected a 2x2 matrix"):
        _core.HybridConfig(Qc=np.eye(3))
    with pytest.raises(TypeError):
        _core.SampledReference([0.0, 1.0, 2.0], "q")
    with pytest.raises(TypeError):
        _core.HybridController(_core.PDConfig())


def test_sampled_reference_interpolates_the_knots_and_holds_outside():
    t = np.array([0.0, 0.5, 1.5, 2.0])
    q = np.column_stack([np.sin(t), t**2])
    ref = _core.SampledReference(t, q)
    np.testing.assert_array_equal(ref.times, t)
    np.testing.assert_array_equal(ref.values, q)
    for tk, qk in zip(t, q):
        np.testing.assert_allclose(ref.sample(tk).q, qk, atol=1e-14)
    for outside, end in ((-1.0, q[0]), (3.0, q[-1])):
        s = ref.sample(outside)
        np.testing.assert_array_equal(s.q, end)
        np.testing.assert_array_equal(s.qd, [0.0, 0.0])
    # natural spline: q'' = 0 at both ends, and q' is the derivative of q
    np.testing.assert_allclose(ref.sample(1e-12).qdd, [0.0, 0.0], atol=1e-9)
    h = 1e-6
    for tm in (0.3, 1.0, 1.7):
        fd = (ref.sample(tm + h).q - ref.sample(tm - h).q) / (2 * h)
        np.testing.assert_allclose(ref.sample(tm).qd, fd, rtol=1e-7, atol=1e-8)


@pytest.mark.parametrize("t", [[-1e300, 0.0], [-1e300, 1e300], [0.0, 1e160]])
def test_sampled_reference_rejects_time_steps_that_overflow_the_spline(t):
    # found by tests/fuzz/fuzz_config.py: such steps passed validation and sampled NaN
    with pytest.raises(ValueError, match="finite steps"):
        _core.SampledReference(t, [[0.0, 0.0], [1.0, 1.0]])
