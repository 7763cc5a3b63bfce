"""A robot's torque limits belong to the robot (issue 29): replacing the controller of a
robot's scenario keeps them (README quick start 2 ran the UR5's wrist at 82.7 N m against its
28 N m limit), a controller's own limits stay its own, and a MujocoArm built from a URDF has the
URDF's effort limits as a RobotArm from the same file has."""

import dataclasses

import numpy as np
import pytest

import neurocore as nc
from robot_support import HAVE_MUJOCO, needs_data, needs_robots

URDF = """<robot name="r"><link name="base"/>
<link name="l1"><inertial><origin xyz="0 0 -0.25"/><mass value="1"/>
<inertia ixx="0.02" iyy="0.02" izz="0.002" ixy="0" ixz="0" iyz="0"/></inertial></link>
<joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 1 0"/>
<limit lower="-2" upper="2" effort="30" velocity="3"/></joint>
<link name="l2"><inertial><origin xyz="0 0 -0.2"/><mass value="0.5"/>
<inertia ixx="0.01" iyy="0.01" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
<joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0 -0.5"/>
<axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="12" velocity="3"/></joint></robot>"""


@needs_data
def test_replacing_a_robots_controller_keeps_the_robots_limits():
    ur5 = nc.robots.load("ur5")
    scenario = nc.Scenario.paper("hybrid", arm=ur5, duration=0.5, settle_time=0.25)
    replaced = dataclasses.replace(scenario, controller=nc.HybridConfig(n_joints=6, k=20.0))
    np.testing.assert_array_equal(replaced.controller.safety.torque_limit, ur5.effort_limits)
    result = nc.simulate(replaced)
    assert np.all(np.abs(result.tau) <= np.asarray(ur5.effort_limits))


@needs_data
def test_a_controllers_own_limits_stay_its_own():
    ur5 = nc.robots.load("ur5")
    own = nc.PDConfig(6, safety=nc.SafetyConfig(6, torque_limit=[5.0] * 6))
    scenario = nc.Scenario(controller=own, arm=ur5, reference=nc.ConstantReference([0.0] * 6),
                           sim=nc.SimConfig(6, duration=0.01))
    np.testing.assert_array_equal(scenario.controller.safety.torque_limit, [5.0] * 6)


@pytest.mark.skipif(not HAVE_MUJOCO, reason="no MujocoArm here")
@needs_robots
def test_a_mujoco_arm_from_a_urdf_has_its_effort_limits(tmp_path):
    path = tmp_path / "arm.urdf"
    path.write_text(URDF)
    mujoco_arm = nc.MujocoArm.from_file(path)
    robot_arm = nc.RobotArm.from_urdf(path)
    np.testing.assert_array_equal(mujoco_arm.effort_limits, [30.0, 12.0])
    np.testing.assert_array_equal(mujoco_arm.effort_limits, robot_arm.effort_limits)
    scenario = nc.Scenario.paper("pd", arm=mujoco_arm, duration=0.2,
                                 controller=nc.PDConfig(2, kp=1e4))
    np.testing.assert_array_equal(scenario.controller.safety.torque_limit, [30.0, 12.0])
    result = nc.simulate(scenario)
    assert np.all(np.abs(result.tau) <= [30.0, 12.0])
    assert np.max(np.abs(result.tau[:, 0])) == 30.0  # the limit, not 43 N m


@pytest.mark.skipif(not HAVE_MUJOCO, reason="no MujocoArm here")
def test_an_mjcf_joint_without_a_force_range_is_unlimited():
    arm = nc.mujoco.load("two_link")
    assert np.all(np.isinf(arm.effort_limits))
