"""neurocore.mujoco: MujocoArm from Python is a Plant that _core.simulate drives, the named
robots load through robots.load(engine="mujoco"), configs are checked, copies and pickles are
the same robot, and without the extension the error says what to install."""

import copy
import importlib
import pickle

import numpy as np
import pytest

import neurocore as nc
from neurocore import mujoco as ncm
from neurocore import _core
from robot_support import HAVE_DATA, HAVE_MUJOCO, WHY_NO_DATA
from robot_support import WHY_NO_MUJOCO as WHY_NOT

needs_mujoco = pytest.mark.skipif(not HAVE_MUJOCO, reason=f"no MujocoArm here: {WHY_NOT}")
needs_data = pytest.mark.skipif(not (HAVE_MUJOCO and HAVE_DATA),
                                reason=WHY_NOT or f"no robot data: {WHY_NO_DATA}")


def test_missing_extension_says_what_to_install(monkeypatch):
    real = importlib.import_module

    def without_mujoco(name, *args):
        if name == "neurocore._mujoco":
            raise ModuleNotFoundError("No module named 'neurocore._mujoco'", name=name)
        return real(name, *args)

    monkeypatch.setattr(importlib, "import_module", without_mujoco)
    with pytest.raises(ncm.MujocoSupportUnavailable, match=r'pip install ".\[mujoco\]"'):
        ncm.MujocoArm  # noqa: B018
    with pytest.raises(ncm.MujocoSupportUnavailable, match=r'pip install ".\[mujoco\]"'):
        nc.robots.load("two_link", engine="mujoco")


def test_unknown_engine_and_misplaced_keywords_are_refused():
    with pytest.raises(ValueError, match="unknown engine 'bullet'"):
        nc.robots.load("two_link", engine="bullet")
    with pytest.raises(TypeError, match="friction and payload"):
        nc.robots.load("two_link", engine="mujoco", payload=1.0)
    with pytest.raises(TypeError, match="unexpected keywords"):
        nc.robots.load("two_link", contact=False)


@needs_mujoco
def test_two_link_model_is_the_papers_arm():
    arm = nc.robots.load("two_link", engine="mujoco", friction_loss=False)
    assert isinstance(arm, _core.Plant)
    assert arm.n_joints == 2 and arm.joint_names == ["joint1", "joint2"]
    np.testing.assert_allclose(arm.damping, [0.4, 0.4])  # the paper's viscous ν
    paper = nc.TwoLinkArm(nc.ArmParams(kappa=[0.0, 0.0]))
    rng = np.random.default_rng(5)
    for _ in range(50):
        q, qd, tau = rng.uniform(-3, 3, 2), rng.uniform(-5, 5, 2), rng.uniform(-30, 30, 2)
        np.testing.assert_allclose(arm.mass_matrix(q), paper.mass_matrix(q), atol=1e-12)
        np.testing.assert_allclose(arm.forward_dynamics(q, qd, tau),
                                   paper.forward_dynamics(q, qd, tau), rtol=1e-10, atol=1e-10)


@needs_mujoco
def test_config_fields_are_checked_by_name():
    with pytest.raises(ValueError, match="MujocoArmConfig.timestep"):
        ncm.load("two_link", timestep=-1.0)
    with pytest.raises(ValueError, match="'elbow'"):
        ncm.load("two_link", locked_joints=["elbow"])
    with pytest.raises(TypeError, match="unknown keyword 'dt'"):
        ncm.load("two_link", dt=1e-4)
    with pytest.raises(ValueError, match="cannot parse"):
        ncm.MujocoArm.from_string("<mujoco><worldbody>")
    config = ncm.MujocoArmConfig(contact=False, integrator=ncm.MujocoIntegrator.euler)
    arm = ncm.load("two_link", config=config, timestep=2e-4)
    assert arm.config.contact is False and arm.config.integrator == ncm.MujocoIntegrator.euler
    assert arm.timestep == 2e-4


@needs_mujoco
def test_step_faults_keep_the_state():
    arm = ncm.load("two_link")
    state = nc.ArmState(q=[0.2, 0.1], qd=[0.0, 0.0])
    assert arm.step(state, np.array([np.nan, 0.0]), 1e-4) == nc.Status.plant_fault
    assert arm.step(state, np.zeros(2), 1.5e-4) == nc.Status.plant_fault
    np.testing.assert_array_equal(state.q, [0.2, 0.1])
    assert arm.step(state, np.zeros(2), 1e-4) == nc.Status.ok
    assert not np.array_equal(state.qd, [0.0, 0.0])  # gravity pulled


@needs_mujoco
def test_simulation_integrator_is_the_arms_or_refused():
    """SimConfig.integrator is never ignored: a MujocoArm steps with MuJoCo's integrator, fixed
    when it is built, and a run or a step naming another is refused (the two-joint run goes
    through the fixed-size loop's plant wrapper, which asks the arm too)."""
    rk4 = ncm.load("two_link")
    euler = ncm.load("two_link", integrator=ncm.MujocoIntegrator.euler)
    implicit = ncm.load("two_link", integrator=ncm.MujocoIntegrator.implicit)
    assert rk4.integrator == nc.Integrator.rk4
    assert euler.integrator == implicit.integrator == nc.Integrator.semi_implicit_euler
    for arm, other in ((rk4, nc.Integrator.semi_implicit_euler), (euler, nc.Integrator.rk4)):
        scenario = nc.Scenario.paper("pd", arm=arm, duration=0.01, integrator=other)
        with pytest.raises(ValueError, match=r"SimConfig.integrator must be .* MujocoArm"):
            nc.simulate(scenario)
        with pytest.raises(ValueError, match="SimConfig.integrator"):
            arm.check_integrator(other)
        state = nc.ArmState(q=[0.2, 0.1], qd=[0.0, 0.0])
        with pytest.raises(ValueError, match="SimConfig.integrator"):
            arm.step(state, np.zeros(2), 1e-4, other)
        np.testing.assert_array_equal(state.q, [0.2, 0.1])
        assert arm.step(state, np.zeros(2), 1e-4, arm.integrator) == nc.Status.ok
        ok = nc.Scenario.paper("pd", arm=arm, duration=0.01, integrator=arm.integrator)
        assert not nc.simulate(ok).diverged
    # the two methods give different runs (Euler departs from RK4 by its first-order error)
    runs = [nc.simulate(nc.Scenario.paper("pd", arm=arm, duration=0.2, integrator=arm.integrator))
            for arm in (rk4, euler)]
    assert np.max(np.abs(runs[0].q - runs[1].q)) > 1e-6


@needs_mujoco
def test_copies_and_pickles_are_the_same_robot():
    arm = ncm.load("two_link", contact=False)
    for other in (copy.copy(arm), copy.deepcopy(arm), pickle.loads(pickle.dumps(arm))):
        assert other == arm and other is not arm
        a = nc.ArmState(q=[0.3, 0.2], qd=[0.0, 1.0])
        b = nc.ArmState(q=[0.3, 0.2], qd=[0.0, 1.0])
        for _ in range(100):
            arm.step(a, np.ones(2), 1e-4)
            other.step(b, np.ones(2), 1e-4)
        np.testing.assert_array_equal(a.q, b.q)
    assert ncm.load("two_link", contact=True) != arm


@needs_data
def test_ur5_through_mujoco_runs_the_papers_hybrid_for_10_s():
    """The issue's "done when": robots.load("ur5", engine="mujoco") runs the hybrid 10 s."""
    arm = nc.robots.load("ur5", engine="mujoco")
    assert arm.n_joints == 6
    n = arm.n_joints
    sim = _core.SimConfig(n, duration=10.0, log_every=100, q0=arm.home, qd0=np.zeros(n))
    reference = _core.SinusoidReference(np.full(n, 0.3), np.linspace(0.5, 1.5, n),
                                         np.zeros(n), np.zeros(n))
    log = _core.simulate(sim, arm, _core.HybridController(_core.HybridConfig(n)), reference)
    assert log.ticks == 100000 and not log.diverged
    q, q_ref = np.asarray(log.q).reshape(-1, n), np.asarray(log.q_ref).reshape(-1, n)
    assert np.all(np.isfinite(q))
    late = slice(len(q) // 2, None)  # after the transient: it tracks
    assert np.sqrt(np.mean((q[late] - q_ref[late]) ** 2)) < 0.05


@needs_data
def test_panda_fingers_are_locked_as_in_robots_load():
    arm = nc.robots.load("panda", engine="mujoco")
    assert arm.n_joints == 7
    assert arm.joint_names == nc.robots.load("panda").joint_names


@needs_mujoco
def test_contact_scene_table_holds_the_tip_and_limits_hold():
    arm = ncm.MujocoArm.from_string(ncm.contact_scene())
    config = _core.HybridConfig(2)
    config.safety.torque_limit = [60.0, 60.0]
    reference = _core.SinusoidReference([1.0, 1.0], [1.0, 1.0], [0.0, np.pi / 2], [0.0, 0.0])
    log = _core.simulate(_core.SimConfig(2, duration=6.0), arm,
                          _core.HybridController(config), reference)
    q, tau = np.asarray(log.q).reshape(-1, 2), np.asarray(log.tau).reshape(-1, 2)
    assert not log.diverged and np.all(np.isfinite(q)) and np.all(np.isfinite(tau))
    assert np.max(np.abs(tau)) <= 60.0
    tip_z = np.sin(q[:, 0]) + np.sin(q[:, 0] + q[:, 1])
    assert -1.17 < tip_z.min() < -1.13  # on the table (top -1.2, tip radius 0.05), not through


@needs_mujoco
def test_a_scenario_file_keeps_the_mujoco_engine(tmp_path):
    # [arm] engine = "mujoco" with robot = or mjcf =: the file rebuilds a MujocoArm with its
    # config, not the Pinocchio robot of the same name
    for arm in (ncm.load("two_link", timestep=5e-5),
                ncm.MujocoArm.from_file(ncm.model_path(), config=ncm.MujocoArmConfig(
                    contact=False))):
        scenario = nc.Scenario.paper("hybrid", arm=arm, duration=0.1)
        scenario.to_toml(tmp_path / "s.toml")
        back = nc.Scenario.from_toml(tmp_path / "s.toml")
        assert type(back.arm).__name__ == "MujocoArm"
        assert back.arm.config == arm.config and back.arm.xml == arm.xml
        a, b = nc.simulate(scenario), nc.simulate(back)
        np.testing.assert_array_equal(a.q, b.q)


def test_a_scenario_file_refuses_an_unknown_engine_and_a_misplaced_file_key():
    from neurocore.scenario_toml import arm_from_dict

    with pytest.raises(ValueError, match="arm.engine: expected 'pinocchio' or 'mujoco'"):
        arm_from_dict({"engine": "bullet", "robot": "ur5"})
    with pytest.raises(ValueError, match="arm.mjcf: not a key of engine = 'pinocchio'"):
        arm_from_dict({"mjcf": "arm.xml"})
    with pytest.raises(ValueError, match="arm.urdf: not a key of engine = 'mujoco'"):
        arm_from_dict({"engine": "mujoco", "urdf": "arm.urdf"})
    with pytest.raises(ValueError, match="arm: give robot or mjcf$"):
        arm_from_dict({"engine": "mujoco"})
    with pytest.raises(ValueError, match="give robot or mjcf, not both"):
        arm_from_dict({"engine": "mujoco", "robot": "ur5", "mjcf": "arm.xml"})
