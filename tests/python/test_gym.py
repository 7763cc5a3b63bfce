"""neurocore.gym (issue 31): the Gymnasium environment against the C++ loop and its own contract.
Skipped without Gymnasium (the ``gym`` extra)."""

import dataclasses
import json
import subprocess
import sys

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium", reason="Gymnasium is not installed (the gym extra)")

import neurocore as nc  # noqa: E402
from neurocore.gym import NeurocoreEnv  # noqa: E402
from gymnasium.utils.env_checker import check_env  # noqa: E402
from robot_support import needs_data, needs_mujoco  # noqa: E402


def run(env, action, steps=None, seed=None):
    """Observations of an episode under a constant action (every one, the reset's first)."""
    obs, _ = env.reset(seed=seed)
    out = [obs]
    for _ in range(env.max_steps if steps is None else steps):
        obs, reward, terminated, truncated, _ = env.step(action)
        out.append(obs)
        if terminated or truncated:
            break
    return np.array(out)


def test_check_env_passes_for_the_two_link_arm():
    check_env(gymnasium.make("neurocore/TwoLink-v0").unwrapped)
    # a residual one, at the plant's rate, with a seeded start: check_env's reset(seed) checks
    check_env(gymnasium.make("neurocore/TwoLink-v0", base="pd_gravity", control_ticks=1,
                             start_noise=0.01).unwrapped)


@needs_data
@pytest.mark.parametrize("env_id, n", [("neurocore/UR5-v0", 6), ("neurocore/Panda-v0", 7)])
def test_check_env_passes_for_the_robots(env_id, n):
    env = gymnasium.make(env_id, duration=0.05)
    check_env(env.unwrapped)
    assert env.observation_space.shape == (4 * n,)
    # the robot's URDF effort limits bound the torque
    assert np.array_equal(env.unwrapped.torque_limit, env.unwrapped.scenario.arm.effort_limits)


@needs_mujoco
def test_check_env_passes_for_the_mujoco_variants_which_step_mujoco():
    env = gymnasium.make("neurocore/TwoLinkMujoco-v0", duration=0.05)
    check_env(env.unwrapped)
    assert type(env.unwrapped.scenario.arm).__name__ == "MujocoArm"
    assert env.observation_space.shape == (8,)
    # its hybrid and the closed-form arm's start alike and part as the plants differ: a step
    # of MuJoCo's arm is MuJoCo's (the shipped MJCF is the paper's arm, so they stay close)
    closed = gymnasium.make("neurocore/TwoLink-v0", duration=0.05)
    a, _ = env.reset(seed=0)
    b, _ = closed.reset(seed=0)
    np.testing.assert_array_equal(a, b)
    a = env.step(np.zeros(2))[0]
    b = closed.step(np.zeros(2))[0]
    assert not np.array_equal(a, b) and np.allclose(a, b, atol=1e-3)


@needs_data
@needs_mujoco
def test_the_ur5_mujoco_variant_runs_the_ur5_on_mujoco():
    env = gymnasium.make("neurocore/UR5Mujoco-v0", duration=0.02)
    check_env(env.unwrapped)
    assert type(env.unwrapped.scenario.arm).__name__ == "MujocoArm"
    assert env.unwrapped.n_joints == 6


def test_a_zero_residual_is_the_base_controllers_closed_loop():
    # at one plant tick per step, the env ticks what the C++ loop ticks, in its order:
    # q*(t_k), the base's step(q, q', ref, dt), tau + 0 clipped at the limits the base already
    # clips at, then plant.step(x, tau, dt, integrator); simulate logs x(t_k) before tick k
    # (log_every = 1), the env observes it after tick k - 1: the same numbers
    for kind in ("hybrid", "pd_gravity"):
        scenario = nc.Scenario.paper(kind, duration=0.3, log_every=1)
        env = NeurocoreEnv(scenario, base="scenario", control_ticks=1)
        result = nc.simulate(env.scenario)
        obs = run(env, np.zeros(2), steps=len(result.t) - 1)
        assert obs.shape == (len(result.t), 8)
        np.testing.assert_allclose(obs[:, :2], result.q, rtol=0, atol=1e-12)
        np.testing.assert_allclose(obs[:, 2:4], result.qd, rtol=0, atol=1e-9)
        np.testing.assert_allclose(obs[:, 4:6], result.q_ref, rtol=0, atol=0)
        assert np.max(np.abs(result.q - result.q_ref)) > 1e-3  # a run that moves, not a rest


def test_the_base_keeps_ticking_at_the_plant_rate_under_a_1khz_policy():
    scenario = nc.Scenario.paper("hybrid", duration=0.3, log_every=10)
    env = NeurocoreEnv(scenario, base="scenario", control_ticks=10)
    result = nc.simulate(env.scenario)  # logged every 10th tick: the env's step ends
    obs = run(env, np.zeros(2))
    assert env.max_steps == 300 and len(obs) == len(result.t) + 1
    np.testing.assert_allclose(obs[:-1, :2], result.q, rtol=0, atol=1e-12)


def test_a_1khz_control_period_holds_the_action_for_ten_ticks():
    env = NeurocoreEnv(control_ticks=10)  # torques, 1 kHz over the paper's 10 kHz plant
    assert env.dt == 1e-4
    obs, _ = env.reset()
    action = np.array([0.3, -0.2])
    obs1, _, _, _, info = env.step(action)
    assert info["t"] == pytest.approx(10 * env.dt, abs=1e-15)
    # the same torque held over ten plant ticks, by hand
    plant, tau = nc.TwoLinkArm(nc.ArmParams()), action * env.torque_limit
    x = nc.ArmState(q=obs[:2], qd=obs[2:4])
    for _ in range(10):
        plant.step(x, tau, env.dt)
    np.testing.assert_array_equal(obs1[:2], x.q)
    np.testing.assert_array_equal(obs1[2:4], x.qd)
    plant.step(x, tau, env.dt)  # an eleventh tick is another state: ten it was
    assert not np.array_equal(obs1[:2], x.q)


def test_the_reward_falls_with_the_tracking_error():
    env = NeurocoreEnv(control_ticks=1, torque_weight=0.0)
    q_ref = env.scenario.reference.sample(env.dt)
    rewards = []
    for offset in (0.0, 0.1, 0.2, 0.4):  # reset's options: the start state
        obs, _ = env.reset(options={"q0": np.asarray(q_ref.q) + offset, "qd0": q_ref.qd})
        np.testing.assert_array_equal(obs[:2], np.asarray(q_ref.q) + offset)
        _, reward, _, _, _ = env.step(np.zeros(2))
        rewards.append(reward)
    assert all(a > b for a, b in zip(rewards, rewards[1:]))
    # and it is -w e'e at the step's end: w = 2 doubles it
    env2 = NeurocoreEnv(control_ticks=1, torque_weight=0.0, tracking_weight=2.0)
    env2.reset(options={"q0": np.asarray(q_ref.q) + 0.4, "qd0": q_ref.qd})
    _, reward2, _, _, _ = env2.step(np.zeros(2))
    assert reward2 == pytest.approx(2 * rewards[-1], rel=1e-12)


def test_the_torque_penalty_is_the_normalized_square():
    env = NeurocoreEnv(control_ticks=10, tracking_weight=0.0, torque_weight=0.5)
    env.reset()
    _, reward, _, _, _ = env.step(np.array([0.5, -1.0]))
    assert reward == pytest.approx(-0.5 * (0.25 + 1.0), rel=1e-12)


def test_a_diverging_plant_terminates_without_a_nan_observation():
    # 1e9 N m on the paper's arm: q' passes 1e3 rad/s within a tick or two
    env = NeurocoreEnv(control_ticks=10, torque_limit=1e9)
    env.reset()
    terminated, steps = False, 0
    while not terminated and steps < 100:
        obs, reward, terminated, truncated, info = env.step(np.ones(2))
        steps += 1
        assert np.all(np.isfinite(obs)) and np.isfinite(reward)
        assert env.observation_space.contains(obs)
    assert terminated and not truncated and info["diverged"]
    with pytest.raises(RuntimeError, match="reset"):
        env.step(np.zeros(2))
    # a torque the plant cannot integrate (a non-finite result): the same end, the last state
    env = NeurocoreEnv(control_ticks=1, torque_limit=1e300, state_bound=1e308)
    obs0, _ = env.reset()
    obs, _, terminated, _, info = env.step(np.ones(2))
    assert terminated and info["diverged"] and np.all(np.isfinite(obs))
    assert info["status"] & int(nc.Status.plant_fault)
    np.testing.assert_array_equal(obs[:4], obs0[:4])


def test_an_episode_truncates_at_its_duration():
    env = NeurocoreEnv(control_ticks=10, duration=0.05, base="hybrid")
    obs = run(env, np.zeros(2))
    assert env.max_steps == 50 and len(obs) == 51
    env.reset()
    for _ in range(49):
        assert env.step(np.zeros(2))[3] is False
    _, _, terminated, truncated, info = env.step(np.zeros(2))
    assert truncated and not terminated and info["t"] == pytest.approx(0.05)


def test_reset_with_a_seed_is_reproducible():
    env = NeurocoreEnv(control_ticks=10, start_noise=0.01)
    a, b = run(env, np.zeros(2), steps=20, seed=7), run(env, np.zeros(2), steps=20, seed=7)
    np.testing.assert_array_equal(a, b)
    c = run(env, np.zeros(2), steps=20, seed=8)
    assert not np.array_equal(a[0], c[0])
    start = np.concatenate([env.scenario.sim.q0, env.scenario.sim.qd0])
    assert 0 < np.max(np.abs(a[0, :4] - start)) < 0.1  # a small perturbation of the start
    # no start_noise: every reset starts where the scenario does
    plain = NeurocoreEnv(control_ticks=10)
    np.testing.assert_array_equal(plain.reset(seed=1)[0][:4], start)


def test_model_errors_and_bases_reach_the_run():
    errors = nc.ModelErrors(mass_scale=1 / 1.2)
    env = NeurocoreEnv(base="computed_torque", model_errors=errors, control_ticks=1)
    assert env.scenario.model_errors == errors and env.scenario.name == "computed_torque"
    exact = NeurocoreEnv(base="computed_torque", control_ticks=1)
    assert not np.array_equal(run(env, np.zeros(2), steps=200),
                              run(exact, np.zeros(2), steps=200))
    with pytest.raises(ValueError, match="base must be"):
        NeurocoreEnv(base="lqr")
    # what the loop does not model is refused, naming the field: a slower base controller
    # (the env's own control period is control_ticks), an actuator, an encoder
    sim = nc.SimConfig(duration=1.0, control_every=2)
    with pytest.raises(ValueError, match="SimConfig.control_every"):
        NeurocoreEnv(nc.Scenario(name="pd", controller=nc.PDConfig(), sim=sim),
                     torque_limit=10.0)
    sim = nc.SimConfig(duration=1.0, encoder_resolution=1e-3)
    with pytest.raises(ValueError, match="SimConfig.encoder_resolution"):
        NeurocoreEnv(nc.Scenario(name="pd", controller=nc.PDConfig(), sim=sim),
                     torque_limit=10.0)


def test_registering_loads_no_robot_and_make_imports_the_module():
    # a fresh process: the "module:id" form imports neurocore.gym, which registers the ids;
    # nothing of Pinocchio is loaded by that (UR5-v0 and Panda-v0 load it when made)
    code = ("import sys, json, gymnasium\n"
            "env = gymnasium.make('neurocore.gym:neurocore/TwoLink-v0')\n"
            "ids = sorted(i for i in gymnasium.registry if i.startswith('neurocore/'))\n"
            "robot = [m for m in sys.modules if 'pinocchio' in m or m.endswith('_robot')]\n"
            "print(json.dumps([ids, env.unwrapped.n_joints, robot]))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout
    ids, n, loaded = json.loads(out.splitlines()[-1])
    assert ids == ["neurocore/Panda-v0", "neurocore/PandaMujoco-v0", "neurocore/TwoLink-v0",
                   "neurocore/TwoLinkMujoco-v0", "neurocore/UR5-v0", "neurocore/UR5Mujoco-v0"]
    assert n == 2 and loaded == []


def test_a_scenario_of_a_robot_without_a_finite_limit_needs_one():
    scenario = dataclasses.replace(nc.Scenario.paper("pd", duration=0.1))
    env = NeurocoreEnv(scenario, torque_limit=[5.0, 7.0])
    assert np.array_equal(env.torque_limit, [5.0, 7.0])
    assert np.array_equal(env.scenario.controller.safety.torque_limit, [5.0, 7.0])
    with pytest.raises(ValueError, match="torque_limit"):
        NeurocoreEnv(scenario, torque_limit=[5.0, np.inf])


def test_the_env_leaves_the_scenario_it_was_given_unchanged():
    # the env sets its torque limits on its own copy of the controller: the caller's scenario
    # (its controller's safety is a reference into the config) keeps its own
    for base in (None, "scenario"):
        scenario = nc.Scenario.paper("pd", duration=0.1)
        before = np.array(scenario.controller.safety.torque_limit)
        env = NeurocoreEnv(scenario, base=base, torque_limit=[5.0, 7.0])
        assert np.array_equal(env.scenario.controller.safety.torque_limit, [5.0, 7.0])
        assert np.array_equal(scenario.controller.safety.torque_limit, before)
        assert not np.array_equal(before, [5.0, 7.0])
