"""A robot whose parameters are finite but absurd (a payload 1e300 m from its frame) overflows
its model: the gain design says which field, with a ValueError, instead of NumPy's
LinAlgError ("Eigenvalues did not converge") from deep inside it."""

import pytest
from robot_support import needs_data

import neurocore as nc


@needs_data
@pytest.mark.parametrize("offset", [[1e300, 0.0, 0.0], [0.0, -1e200, 0.0]])
def test_an_absurd_payload_offset_is_a_value_error_naming_it(offset):
    robot = nc.robots.load("ur5", payload=dict(mass=1.0, offset=offset))
    with pytest.raises(ValueError, match=r"RobotArmConfig\.payload_offset = .*out of range"):
        nc.Scenario.paper("hybrid", arm=robot, duration=0.01)
    with pytest.raises(ValueError, match=r"^design: the RobotArm's .*payload_offset"):
        nc.design(robot)


@needs_data
def test_a_large_but_sane_payload_offset_still_designs():
    robot = nc.robots.load("ur5", payload=dict(mass=1.0, offset=[0.0, 0.0, 0.5]))
    design = nc.design(robot, horizon=1.0, grid_step=0.1)
    assert design.k > 0 and design.kp > 0
