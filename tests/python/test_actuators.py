"""SimConfig's real actuators and sensors from Python (control_every, actuator_time_constant,
torque_rate_limit, encoder_resolution; the behaviour itself is checked against its derivation
in tests/cpp/test_actuators.cpp): they reach the two-joint loop (the fixed-size core, through
the binding's copy of the config) and the n-joint one, each bad value is a ValueError naming
the field and the value, and they pickle."""

import copy
import math
import pickle

import numpy as np
import pytest

import neurocore as nc
from neurocore import _core


class Joints(_core.Plant):
    """Three unit inertias with unit damping: a plant of the Dynamic loop."""

    def __init__(self):
        super().__init__(3)
        self.tau = []

    def step(self, q, qd, tau, dt):
        self.tau.append(np.array(tau))
        qd = qd + dt * (tau - qd)
        return q + dt * qd, qd


class Recorder(nc.PythonController):
    """A PD law that records what it measured and the period it was given."""

    def __init__(self, n):
        super().__init__(n)
        self.q, self.qd, self.dt = [], [], []

    def law(self, q, qd, ref, dt):
        self.q.append(np.array(q))
        self.qd.append(np.array(qd))
        self.dt.append(dt)
        return -10.0 * (q - ref.q) - 5.0 * (qd - ref.qd)


def run(n, config, controller):
    if n == 2:
        plant, reference = _core.TwoLinkArm(), _core.SinusoidReference.paper()
    else:
        plant = Joints()
        reference = _core.SinusoidReference([1.0] * n, [1.0] * n, [0.0] * n, [0.0] * n)
    return _core.simulate(config, plant, controller, reference), plant


@pytest.mark.parametrize("n", [2, 3])
def test_the_control_period_and_the_encoder_reach_the_loop(n):
    res = 2 * math.pi / 4096
    config = nc.SimConfig(n, duration=0.05, control_every=10, encoder_resolution=res)
    controller = Recorder(n)
    log, _ = run(n, config, controller)
    assert len(controller.dt) == 50 and set(controller.dt) == {10 * config.dt}
    tau = np.asarray(log.tau).reshape(-1, n)
    np.testing.assert_array_equal(tau, np.repeat(tau[::10], 10, axis=0))  # held 10 ticks
    q, qd = np.array(controller.q), np.array(controller.qd)
    np.testing.assert_allclose(q / res, np.round(q / res), rtol=0, atol=1e-9)
    true_q = np.asarray(log.q).reshape(-1, n)[::10]
    assert np.max(np.abs(q - true_q)) <= res / 2 * (1 + 1e-9)
    np.testing.assert_array_equal(qd[0], 0.0)
    np.testing.assert_allclose(qd[1:], np.diff(q, axis=0) / (10 * config.dt), rtol=1e-12,
                               atol=1e-12)


def test_the_actuator_reaches_the_n_joint_loop():
    t_a = 1e-3
    config = nc.SimConfig(3, duration=0.01, actuator_time_constant=t_a,
                          torque_rate_limit=[np.inf, 50.0, np.inf])
    controller = nc.PythonController(3, law=lambda q, qd, ref, dt: np.array([1.0, 1.0, 0.0]))
    _, plant = run(3, config, controller)
    applied = np.array(plant.tau)
    k = np.arange(1, len(applied) + 1)
    np.testing.assert_allclose(applied[:, 0], 1 - np.exp(-k * config.dt / t_a), rtol=0,
                               atol=1e-13)
    assert np.max(np.abs(np.diff(applied[:, 1], prepend=0.0))) <= 50.0 * config.dt * (1 + 1e-12)


@pytest.mark.parametrize("field, bad, words", [
    ("control_every", 0, "at least 1, got 0"),
    ("actuator_time_constant", -1e-3, "got -0.001"),
    ("actuator_time_constant", np.inf, "got inf"),
    ("torque_rate_limit", [10.0, 0.0], "got [10, 0]"),
    ("torque_rate_limit", [10.0, np.nan], "got [10, nan]"),
    ("encoder_resolution", -1.0, "got -1"),
])
def test_bad_values_are_refused_naming_the_field_and_the_value(field, bad, words):
    with pytest.raises(ValueError, match=f"SimConfig.{field}") as error:
        nc.SimConfig(duration=0.01, **{field: bad})  # checked as it is built
    assert words in str(error.value)
    config = nc.SimConfig(duration=0.01)
    setattr(config, field, bad)  # and when a run starts, for a field set afterwards
    with pytest.raises(ValueError, match=f"SimConfig.{field}"):
        run(2, config, nc.PDController(nc.PDConfig()))


def test_the_encoder_refuses_velocity_noise():
    with pytest.raises(ValueError, match="SimConfig.noise_std_qd.*encoder_resolution"):
        nc.SimConfig(duration=0.01, encoder_resolution=1e-3, noise_std_qd=[0.0, 0.1])


def test_the_options_default_off_and_pickle():
    default = nc.SimConfig()
    assert default.control_every == 1 and default.actuator_time_constant == 0.0
    assert default.encoder_resolution == 0.0
    np.testing.assert_array_equal(default.torque_rate_limit, [np.inf, np.inf])
    np.testing.assert_array_equal(nc.SimConfig(4).torque_rate_limit, [np.inf] * 4)
    on = nc.SimConfig(control_every=4, actuator_time_constant=8e-4,
                      torque_rate_limit=[1e3, np.inf], encoder_resolution=1e-4)
    for again in (pickle.loads(pickle.dumps(on)), copy.copy(on)):
        assert again == on and again.control_every == 4
        np.testing.assert_array_equal(again.torque_rate_limit, [1e3, np.inf])
