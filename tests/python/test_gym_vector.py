"""neurocore.gym's VectorEnv (copies stepped in C++ by one call) against single NeurocoreEnv and
Gymnasium's own SyncVectorEnv, and the benchmark's conditions (noise, disturbance, model errors)
as environment options. Skipped without Gymnasium (the ``gym`` extra)."""

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium", reason="Gymnasium is not installed (the gym extra)")

import neurocore as nc  # noqa: E402
from neurocore import gym as ncgym  # noqa: E402
from neurocore.gym import NeurocoreEnv, VectorEnv  # noqa: E402
from neurocore.studies import benchmark  # noqa: E402
from robot_support import needs_data, needs_mujoco  # noqa: E402

#: a short episode (20 steps of 1 ms) under a hybrid base with every random part on, so that a
#: run of 50 steps crosses two autoresets
KWARGS = dict(base="hybrid", duration=0.02, control_ticks=10, start_noise=0.01,
              noise_std_q=1e-3, noise_std_qd=1e-2,
              disturbance=nc.Disturbance(2, sine_amplitude=[0.5, 0.2], step=[1.0, -0.5],
                                         step_time=0.01, random_std=[0.2, 0.1]))


def actions(steps, num_envs, n=2, seed=0):
    return np.random.default_rng(seed).uniform(-0.3, 0.3, (steps, num_envs, n))


def test_the_vector_env_is_n_single_envs_with_next_step_autoreset():
    num_envs, steps, seed = 4, 50, 11
    vec = VectorEnv(num_envs, **KWARGS)
    singles = [NeurocoreEnv(**KWARGS) for _ in range(num_envs)]
    obs, infos = vec.reset(seed=seed)
    assert obs.shape == (num_envs, 8) and vec.observation_space.contains(obs)
    ended = [False] * num_envs
    for i, env in enumerate(singles):
        np.testing.assert_array_equal(obs[i], env.reset(seed=seed + i)[0])
    resets = 0
    for a in actions(steps, num_envs):
        obs, reward, terminated, truncated, infos = vec.step(a)
        for i, env in enumerate(singles):
            if ended[i]:  # next-step autoreset: the reset's observation, reward 0, no flags
                first, info = env.reset()
                np.testing.assert_array_equal(obs[i], first)
                assert (reward[i], terminated[i], truncated[i], infos["t"][i]) == (0, 0, 0, 0)
                ended[i] = False
                resets += 1
                continue
            o, r, term, trunc, info = env.step(a[i])
            np.testing.assert_array_equal(obs[i], o)
            assert reward[i] == r and terminated[i] == term and truncated[i] == trunc
            assert infos["t"][i] == info["t"] and infos["status"][i] == info["status"]
            ended[i] = term or trunc
    assert resets == 2 * num_envs  # episodes of 20 steps: autoresets at steps 21 and 42
    # the copies ran different noise (their seeds differ) and moved
    assert len({tuple(o) for o in obs}) == num_envs


def lockstep(kwargs, num_envs=2, steps=9, seed=0):
    """VectorEnv against num_envs NeurocoreEnv under the same actions, from the same seeds."""
    vec = VectorEnv(num_envs, **kwargs)
    singles = [NeurocoreEnv(**kwargs) for _ in range(num_envs)]
    obs, _ = vec.reset(seed=seed)
    np.testing.assert_array_equal(obs, [e.reset(seed=seed + i)[0] for i, e in
                                        enumerate(singles)])
    n = vec.env.n_joints
    for a in actions(steps, num_envs, n):
        obs, reward, *_ = vec.step(a)
        for i, env in enumerate(singles):
            o, r, *_ = env.step(a[i])
            np.testing.assert_array_equal(obs[i], o)
            assert reward[i] == r
    return obs


@needs_data
def test_the_vector_env_of_a_robot_steps_its_fixed_size_copies_as_single_envs():
    obs = lockstep(dict(robot="ur5", base="pd_gravity", duration=0.01, start_noise=0.01))
    assert obs.shape == (2, 24) and not np.array_equal(obs[0], obs[1])


@needs_mujoco
def test_the_vector_env_of_a_mujoco_arm_steps_its_copies_as_single_envs():
    # two joints through MuJoCo: the fixed-size loop over the Dynamic plant (FixedSizePlant<2>)
    obs = lockstep(dict(robot="two_link", engine="mujoco", base="hybrid", duration=0.01,
                        start_noise=0.01))
    assert obs.shape == (2, 8) and not np.array_equal(obs[0], obs[1])


def test_the_vector_env_is_gymnasiums_sync_vector_env_of_the_same_envs():
    # Gymnasium 1.4 ships no checker for vector environments: its SyncVectorEnv over
    # NeurocoreEnv is the reference of the vector semantics (seeding, next-step autoreset)
    num_envs, seed = 3, 5
    ours = VectorEnv(num_envs, **KWARGS)
    theirs = gymnasium.vector.SyncVectorEnv([lambda: NeurocoreEnv(**KWARGS)] * num_envs)
    assert ours.metadata["autoreset_mode"] == theirs.metadata["autoreset_mode"] \
        == gymnasium.vector.AutoresetMode.NEXT_STEP
    assert ours.observation_space == theirs.observation_space
    assert ours.action_space == theirs.action_space
    np.testing.assert_array_equal(ours.reset(seed=seed)[0], theirs.reset(seed=seed)[0])
    for a in actions(45, num_envs, seed=1):
        for x, y in zip(ours.step(a)[:4], theirs.step(a)[:4]):
            np.testing.assert_array_equal(x, y)
    # and a vector wrapper of Gymnasium's runs on it (it reads the autoreset mode)
    stats = gymnasium.wrappers.vector.RecordEpisodeStatistics(VectorEnv(2, **KWARGS))
    stats.reset(seed=0)
    returns = np.zeros(2)
    for a in actions(20, 2, seed=2):
        _, reward, terminated, truncated, infos = stats.step(a)
        returns += reward
    assert np.all(truncated) and "episode" in infos
    np.testing.assert_allclose(infos["episode"]["r"], returns, rtol=1e-12)


def test_make_vec_builds_it_and_it_checks_its_arguments():
    vec = gymnasium.make_vec("neurocore/TwoLink-v0", num_envs=3, duration=0.01)
    assert isinstance(vec.unwrapped, VectorEnv) and vec.num_envs == 3
    assert vec.observation_space.shape == (3, 8) and vec.action_space.shape == (3, 2)
    with pytest.raises(RuntimeError, match="reset"):
        vec.step(np.zeros((3, 2)))
    vec.reset(seed=0)
    with pytest.raises(ValueError, match=r"\(3, 2\)"):
        vec.step(np.zeros((2, 2)))
    bad = np.zeros((3, 2))
    bad[1, 0] = np.nan
    with pytest.raises(ValueError, match="finite"):
        vec.step(bad)
    with pytest.raises(ValueError, match="num_envs"):
        VectorEnv(0)
    with pytest.raises(ValueError, match="one seed per copy"):
        vec.reset(seed=[1, 2])


def test_a_reset_mask_resets_only_those_copies():
    vec = VectorEnv(3, **KWARGS)
    first, _ = vec.reset(seed=[1, 2, 3])
    for a in actions(5, 3):
        moved, *_ = vec.step(a)
    obs, _ = vec.reset(options={"reset_mask": np.array([False, True, False])})
    np.testing.assert_array_equal(obs[[0, 2]], moved[[0, 2]])
    # copy 1 starts again from its generator, which went on: another start than its first
    assert not np.array_equal(obs[1], moved[1]) and not np.array_equal(obs[1], first[1])
    np.testing.assert_array_equal(obs[1, 4:], first[1, 4:])  # at t = 0 again


def test_the_core_writes_only_into_arrays_it_can_write():
    env = NeurocoreEnv(duration=0.01)
    b = env._core
    env.reset(seed=0)
    for name, bad in (("obs", np.zeros((1, 8), dtype=np.float32)),
                      ("reward", np.zeros(2)), ("terminated", np.zeros(1)),
                      ("status", np.zeros(1, dtype=np.int64))):
        arrays = dict(obs=b.obs, reward=b.reward, terminated=b.terminated,
                      truncated=b.truncated, status=b.status, t=b.t)
        arrays[name] = bad
        with pytest.raises(ValueError, match=name):
            b.core.step(b.action, b.active, **arrays)
    frozen = b.t.copy()
    frozen.setflags(write=False)
    with pytest.raises(ValueError, match="t must be a writable"):
        b.core.step(b.action, b.active, b.obs, b.reward, b.terminated, b.truncated, b.status,
                    frozen)


# --- the benchmark's conditions as options -----------------------------------------------------

def episode(env, steps, seed=None, options=None):
    obs, _ = env.reset(seed=seed, options=options)
    out, rewards = [obs], []
    for _ in range(steps):
        obs, reward, *_ = env.step(np.zeros(env.n_joints))
        out.append(obs)
        rewards.append(reward)
    return np.array(out), np.array(rewards)


def test_noise_follows_the_reset_seed():
    env = NeurocoreEnv(condition="noise", base="pd_gravity", duration=0.05)
    assert np.all(np.asarray(env.scenario.sim.noise_std_q) == benchmark.NOISE_STD_Q)
    a, ra = episode(env, 30, seed=3)
    b, rb = episode(env, 30, seed=3)
    c, rc = episode(env, 30, seed=4)
    np.testing.assert_array_equal(a, b)  # the same seed: the same trajectory
    np.testing.assert_array_equal(ra, rb)
    assert not np.array_equal(a[0], c[0])  # another seed: another measurement from the start
    assert not np.array_equal(ra, rc)
    # the measured q is the true one plus noise of the benchmark's std: the exact condition's
    # run is the truth here for the first tick's measurement (the start is the same)
    exact, _ = episode(NeurocoreEnv(condition="exact", base="pd_gravity", duration=0.05), 0)
    deviation = a[0, :2] - exact[0, :2]
    assert np.all(deviation != 0) and np.all(np.abs(deviation) < 6 * benchmark.NOISE_STD_Q)
    np.testing.assert_array_equal(a[0, 4:], exact[0, 4:])  # the reference is not measured


def test_the_environment_runs_every_benchmark_condition_but_the_real_actuator():
    assert ncgym.env_conditions() == tuple(c for c in benchmark.CONDITIONS if c != "actuator")
    # the actuator condition's 1 kHz control, torque lag and encoder are simulate()'s loop
    sim = ncgym.benchmark_scenario("two_link", "actuator", "pd_gravity", duration=0.1).sim
    assert sim.control_every > 1 and sim.actuator_time_constant > 0 and \
        sim.encoder_resolution > 0
    with pytest.raises(ValueError, match=r"condition='actuator' models a real actuator.*"
                                         r"condition must be one of 'exact'"):
        NeurocoreEnv(condition="actuator", base="pd_gravity", duration=0.1)


@pytest.mark.parametrize("condition", ncgym.env_conditions())
def test_a_zero_residual_under_a_condition_is_the_benchmarks_run(condition):
    # the true tracking error (the reward with w_q = 1, nothing else) of a zero residual over
    # the benchmark's controller, the episode's noise seeded as the benchmark seeds it, is
    # simulate()'s of the benchmark's scenario, sample for sample
    env = NeurocoreEnv(condition=condition, base="pd_gravity", duration=0.3, control_ticks=10,
                       tracking_weight=1.0, torque_weight=0.0)
    scenario = ncgym.benchmark_scenario("two_link", condition, "pd_gravity", duration=0.3)
    assert env.scenario.sim == scenario.sim and env.scenario.arm == scenario.arm
    assert env.scenario.model_errors == scenario.model_errors
    result = nc.simulate(env.scenario)
    _, rewards = episode(env, len(result.t) - 1, options={"noise_seed": env.scenario.sim.seed})
    squares = np.sum((result.q - result.q_ref) ** 2, axis=1)[1:]
    np.testing.assert_allclose(-rewards, squares, rtol=1e-12, atol=0)
    assert np.max(squares) > 1e-6


def test_the_conditions_change_the_run_and_bad_options_are_refused():
    runs = {c: episode(NeurocoreEnv(condition=c, base="pd_gravity", duration=0.1), 100,
                       seed=0)[1] for c in ncgym.env_conditions()}
    for c in ncgym.env_conditions()[1:]:
        assert not np.array_equal(runs[c], runs["exact"]), c
    # the options themselves: noise of (n,) stds, a Disturbance
    env = NeurocoreEnv(noise_std_q=[0.0, 1e-3], disturbance=nc.Disturbance(2, constant=[1, 0]))
    assert np.array_equal(env.scenario.sim.noise_std_q, [0.0, 1e-3])
    assert np.array_equal(env.scenario.sim.disturbance.constant, [1.0, 0.0])
    with pytest.raises(ValueError, match="condition must be one of"):
        NeurocoreEnv(condition="rain")
    with pytest.raises(ValueError, match="not both"):
        NeurocoreEnv(nc.Scenario.paper("pd"), condition="noise")
    with pytest.raises(ValueError, match="benchmark's controller"):
        NeurocoreEnv(condition="noise", base="hybrid")
    with pytest.raises(ValueError, match="noise_std_q"):
        NeurocoreEnv(noise_std_q=-1.0)
    with pytest.raises(TypeError, match="Disturbance"):
        NeurocoreEnv(disturbance=[1.0, 2.0])
    with pytest.raises(ValueError, match="noise_seed"):
        NeurocoreEnv().reset(options={"noise_seed": -1})
    with pytest.raises(ValueError, match="q0"):
        NeurocoreEnv().reset(options={"q0": [0.0, np.nan]})


def test_the_core_refuses_parts_that_do_not_fit():
    scenario = nc.Scenario.paper("pd", duration=0.1)
    _, plant, controller, reference, _ = scenario.build()
    options = dict(control_ticks=10, max_steps=10, torque_limit=np.ones(2),
                   tracking_weight=np.ones(2), velocity_weight=np.zeros(2), torque_weight=0.0,
                   state_bound=1e3)
    with pytest.raises(ValueError, match="as many"):
        nc._core.VectorEnv(scenario.sim, [plant], [], [None], **options)
    three = nc.ConstantReference(np.zeros(3))
    with pytest.raises(ValueError, match="2 joints"):
        nc._core.VectorEnv(scenario.sim, [plant], [three], [controller], **options)
    with pytest.raises(ValueError, match="EnvConfig.torque_limit"):
        nc._core.VectorEnv(scenario.sim, [plant], [reference], [None],
                           **{**options, "torque_limit": np.array([1.0, -1.0])})
    core = nc._core.VectorEnv(scenario.sim, [plant], [reference], [controller], **options)
    assert core.size == 1 and core.n_joints == 2 and core.done(0)
    with pytest.raises(IndexError):
        core.reset(1, np.zeros(2), np.zeros(2), 0)
    with pytest.raises(ValueError, match="finite"):
        core.reset(0, np.array([0.0, np.inf]), np.zeros(2), 0)
