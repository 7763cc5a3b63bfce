"""A controller written in Python (neurocore.PythonController, issue 31) runs wherever a
built-in one runs, under the same safety guard: its PD law gives the built-in PD's torques bit
for bit (two joints, the fixed-size loop, and three, the Dynamic one), its torque is limited,
a NaN torque is held safe, a bad measurement never reaches it, and what it raises or returns
wrongly is raised again by the call that ran it."""

import gc
import weakref

import numpy as np
import pytest

import neurocore as nc
from neurocore import _core


def pd_law(q, qd, ref, dt):
    return -10.0 * (q - ref.q) - 5.0 * (qd - ref.qd)  # PDConfig's defaults


class PD(nc.PythonController):
    """The same law as a subclass, with its gains as attributes."""

    def __init__(self, n, kp=10.0, kd=5.0, **kwargs):
        super().__init__(n, **kwargs)
        self.kp, self.kd, self.calls = kp, kd, 0

    def law(self, q, qd, ref, dt):
        self.calls += 1
        return -self.kp * (q - ref.q) - self.kd * (qd - ref.qd)


class Joints(_core.Plant):
    """Three unit inertias with unit damping: a plant of the Dynamic loop."""

    def __init__(self):
        super().__init__(3)

    def step(self, q, qd, tau, dt):
        qd = qd + dt * (tau - qd)
        return q + dt * qd, qd


def runs(n, controller, duration=0.5):
    if n == 2:
        plant, reference = _core.TwoLinkArm(), _core.SinusoidReference.paper()
    else:
        plant, reference = Joints(), _core.SinusoidReference([1.0] * 3, [1.0] * 3, [0.0] * 3,
                                                             [0.0] * 3)
    return _core.simulate(_core.SimConfig(n, duration=duration), plant, controller, reference)


@pytest.mark.parametrize("n", [2, 3])
@pytest.mark.parametrize("make", [lambda n: nc.PythonController(n, law=pd_law), PD],
                         ids=["function", "subclass"])
def test_a_python_pd_gives_the_built_in_pds_torques_bit_for_bit(n, make):
    python, built_in = runs(n, make(n)), runs(n, nc.PDController(nc.PDConfig(n)))
    assert python.ticks == built_in.ticks == 5000
    np.testing.assert_array_equal(python.tau, built_in.tau)
    np.testing.assert_array_equal(python.q, built_in.q)


def test_its_torque_is_limited_by_its_safety_config():
    safety = nc.SafetyConfig(2, torque_limit=[1.0, 2.0])
    log = runs(2, PD(2, kp=1e3, safety=safety))
    tau = np.asarray(log.tau)
    assert np.all(np.abs(tau) <= [1.0, 2.0]) and log.flag_ticks["torque_limited"] > 0
    assert np.max(np.abs(tau[:, 0])) == 1.0


def test_a_non_finite_torque_is_replaced_by_the_fault_rule_and_times_out_safe():
    controller = nc.PythonController(2, law=lambda q, qd, ref, dt: np.array([np.nan, 1.0]))
    log = runs(2, controller, duration=0.1)
    assert np.all(np.asarray(log.tau) == 0.0)  # hold_last of no valid torque, then safe_torque
    assert log.flag_ticks["identifier_fault"] == 1000
    assert log.flag_ticks["fault_timeout"] == 1000 - 100  # after max_hold_ticks = 100


def test_a_bad_measurement_never_reaches_the_law():
    pd = PD(2)
    ref = nc.ReferenceSample(q=[0.0, 0.0], qd=[0.0, 0.0], qdd=[0.0, 0.0])
    out = pd.step(np.array([np.nan, 0.0]), np.zeros(2), ref, 1e-4)
    assert out.status & nc.Status.measurement_fault and pd.calls == 0
    assert np.all(np.isfinite(out.tau))
    pd.step(np.array([0.1, 0.0]), np.zeros(2), ref, 1e-4)
    assert pd.calls == 1


class Raising(nc.PythonController):
    def __init__(self):
        super().__init__(2)
        self.calls = 0

    def law(self, q, qd, ref, dt):
        self.calls += 1
        if self.calls == 3:
            raise ZeroDivisionError("my law divided by zero")
        return np.zeros(2)


def test_what_the_law_raises_is_raised_by_simulate_and_it_is_not_called_again():
    controller = Raising()
    with pytest.raises(ZeroDivisionError, match="my law divided by zero"):
        runs(2, controller, duration=0.05)
    assert controller.calls == 3


def test_what_the_law_raises_is_raised_by_step_and_step_buffer():
    ref = nc.ReferenceSample(q=[0.0, 0.0], qd=[0.0, 0.0], qdd=[0.0, 0.0])
    boom = nc.PythonController(2, law=lambda *args: 1 / 0)
    with pytest.raises(ZeroDivisionError):
        boom.step(np.zeros(2), np.zeros(2), ref, 1e-4)
    inputs = np.zeros(11)
    inputs[-1] = 1e-4  # dt: a tick the guard lets through to the law
    with pytest.raises(ZeroDivisionError):
        nc.PythonController(2, law=lambda *args: 1 / 0).step_buffer(inputs, np.zeros(2))


@pytest.mark.parametrize("result, error, match", [
    (np.zeros(3), ValueError, "returned tau: expected 2 values, got 3"),
    (np.zeros((1, 2)), ValueError, "returned tau: expected 2 values, got shape"),
    (np.zeros(2, complex), TypeError, "returned tau: .*complex"),
    (np.zeros(2, bool), TypeError, "returned tau: .*bool"),
    ("tau", TypeError, "returned tau"),
    (None, TypeError, "returned tau"),
])
def test_a_result_that_is_no_torque_is_raised_naming_it(result, error, match):
    with pytest.raises(error, match=match):
        runs(2, nc.PythonController(2, law=lambda *args: result), duration=0.01)


def test_construction_is_checked():
    with pytest.raises(TypeError, match="PythonController.n_joints: expected an integer"):
        nc.PythonController(True, law=pd_law)
    with pytest.raises(ValueError, match="PythonController.n_joints: expected 1 to 64, got 0"):
        nc.PythonController(0, law=pd_law)
    with pytest.raises(TypeError, match="PythonController.law: expected a callable"):
        nc.PythonController(2, law=5)
    with pytest.raises(ValueError, match="PythonController.safety: expected 2 joints, got 3"):
        nc.PythonController(2, law=pd_law, safety=nc.SafetyConfig(3))
    with pytest.raises(ValueError, match="torque_limit"):
        nc.PythonController(2, law=pd_law, safety=nc.SafetyConfig(2, torque_limit=[-1.0, 1.0]))
    with pytest.raises(TypeError, match="define law"):  # neither a law nor a subclass's
        runs(2, nc.PythonController(2), duration=0.01)


def test_a_subclassed_controller_is_collected_when_dropped():
    # the C++ controller finds the law through the Python object, holding no reference to it
    controller = PD(2)
    runs(2, controller, duration=0.01)
    ref = weakref.ref(controller)
    del controller
    gc.collect()
    assert ref() is None


def test_its_safety_is_a_read_only_copy():
    controller = PD(2, safety=nc.SafetyConfig(2, torque_limit=[3.0, 3.0]))
    np.testing.assert_array_equal(controller.safety.torque_limit, [3.0, 3.0])
    with pytest.raises(AttributeError, match="read-only copy"):
        controller.safety.torque_limit = [1.0, 1.0]


# --- in a Scenario -----------------------------------------------------------------------------


def test_a_scenario_runs_a_python_controller_like_a_built_in_one():
    scenario = nc.Scenario(name="python_pd", controller=PD(2), sim=nc.SimConfig(duration=0.5))
    built_in = nc.Scenario(name="pd", controller=nc.PDConfig(), sim=nc.SimConfig(duration=0.5))
    a, b = nc.simulate(scenario), nc.simulate(built_in)
    np.testing.assert_array_equal(a.tau, b.tau)
    assert nc.simulate(scenario).metrics() == a.metrics()  # each run a fresh controller
    assert "PD(n_joints=2)" in repr(scenario)


def test_a_sweep_on_threads_runs_it_and_its_table_names_its_class():
    base = nc.Scenario(name="python_pd", controller=PD(2, kp=20.0),
                       sim=nc.SimConfig(duration=0.2))
    sweep = nc.sweep([base, base], progress=False, keep="results")
    np.testing.assert_array_equal(sweep.results[0].tau, sweep.results[1].tau)
    frame = sweep.to_dataframe()
    assert list(frame["controller.type"]) == ["PD", "PD"]


def test_a_process_pool_pickle_or_file_is_refused_saying_why(tmp_path):
    import pickle
    from concurrent.futures import ProcessPoolExecutor

    scenario = nc.Scenario(controller=PD(2), sim=nc.SimConfig(duration=0.01))
    with pytest.raises(TypeError, match="Scenario.controller: a PythonController \\(PD\\) runs "
                                        "a law in this process"):
        pickle.dumps(scenario)
    with ProcessPoolExecutor(1) as pool, pytest.raises(TypeError, match="scenarios\\[0\\]"):
        nc.sweep([scenario], executor=pool, progress=False)
    with pytest.raises(ValueError, match="a PythonController \\(PD\\) is code"):
        scenario.to_toml()
    with pytest.raises(ValueError, match="a PythonController \\(PD\\) is code"):
        nc.simulate(scenario).save(tmp_path / "run.npz")


def test_a_scenario_refuses_a_python_controller_of_another_joint_count():
    with pytest.raises(ValueError, match="Scenario.controller: expected 2 joints"):
        nc.Scenario(controller=PD(3))
