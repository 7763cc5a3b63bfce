"""MujocoArm under a careless or hostile user (issue 30): every fault is reported, not only the
first; a step it cannot take is refused before the run; its config cannot be changed behind
its back; a pickle rebuilds the same robot anywhere; model files are regular files; MuJoCo's
warnings reach Python and the result, never a MUJOCO_LOG.TXT in the working folder."""

import os
import pickle
import shutil
import warnings

import numpy as np
import pytest

import neurocore as nc
from neurocore import _core
from robot_support import HAVE_MUJOCO, WHY_NO_MUJOCO

pytestmark = pytest.mark.skipif(not HAVE_MUJOCO, reason=f"no MujocoArm here: {WHY_NO_MUJOCO}")

if HAVE_MUJOCO:
    from neurocore import mujoco as ncm


def diverging_scenario(arm):
    pd = _core.PDConfig(2, kp=1e13)
    return nc.Scenario.paper("pd", arm=arm, controller=pd, duration=0.01)


def test_a_reused_arm_reports_every_divergence(monkeypatch, tmp_path):
    monkeypatch.chdir(tmp_path)
    arm = ncm.load("two_link")
    scenario = diverging_scenario(arm)
    for run in range(3):  # the same arm object each time (a Scenario keeps it)
        with pytest.warns(RuntimeWarning, match="MuJoCo warned 1 time.*QACC"):
            result = nc.simulate(scenario)
        assert result.diverged and result.ticks < 10, run
        assert "QACC" in result.plant_warnings[0]
    assert not (tmp_path / "MUJOCO_LOG.TXT").exists()  # MuJoCo's own handler would append there


def test_a_quiet_run_has_no_plant_warnings():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        result = nc.simulate(nc.Scenario.paper("hybrid", arm=ncm.load("two_link"), duration=0.05))
    assert result.plant_warnings == () and not result.diverged


def test_a_dt_the_arm_cannot_step_is_refused_naming_sim_dt():
    arm = ncm.load("two_link")  # timestep 1e-4
    for dt in (1.5e-4, 5e-5):  # not k h, below h
        scenario = nc.Scenario.paper("pd", arm=arm, dt=dt, duration=0.01)
        with pytest.raises(ValueError, match=r"SimConfig\.dt must be a whole multiple k h of the "
                                             r"MujocoArm's timestep h = 0\.0001 s"):
            nc.simulate(scenario)
    fine = ncm.load("two_link", timestep=1e-7)  # 1e-2 s would be 1e5 substeps a tick
    with pytest.raises(ValueError, match=r"1 <= k <= 10000"):
        nc.simulate(nc.Scenario.paper("pd", arm=fine, dt=1e-2, duration=0.02))
    with pytest.raises(ValueError, match="SimConfig.dt"):
        arm.check_step(1e6)
    arm.check_step(1e-3)  # ten substeps: fine


def test_the_config_is_a_read_only_copy():
    arm = ncm.load("two_link")
    before = pickle.loads(pickle.dumps(arm))
    config = arm.config
    # it was the live config: a write changed what pickle and to_toml wrote, and a pickled
    # copy had another joint count
    for name, value in (("timestep", 1e-300), ("locked_joints", ["joint2"])):
        with pytest.raises(AttributeError, match=f"MujocoArmConfig.{name}: .*read-only copy"):
            setattr(config, name, value)
    assert arm.config.timestep == 1e-4 and arm.config.locked_joints == []
    back = pickle.loads(pickle.dumps(arm))
    assert back == before and back.n_joints == 2 and back.timestep == 1e-4


def test_a_pickle_rebuilds_the_same_robot_with_its_includes_gone(tmp_path, monkeypatch):
    model = tmp_path / "model"
    model.mkdir()
    (model / "forearm.xml").write_text(
        '<mujoco><body name="forearm" pos="0 0 -1"><joint name="elbow" axis="0 1 0"/>'
        '<geom type="sphere" size="0.1" mass="2"/></body></mujoco>')
    (model / "arm.xml").write_text(
        '<mujoco><worldbody><body name="upper"><joint name="shoulder" axis="0 1 0"/>'
        '<geom type="sphere" size="0.1" mass="1"/><include file="forearm.xml"/></body>'
        "</worldbody></mujoco>")
    arm = ncm.MujocoArm.from_file(model / "arm.xml")
    state = pickle.dumps(arm)
    shutil.rmtree(model)
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    # a forearm.xml where a rebuild from the original text would look: it must not be used
    (elsewhere / "forearm.xml").write_text(
        '<mujoco><body name="other"><joint name="x" axis="1 0 0"/><joint name="y" axis="0 1 0"/>'
        '<geom type="sphere" size="0.1" mass="9"/></body></mujoco>')
    monkeypatch.chdir(elsewhere)
    back = pickle.loads(state)
    assert back == arm and back.joint_names == ["shoulder", "elbow"]
    q = np.array([0.3, -0.7])
    np.testing.assert_array_equal(back.mass_matrix(q), arm.mass_matrix(q))


def test_model_files_are_regular_files_named_without_nul(tmp_path):
    fifo = tmp_path / "arm.xml"
    os.mkfifo(fifo)
    with pytest.raises(ValueError, match="is not a regular file"):  # not blocked in open()
        ncm.MujocoArm.from_file(fifo)
    with pytest.raises(ValueError, match="NUL byte"):
        ncm.MujocoArm.from_file(str(ncm.model_path()) + "\0.bak")
    with pytest.raises(ValueError, match="NUL byte"):
        ncm.MujocoArm.from_string("<mujoco/>\0<x/>")


def test_the_command_line_refuses_a_fifo_as_the_model(tmp_path):
    import subprocess
    import sys

    fifo = tmp_path / "arm.xml"
    os.mkfifo(fifo)
    (tmp_path / "s.toml").write_text(f'[arm]\nengine = "mujoco"\nmjcf = "{fifo}"\n')
    run = subprocess.run([sys.executable, "-m", "neurocore", "simulate", "--config",
                          str(tmp_path / "s.toml"), "--out", str(tmp_path / "out")],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 2 and "is not a regular file" in run.stderr, run.stderr


@pytest.mark.parametrize("build, error, match", [
    (lambda: ncm.MujocoArm.from_file(ncm.model_path(), config=5), TypeError,
     "MujocoArm: config: expected MujocoArmConfig, got 5"),
    (lambda: ncm.MujocoArm.from_string("<mujoco/>", config="rk4"), TypeError,
     "MujocoArm: config: expected MujocoArmConfig"),
])
def test_bad_arguments_are_named(build, error, match):
    with pytest.raises(error, match=match):
        build()


@pytest.mark.parametrize("state, error, match", [
    (("<mujoco/>",), ValueError, r"expected \(xml, config, dict\)"),
    ((5, None, {}), TypeError, "xml: expected str"),
    (("<mujoco/>", 5, {}), TypeError, "config: expected MujocoArmConfig"),
    (("<mujoco/>", None, []), TypeError, "dict: expected a dict"),
])
def test_a_bad_pickle_state_is_refused_naming_its_part(state, error, match):
    arm = ncm.MujocoArm.__new__(ncm.MujocoArm)  # as pickle makes it, then sets its state
    with pytest.raises(error, match=match):
        arm.__setstate__(state)


def test_dynamics_queries_refuse_non_finite_states():
    arm = ncm.load("two_link")
    with pytest.raises(ValueError, match="q must be finite"):
        arm.forward_dynamics([np.nan, 0.0], [0.0, 0.0], [0.0, 0.0])
    with pytest.raises(ValueError, match="qd must be finite"):
        arm.bias([0.0, 0.0], [np.inf, 0.0])


@pytest.mark.parametrize("extra, match", [
    ('<size memory="64G"/>', "kMaxDataBytes"),
    ('<option timestep="1e-300"/>', "option timestep"),
    ('<option gravity="0 0 nan"/>', "non-finite gravity"),
])
def test_models_that_would_hang_or_lie_are_refused(extra, match):
    xml = ("<mujoco>" + extra + '<worldbody><body><joint axis="0 1 0"/>'
           '<geom size="0.1" mass="1"/></body></worldbody></mujoco>')
    with pytest.raises(ValueError, match=match):
        ncm.MujocoArm.from_string(xml, timestep=0)


def test_a_results_plant_warnings_survive_save_and_load(tmp_path):
    with pytest.warns(RuntimeWarning, match="MuJoCo warned"):
        result = nc.simulate(diverging_scenario(ncm.load("two_link")))
    back = nc.load_result(result.save(tmp_path / "run.npz"))
    assert back.plant_warnings == result.plant_warnings and "QACC" in back.plant_warnings[0]
