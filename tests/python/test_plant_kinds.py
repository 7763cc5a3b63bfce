"""Every kind of plant a Scenario takes as its arm (the paper's ArmParams, a RobotArm, a
MujocoArm, a Python neurocore.Plant) goes through simulate, sweeps on threads, tables and
copies; where it cannot go (a Python Plant to another process), the error names the arm and
what to do."""

import copy
import pickle
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor

import numpy as np
import pytest
from robot_support import HAVE_MUJOCO, WHY_NO_MUJOCO, needs_data

import neurocore as nc
from neurocore import _core

DAMPING = np.array([0.5, 0.2])
needs_mujoco = pytest.mark.skipif(not HAVE_MUJOCO, reason=f"no MujocoArm here: {WHY_NO_MUJOCO}")


class DampedJoints(nc.Plant):
    """q'' = tau - b q' per joint, semi-implicit Euler: two joints, stateless."""

    def __init__(self):
        super().__init__(2)

    def step(self, q, qd, tau, dt):
        qd = qd + dt * (tau - DAMPING * qd)
        return q + dt * qd, qd


def python_loop(scenario):
    """The same run as a Python tick loop: q, tau at every tick (log_every = 1)."""
    controller, plant, sim = _core.PDController(scenario.controller), DampedJoints(), scenario.sim
    q, qd, qs, taus = np.array(sim.q0), np.array(sim.qd0), [], []
    for k in range(sim.steps):
        tau = controller.step(q, qd, scenario.reference.sample(k * sim.dt), sim.dt).tau
        qs.append(q)
        taus.append(tau)
        q, qd = plant.step(q, qd, tau, sim.dt)
    return np.array(qs), np.array(taus)


def python_scenario(**kw):
    return nc.Scenario.paper("pd", arm=DampedJoints(), duration=0.05, log_every=1,
                             settle_time=0.0, **kw)


def test_a_python_plant_is_a_scenarios_arm_in_simulate():
    scenario = python_scenario()
    result = nc.simulate(scenario)
    q, tau = python_loop(scenario)
    np.testing.assert_allclose(result.q, q, rtol=0, atol=1e-12)
    np.testing.assert_allclose(result.tau, tau, rtol=0, atol=1e-9)
    assert not result.diverged and result.ticks == scenario.sim.steps


def test_a_python_plant_runs_on_a_thread_pool_as_in_process():
    scenarios = [python_scenario(seed=s, noise_std_q=[1e-4, 1e-4]) for s in range(4)]
    alone = [nc.simulate(s).metrics()["rms_tracking_error"] for s in scenarios]
    with ThreadPoolExecutor(2) as pool:
        swept = nc.sweep(scenarios, executor=pool)
    np.testing.assert_array_equal(swept.metric("rms_tracking_error"), alone)
    assert len(set(alone)) == 4  # the seeds differ: four different runs


def test_a_scenario_holds_a_python_plant_and_each_run_steps_a_copy():
    scenario = python_scenario()
    assert copy.copy(scenario).arm is scenario.arm and copy.deepcopy(scenario) == scenario
    scenario.arm.label = "mine"
    run_plant = scenario.build()[1]
    assert type(run_plant) is DampedJoints and run_plant is not scenario.arm
    assert run_plant.label == "mine" and run_plant.n_joints == 2

    class Copyable(DampedJoints):
        def __copy__(self):
            clone = Copyable()
            clone.copied = True
            return clone

    assert nc.Scenario(arm=Copyable(), controller=nc.PDConfig()).build()[1].copied


def test_a_python_plant_to_a_process_pool_is_a_clear_error():
    scenario = python_scenario()
    with ProcessPoolExecutor(1) as pool:
        with pytest.raises(TypeError, match=r"scenarios\[0\]\.arm: the Python Plant "
                                            r"DampedJoints cannot be pickled.*thread pool"):
            nc.sweep([scenario], executor=pool)
    with pytest.raises(TypeError, match="Scenario.arm: the Python Plant DampedJoints cannot be "
                                        "pickled.*make DampedJoints picklable"):
        pickle.dumps(scenario)


def test_a_result_of_a_python_plant_says_why_it_cannot_be_saved(tmp_path):
    result = nc.simulate(python_scenario())
    with pytest.raises(ValueError, match=r"arm: a Python Plant \(DampedJoints\) is code"):
        result.save(tmp_path / "r.npz")
    assert list(tmp_path.iterdir()) == []


def arms():
    """Every plant kind, as a pytest param (skipped where it is not built)."""
    from neurocore import mujoco, robots

    return [
        pytest.param(lambda: _core.ArmParams(), "ArmParams", id="two_link"),
        pytest.param(lambda: robots.load("ur5"), "RobotArm", id="robot_arm",
                     marks=needs_data),
        pytest.param(lambda: mujoco.load("two_link"), "MujocoArm", id="mujoco_arm",
                     marks=needs_mujoco),
        pytest.param(DampedJoints, "DampedJoints", id="python_plant"),
    ]


@pytest.mark.parametrize("make, kind", arms())
def test_to_dataframe_works_for_every_plant_kind(make, kind):
    arm = make()
    scenario = nc.Scenario.paper("pd", arm=arm, duration=0.02, settle_time=0.0, design=False)
    table = nc.sweep([scenario, scenario]).to_dataframe()
    assert len(table) == 2 and table["error"].isna().all()
    np.testing.assert_array_equal(table["rms_tracking_error"],
                                  [nc.simulate(scenario).metrics()["rms_tracking_error"]] * 2)
    if kind == "ArmParams":
        assert table["arm.m_load"].tolist() == [arm.m_load] * 2
        return
    assert table["arm.type"].tolist() == [kind] * 2
    expected = {"RobotArm": "ur5", "MujocoArm": "two_link", "DampedJoints": None}[kind]
    assert table["arm.robot"].tolist() == [expected] * 2
    if kind == "MujocoArm":
        assert table["arm.contact"].tolist() == [arm.config.contact] * 2
    if kind == "RobotArm":
        assert table["arm.nu_6"].tolist() == [arm.config.nu[5]] * 2
