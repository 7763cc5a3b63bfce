"""A plant written in Python (a subclass of neurocore.Plant defining step) runs in the C++ loop of
simulate(): the trajectory is the one a Python tick loop over the same plant and controller
gives, and its failures end the run the way every plant's do."""

import os
import signal
import threading
import time

import numpy as np
import pytest

from neurocore import _core

INERTIA = np.array([0.8, 0.3, 1.2])
DAMPING = np.array([0.5, 0.2, 0.1])
LOAD = np.array([2.0, -1.0, 0.5])


class LoadedJoints(_core.Plant):
    """I q'' + b q' + g0 = tau per joint, semi-implicit Euler."""

    def __init__(self):
        super().__init__(3)
        self.calls = 0

    def step(self, q, qd, tau, dt):
        self.calls += 1
        qd = qd + dt * (tau - DAMPING * qd - LOAD) / INERTIA
        return q + dt * qd, qd


def test_a_python_plant_runs_in_simulate_as_in_a_python_loop():
    plant, pd = LoadedJoints(), _core.PDConfig(3)
    reference = _core.ConstantReference([0.5, -0.25, 1.0])
    config = _core.SimConfig(3, duration=0.5, log_every=1)
    log = _core.simulate(config, plant, _core.PDController(pd), reference)
    assert plant.calls == log.ticks == config.steps and not log.diverged

    controller, q, qd = _core.PDController(pd), np.zeros(3), np.zeros(3)
    for k in range(config.steps):
        np.testing.assert_array_equal(log.q[k], q)
        tau = controller.step(q, qd, reference.sample(k * config.dt), config.dt).tau
        np.testing.assert_array_equal(log.tau[k], tau)
        q, qd = LoadedJoints().step(q, qd, tau, config.dt)


def test_a_python_plant_settles_where_the_closed_form_says():
    """At rest under PD, tau = g0 = -kp e: e = -g0 / kp (an independent derivation)."""
    pd = _core.PDConfig(3)
    reference = _core.ConstantReference([0.5, -0.25, 1.0])
    log = _core.simulate(_core.SimConfig(3, duration=20.0, log_every=1000), LoadedJoints(),
                      _core.PDController(pd), reference)
    np.testing.assert_allclose(log.q[-1] - reference.value, -LOAD / pd.kp, rtol=1e-4)


class Failing(_core.Plant):
    def __init__(self, result, fail_at=3):
        super().__init__(3)
        self.result, self.fail_at, self.calls = result, fail_at, 0

    def step(self, q, qd, tau, dt):
        self.calls += 1
        if self.calls < self.fail_at:
            return q, qd
        if isinstance(self.result, Exception):
            raise self.result
        return self.result


def _run(plant):
    return _core.simulate(_core.SimConfig(3, duration=0.01), plant,
                          _core.PDController(_core.PDConfig(3)), _core.ConstantReference([0.0] * 3))


def test_an_exception_in_step_ends_the_run_and_is_raised_again():
    plant = Failing(ZeroDivisionError("my model divided by zero"))
    with pytest.raises(ZeroDivisionError, match="my model divided by zero"):
        _run(plant)
    assert plant.calls == 3  # no call after the one that raised


@pytest.mark.parametrize("result", [
    (np.full(3, np.nan), np.zeros(3)),  # not finite: the plant diverged
    [np.zeros(3), np.full(3, np.inf)],  # a list of two is (q, qd) too
])
def test_a_non_finite_state_from_step_is_a_plant_fault(result):
    plant = Failing(result)
    log = _run(plant)
    assert log.diverged and log.ticks == 3 and plant.calls == 3
    assert log.flag_ticks["plant_fault"] == 1


# What step returns is converted as every other input is: a result that is no state of the
# plant is the model's mistake, raised naming what was returned, never read by guesswork (the
# imaginary part, the mask or the object dtype dropped, True taken for 1.0).
@pytest.mark.parametrize("result, error, match", [
    ((np.zeros(2), np.zeros(3)), ValueError, r"returned q: expected 3 values, got 2"),
    ((np.zeros((1, 3)), np.zeros(3)), ValueError, r"returned q: expected 3 values, got shape"),
    ((np.zeros(3), np.zeros(3, complex)), TypeError, r"returned qd: .*complex"),
    ((np.zeros(3, bool), np.zeros(3)), TypeError, r"returned q: .*bool"),
    ((np.ma.masked_array(np.zeros(3), [1, 0, 0]), np.zeros(3)), TypeError, r"returned q"),
    ((np.array([0.0, None, 1.0], dtype=object), np.zeros(3)), TypeError, r"returned q"),
    ((np.zeros(3), np.zeros(3), np.zeros(3)), TypeError, r"must return \(q, qd\), got"),
    (np.zeros(3), TypeError, r"must return \(q, qd\), got"),
    ({"q": 0, "qd": 0}, TypeError, r"must return \(q, qd\), got"),
])
def test_a_result_that_is_no_state_is_raised_naming_it(result, error, match):
    plant = Failing(result)
    with pytest.raises(error, match=match):
        _run(plant)
    assert plant.calls == 3  # no call after the bad result


def test_a_python_plant_needs_its_joint_count():
    with pytest.raises(ValueError, match="n_joints: expected 1 to 64, got 0"):
        _core.Plant(0)
    with pytest.raises(ValueError, match="n_joints: expected 1 to 64, got 65"):
        _core.Plant(65)
    for not_a_count in (True, 2.0, "2", None):  # True is no joint count
        with pytest.raises(TypeError, match="Plant.n_joints: expected an integer"):
            _core.Plant(not_a_count)

    class NoStep(_core.Plant):
        def __init__(self):
            super().__init__(3)

    with pytest.raises(TypeError, match=r"must define step\(q, qd, tau, dt\)"):
        _run(NoStep())


class TwoLinkInPython(_core.Plant):
    """The two-link arm stepped through Python: two joints, so simulate() runs the fixed-size
    loop with this plant behind a two-joint view."""

    def __init__(self):
        super().__init__(2)
        self.arm = _core.TwoLinkArm()

    def step(self, q, qd, tau, dt):
        state = _core.ArmState(q=q, qd=qd)
        assert self.arm.step(state, tau, dt) == _core.Status.ok
        return state.q, state.qd


def test_a_two_joint_python_plant_gives_the_two_link_arms_run_bit_for_bit():
    config = _core.SimConfig(duration=0.05)  # the paper's start
    runs = [_core.simulate(config, plant, _core.HybridController(), _core.SinusoidReference.paper())
            for plant in (_core.TwoLinkArm(), TwoLinkInPython())]
    assert runs[0].samples == runs[1].samples == 500 and not runs[1].diverged
    for name in ("q", "qd", "tau", "xhat", "W"):
        np.testing.assert_array_equal(getattr(runs[1], name), getattr(runs[0], name), name)


def test_an_exception_in_a_two_joint_python_plant_is_raised_again():
    class Raising(_core.Plant):
        def __init__(self):
            super().__init__(2)

        def step(self, q, qd, tau, dt):
            raise KeyError("two-joint plant")

    with pytest.raises(KeyError, match="two-joint plant"):
        _core.simulate(_core.SimConfig(duration=0.01), Raising(), _core.PDController(),
                       _core.SinusoidReference.paper())


class SlowSteps(_core.Plant):
    """A plant whose step takes 5 ms (a heavy Python model): it sends this process SIGINT at
    its tenth call and counts the calls that follow."""

    def __init__(self):
        super().__init__(3)
        self.calls, self.after_signal = 0, 0

    def step(self, q, qd, tau, dt):
        self.calls += 1
        if self.calls == 10:
            os.kill(os.getpid(), signal.SIGINT)
        elif self.calls > 10:
            self.after_signal += 1
        time.sleep(0.005)
        return q, qd


@pytest.mark.skipif(threading.current_thread() is not threading.main_thread(),
                    reason="signals reach the main thread only")
def test_ctrl_c_stops_a_slow_plant_within_a_few_ticks():
    # The loop read its stop flag every 4096 ticks: 4096 x 5 ms = 20 s (34.5 s was measured)
    # before KeyboardInterrupt. Read every tick, the run stops as soon as the 10 ms poll has
    # seen the signal: a few ticks, counted here (not timed).
    plant = SlowSteps()
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        with pytest.raises(KeyboardInterrupt):
            _core.simulate(_core.SimConfig(3, duration=10.0), plant,
                           _core.PDController(_core.PDConfig(3)),
                           _core.ConstantReference([0.0] * 3))
    finally:
        signal.signal(signal.SIGINT, previous)
    assert plant.calls >= 10 and plant.after_signal <= 40, plant.after_signal
