"""One state type for every plant (issue 18): neurocore.ArmState of any joint count, sized by
its vectors, taken by the two-link arm's, a RobotArm's and a MujocoArm's step; RobotState is
gone from Python."""

import copy
import pickle

import numpy as np
import pytest

import neurocore as nc
from neurocore import _core


def test_the_joint_count_comes_from_the_vectors_or_the_constructor():
    three = nc.ArmState(q=[0.1, 0.2, 0.3], qd=[1.0, 2.0, 3.0])
    assert three.n_joints == 3
    np.testing.assert_array_equal(three.q, [0.1, 0.2, 0.3])
    np.testing.assert_array_equal(three.qd, [1.0, 2.0, 3.0])
    assert nc.ArmState(qd=np.ones(7)).n_joints == 7  # q at rest, sized by qd
    six = nc.ArmState(n_joints=6)
    assert six.n_joints == 6
    np.testing.assert_array_equal(six.q, np.zeros(6))
    np.testing.assert_array_equal(six.qd, np.zeros(6))
    two = nc.ArmState()  # the paper's arm
    assert two.n_joints == 2
    np.testing.assert_array_equal(two.q, [0.0, 0.0])
    assert nc.ArmState(n_joints=3, q=[1.0, 2.0, 3.0]).n_joints == 3


def test_sizes_that_disagree_are_refused_naming_both():
    with pytest.raises(ValueError, match=r"ArmState\.qd: expected 3 values, got 2"):
        nc.ArmState(q=[0.0, 0.0, 0.0], qd=[0.0, 0.0])
    with pytest.raises(ValueError, match=r"ArmState\.q: expected 4 values, got 3"):
        nc.ArmState(n_joints=4, q=[0.0, 0.0, 0.0])
    state = nc.ArmState(q=[0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match=r"ArmState\.q: expected 3 values, got 2"):
        state.q = [1.0, 2.0]
    np.testing.assert_array_equal(state.q, np.zeros(3))  # kept


def test_empty_and_oversized_states_are_refused():
    with pytest.raises(ValueError, match=r"ArmState\.q: expected at least 1 value, got 0"):
        nc.ArmState(q=[], qd=[])
    with pytest.raises(ValueError, match=r"ArmState\.n_joints: expected at least 1, got 0"):
        nc.ArmState(n_joints=0)
    too_many = r"ArmState\.n_joints: expected at most kMaxJoints = 64, got 65"
    with pytest.raises(ValueError, match=too_many):
        nc.ArmState(q=np.zeros(65))
    with pytest.raises(ValueError, match=too_many):
        nc.ArmState(n_joints=65)
    assert nc.ArmState(q=np.zeros(64)).n_joints == 64
    with pytest.raises(TypeError, match=r"ArmState\.n_joints"):
        nc.ArmState(n_joints=True)
    with pytest.raises(TypeError, match=r"ArmState\.q"):
        nc.ArmState(q="ab")


@pytest.mark.parametrize("n", [1, 2, 6])
def test_pickle_copy_equality_and_repr_keep_the_joint_count(n):
    state = nc.ArmState(q=np.arange(n) * 0.1, qd=-np.arange(n) * 1.0)
    for other in (pickle.loads(pickle.dumps(state)), pickle.loads(pickle.dumps(state, 0)),
                  copy.copy(state), copy.deepcopy(state)):
        assert type(other) is nc.ArmState and other is not state
        assert other == state and other.n_joints == n
        np.testing.assert_array_equal(other.q, state.q)
    changed = copy.copy(state)
    changed.qd = changed.qd + 1.0
    assert changed != state
    assert repr(state) == (f"ArmState(n_joints={n}, q={state.q.tolist()!r}, "
                           f"qd={state.qd.tolist()!r})")


def test_states_of_different_joint_counts_are_unequal():
    assert nc.ArmState(q=[0.0, 0.0]) != nc.ArmState(q=[0.0, 0.0, 0.0])
    assert nc.ArmState(n_joints=2) == nc.ArmState()


def test_robot_state_is_gone_and_arm_state_is_the_core_class():
    assert nc.ArmState is _core.ArmState
    assert not hasattr(nc, "RobotState")
    assert "RobotState" not in nc.__all__
    for module in ("neurocore._robot", "neurocore._mujoco"):
        try:
            ext = __import__(module, fromlist=["_"])
        except ImportError:
            continue
        assert not hasattr(ext, "RobotState"), module


def test_the_two_link_arm_steps_an_arm_state_as_its_own_fixed_size_state():
    """The Python step copies into the fixed-size ArmState of C++ and back: its result is the
    closed loop's own step, bit for bit (simulate steps the fixed-size state directly)."""
    config = nc.SimConfig(duration=0.01, log_every=1)  # no noise, no disturbance
    pd = nc.PDController(nc.PDConfig())
    ref = nc.SinusoidReference.paper()
    log = _core.simulate(config, nc.TwoLinkArm(), pd, ref)
    pd.reset()
    arm = nc.TwoLinkArm()
    x = nc.ArmState(q=config.q0, qd=config.qd0)
    for i in range(log.samples - 1):
        out = pd.step(x.q, x.qd, ref.sample(log.t[i]), config.dt)
        np.testing.assert_array_equal(out.tau, log.tau[i])
        assert arm.step(x, out.tau, config.dt, config.integrator) == nc.Status.ok
        np.testing.assert_array_equal(x.q, log.q[i + 1])
        np.testing.assert_array_equal(x.qd, log.qd[i + 1])


def test_the_two_link_arm_refuses_a_state_of_another_size_and_keeps_it():
    arm = nc.TwoLinkArm()
    six = nc.ArmState(q=np.full(6, 0.3))
    with pytest.raises(ValueError, match=r"TwoLinkArm\.step\.state\.q: expected 2 values, got 6"):
        arm.step(six, [0.0, 0.0], 1e-4)
    np.testing.assert_array_equal(six.q, np.full(6, 0.3))


def test_a_mujoco_arm_refuses_a_state_of_another_size_and_keeps_it():
    ncm = pytest.importorskip("neurocore.mujoco")
    try:
        arm = ncm.load("two_link")
    except ImportError as err:
        pytest.skip(str(err))
    three = nc.ArmState(q=[0.1, 0.2, 0.3])
    with pytest.raises(ValueError, match=r"MujocoArm\.step\.state\.q: expected 2 values, got 3"):
        arm.step(three, np.zeros(2), 1e-4)
    np.testing.assert_array_equal(three.q, [0.1, 0.2, 0.3])
    x = nc.ArmState(q=[0.1, 0.2])
    with pytest.raises(ValueError, match=r"MujocoArm\.step\.tau: expected 2 values, got 3"):
        arm.step(x, np.zeros(3), 1e-4)
    np.testing.assert_array_equal(x.q, [0.1, 0.2])
    assert arm.step(x, np.zeros(2), 1e-4) == nc.Status.ok
