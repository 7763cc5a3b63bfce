"""Whether this installation can build robots (neurocore._robot, Pinocchio; neurocore._mujoco,
MuJoCo) and find the URDFs of example-robot-data, and the skip markers the robot tests use, in
one place."""

import pytest

from neurocore import mujoco, robots

try:
    robots._extension()
    HAVE_ROBOTS, WHY_NOT = True, ""
except robots.RobotSupportUnavailable as err:
    HAVE_ROBOTS, WHY_NOT = False, str(err)

try:
    robots.urdf_path("ur5")
    HAVE_DATA, WHY_NO_DATA = True, ""
except robots.RobotDataUnavailable as err:
    HAVE_DATA, WHY_NO_DATA = False, str(err)

try:
    mujoco._extension()
    HAVE_MUJOCO, WHY_NO_MUJOCO = True, ""
except mujoco.MujocoSupportUnavailable as err:
    HAVE_MUJOCO, WHY_NO_MUJOCO = False, str(err)

needs_robots = pytest.mark.skipif(not HAVE_ROBOTS, reason=f"no RobotArm here: {WHY_NOT}")
needs_data = pytest.mark.skipif(
    not (HAVE_ROBOTS and HAVE_DATA), reason=WHY_NOT or f"no robot data: {WHY_NO_DATA}"
)
needs_mujoco = pytest.mark.skipif(not HAVE_MUJOCO, reason=f"no MujocoArm here: {WHY_NO_MUJOCO}")
