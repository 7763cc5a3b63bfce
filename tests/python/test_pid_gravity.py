"""PID + gravity compensation (the ``pid_gravity`` kind, docs/baselines.md; the worked example of
docs/adding.md): the torque of every tick of a closed-loop run against a NumPy re-statement of
tau = -kp e - ki I - kd e' + g_hat(q) (I the clamped, conditionally integrated sum of e dt),
the design rule's gains against the pole placement m (s + w)^3, the steady-state error PD +
gravity leaves under a gravity-model error and PID removes (both against the equilibrium they
predict), the scenario on a robot, its TOML file, a sweep over ki, and the anti-windup."""

import dataclasses

import numpy as np
import pytest

import oracle_baselines as ob
import neurocore as nc
from neurocore import _core, registry, robot_design

from robot_support import needs_data

DT = 1e-4
# the paper's arm without Coulomb friction (a sticking joint would hold any error at rest), so
# that the equilibrium is the gravity balance alone
NO_COULOMB = dict(ob.PAPER_ARM, kappa=(0.0, 0.0))
HOLD = np.array([0.5, 0.3])  # a constant reference q* [rad]


def arm_params(**kw):
    return nc.ArmParams(kappa=[0.0, 0.0], **kw)


# gains of the design rule's triple pole at w = 3 rad/s on the arm's heaviest inertia m = 6.45
# kg m² (kp = 3 w² m, kd = 3 w m, ki = w³ m), rounded
KP, KD, KI = (175.0, 175.0), (58.0, 58.0), (175.0, 175.0)


def pid(kp=KP, ki=KI, kd=KD, **kw):
    return nc.PIDGravityConfig(kp=list(kp), ki=list(ki), kd=list(kd), **kw)


def numpy_pid(p, kp, ki, kd, limit, dt, q, qd, q_ref, qd_ref, clipped):
    """tau of every tick (K, 2) of the law on these states, I_k = clamp(I_{k-1} + e_{k-1} dt)
    except after a clipped tick, I_0 = 0; and the number of ticks the clamp changed I."""
    kp, ki, kd, limit = (np.asarray(x, dtype=float) for x in (kp, ki, kd, limit))
    e, ed = q - q_ref, qd - qd_ref
    g = ob.gravity(p, q)
    tau, integral, clamped = np.empty_like(q), np.zeros(2), 0
    for k in range(len(q)):
        tau[k] = -kp * e[k] - ki * integral - kd * ed[k] + g[k]
        if not clipped[k]:
            free = integral + e[k] * dt
            integral = np.clip(free, -limit, limit)
            clamped += int(np.any(integral != free))
    return tau, clamped


@pytest.mark.parametrize("limit, torque_limit", [([np.inf, np.inf], [np.inf, np.inf]),
                                                  ([0.01, 0.004], [40.0, 12.0])])
def test_every_ticks_torque_is_the_numpy_laws(limit, torque_limit):
    truth = nc.ArmParams(m_load=0.5)
    errors = nc.ModelErrors(mass_scale=1.2, payload_known=False)
    model = nc.TwoLinkNominalModel.with_errors(truth, errors)
    safety = nc.SafetyConfig(2, torque_limit=torque_limit)
    config = pid(integral_limit=limit, safety=safety)
    controller = nc.PIDGravityController(config, model)
    log = _core.simulate(nc.SimConfig(dt=DT, duration=1.0, log_every=1), nc.TwoLinkArm(truth),
                         controller, nc.SinusoidReference.paper())
    assert log.ticks == 10000 and not log.diverged
    clipped = (np.asarray(log.status) & int(nc.Status.torque_limited)) != 0
    q_ref, qd_ref, _ = ob.sinusoid_reference(np.asarray(log.t))
    law, clamped = numpy_pid(ob.with_errors(dict(ob.PAPER_ARM, m_load=0.5), mass_scale=1.2,
                                   payload_known=False),
                    config.kp, config.ki, config.kd, limit, DT, np.asarray(log.q),
                    np.asarray(log.qd), q_ref, qd_ref, clipped)
    expected = np.clip(law, -np.asarray(torque_limit), np.asarray(torque_limit))
    assert np.max(np.abs(np.asarray(log.tau) - expected)) < 1e-9
    if np.isfinite(limit[0]):  # the case tests the clamp and the clipping, so both happen
        assert clipped.any() and not clipped.all() and clamped > 0
    else:
        assert not clipped.any() and clamped == 0


def test_the_design_rule_places_a_triple_pole_at_the_pd_bandwidth():
    # a design of any arm will do: the rule is algebra on (m_heavy, pd_bandwidth)
    design = dataclasses.make_dataclass("D", ["m_heavy", "pd_bandwidth"])(2.5, 8.0)
    config = nc.PIDGravityConfig(3)
    registry.CONTROLLER_TYPES["pid_gravity"].design_gains(design, config)
    m, w = 2.5, 8.0
    # m s^3 + kd s^2 + kp s + ki has the roots of m (s + w)^3: -w three times
    for i in range(3):
        roots = np.roots([m, config.kd[i], config.kp[i], config.ki[i]])
        np.testing.assert_allclose(roots, [-w, -w, -w], rtol=1e-4)
        np.testing.assert_allclose([m, config.kd[i], config.kp[i], config.ki[i]],
                                   np.polynomial.polynomial.polyfromroots([-w] * 3)[::-1] * m)


def equilibrium_error(p_true, p_model, kp, q_ref):
    """e with -kp e + g_hat(q* + e) = g(q* + e): where PD + gravity comes to rest (fixed-point
    iteration, kp large enough to contract)."""
    e = np.zeros(2)
    for _ in range(200):
        q = (q_ref + e)[None, :]
        e = (ob.gravity(p_model, q)[0] - ob.gravity(p_true, q)[0]) / kp
    return e


def test_pid_removes_the_steady_state_error_pd_gravity_leaves():
    errors = nc.ModelErrors(mass_scale=1.15)
    hold = nc.ConstantReference(HOLD)
    kp, kd, ki = np.array(KP), np.array(KD), np.array(KI)
    common = dict(arm=arm_params(), model_errors=errors, reference=hold, duration=10.0,
                  q0=HOLD, qd0=[0.0, 0.0])
    pd = nc.simulate(nc.Scenario.paper("pd_gravity", controller=nc.PDGravityConfig(
        kp=kp, kd=kd), **common))
    pi = nc.simulate(nc.Scenario.paper("pid_gravity", controller=pid(kp, ki, kd), **common))
    predicted = equilibrium_error(NO_COULOMB, ob.with_errors(NO_COULOMB, mass_scale=1.15), kp,
                                  HOLD)
    assert np.all(np.abs(predicted) > 0.005)  # the error is there to remove
    pd_error = np.asarray(pd.q)[-1] - HOLD
    pid_error = np.asarray(pi.q)[-1] - HOLD
    np.testing.assert_allclose(pd_error, predicted, rtol=1e-3, atol=1e-5)
    assert np.all(np.abs(pid_error) < 1e-3 * np.abs(predicted))
    # and the integral holds the gravity error: ki I = -(g - g_hat) at rest
    g_err = (ob.gravity(ob.with_errors(NO_COULOMB, mass_scale=1.15), HOLD[None])[0]
             - ob.gravity(NO_COULOMB, HOLD[None])[0])
    np.testing.assert_allclose(np.asarray(pi.tau)[-1], ob.gravity(NO_COULOMB, HOLD[None])[0],
                               rtol=1e-3)
    assert np.all(np.abs(g_err) > 0.5)


def test_the_paper_kind_runs_with_the_configs_defaults():
    s = nc.Scenario.paper("pid_gravity", duration=2.0)
    assert s.controller == nc.PIDGravityConfig()
    result = nc.simulate(s)
    assert not result.diverged
    # the paper's sinusoid tracked: the same order of error as PD + gravity at the same kp, kd
    pd = nc.simulate(nc.Scenario.paper("pd_gravity", duration=2.0))
    assert result.metrics()["rms_tracking_error"] < 1.5 * pd.metrics()["rms_tracking_error"]


@needs_data
def test_the_kind_on_a_robot_has_the_rules_gains_and_removes_the_gravity_error():
    robot = nc.robots.load("ur5")
    d = robot_design.scenario_design(robot)
    pose = d.start()[0]
    hold = nc.ConstantReference(pose)
    errors = nc.ModelErrors(mass_scale=1.2)
    s = nc.Scenario.paper("pid_gravity", arm=robot, reference=hold, q0=pose, qd0=np.zeros(6),
                          duration=3.0, model_errors=errors)
    w, m = d.pd_bandwidth, d.m_heavy
    np.testing.assert_allclose(s.controller.kp, 3 * w**2 * m)
    np.testing.assert_allclose(s.controller.kd, 3 * w * m)
    np.testing.assert_allclose(s.controller.ki, w**3 * m)
    np.testing.assert_array_equal(s.controller.safety.torque_limit, robot.effort_limits)
    pd = nc.Scenario.paper("pd_gravity", arm=robot, reference=hold, q0=pose, qd0=np.zeros(6),
                           duration=3.0, model_errors=errors)
    finals = [np.abs(np.asarray(nc.simulate(x).q)[-1] - pose).max() for x in (pd, s)]
    assert finals[0] > 1e-3  # PD + gravity rests off the pose
    assert finals[1] < 0.01 * finals[0]  # the integral takes the gravity error away


def test_a_scenario_file_round_trips():
    s = nc.Scenario.paper("pid_gravity", controller=pid(integral_limit=[0.05, np.inf]),
                          model_errors=nc.ModelErrors(mass_scale=0.9), duration=0.2,
                          name="pid_run")
    text = s.to_toml()
    assert 'type = "pid_gravity"' in text and "integral_limit" in text
    back = nc.Scenario.from_toml_string(text)
    assert back == s
    np.testing.assert_array_equal(nc.simulate(back).tau, nc.simulate(s).tau)


def test_a_sweep_over_ki_is_the_scenarios_one_by_one():
    hold = nc.ConstantReference(HOLD)
    base = nc.Scenario.paper("pid_gravity", controller=pid(), arm=arm_params(), reference=hold,
                             q0=HOLD, qd0=[0.0, 0.0], duration=3.0,
                             model_errors=nc.ModelErrors(mass_scale=1.15))
    kis = [[0.0, 0.0], [60.0, 60.0], [175.0, 175.0]]
    swept = nc.sweep(base, grid={"controller.ki": kis}, keep="results", progress=False)
    finals = []
    for item, ki in zip(swept, kis):
        assert list(item.scenario.controller.ki) == ki
        np.testing.assert_array_equal(item.result.tau, nc.simulate(dataclasses.replace(
            base, controller=pid(ki=ki))).tau)
        finals.append(np.abs(np.asarray(item.result.q)[-1] - HOLD).max())
    # more integral action, less error left after 3 s; ki = 0 is PD + gravity's error
    assert finals[0] > finals[1] > finals[2]
    df = swept.to_dataframe()  # a vector field is a column per joint
    assert [[a, b] for a, b in zip(df["controller.ki_1"], df["controller.ki_2"])] == kis


def windup_run(anti_windup: bool):
    """A step of the reference the torque limit cannot follow at once: 0.6 s saturated, then
    the hold. Without anti-windup (no clamp, and the clipped ticks integrated: the C++ rule
    switched off by an ablation in Python) the integral winds up while clipped."""
    hold = nc.ConstantReference([1.2, 0.3])
    safety = nc.SafetyConfig(2, torque_limit=[45.0, 15.0])
    config = pid(safety=safety, integral_limit=[0.05, 0.05] if anti_windup else [np.inf] * 2)
    s = nc.Scenario.paper("pid_gravity", controller=config, arm=arm_params(), reference=hold,
                          q0=[0.2, 0.3], qd0=[0.0, 0.0], duration=6.0, log_every=1)
    return s


def test_anti_windup_bounds_the_integral_and_the_overshoot():
    target = np.array([1.2, 0.3])
    with_aw = windup_run(True)
    result = nc.simulate(with_aw)
    clipped = (np.asarray(result.status) & int(nc.Status.torque_limited)) != 0
    assert clipped[:100].any()  # the step saturates the actuator

    # the controller's integral, read back from the torques of the unclipped ticks:
    # ki I = g_hat(q) - kp e - kd e' - tau; it stays within the clamp
    cfg = with_aw.controller
    q, qd, tau = (np.asarray(x) for x in (result.q, result.qd, result.tau))
    ki_I = ob.gravity(NO_COULOMB, q) - cfg.kp * (q - target) - cfg.kd * qd - tau
    integral = ki_I[~clipped] / cfg.ki
    assert np.abs(integral).max() <= 0.05 + 1e-9
    assert np.abs(integral).max() > 0.049  # and reaches it: the clamp is what bounds it

    # the ablation: a PythonController with the same law and guard, integrating every tick
    model = nc.TwoLinkNominalModel(arm_params())

    class Windup(nc.PythonController):
        def __init__(self):
            super().__init__(2, safety=cfg.safety)
            self.integral = np.zeros(2)

        def law(self, q, qd, ref, dt):
            e = q - ref.q
            tau = (-cfg.kp * e - cfg.ki * self.integral - cfg.kd * (qd - ref.qd)
                   + model.gravity(q))
            self.integral = self.integral + e * dt
            return tau

    windup = nc.simulate(dataclasses.replace(with_aw, controller=Windup()))
    overshoot = [float(np.max(np.asarray(r.q)[:, 0] - target[0])) for r in (result, windup)]
    assert overshoot[1] > 0.05  # the wound-up integral throws the joint past the target
    assert overshoot[0] < 0.5 * overshoot[1]
    # both settle: the anti-windup does not cost the steady state
    assert np.abs(np.asarray(result.q)[-1] - target).max() < 1e-3


def test_a_bad_field_is_refused_naming_it():
    for field, value in [("ki", [-1.0, 0.0]), ("integral_limit", [0.0, 1.0]),
                         ("integral_limit", [np.nan, 1.0]), ("kp", [1.0, np.inf])]:
        with pytest.raises(ValueError, match=f"PIDGravityConfig.{field}"):
            nc.Scenario.paper("pid_gravity", controller=nc.PIDGravityConfig(**{field: value}))
