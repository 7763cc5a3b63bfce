"""The gain design rule (neurocore.robot_design) as Scenario.paper's default for a robot: the
UR5's hybrid run off the torque limit and tracking better than without the rule, k recomputed
here from the arm's inverse dynamics, every override taking precedence, the two-joint setup
untouched, and the rule's guards. Tests that need a RobotArm skip without Pinocchio."""

import copy
import dataclasses
import types

import numpy as np
import pytest

import neurocore as nc
from neurocore import robot_design, robots

from robot_support import needs_data

DURATION = 2.0


def limited_share(result) -> float:
    return result.flag_ticks.get("torque_limited", 0) / result.ticks


@pytest.fixture(scope="module")
def ur5():
    if not robot_support_ok():
        pytest.skip("needs RobotArm and example-robot-data")
    return robots.load("ur5")


def robot_support_ok() -> bool:
    from robot_support import HAVE_DATA, HAVE_ROBOTS

    return HAVE_ROBOTS and HAVE_DATA


@pytest.fixture(scope="module")
def ur5_runs(ur5):
    """The hybrid on the UR5 over 2 s: by the rule (the default), without it (design=False,
    today's setup before the rule), and the paper's gains on the rule's reference and start."""
    ruled = nc.Scenario.paper("hybrid", arm=ur5, duration=DURATION, settle_time=1.0)
    old = nc.Scenario.paper("hybrid", arm=ur5, duration=DURATION, settle_time=1.0,
                            design=False)
    paper_gains = dataclasses.replace(ruled, controller=old.controller)
    return {name: nc.simulate(s) for name, s in
            (("rule", ruled), ("old", old), ("paper_gains", paper_gains))}


# --- the UR5's hybrid run by the rule ---------------------------------------------------------


@needs_data
def test_the_ur5_hybrid_by_rule_stays_off_the_torque_limit(ur5_runs):
    # the issue: without the rule the run sits at the torque limit on most ticks
    assert limited_share(ur5_runs["old"]) > 0.5
    assert limited_share(ur5_runs["paper_gains"]) > 0.5
    assert limited_share(ur5_runs["rule"]) < 0.01


@needs_data
def test_the_ur5_hybrid_by_rule_tracks_better_than_without_it(ur5_runs):
    rms = {k: r.metrics()["rms_tracking_error"] for k, r in ur5_runs.items()}
    assert not any(r.metrics()["diverged"] for r in ur5_runs.values())
    assert rms["rule"] < rms["old"] / 2, rms
    # on the rule's own reference the paper's gains track about as well (measured: 1.4 % lower
    # RMS), by switching the torque every tick: the rule buys a smooth torque, not accuracy
    assert rms["rule"] < 1.1 * rms["paper_gains"], rms


@needs_data
def test_the_ur5_hybrid_by_rule_does_not_chatter(ur5_runs):
    metrics = {k: r.metrics() for k, r in ur5_runs.items()}
    switching = {k: max(m["switching_frequency"]) for k, m in metrics.items()}
    assert switching["rule"] < 100 and switching["paper_gains"] > 5000, switching
    variation = {k: m["torque_variation"] for k, m in metrics.items()}
    assert variation["rule"] * 1000 < variation["paper_gains"], variation


@needs_data
def test_k_is_margin_times_lambda_max_pc_times_sup_d_from_the_inverse_dynamics(ur5):
    scenario = nc.Scenario.paper("hybrid", arm=ur5)
    # the reference, derived here: the middle of the ranges, a_i = min(0.5, h_i / 2, v_i / 2)
    limits = np.asarray(ur5.position_limits)
    nominal = limits.mean(axis=1)
    room = np.minimum(nominal - limits[:, 0], limits[:, 1] - nominal)
    a = np.minimum(0.5, 0.5 * np.minimum(room, np.asarray(ur5.velocity_limits)))
    phase = np.arange(6) * np.pi / 2
    t = np.linspace(0, 2 * np.pi, 20001)  # a finer grid than the rule's, one period
    angle = t[:, None] + phase
    q, qd, qdd = nominal + a * np.sin(angle), a * np.cos(angle), -a * np.sin(angle)
    for ti in (0.0, 0.7, 4.1):
        s = scenario.reference.sample(ti)
        np.testing.assert_allclose(s.q, nominal + a * np.sin(ti + phase), atol=1e-14)
    np.testing.assert_allclose(scenario.sim.q0, q[0], atol=1e-15)  # starts on the reference
    np.testing.assert_allclose(scenario.sim.qd0, qd[0], atol=1e-15)
    # u1 = φ − A x* = (q'' + q') + 2 (q' + q) with A = −2 I, Λ = I; Pc = I/4 from the Lyapunov
    # equation −2 Pc − 2 Pc = −I, so λmax(Pc) = 1/4 and k = 2 · 1/4 · sup ‖d‖
    tau = np.array([ur5.inverse_dynamics(x, v, w) for x, v, w in zip(q, qd, qdd)])
    d = tau - (qdd + 3 * qd + 2 * q)
    k = 2 * 0.25 * np.linalg.norm(d, axis=1).max()
    assert scenario.controller.k == pytest.approx(k, rel=1e-4)
    # the layer is at least twice its discrete-time limit k λmax(Pc⁻¹) sup λmax(M⁻¹) dt / 2
    m_inv = max(1 / np.linalg.eigvalsh(ur5.mass_matrix(x)).min() for x in q[::50])
    assert scenario.controller.delta >= 0.1
    assert scenario.controller.delta >= 0.999 * 2 * k * 4 * m_inv * 1e-4 / 2


@needs_data
def test_every_kind_gets_the_same_closed_loop_double_pole(ur5):
    d = robot_design.scenario_design(ur5)
    m, w = d.m_heavy, d.pd_bandwidth
    pd = nc.Scenario.paper("pd", arm=ur5).controller
    # m s² + kd s + kp = m (s + ω)²
    assert (pd.kp, pd.kd) == pytest.approx((m * w**2, 2 * m * w), rel=1e-12)
    pdg = nc.Scenario.paper("pd_gravity", arm=ur5).controller
    np.testing.assert_allclose(pdg.kp, pd.kp, rtol=1e-15)
    np.testing.assert_allclose(pdg.kd, pd.kd, rtol=1e-15)
    ct = nc.Scenario.paper("computed_torque", arm=ur5).controller  # s² + kd s + kp = (s + ω)²
    np.testing.assert_allclose(ct.kp, w**2, rtol=1e-12)
    np.testing.assert_allclose(ct.kd, 2 * w, rtol=1e-12)
    sl = nc.Scenario.paper("slotine_li", arm=ur5).controller
    # M (e'' + Λ e') = −k (e' + Λ e): m s² + (m Λ + k) s + k Λ, the PD's polynomial
    np.testing.assert_allclose(m * sl.Lambda + sl.k, pd.kd, rtol=1e-12)
    np.testing.assert_allclose(sl.k * sl.Lambda, pd.kp, rtol=1e-12)
    for kind in ("sliding", "sign"):
        c = nc.Scenario.paper(kind, arm=ur5).controller
        assert (c.k, c.delta) == (d.k, d.delta)
    assert not nc.Scenario.paper("sliding", arm=ur5).controller.neural_term  # presets kept
    assert nc.Scenario.paper("sign", arm=ur5).controller.switching == nc.SwitchingLaw.sign


# --- what is given takes precedence -----------------------------------------------------------


@needs_data
def test_reference_start_controller_k_and_delta_given_override_the_rule(ur5):
    d = robot_design.scenario_design(ur5)
    hold = nc.ConstantReference(np.full(6, 0.2))
    s = nc.Scenario.paper("hybrid", arm=ur5, reference=hold)
    assert s.reference is not None and np.allclose(s.reference.sample(3.0).q, 0.2)
    np.testing.assert_array_equal(s.sim.q0, np.full(6, 0.2))  # starts on the given reference
    assert s.controller.k == d.k  # the gains still the rule's
    s = nc.Scenario.paper("hybrid", arm=ur5, q0=np.zeros(6), qd0=np.ones(6))
    np.testing.assert_array_equal(s.sim.q0, np.zeros(6))
    np.testing.assert_array_equal(s.sim.qd0, np.ones(6))
    np.testing.assert_allclose(s.reference.sample(0.5).q, d.reference([0.5])[0][0])
    cfg = nc.HybridConfig(6, k=20.0)
    s = nc.Scenario.paper("hybrid", arm=ur5, controller=cfg)
    with_limits = copy.copy(cfg)  # the given config, with the robot's torque limits
    with_limits.safety.torque_limit = ur5.effort_limits
    assert s.controller == with_limits
    np.testing.assert_allclose(s.sim.q0, d.start()[0])  # the start is still the rule's
    s = nc.Scenario.paper("hybrid", arm=ur5, k=7.0)
    assert (s.controller.k, s.controller.delta) == (7.0, d.delta)
    s = nc.Scenario.paper("hybrid", arm=ur5, delta=0.3)
    assert (s.controller.k, s.controller.delta) == (d.k, 0.3)


@needs_data
def test_design_false_is_the_setup_without_the_rule(ur5):
    s = nc.Scenario.paper("hybrid", arm=ur5, design=False)
    assert s.controller.k == nc.HybridConfig(6).k and s.controller.delta == 0.1
    np.testing.assert_array_equal(s.sim.q0, np.zeros(6))
    np.testing.assert_array_equal(s.reference.sample(1.0).q, np.zeros(6))


@needs_data
def test_a_given_design_is_used_as_it_is_and_the_rule_follows_dt(ur5):
    d = nc.design(ur5, dt=1e-4, margin=3.0)
    s = nc.Scenario.paper("hybrid", arm=ur5, design=d)
    assert s.controller.k == d.k == pytest.approx(1.5 * nc.design(ur5, dt=1e-4).k, rel=1e-12)
    # a coarser step: the layer's discrete-time limit grows with dt, and PD's kd cap lowers ω
    coarse = nc.Scenario.paper("hybrid", arm=ur5, dt=1e-3).controller
    assert coarse.delta > nc.Scenario.paper("hybrid", arm=ur5).controller.delta
    with pytest.raises(ValueError, match="RobotDesign of 6 joints for an arm of 2"):
        nc.Scenario.paper("hybrid", design=d)
    with pytest.raises(TypeError, match="design must be True, False or a RobotDesign"):
        nc.Scenario.paper("hybrid", arm=ur5, design="yes")


@needs_data
def test_a_designed_scenario_round_trips_through_toml(ur5):
    s = nc.Scenario.paper("slotine_li", arm=ur5, duration=1.0)
    assert nc.Scenario.from_toml_string(s.to_toml()) == s


# --- two joints: the paper's setup, unchanged -------------------------------------------------


def test_two_joints_keep_the_papers_setup_field_by_field():
    s = nc.Scenario.paper("hybrid")
    by_hand = nc.Scenario(name="hybrid", controller=nc.HybridConfig(),
                          reference=nc.SinusoidReference.paper(),
                          sim=nc.SimConfig(log_every=10))
    assert s == by_hand
    assert nc.Scenario.paper("hybrid", design=False) == s


@needs_data
def test_a_two_joint_robot_keeps_the_papers_setup():
    two_link = robots.load("two_link")
    s = nc.Scenario.paper("hybrid", arm=two_link)
    assert s == nc.Scenario.paper("hybrid", arm=two_link, design=False)
    assert s.reference == nc.SinusoidReference.paper()
    limits = nc.SafetyConfig(2, torque_limit=two_link.effort_limits)
    assert s.controller == nc.HybridConfig(2, safety=limits)
    assert s.sim == nc.SimConfig(2, log_every=10)


# --- the rule's guards --------------------------------------------------------------------------


def test_design_refuses_an_arm_without_the_model_it_needs():
    plant = types.SimpleNamespace(n_joints=3, position_limits=np.zeros((3, 2)))
    assert not robot_design.designable(plant)
    with pytest.raises(ValueError, match="no velocity_limits, effort_limits, mass_matrix"):
        nc.design(plant)


def test_a_mujoco_arm_is_not_designable():
    mujoco = pytest.importorskip("neurocore.mujoco")
    try:
        arm = mujoco.load("two_link")
    except ImportError as err:
        pytest.skip(str(err))
    assert not robot_design.designable(arm)  # no inverse dynamics: paper() keeps the hold


def test_the_nominal_pose_of_an_unbounded_joint_has_room_inside_its_limits():
    arm = types.SimpleNamespace(position_limits=[[-1.0, 3.0], [-np.inf, np.inf], [0.5, np.inf],
                                                 [-np.inf, -2.0], [-np.inf, 4.0]])
    np.testing.assert_array_equal(robot_design.nominal_pose(arm), [1.0, 0.0, 1.5, -3.0, 0.0])


@pytest.mark.parametrize("name", ["horizon", "dt", "margin", "layer_margin", "delta_paper",
                                  "pd_bandwidth", "frequency", "grid_step"])
@pytest.mark.parametrize("value", [-1.0, 0.0, np.inf, np.nan, "x", None])
def test_design_names_a_bad_number(name, value):
    with pytest.raises(ValueError, match=f"^{name} must be positive and finite, got "):
        nc.design(object(), **{name: value})


@needs_data
def test_scenario_paper_names_a_bad_dt_of_a_robot(ur5):
    with pytest.raises(ValueError, match="^dt must be positive and finite, got 'x'"):
        nc.Scenario.paper("hybrid", arm=ur5, dt="x")


@needs_data
def test_a_design_refuses_a_config_it_has_no_gains_for(ur5):
    d = robot_design.scenario_design(ur5)
    with pytest.raises(ValueError, match="the design is for 6 joints, the config has 2"):
        d.apply(nc.HybridConfig())
    with pytest.raises(TypeError, match="the design has no gains for a IdentifierConfig"):
        d.apply(nc.IdentifierConfig(6))
