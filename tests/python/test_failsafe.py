"""Fail-safe behaviour seen from Python: the fault timeout in a closed-loop run, configs that
validate field by field but cannot work, the log's memory cap, Ctrl-C, and objects used by two
runs at once."""

import threading
import time

import numpy as np
import pytest

from interrupt import ctrl_c_after
from neurocore import _core


def run(controller, duration=0.5, log_every=1, **sim):
    config = _core.SimConfig(duration=duration, log_every=log_every, **sim)
    return _core.simulate(config, _core.TwoLinkArm(), controller, _core.SinusoidReference.paper())


def test_a_sustained_fault_in_a_run_ends_in_the_safe_torque_and_is_reported():
    # q'(0) = 3.14 is above a measurement bound of 2: every tick from the start is a fault until
    # the arm slows down, far longer than max_hold_ticks = 50
    safety = _core.SafetyConfig(measurement_bound=2.0, max_hold_ticks=50, recovery_ticks=20,
                                safe_torque=[1.0, -0.5])
    log = run(_core.PDController(_core.PDConfig(safety=safety)))
    status = log.status.astype(int)
    fault = (status & int(_core.Status.measurement_fault)) != 0
    timeout = (status & int(_core.Status.fault_timeout)) != 0
    assert fault[:51].all()
    assert not timeout[:50].any() and timeout[50]  # the 51st fault tick switches
    np.testing.assert_array_equal(log.tau[:50], 0.0)  # hold_last of no torque yet
    np.testing.assert_array_equal(log.tau[timeout], np.tile([1.0, -0.5], (timeout.sum(), 1)))
    assert log.flag_ticks["fault_timeout"] == timeout.sum() > 0


@pytest.mark.parametrize("make,field", [
    (lambda: _core.ArmParams(l2=1e300), "ArmParams.l2"),
    (lambda: _core.HybridController(_core.HybridConfig(Qc=1e-300 * np.eye(2))), "HybridConfig.Qc"),
    (lambda: _core.DnnIdentifier(_core.IdentifierConfig(A=-1e300 * np.eye(2))),
     "IdentifierConfig.A"),
    (lambda: _core.SafetyConfig(max_hold_ticks=-1), "SafetyConfig.max_hold_ticks"),
    (lambda: _core.SafetyConfig(recovery_ticks=0), "SafetyConfig.recovery_ticks"),
    (lambda: _core.SafetyConfig(torque_limit=[1.0, 1.0], safe_torque=[2.0, 0.0]),
     "SafetyConfig.safe_torque"),
])
def test_configs_that_cannot_work_are_refused_naming_the_field(make, field):
    with pytest.raises(ValueError, match=field):
        make()


def test_arm_step_with_a_bad_dt_keeps_the_state():
    arm = _core.TwoLinkArm()
    for dt in (0.0, -1.0, float("nan"), float("inf")):
        state = _core.ArmState(q=[0.3, 0.1], qd=[1.0, -1.0])
        assert arm.step(state, [1.0, 1.0], dt) == _core.Status.plant_fault
        np.testing.assert_array_equal(state.q, [0.3, 0.1])
        np.testing.assert_array_equal(state.qd, [1.0, -1.0])


def test_a_log_too_large_is_refused_before_allocating_with_what_would_fit():
    per_sample = _core.SimConfig(duration=1e-4).log_bytes
    assert per_sample == 8 * (2 + 9 * 2 + 4) + 1  # the doubles and the status byte of a sample
    with pytest.raises(ValueError) as err:
        _core.SimConfig(duration=100.0, log_every=1, max_log_bytes=10_000_000)
    text = str(err.value)
    assert "SimConfig.log_every" in text and str(1_000_000 * per_sample) in text
    fits = int(text.split("log_every >= ")[1].split()[0])
    assert _core.SimConfig(duration=100.0, log_every=fits, max_log_bytes=10_000_000).log_bytes \
        <= 10_000_000
    with pytest.raises(ValueError):
        _core.SimConfig(duration=100.0, log_every=fits - 1, max_log_bytes=10_000_000).validate()
    # the default cap, 4 GiB, refuses the 38.6 GB run a sample count let through
    with pytest.raises(ValueError, match="log_every"):
        _core.SimConfig(duration=2e4, log_every=1).validate()


@pytest.mark.skipif(threading.current_thread() is not threading.main_thread(),
                    reason="signals reach the main thread only")
def test_ctrl_c_stops_a_long_run_promptly():
    # a run of about a minute of compute; SIGINT after 0.2 s must end it long before that
    controller = _core.HybridController()
    with pytest.raises(KeyboardInterrupt), ctrl_c_after(0.2) as clock:
        run(controller, duration=3e4, log_every=100_000)
    elapsed = clock["elapsed"]
    assert elapsed < 10.0, elapsed
    controller.reset()  # no longer in use: usable again
    assert run(controller, duration=0.01).ticks == 100


def test_an_object_inside_a_running_simulation_cannot_be_used_elsewhere():
    controller = _core.HybridController()
    observer = _core.DnnIdentifier()
    started = threading.Event()
    errors = []

    def long_run():
        started.set()
        try:
            config = _core.SimConfig(duration=20.0, log_every=1000)
            _core.simulate(config, _core.TwoLinkArm(), controller,
                           _core.SinusoidReference.paper(), observer)
        except Exception as e:  # pragma: no cover - reported below
            errors.append(e)

    worker = threading.Thread(target=long_run)
    worker.start()
    started.wait()
    deadline = time.monotonic() + 5.0
    while not _core_in_use(controller) and time.monotonic() < deadline:
        time.sleep(0.001)
    calls = {
        "simulate": lambda: run(controller, duration=0.01),
        "reset": controller.reset,
        "step": lambda: controller.step([0, 0], [0, 0], _core.ReferenceSample(), 1e-4),
        "identifier.step": lambda: controller.identifier.step([0, 0], [0, 0], [0, 0], 1e-4),
        "observer.reset": observer.reset,
    }
    for name, call in calls.items():
        with pytest.raises(RuntimeError) as err:
            call()
        assert "inside a running simulate" in str(err.value), name
    worker.join()
    assert not errors
    controller.reset()  # free again


def _core_in_use(controller) -> bool:
    try:
        controller.reset()
        return False
    except RuntimeError:
        return True


def test_cancel_runs_stops_simulations_on_other_threads():
    errors, started = [], threading.Event()

    def long_run():
        started.set()
        try:
            run(_core.HybridController(), duration=3e4, log_every=100_000)
        except RuntimeError as e:
            errors.append(str(e))

    workers = [threading.Thread(target=long_run) for _ in range(2)]
    start = time.monotonic()
    for w in workers:
        w.start()
    started.wait()
    time.sleep(0.2)
    _core.cancel_runs()
    for w in workers:
        w.join()
    assert time.monotonic() - start < 10.0  # the runs would take a minute each
    assert len(errors) == 2 and all("cancel" in e for e in errors)
    assert run(_core.HybridController(), duration=0.01).ticks == 100  # later runs unaffected
