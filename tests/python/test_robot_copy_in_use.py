"""Copying a RobotArm copies its Pinocchio workspace: while a simulate() steps the robot on its
worker thread, copy.copy and copy.deepcopy must raise instead of reading it mid-write."""

import copy
import threading
import time

import numpy as np
import pytest

from neurocore import _core, robots

from robot_support import needs_data


@needs_data
def test_a_robot_inside_a_running_simulation_cannot_be_copied():
    robot = robots.load("ur5")
    done = []

    def long_run():
        try:
            _core.simulate(_core.SimConfig(6, duration=3e4, log_every=1_000_000), robot,
                        _core.PDController(_core.PDConfig(6)), _core.ConstantReference([0.0] * 6))
        except RuntimeError as e:
            done.append(str(e))

    worker = threading.Thread(target=long_run)
    worker.start()
    try:
        deadline = time.monotonic() + 10.0
        while time.monotonic() < deadline:
            try:
                robot.gravity(np.zeros(6))
                time.sleep(0.001)
            except RuntimeError:
                break
        else:
            pytest.fail("the run never marked the robot in use")
        for call in (lambda: copy.copy(robot), lambda: copy.deepcopy(robot)):
            with pytest.raises(RuntimeError, match="this RobotArm is inside a running simulate"):
                call()
    finally:
        _core.cancel_runs()
        worker.join()
    assert done and "cancel" in done[0]
    other = copy.copy(robot)  # free again: copies work and give the same robot
    assert other == robot
    np.testing.assert_array_equal(other.gravity(np.zeros(6)), robot.gravity(np.zeros(6)))
