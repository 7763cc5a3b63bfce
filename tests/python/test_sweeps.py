"""neurocore.sweep (in the module neurocore.sweeps): the same metrics as serial runs on every
executor, in input order."""

import multiprocessing
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor

import numpy as np
import pytest

import neurocore as nc
from neurocore.sweeps import flatten, scenario_parameters


def _scenarios(n, duration=0.5):
    """Short runs that differ: controller, plant, noise seed, and durations that make later
    scenarios finish first on a pool (so input order is not completion order)."""
    rng = np.random.default_rng(0)
    out = []
    for i in range(n):
        kind = ("pd", "hybrid", "sliding")[i % 3]
        out.append(nc.Scenario.paper(
            kind, duration=duration * (1 + (n - i) / n), log_every=50, settle_time=0.2,
            arm=nc.perturbed_arm(rng, payload=(0.0, 1.0)), noise_std_q=(1e-3, 1e-3), seed=i))
    return out


@pytest.fixture(scope="module")
def scenarios():
    return _scenarios(12)


@pytest.fixture(scope="module")
def serial(scenarios):
    return [nc.simulate(s).metrics() for s in scenarios]


def _check(sweep_result, scenarios, serial):
    assert len(sweep_result) == len(scenarios)
    for i, (item, scenario, metrics) in enumerate(zip(sweep_result, scenarios, serial)):
        assert item.index == i and item.scenario is scenario and item.seed == scenario.sim.seed
        assert item.metrics == metrics  # exactly: same C++ loop, same seed


def test_thread_pool_default_matches_serial_in_order(scenarios, serial):
    result = nc.sweep(scenarios, progress=False)
    _check(result, scenarios, serial)
    assert result.executor == "ThreadPoolExecutor"
    assert all(item.result is None for item in result)  # keep="metrics"


def test_given_thread_pool_is_left_running(scenarios, serial):
    with ThreadPoolExecutor(max_workers=3) as pool:
        _check(nc.sweep(scenarios, pool, progress=False), scenarios, serial)
        assert pool.submit(lambda: 42).result() == 42


def test_process_pool_matches_serial(scenarios, serial):
    # spawn, not fork: scenarios and results must really cross a process boundary by pickle
    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=2, mp_context=context) as pool:
        _check(nc.sweep(scenarios, pool, progress=False, batch_size=3), scenarios, serial)


def test_dask_local_cluster_matches_serial(scenarios, serial):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            result = nc.sweep(scenarios, client.get_executor(), keep="results", progress=False)
    _check(result, scenarios, serial)
    assert all(isinstance(item.result, nc.SimResult) for item in result)


def test_keep_results_returns_the_simulations(scenarios):
    result = nc.sweep(scenarios[:4], keep="results", progress=False)
    for item in result:
        direct = nc.simulate(item.scenario)
        assert isinstance(item.result, nc.SimResult)
        np.testing.assert_array_equal(item.result.q, direct.q)
        np.testing.assert_array_equal(item.result.tau, direct.tau)
    assert result.results == [item.result for item in result]


def test_parallel_sweep_equals_serial():
    # a thread-pool sweep gives every scenario's metrics exactly as a serial loop does (its
    # speed-up is a benchmark's business, not a test's: a timing assertion fails on a busy
    # machine)
    scenarios = _scenarios(200, duration=0.5)
    serial = [nc.simulate(s).metrics() for s in scenarios]
    result = nc.sweep(scenarios, progress=False)
    assert [item.metrics for item in result] == serial


def test_bad_arguments_are_named():
    scenario = nc.Scenario.paper("pd", duration=0.1)
    with pytest.raises(ValueError, match="keep"):
        nc.sweep([scenario], keep="everything")
    with pytest.raises(TypeError, match="executor"):
        nc.sweep([scenario], executor=4)
    with pytest.raises(TypeError, match=r"scenarios\[1\]"):
        nc.sweep([scenario, "pd"])
    with pytest.raises(ValueError, match="batch_size"):
        nc.sweep([scenario], batch_size=0)
    with pytest.raises(TypeError, match="progress"):
        nc.sweep([scenario], progress="yes")


def test_a_failing_scenario_raises_from_the_sweep():
    good = nc.Scenario.paper("pd", duration=0.1, settle_time=0.0)
    bad = nc.Scenario.paper("pd", duration=0.1, settle_time=0.0)
    bad.sim.dt = -1.0  # mutated after validation: only the worker finds out
    with pytest.raises(nc.SweepError, match=r"scenario 1 \('pd'\) failed: .*SimConfig\.dt"):
        nc.sweep([good, bad], progress=False)


def test_empty_sweep():
    result = nc.sweep([])
    assert len(result) == 0 and list(result) == []


def test_progress_bar_shows_when_asked_and_not_otherwise(capsys):
    scenarios = [nc.Scenario.paper("pd", duration=0.05, seed=i, settle_time=0.0) for i in range(25)]
    nc.sweep(scenarios, progress=False)
    assert capsys.readouterr().err == ""
    nc.sweep(scenarios)  # 25 > 20, but stderr is captured, not a terminal: no bar
    assert capsys.readouterr().err == ""
    nc.sweep(scenarios, progress=True)
    err = capsys.readouterr().err
    assert "neurocore sweep: 100%" in err and "25/25" in err  # tqdm's bar, a regular dependency


def test_to_dataframe_has_flat_metrics_and_parameters(scenarios, serial):
    pd = pytest.importorskip("pandas")
    df = nc.sweep(scenarios, progress=False).to_dataframe()
    assert isinstance(df, pd.DataFrame) and len(df) == len(scenarios)
    np.testing.assert_array_equal(df["rms_tracking_error"], [m["rms_tracking_error"]
                                                             for m in serial])
    np.testing.assert_array_equal(df["arm.m_load"], [s.arm.m_load for s in scenarios])
    assert list(df["seed"]) == [s.sim.seed for s in scenarios]
    assert list(df["name"]) == [s.name for s in scenarios]
    for column in ("rms_tracking_error_per_joint_2", "fault_ticks.plant_fault",
                   "sim.noise_std_q_1", "sim.integrator", "controller.type", "controller.kp",
                   "controller.k", "sim.disturbance.random_std_2"):
        assert column in df.columns
    assert set(df["controller.type"]) == {"PDConfig", "HybridConfig"}


def test_flatten_and_scenario_parameters():
    flat = flatten({"a": [1.0, 2.0], "b": {"c": np.eye(2)}, "d": nc.Integrator.rk4, "lambda_": 3})
    assert flat == {"a_1": 1.0, "a_2": 2.0, "b.c_11": 1.0, "b.c_12": 0.0, "b.c_21": 0.0,
                    "b.c_22": 1.0, "d": "rk4", "lambda": 3}
    params = scenario_parameters(nc.Scenario.paper("hybrid", k=7.0, structure="series_parallel"))
    assert params["controller.k"] == 7.0
    assert params["controller.identifier.structure"] == "series_parallel"
    assert params["controller.identifier.Lambda_1"] == 1.0
    assert all(np.isscalar(v) or v is None for v in params.values())


def test_sweep_items_and_results_pickle(scenarios):
    import pickle

    result = nc.sweep(scenarios[:2], keep="results", progress=False)
    again = pickle.loads(pickle.dumps(result))
    assert [i.metrics for i in again] == [i.metrics for i in result]
    np.testing.assert_array_equal(again[1].result.q, result[1].result.q)


def test_the_module_and_the_function_have_their_own_names():
    import importlib

    module = importlib.import_module("neurocore.sweeps")
    assert callable(nc.sweep) and nc.sweep is module.sweep
    import neurocore.sweeps as imported  # the module, not the function of the same name

    assert imported is module and imported.SweepResult is nc.SweepResult


def test_the_progress_bar_carries_the_label_given(capsys):
    scenarios = [nc.Scenario.paper("pd", duration=0.05, seed=i, settle_time=0.0) for i in range(3)]
    nc.sweep(scenarios, progress=True, label="gains: k x δ grid")
    err = capsys.readouterr().err
    assert "gains: k x δ grid: 100%" in err and "neurocore sweep" not in err
    with pytest.raises(TypeError, match="label must be a str"):
        nc.sweep(scenarios, label=3)
