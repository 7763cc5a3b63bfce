"""Plant uncertainty (perturbed_arm) and the C++ loop's measurement noise and disturbances."""

import pickle

import numpy as np
import pytest

import neurocore as nc
from neurocore.uncertainty import perturbed_arm

# --- perturbed_arm ----------------------------------------------------------------------------


def test_perturbed_arm_draws_inside_the_ranges_and_leaves_the_rest():
    rng = np.random.default_rng(1)
    base = nc.ArmParams()
    arms = [perturbed_arm(rng, payload=(0.5, 2.0), mass_scale=(0.8, 1.2),
                          friction_scale=(0.5, 3.0)) for _ in range(300)]
    m_load = np.array([a.m_load for a in arms])
    assert m_load.min() >= 0.5 and m_load.max() <= 2.0
    # uniform: the mean within 4 standard errors of the middle
    assert abs(m_load.mean() - 1.25) < 4 * 1.5 / np.sqrt(12 * len(arms))
    for a in arms:
        assert 0.8 * base.m1 <= a.m1 <= 1.2 * base.m1 and 0.8 * base.m2 <= a.m2 <= 1.2 * base.m2
        assert np.all((a.nu >= 0.5 * base.nu) & (a.nu <= 3.0 * base.nu))
        assert np.all((a.kappa >= 0.5 * base.kappa) & (a.kappa <= 3.0 * base.kappa))
        assert (a.l1, a.l2, a.r1, a.r2, a.g) == (base.l1, base.l2, base.r1, base.r2, base.g)
    # every joint draws its own factor
    nu = np.array([a.nu for a in arms])
    assert np.all(nu[:, 0] != nu[:, 1])


def test_perturbed_arm_is_reproducible_from_the_generator_and_keeps_base():
    base = nc.ArmParams(m_load=0.3)
    a = perturbed_arm(np.random.default_rng(7), base, friction_scale=(0.5, 2.0))
    b = perturbed_arm(np.random.default_rng(7), base, friction_scale=(0.5, 2.0))
    assert pickle.dumps(a) == pickle.dumps(b)
    assert base.m_load == 0.3 and np.array_equal(base.nu, [0.4, 0.4])  # base not modified
    # ranges left out keep the base values
    same = perturbed_arm(np.random.default_rng(0), base)
    assert pickle.dumps(same) == pickle.dumps(base)
    only_payload = perturbed_arm(np.random.default_rng(0), base, payload=(1.0, 1.0))
    assert only_payload.m_load == 1.0 and only_payload.m2 == base.m2


@pytest.mark.parametrize(
    "kwargs, name",
    [
        (dict(payload=(-0.1, 1.0)), "payload"),
        (dict(payload=(2.0, 1.0)), "payload"),
        (dict(mass_scale=(0.0, 1.0)), "mass_scale"),
        (dict(friction_scale=(1.0, float("nan"))), "friction_scale"),
        (dict(length_scale=(1.0,)), "length_scale"),
        (dict(friction_scale="wide"), "friction_scale"),
    ],
)
def test_perturbed_arm_rejects_bad_ranges_by_name(kwargs, name):
    with pytest.raises(ValueError, match=name):
        perturbed_arm(np.random.default_rng(0), **kwargs)


def test_perturbed_arm_wants_a_generator():
    with pytest.raises(TypeError, match="Generator"):
        perturbed_arm(0)
    with pytest.raises(TypeError, match="base"):
        perturbed_arm(np.random.default_rng(0), base="paper")


# --- disturbances and noise in the C++ loop ----------------------------------------------------

# A static case derived by hand: no gravity and no Coulomb friction, so at rest (q' = 0,
# q'' = 0) the arm's equation M q'' + V q' + G + F = τ + d reduces to 0 = τ + d, and the PD law
# τ = -kp (q - q*) - kd q' gives the steady error e = d / kp, joint by joint, whatever M is.
STATIC_ARM = nc.ArmParams(g=0.0, kappa=[0.0, 0.0])
STIFF_PD = nc.PDConfig(kp=100.0, kd=30.0)  # settles in about 2 s (slowest pole ~2.6 1/s)
SET_POINT = (0.3, -0.2)


def _regulate(disturbance, duration=10.0, arm=STATIC_ARM, seed=0):
    sim = nc.SimConfig(q0=SET_POINT, qd0=(0.0, 0.0), duration=duration, dt=1e-3, log_every=1,
                       disturbance=disturbance, seed=seed)
    return nc.simulate(nc.Scenario(name="pd", controller=STIFF_PD, arm=arm, sim=sim,
                                   reference=nc.ConstantReference(list(SET_POINT))))


def test_constant_disturbance_shifts_the_pd_steady_error_by_d_over_kp():
    d = np.array([1.0, -0.5])
    r = _regulate(nc.Disturbance(constant=d))
    np.testing.assert_allclose(r.tracking_error[-1], d / STIFF_PD.kp, rtol=1e-6)
    undisturbed = _regulate(nc.Disturbance())
    np.testing.assert_allclose(undisturbed.tracking_error[-1], 0.0, atol=1e-12)


def test_step_disturbance_acts_from_its_step_time_on():
    d = np.array([-2.0, 0.8])
    r = _regulate(nc.Disturbance(step=d, step_time=4.0), duration=14.0)
    before, after = r.tracking_error[r.t < 4.0], r.tracking_error[-1]
    np.testing.assert_allclose(before, 0.0, atol=1e-12)
    np.testing.assert_allclose(after, d / STIFF_PD.kp, rtol=1e-6)


def test_band_limited_disturbance_has_the_configured_std_and_bandwidth():
    # isolate d: no friction, no gravity; with every tick logged, d_k = ID(q_k, q'_k, q''_k) - τ_k
    # where q''_k is the finite difference of q' over the tick (the torque is held over it)
    std, bandwidth = np.array([2.0, 0.5]), 20.0
    arm = nc.ArmParams(g=0.0, kappa=[0.0, 0.0], nu=[0.0, 0.0])
    r = _regulate(nc.Disturbance(random_std=std, random_bandwidth=bandwidth), duration=20.0,
                  arm=arm, seed=3)
    plant = nc.TwoLinkArm(arm)
    qdd = np.diff(r.qd, axis=0) / r.scenario.sim.dt
    d = np.array([plant.inverse_dynamics(r.q[i], r.qd[i], qdd[i]) for i in range(len(qdd))])
    d -= r.tau[:-1]
    # 20 s of a process with correlation time 1/(2π 20 Hz) are ~1300 independent samples:
    # the std is known to ~2 %, so 10 % is a safe bound that still catches a wrong scale
    np.testing.assert_allclose(d.std(axis=0), std, rtol=0.1)
    assert np.all(np.abs(d.mean(axis=0)) < 0.1 * std)
    # first-order Gauss-Markov: correlation exp(-2π f τ) at lag τ = one correlation time
    lag = int(round(1 / (2 * np.pi * bandwidth) / r.scenario.sim.dt))
    x = (d - d.mean(axis=0)) / d.std(axis=0)
    corr = np.mean(x[:-lag] * x[lag:], axis=0)
    np.testing.assert_allclose(corr, np.exp(-2 * np.pi * bandwidth * lag * r.scenario.sim.dt),
                               atol=0.1)


def _noisy(seed, std_q=(1e-3, 2e-3), std_qd=(1e-2, 5e-3)):
    return nc.simulate(nc.Scenario.paper("pd", duration=2.0, log_every=1, noise_std_q=std_q,
                                         noise_std_qd=std_qd, seed=seed, settle_time=0.0))


def test_measurement_noise_is_reproducible_from_the_seed():
    a, b, c = _noisy(seed=5), _noisy(seed=5), _noisy(seed=6)
    for name in ("q", "qbar", "tau", "xhat", "W"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
    assert not np.array_equal(a.qbar, c.qbar)
    assert a.metrics() == b.metrics()


def test_measurement_noise_has_the_configured_std():
    # the logged q̄ is what the controller measured: q̄ = (q' + n_qd) + Λ (q + n_q), Λ = I,
    # so q̄ - (q' + q) is white with std sqrt(σ_q² + σ_qd²) per joint
    std_q, std_qd = np.array([1e-3, 2e-3]), np.array([1e-2, 5e-3])
    r = _noisy(seed=11, std_q=std_q, std_qd=std_qd)
    n = r.qbar - (r.qd + r.q)
    np.testing.assert_allclose(n.std(axis=0), np.hypot(std_q, std_qd), rtol=0.05)
    assert abs(np.corrcoef(n[:-1, 0], n[1:, 0])[0, 1]) < 0.05  # white: drawn afresh per tick
    clean = _noisy(seed=11, std_q=(0.0, 0.0), std_qd=(0.0, 0.0))
    np.testing.assert_allclose(clean.qbar, clean.qd + clean.q, atol=1e-12)
