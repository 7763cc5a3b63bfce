"""A robot whose parameters are finite but absurd (a payload 1e300 m from its frame) overflows
its model: it is refused when built, naming the field (RobotArmConfig.validate), instead of
NumPy's LinAlgError ("Eigenvalues did not converge") from deep inside the gain design, or a
run that diverges on its first tick without a word."""

import pytest
from robot_support import needs_data

import neurocore as nc


@needs_data
@pytest.mark.parametrize("offset", [[1e300, 0.0, 0.0], [0.0, -1e200, 0.0]])
def test_an_absurd_payload_offset_is_a_value_error_naming_it(offset):
    with pytest.raises(ValueError, match=r"RobotArmConfig\.payload_offset must be at most 1000 m "
                                         r"from its frame, got \["):
        nc.robots.load("ur5", payload=dict(mass=1.0, offset=offset))


@needs_data
def test_an_absurd_payload_mass_is_a_value_error_naming_it():
    with pytest.raises(ValueError,
                       match=r"RobotArmConfig\.payload_mass must be at most 1000000 kg"):
        nc.robots.load("ur5", payload=dict(mass=1e300, offset=[0.0, 0.0, 0.1]))


@needs_data
def test_a_large_but_sane_payload_offset_still_designs():
    robot = nc.robots.load("ur5", payload=dict(mass=1.0, offset=[0.0, 0.0, 0.5]))
    design = nc.design(robot, horizon=1.0, grid_step=0.1)
    assert design.k > 0 and design.kp > 0
