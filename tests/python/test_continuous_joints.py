"""Continuous joints (a revolute joint without position limits, common in real URDFs): RobotArm
builds them with one angle per joint and no position limits, its dynamics are those of
Pinocchio's own model of the same URDF (RevoluteUnbounded joints, whose configuration is
(cos q, sin q)), and MuJoCo's import of the same URDF (an unlimited hinge) agrees."""

import numpy as np
import pytest

import neurocore as nc
from robot_support import HAVE_MUJOCO, needs_robots

BODY = ("<inertial><origin xyz='0.1 0.02 -0.2' rpy='0.1 0.2 0.3'/><mass value='1.5'/>"
        "<inertia ixx='0.03' ixy='0.001' ixz='0' iyy='0.025' iyz='0.002' izz='0.012'/></inertial>")

#: three links: j1 continuous about z (with <limit effort velocity>), j2 continuous about an
#: unaligned axis without a <limit> (Pinocchio: RUBZ and RevoluteUnboundedUnaligned), j3
#: revolute about y with limits
URDF = f"""<robot name="wrist"><link name="base"/>
<link name="l1">{BODY}</link><link name="l2">{BODY}</link><link name="l3">{BODY}</link>
<joint name="j1" type="continuous"><parent link="base"/><child link="l1"/>
  <origin xyz="0 0 0.3"/><axis xyz="0 0 1"/><limit effort="9" velocity="2"/></joint>
<joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/>
  <origin xyz="0 0.1 0.4" rpy="0.3 0 0"/><axis xyz="0.6 0.8 0"/></joint>
<joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/>
  <origin xyz="0.2 0 0.1"/><axis xyz="0 1 0"/>
  <limit lower="-1" upper="1" effort="5" velocity="4"/></joint>
</robot>"""


def pinocchio_configuration(model, q):
    """neurocore's q (one angle per joint) as the native model's configuration: (cos, sin) for a
    RevoluteUnbounded joint (nq = 2), the angle for the others."""
    config = np.empty(model.nq)
    for joint, angle in zip(model.joints[1:], q):
        if joint.nq == 2:
            config[joint.idx_q:joint.idx_q + 2] = np.cos(angle), np.sin(angle)
        else:
            config[joint.idx_q] = angle
    return config


@needs_robots
def test_continuous_joints_build_with_one_angle_each_and_no_position_limits():
    arm = nc.RobotArm.from_urdf_string(URDF)
    assert arm.n_joints == 3 and arm.joint_names == ["j1", "j2", "j3"]
    np.testing.assert_array_equal(arm.position_limits,
                                  [[-np.inf, np.inf], [-np.inf, np.inf], [-1.0, 1.0]])
    np.testing.assert_array_equal(arm.velocity_limits, [2.0, np.inf, 4.0])
    np.testing.assert_array_equal(arm.effort_limits, [9.0, np.inf, 5.0])
    assert arm.dynamics == "serial_aba"


@needs_robots
def test_dynamics_are_pinocchios_revolute_unbounded_model():
    pin = pytest.importorskip("pinocchio", reason="pin (Pinocchio's Python bindings) not installed")
    model = pin.buildModelFromXML(URDF)
    assert [j.shortname() for j in model.joints[1:]] == [
        "JointModelRUBZ", "JointModelRevoluteUnboundedUnaligned", "JointModelRY"]
    assert (model.nq, model.nv) == (5, 3)
    data = model.createData()
    serial = nc.RobotArm.from_urdf_string(URDF)
    reference = nc.RobotArm.from_urdf_string(URDF, dynamics="pinocchio")
    rng = np.random.default_rng(3)
    for _ in range(100):
        # angles of several turns: (cos, sin) forgets the turn, the dynamics do not see it
        q, qd, tau = rng.uniform(-20, 20, 3), rng.uniform(-5, 5, 3), rng.uniform(-10, 10, 3)
        config = pinocchio_configuration(model, q)
        expected = pin.aba(model, data, config, qd, tau)
        scale = max(1.0, np.max(np.abs(expected)))
        for arm in (serial, reference):
            np.testing.assert_allclose(arm.forward_dynamics(q, qd, tau), expected,
                                       rtol=0, atol=1e-9 * scale)
        M = pin.crba(model, data, config)
        M = np.triu(M) + np.triu(M, 1).T
        np.testing.assert_allclose(serial.mass_matrix(q), M, rtol=0, atol=1e-12)
        np.testing.assert_allclose(serial.gravity(q),
                                   pin.computeGeneralizedGravity(model, data, config),
                                   rtol=0, atol=1e-12)
        np.testing.assert_allclose(serial.inverse_dynamics(q, qd, expected),
                                   pin.rnea(model, data, config, qd, expected),
                                   rtol=0, atol=1e-9 * max(1.0, np.max(np.abs(tau))))


@needs_robots
@pytest.mark.skipif(not HAVE_MUJOCO, reason="no MujocoArm here")
def test_mujoco_imports_the_same_urdf_with_the_same_dynamics():
    from neurocore import mujoco as ncm

    mj = ncm.MujocoArm.from_string(URDF, contact=False, joint_limits=False, friction_loss=False)
    arm = nc.RobotArm.from_urdf_string(URDF)
    assert mj.joint_names == arm.joint_names
    np.testing.assert_array_equal(mj.position_limits, arm.position_limits)
    np.testing.assert_array_equal(mj.effort_limits, arm.effort_limits)
    rng = np.random.default_rng(4)
    for _ in range(100):
        q, qd, tau = rng.uniform(-20, 20, 3), rng.uniform(-5, 5, 3), rng.uniform(-10, 10, 3)
        M = arm.mass_matrix(q)
        expected = arm.forward_dynamics(q, qd, tau)
        # q'' = M⁻¹ (τ − b) loses about κ(M) ε in the solve, and each side rounds the model
        # data differently (MuJoCo's quaternions and principal inertias): 1e3 κ(M) ε (1 + |q''|),
        # tests/cpp/test_mujoco_arm.cpp's bound
        tolerance = 1e3 * np.linalg.cond(M) * np.finfo(float).eps * (1 + np.max(np.abs(expected)))
        np.testing.assert_allclose(mj.mass_matrix(q), M, rtol=0,
                                   atol=1e3 * np.finfo(float).eps * np.linalg.norm(M))
        np.testing.assert_allclose(mj.forward_dynamics(q, qd, tau), expected, rtol=0,
                                   atol=tolerance)
