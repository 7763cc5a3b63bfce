"""sweep() keeps what finished: a failing scenario is named and the completed results survive
(on_error="raise"), or every item comes back with the failures marked (on_error="keep");
Ctrl-C cancels what has not started."""

import threading

import numpy as np
import pytest

import neurocore as nc
from interrupt import ctrl_c_after


def scenarios(n=6, bad=(2,)):
    out = []
    for i in range(n):
        s = nc.Scenario.paper("pd", duration=0.2, settle_time=0.0, name=f"run{i}")
        if i in bad:
            s.sim.duration = -1.0  # the C++ run refuses it on the worker
        out.append(s)
    return out


def test_raise_names_the_scenario_and_keeps_the_completed_results():
    with pytest.raises(nc.SweepError) as err:
        nc.sweep(scenarios(), executor=None, batch_size=1)
    e = err.value
    assert e.index == 2 and e.scenario.name == "run2"
    assert "scenario 2 ('run2')" in str(e) and "duration" in str(e)
    done = e.completed
    assert all(not it.failed for it in done) and 2 not in [it.index for it in done]
    for it in done:  # the completed ones are real results
        assert it.metrics["rms_tracking_error"] > 0


def test_keep_returns_every_item_with_failures_marked():
    result = nc.sweep(scenarios(bad=(1, 4)), on_error="keep")
    assert len(result) == 6 and [it.index for it in result] == list(range(6))
    assert [it.index for it in result.failures] == [1, 4]
    for it in result.failures:
        assert "SimConfig.duration" in it.error and it.metrics == {}
    rms = result.metric("rms_tracking_error")
    assert np.isnan(rms[[1, 4]]).all() and np.isfinite(rms[[0, 2, 3, 5]]).all()
    pytest.importorskip("pandas")
    frame = result.to_dataframe()
    assert frame["error"].notna().tolist() == [False, True, False, False, True, False]


def test_a_failing_measure_is_a_failed_item_too():
    def measure(r):
        if r.scenario.name == "run3":
            raise ZeroDivisionError("no")
        return {"extra": 1.0}

    result = nc.sweep(scenarios(bad=()), measure=measure, on_error="keep")
    assert [it.index for it in result.failures] == [3]
    assert "ZeroDivisionError" in result[3].error and result[0].metrics["extra"] == 1.0


def test_on_error_is_checked():
    with pytest.raises(ValueError, match="on_error"):
        nc.sweep(scenarios(bad=()), on_error="ignore")


@pytest.mark.skipif(threading.current_thread() is not threading.main_thread(),
                    reason="signals reach the main thread only")
def test_ctrl_c_cancels_a_sweep_promptly():
    # 40 runs of ~5 s of compute each on a thread pool: minutes of work; SIGINT after 0.5 s
    long = [nc.Scenario.paper("pd", duration=2000.0, log_every=100_000, settle_time=0.0)
            for _ in range(40)]
    with pytest.raises(KeyboardInterrupt), ctrl_c_after(0.5) as clock:
        nc.sweep(long)
    elapsed = clock["elapsed"]
    assert elapsed < 20.0, elapsed
