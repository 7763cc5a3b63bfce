"""The robots study (neurocore.studies.robots): its rules for the reference and the gains,
checked against the C++ reference and controller, the hand-written two-link arm, and the
limits of the UR5 and the Panda. Without Pinocchio (or the robots' URDFs) the tests that need
a RobotArm skip, saying why."""

import csv
import math

import numpy as np
import pytest

import neurocore as nc
from neurocore import robots
from neurocore.studies import robots as study

from robot_support import HAVE_DATA, HAVE_ROBOTS, WHY_NO_DATA, WHY_NOT, needs_data, needs_robots
WHY_NO_STUDY = study.unavailable_reason()
needs_study = pytest.mark.skipif(WHY_NO_STUDY is not None, reason=str(WHY_NO_STUDY))


@pytest.fixture(scope="module")
def designs():
    if not (HAVE_ROBOTS and HAVE_DATA):
        pytest.skip(WHY_NOT or f"no robot data: {WHY_NO_DATA}")
    return {name: study.design(study.load_robot(name), name) for name in study.ROBOT_NAMES}


# --- the design's formulas are the C++ ones ---------------------------------------------------


def test_reference_samples_are_the_sinusoid_in_closed_form():
    a, w, phase, offset = (np.array(v) for v in ([0.5, 0.3], [1.0, 2.5], [0.0, math.pi / 2],
                                                  [0.2, -1.0]))
    t = np.array([0.0, 0.37, 1.9, 7.5])
    q, qd, qdd = study.reference_samples(offset, a, w, phase, t)
    angle = w * t[:, None] + phase
    np.testing.assert_allclose(q, offset + a * np.sin(angle), rtol=0, atol=1e-15)
    np.testing.assert_allclose(qd, a * w * np.cos(angle), rtol=0, atol=1e-13)
    np.testing.assert_allclose(qdd, -a * w**2 * np.sin(angle), rtol=0, atol=1e-13)


def test_sliding_u1_is_phi_less_a_x_star():
    # u1 = φ - A x*, x* = q*' + Λ q*, φ = q*'' + Λ q*' (docs/theory.md section 4), at 3 joints
    A, Lambda = np.array([[-2.0, 0.3, 0.0], [0.0, -3.0, 0.1], [0.2, 0.0, -1.5]]), [1.0, 0.5, 2.0]
    q, qd, qdd = np.random.default_rng(3).uniform(-2, 2, (3, 5, 3))
    u1 = study.sliding_u1(q, qd, qdd, A, Lambda)
    expected = (qdd + Lambda * qd) - (qd + Lambda * q) @ A.T
    np.testing.assert_allclose(u1, expected, rtol=1e-14, atol=1e-13)


def test_layer_limit_is_the_gains_studys_discrete_limit():
    from neurocore.studies import discrete_gain_limit
    from neurocore.studies.gains import layer_limit

    Pc = nc.HybridController(nc.HybridConfig()).Pc
    # k λmax(Pc⁻¹) m dt / 2 with Pc = I/4: 10 · 4 · m · 1e-4 / 2
    assert layer_limit(10.0, Pc, 3.0, 1e-4) == pytest.approx(10 * 4 * 3.0 * 1e-4 / 2, rel=1e-12)
    arm = nc.TwoLinkArm()  # M depends on q2 only
    m_inv = max(1 / np.linalg.eigvalsh(arm.mass_matrix([0.0, q2])).min()
                for q2 in np.linspace(-np.pi, np.pi, 73))
    assert discrete_gain_limit(10.0) == pytest.approx(layer_limit(10.0, Pc, m_inv, 1e-4),
                                                      rel=1e-12)


@needs_robots
def test_mismatch_is_the_two_link_arms_inverse_dynamics_less_u1():
    # Pinocchio's two-link URDF against the hand-written TwoLinkArm, and u1 in closed form:
    # with A = -2 I and Λ = I, u1 = q*'' + 3 q*' + 2 q*
    friction = dict(nu=[0.7, 0.3], kappa=[1.1, 0.4])
    robot = robots.load("two_link", friction=friction)
    arm = nc.TwoLinkArm(nc.ArmParams(**friction))
    t = np.linspace(0.0, 7.0, 50)
    q, qd, qdd = study.reference_samples(np.array([0.3, -0.4]), np.array([0.5, 0.8]),
                                         np.array([1.0, 1.7]), np.array([0.0, 1.0]), t)
    d = study.mismatch(robot, q, qd, qdd, -2.0 * np.eye(2), np.ones(2))
    for i in range(len(t)):
        expected = arm.inverse_dynamics(q[i], qd[i], qdd[i]) - (qdd[i] + 3 * qd[i] + 2 * q[i])
        np.testing.assert_allclose(d[i], expected, rtol=0, atol=1e-9)


# --- the rules on the UR5 and the Panda ---------------------------------------------------------


@needs_data
def test_nominal_pose_is_mid_range(designs):
    np.testing.assert_array_equal(designs["ur5"].nominal, np.zeros(6))  # ±2π and ±π joints
    panda = study.load_robot("panda")
    lo, hi = panda.position_limits.T
    np.testing.assert_allclose(designs["panda"].nominal, (lo + hi) / 2, rtol=0, atol=1e-15)
    assert designs["panda"].nominal[3] == pytest.approx((-3.0718 - 0.0698) / 2, abs=1e-4)


@needs_data
@pytest.mark.parametrize("name", study.ROBOT_NAMES)
def test_reference_stays_inside_the_position_and_speed_limits(designs, name):
    d, robot = designs[name], study.load_robot(name)
    lo, hi = robot.position_limits.T
    t = np.random.default_rng(0).uniform(0, 100, 20000)  # times the design never looked at
    q, qd, _ = d.reference(t)
    room = np.minimum(d.nominal - lo, hi - d.nominal)
    assert np.all(np.abs(q - d.nominal) <= room / 2 + 1e-12)  # half the room to the limits
    assert np.all(np.abs(qd) <= robot.velocity_limits / 2 + 1e-12)
    assert np.all(d.amplitude > 0.1)  # and the joints do move
    assert len(d.amplitude) == robot.n_joints == {"ur5": 6, "panda": 7}[name]


@needs_data
@pytest.mark.parametrize("name", study.ROBOT_NAMES)
def test_the_sliding_bound_covers_the_load_along_the_reference(designs, name):
    d, robot = designs[name], study.load_robot(name)
    t = np.random.default_rng(1).uniform(0, d.horizon, 3000)  # off the design's grid
    q, qd, qdd = d.reference(t)
    # the torque u2 has to give, at times between the grid's, stays within sup ‖d‖ (to 0.1 %)
    load = np.linalg.norm(study.mismatch(robot, q, qd, qdd, d.A, d.Lambda), axis=1)
    assert load.max() <= d.d_sup * 1.001
    # on these arms gravity dominates it: the bound is above the gravity load everywhere, and
    # the sliding term's capacity per joint is margin times that or more
    gravity = np.array([np.linalg.norm(robot.gravity(x)) for x in q])
    assert gravity.max() <= d.gravity_sup * 1.001 and d.gravity_sup <= d.d_sup
    assert np.all(d.sliding_capacity() >= d.margin * gravity.max())
    # k is Theorem 2's bound times the margin, Pc the controller's Lyapunov solution
    np.testing.assert_allclose(d.A.T @ d.Pc + d.Pc @ d.A, -d.Qc, rtol=0, atol=1e-14)
    assert d.k == pytest.approx(d.margin * np.linalg.eigvalsh(d.Pc).max() * d.d_sup, rel=1e-14)


@needs_data
def test_a_larger_margin_or_payload_gives_a_larger_k(designs):
    ur5 = study.load_robot("ur5")
    wider = study.design(ur5, margin=4.0)
    base = designs["ur5"]
    assert wider.k == pytest.approx(2 * base.k, rel=1e-14)
    assert wider.delta_discrete == pytest.approx(2 * base.delta_discrete, rel=1e-14)
    assert wider.delta == pytest.approx(2 * base.delta, rel=1e-14)  # the layer follows k
    from neurocore import robots

    heavy = robots.load("ur5", friction=study.friction_rule(ur5.effort_limits), payload=3.0)
    loaded = study.design(heavy)
    assert loaded.gravity_sup > base.gravity_sup + 3.0 * 9.81 * 0.5  # 3 kg, > 0.5 m out
    assert loaded.k > base.k


@needs_data
@pytest.mark.parametrize("name", study.ROBOT_NAMES)
def test_the_layer_and_pd_rules(designs, name):
    d, robot = designs[name], study.load_robot(name)
    t = np.linspace(0, d.horizon, 997)
    q, _, _ = d.reference(t)
    m_inv = max(1 / np.linalg.eigvalsh(robot.mass_matrix(x)).min() for x in q)
    assert m_inv <= d.m_inv_max * 1.001
    # δ_dt = k λmax(Pc⁻¹) sup λmax(M⁻¹) dt / 2, and δ = max(0.1, 2 δ_dt)
    assert d.delta_discrete == pytest.approx(
        d.k * np.linalg.eigvalsh(np.linalg.inv(d.Pc)).max() * d.m_inv_max * d.dt / 2, rel=1e-12)
    assert d.delta == max(0.1, 2 * d.delta_discrete)
    # the finding the summary states: on both arms the paper's δ = 0.1 is below the limit
    assert d.delta_discrete > 0.1
    # PD: critically damped on the heaviest inertia, kd at most half its discrete limit
    assert d.m_heavy == pytest.approx(np.linalg.eigvalsh(robot.mass_matrix(d.nominal)).max())
    assert d.kp == pytest.approx(d.kd**2 / (4 * d.m_heavy), rel=1e-12)
    assert d.kd <= 1 / (d.dt * d.m_inv_max) * (1 + 1e-12)
    assert d.pd_bandwidth <= 10.0
    if d.pd_bandwidth < 10.0:  # lowered only as far as the cap needs
        assert d.kd == pytest.approx(1 / (d.dt * d.m_inv_max), rel=1e-12)
    np.testing.assert_array_equal(d.torque_limit, robot.effort_limits)
    np.testing.assert_allclose(d.nu, 0.01 * robot.effort_limits, rtol=1e-15)
    np.testing.assert_allclose(d.kappa, 0.02 * robot.effort_limits, rtol=1e-15)


@needs_robots
def test_on_the_paper_arm_the_papers_layer_is_wide_enough():
    d = study.design(study.load_robot("two_link"), "two_link")
    assert d.delta_discrete < 0.1 and d.delta == 0.1


@needs_robots
@pytest.mark.parametrize("kwargs, match", [
    (dict(margin=0.0), "margin"), (dict(dt=-1e-4), "dt"), (dict(frequency=np.nan), "frequency"),
    (dict(limit_fraction=1.5), "limit_fraction"), (dict(amplitude=0.0), "amplitude"),
])
def test_bad_design_arguments_are_named(kwargs, match):
    with pytest.raises(ValueError, match=match):
        study.design(robots.load("two_link"), **kwargs)


def test_a_nominal_pose_on_or_outside_the_position_limits_is_refused():
    from types import SimpleNamespace

    arm = SimpleNamespace(position_limits=[[-1.0, 1.0], [0.0, 2.0]], velocity_limits=[3.0, 3.0])
    np.testing.assert_allclose(study.reference_amplitudes(arm, np.array([0.0, 1.0]),
                                                          np.ones(2)), [0.5, 0.5])
    for nominal in ([0.0, 2.0], [1.5, 1.0]):
        with pytest.raises(ValueError, match="not inside the position limits"):
            study.reference_amplitudes(arm, np.array(nominal), np.ones(2))


def test_a_case_that_is_not_one_is_refused():
    from types import SimpleNamespace

    d = SimpleNamespace(n_joints=2, torque_limit=np.full(2, 10.0), kp=1.0, kd=1.0)
    for kind, layer in (("bogus", "rule"), ("hybrid", None), ("sliding", "wide")):
        with pytest.raises(ValueError, match="no such case"):
            study.controller_config(d, kind, layer)


@pytest.mark.parametrize("kwargs, match", [
    (dict(settle_time=0.5), r"settle_time must be in \[0, duration\)"),
    (dict(settle_time=-1.0), r"settle_time must be in \[0, duration\)"),
    (dict(robots=[]), "at least one robot"),
])
def test_bad_study_arguments_are_refused_before_any_run(kwargs, match):
    with pytest.raises(ValueError, match=match):
        study.run_robots(**{"robots": ["ur5"], "duration": 0.5, "settle_time": 0.1, **kwargs})


# --- the report says what the numbers say -------------------------------------------------------


def _fake_rows(robot, rms, w_end=2.0):
    """One row per case with the given RMS errors (case -> rad), everything else plain; ‖W‖_F
    2 half-way, w_end at the end."""
    return [{"robot": robot, "case": case, "rms_tracking_error": rms[case],
             "rms_per_joint": [rms[case]] * 2, "max_tracking_error": 2 * rms[case],
             "switching_frequency_max": 10.0,
             "chattering": 1.0, "torque_limited_share": 0.0, "diverged": False,
             "max_weight_norm": None if kind == "pd" else 3.0,
             "half_weight_norm": None if kind == "pd" else 2.0,
             "final_weight_norm": None if kind == "pd" else w_end}
            for case, kind, _ in study.CASES]


@needs_robots
@pytest.mark.parametrize("hybrid, verdict", [(0.01, "10 times better"),
                                             (0.5, "5 times worse: here the paper's method "
                                                   "does worse than PD")])
def test_findings_state_the_comparison_either_way(hybrid, verdict):
    d = study.design(study.load_robot("two_link"), "arm")
    rms = {"pd": 0.1, "sliding": 0.2, "hybrid": hybrid, "sliding, δ 0.1": 0.3,
           "hybrid, δ 0.1": 0.4}
    text, = study.findings(_fake_rows("arm", rms), {"arm": d})
    assert verdict in text
    assert text.startswith(f"**arm**: lowest RMS error {min(rms.values()):.3g} rad")
    assert ("lowers" if hybrid < 0.2 else "raises") + " the sliding-only error" in text
    assert "2 half-way and 2 at the end, level over the second half" in text


@needs_robots
def test_findings_tell_a_weight_drift_from_a_plateau():
    d = study.design(study.load_robot("two_link"), "arm")
    rms = dict.fromkeys([case[0] for case in study.CASES], 0.1)
    text, = study.findings(_fake_rows("arm", rms, w_end=2.2), {"arm": d})
    assert "2 half-way and 2.2 at the end, still rising" in text


# --- the runs -------------------------------------------------------------------------------------


@needs_study
@pytest.mark.parametrize("kind, layer", [("pd", None), ("sliding", "rule"), ("hybrid", "paper")])
def test_controller_configs_carry_the_design(designs, kind, layer):
    d = designs["panda"]
    c = study.controller_config(d, kind, layer)
    assert c.n_joints == 7
    np.testing.assert_array_equal(c.safety.torque_limit, d.torque_limit)
    if kind == "pd":
        assert (c.kp, c.kd) == (d.kp, d.kd)
        return
    assert c.k == d.k and c.delta == (d.delta if layer == "rule" else 0.1)
    assert c.neural_term == (kind == "hybrid")
    np.testing.assert_array_equal(c.Qc, d.Qc)
    np.testing.assert_array_equal(c.identifier.A, d.A)
    np.testing.assert_array_equal(c.identifier.Lambda, d.Lambda)
    # the controller's own Pc is the one the design's k was computed with
    np.testing.assert_allclose(nc.HybridController(c).Pc, d.Pc, rtol=0, atol=1e-15)


@pytest.fixture(scope="module")
def ran(tmp_path_factory):
    if WHY_NO_STUDY is not None:
        pytest.skip(WHY_NO_STUDY)
    out = tmp_path_factory.mktemp("robots")
    return out, study.robots_study(out, duration=3.0, settle_time=1.0, progress=False)


@needs_study
def test_robots_study_writes_its_files_and_a_row_per_run(ran):
    out, r = ran
    assert sorted(p.name for p in r.files) == ["robots.csv", "robots.md", "robots.png",
                                               "robots_time.png"]
    with open(out / "robots.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert [(row["robot"], row["case"]) for row in rows] == \
        [(robot, case[0]) for robot in study.ROBOT_NAMES for case in study.CASES]
    for row in r.rows:
        n = {"ur5": 6, "panda": 7}[row["robot"]]
        assert len(row["rms_per_joint"]) == len(row["peak_torque_over_limit"]) == n
        # the norm RMS is the root of the sum of the per-joint mean squares (theory §8)
        assert row["rms_tracking_error"] == pytest.approx(
            math.sqrt(sum(v * v for v in row["rms_per_joint"])), rel=1e-12)
        assert not row["diverged"]
    text = (out / "robots.md").read_text()
    for d in r.summary["designs"].values():  # says how the gains were chosen, with the numbers
        assert f"k = 2 · λmax(Pc) · sup ‖d‖ = {d.k:.3g}" in text
        assert f"so δ = {d.delta:.3g}" in text and f"kp = {d.kp:.3g}" in text


@needs_study
def test_robots_study_findings(ran):
    _, r = ran
    by = {(row["robot"], row["case"]): row for row in r.rows}
    for robot in study.ROBOT_NAMES:
        d = r.summary["designs"][robot]
        rms = {case[0]: by[robot, case[0]]["rms_tracking_error"] for case in study.CASES}
        # the hybrid controller beats PD and the sliding term alone; alone, the sliding term at
        # the layer the step allows is worse than PD
        assert rms["hybrid"] < rms["pd"] / 3 and rms["hybrid"] < rms["sliding"] / 10
        assert rms["sliding"] > rms["pd"]
        assert by[robot, "hybrid"]["max_tracking_error"] < d.delta / d.Lambda.min()
        for case in study.CASES:
            row = by[robot, case[0]]
            assert row["peak_torque_over_limit_max"] <= 1 + 1e-12  # the limits hold
            if case[2] == "paper":
                # below the discrete-time limit the layer is gone: some τ_i changes sign on
                # about every tick (10 kHz), pinned at the torque limits
                assert row["switching_frequency_max"] > 0.45 / d.dt
                assert row["torque_limited_share"] > 0.5
            else:
                assert row["switching_frequency_max"] < 100.0
                assert row["torque_limited_share"] == 0.0
