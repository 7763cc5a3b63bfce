"""Scenario, simulate() and SimResult: the Python layer over the C++ loop."""

import copy
import dataclasses
import pickle
import threading

import numpy as np
import pytest

import neurocore as nc


def short(kind="hybrid", **kw):
    kw.setdefault("settle_time", 0.1)
    return nc.Scenario.paper(kind, duration=kw.pop("duration", 0.5), **kw)


def with_sim(scenario, **changes):
    """The scenario with some SimConfig fields changed (it stays as it was)."""
    sim = copy.copy(scenario.sim)
    for name, value in changes.items():
        setattr(sim, name, value)
    return dataclasses.replace(scenario, sim=sim)


def test_paper_kinds_configure_the_controller():
    pd = nc.Scenario.paper("pd")
    assert isinstance(pd.controller, nc.PDConfig) and pd.observer is not None
    hybrid = nc.Scenario.paper("hybrid")
    assert isinstance(hybrid.controller, nc.HybridConfig) and hybrid.observer is None
    assert hybrid.controller.neural_term
    assert hybrid.controller.switching == nc.SwitchingLaw.boundary_layer
    assert not nc.Scenario.paper("sliding").controller.neural_term
    assert nc.Scenario.paper("sign").controller.switching == nc.SwitchingLaw.sign
    # the paper's setup, docs/theory.md section 5
    assert hybrid.sim.duration == 20.0 and hybrid.sim.dt == 1e-4
    assert hybrid.sim.q0.tolist() == [0.0, 0.0] and hybrid.sim.qd0.tolist() == [3.14, 0.6]


def test_the_run_is_configured_once_with_the_defaults_of_the_cpp_simconfig():
    assert nc.Scenario().sim == nc.SimConfig()  # log_every 1, as in C++
    assert "duration" not in {f.name for f in dataclasses.fields(nc.Scenario)}
    paper = nc.Scenario.paper("pd")
    assert paper.sim.log_every == 10  # the paper runs' own documented default
    paper.sim.log_every = nc.SimConfig().log_every
    assert paper.sim == nc.SimConfig()  # every other field as SimConfig has it
    # every SimConfig field is a keyword of paper(), read from the binding
    assert nc.scenario.SIM_FIELDS == tuple(nc.SimConfig().__getstate__())[1:]  # n_joints first
    s = nc.Scenario.paper("hybrid", integrator=nc.Integrator.semi_implicit_euler, dt=2e-4,
                          disturbance=nc.Disturbance(constant=[1.0, 0.0]))
    assert s.sim.integrator == nc.Integrator.semi_implicit_euler and s.sim.dt == 2e-4
    assert s.sim.disturbance == nc.Disturbance(constant=[1.0, 0.0])


def test_paper_overrides():
    s = nc.Scenario.paper("hybrid", duration=2.0, log_every=5, q0=(0.1, 0.2), qd0=(0, 0), k=7.0,
                          delta=0.05, learning=False, structure="series_parallel", seed=3)
    sim = s.sim
    assert (sim.duration, sim.log_every, sim.q0.tolist(), sim.qd0.tolist(), sim.seed) == \
        (2.0, 5, [0.1, 0.2], [0.0, 0.0], 3)
    c = s.controller
    assert (c.k, c.delta, c.learning) == (7.0, 0.05, False)
    assert c.identifier.structure == nc.IdentifierStructure.series_parallel
    pd = nc.Scenario.paper("pd", learning=False, structure="series_parallel")
    assert np.all(pd.observer.K_bar == 0)
    assert pd.observer.structure == nc.IdentifierStructure.series_parallel


def test_paper_takes_the_structure_enum_it_exposes_as_well_as_its_name():
    for member in nc.IdentifierStructure.__members__.values():
        by_enum = nc.Scenario.paper("hybrid", structure=member)
        assert by_enum.controller.identifier.structure == member
        assert by_enum == nc.Scenario.paper("hybrid", structure=member.name)
        assert nc.Scenario.paper("pd", structure=member).observer.structure == member
    with pytest.raises(ValueError, match="IdentifierStructure, got 1"):
        nc.Scenario.paper(structure=1)  # neither a name nor a member
    with pytest.raises(ValueError, match=r"got \[\]"):
        nc.Scenario.paper(structure=[])


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(controller="lqr"), "controller must be one of"),
        (dict(structure="serial"), "structure"),
        (dict(duration=0.0), "duration"),
        (dict(dt=0.0), "dt"),
        (dict(dt=1.0), "dt"),
        (dict(log_every=0), "log_every"),
        (dict(q0=(0.0, float("nan"))), "q0"),
        (dict(q0=(0.0, 1.0, 2.0)), "q0"),
        (dict(k=-1.0), "k"),
        (dict(delta=0.0), "delta"),
        (dict(controller="pd", k=3.0), "k and delta"),
    ],
)
def test_bad_scenarios_raise_value_error_naming_the_field(kwargs, match):
    with pytest.raises(ValueError, match=match):
        nc.Scenario.paper(**kwargs)


def test_bad_types_raise_type_error():
    with pytest.raises(TypeError, match="unexpected"):
        nc.Scenario.paper(durations=1.0)
    with pytest.raises(TypeError, match="controller"):
        nc.Scenario(controller="hybrid")
    with pytest.raises(TypeError, match="Scenario.sim must be a SimConfig"):
        nc.Scenario(sim=nc.ArmParams())
    with pytest.raises(TypeError, match="Scenario.observer must be an IdentifierConfig or None, "
                                        "got HybridConfig"):
        nc.Scenario(observer=nc.HybridConfig())
    with pytest.raises(TypeError, match="sets sim from its keywords"):
        nc.Scenario.paper(sim=nc.SimConfig())
    with pytest.raises(TypeError, match="Scenario"):
        nc.simulate(nc.HybridConfig())


def test_replace_and_shapes():
    s = dataclasses.replace(short(), sim=nc.SimConfig(duration=0.25, log_every=7))
    r = nc.simulate(s)
    steps = round(0.25 / 1e-4)
    n = -(-steps // 7)
    assert r.t.shape == (n,) and r.s.shape == (n,) and r.status.shape == (n,)
    for name in ("q", "qd", "q_ref", "qd_ref", "tau", "u1", "u2", "xhat", "qbar"):
        assert getattr(r, name).shape == (n, 2), name
    assert r.W.shape == (n, 2, 2)
    np.testing.assert_allclose(np.diff(r.t), 7e-4, rtol=1e-9)
    assert r.ticks == steps and not r.diverged
    # the scenario's initial state and reference come out in the first row
    np.testing.assert_array_equal(r.q[0], s.sim.q0)
    np.testing.assert_array_equal(r.qd[0], s.sim.qd0)
    np.testing.assert_allclose(r.q_ref[0], [0.0, 1.0], atol=1e-15)  # (sin 0, cos 0)
    np.testing.assert_array_equal(r.W[0], np.ones((2, 2)))  # W(0)


def test_pd_without_observer_has_no_identifier_columns():
    s = dataclasses.replace(short("pd"), observer=None)
    r = nc.simulate(s)
    assert np.all(np.isnan(r.xhat)) and np.all(np.isnan(r.W))
    m = r.metrics()
    assert m["rms_identification_error"] is None and m["max_weight_norm"] is None
    assert m["rms_tracking_error"] > 0


def test_metrics_match_an_independent_computation():
    r = nc.simulate(short(log_every=1, duration=0.4, settle_time=0.1))
    m = r.metrics()
    after = r.t >= 0.1
    e = r.q[after] - r.q_ref[after]
    assert m["rms_tracking_error"] == pytest.approx(np.sqrt(np.mean(e[:, 0] ** 2 + e[:, 1] ** 2)))
    assert m["max_tracking_error"] == pytest.approx(np.hypot(e[:, 0], e[:, 1]).max())
    np.testing.assert_allclose(m["rms_tracking_error_per_joint"], np.sqrt((e**2).mean(axis=0)))
    np.testing.assert_allclose(m["max_tracking_error_per_joint"], np.abs(e).max(axis=0))
    # the norm is √2 times the pooled per-joint RMS
    assert m["rms_tracking_error"] == pytest.approx(np.sqrt(2) * np.sqrt(np.mean(e**2)))
    d = r.xhat[after] - r.qbar[after]
    assert m["rms_identification_error"] == pytest.approx(np.sqrt(np.mean(np.sum(d**2, axis=1))))
    assert m["max_identification_error"] == pytest.approx(np.hypot(d[:, 0], d[:, 1]).max())
    np.testing.assert_allclose(m["rms_identification_error_per_joint"],
                               np.sqrt((d**2).mean(axis=0)))
    assert m["max_weight_element"] == pytest.approx(np.abs(r.W).max())
    assert m["peak_torque"] == pytest.approx(np.abs(r.tau).max())
    assert m["max_weight_norm"] == pytest.approx(np.sqrt((r.W**2).sum(axis=(1, 2))).max())
    # with every tick logged, the C++ per-tick variation equals the logged one
    assert m["torque_variation"] == pytest.approx(np.abs(np.diff(r.tau, axis=0)).sum(), rel=1e-12)
    assert m["fault_ticks"] == {f: 0 for f in nc.results.STATUS_FLAGS}


def test_scenario_and_result_pickle_round_trip():
    s = short(duration=0.2, k=8.0)
    s2 = pickle.loads(pickle.dumps(s))
    assert s2.controller.k == 8.0 and s2.name == s.name
    a, b = nc.simulate(s), nc.simulate(s2)
    np.testing.assert_array_equal(a.q, b.q)
    np.testing.assert_array_equal(a.W, b.W)
    r = pickle.loads(pickle.dumps(a))
    np.testing.assert_array_equal(r.tau, a.tau)


def test_arrays_are_read_only_views_that_outlive_the_log():
    r = nc.simulate(short(duration=0.1))
    assert not r.q.flags.writeable
    with pytest.raises(ValueError):
        r.q[0, 0] = 1.0
    q = r.q
    del r
    assert np.isfinite(q).all()  # the SimLog is kept alive as the arrays' base


def test_simulations_run_concurrently_with_identical_results():
    s = short(duration=0.5)
    expected = nc.simulate(s).q
    got = [None] * 4

    def run(i):
        got[i] = nc.simulate(s).q

    threads = [threading.Thread(target=run, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for g in got:
        np.testing.assert_array_equal(g, expected)


def test_noise_is_reproducible_from_the_seed():
    s = short(duration=0.3, noise_std_q=(1e-3, 1e-3), noise_std_qd=(1e-2, 1e-2))
    a, b = nc.simulate(s), nc.simulate(s)
    np.testing.assert_array_equal(a.q, b.q)
    c = nc.simulate(with_sim(s, seed=1))
    assert not np.array_equal(a.q, c.q)
    # the controller sees noisy q̄; the logged true state is noise-free
    clean = nc.simulate(with_sim(s, noise_std_q=(0, 0), noise_std_qd=(0, 0)))
    np.testing.assert_array_equal(clean.q[0], a.q[0])
    assert not np.array_equal(clean.qbar[0], a.qbar[0])


def test_step_into_writes_into_views_the_caller_keeps():
    ctrl = nc.HybridController()
    other = nc.HybridController()
    out = nc.ControlOutput()
    tau = out.tau  # a view: updated in place by every step_into
    ref = nc.SinusoidReference.paper().sample(0.3)
    q, qd = np.array([0.1, 0.2]), np.array([0.3, -0.4])
    for _ in range(3):
        status = ctrl.step_into(q, qd, ref, 1e-4, out)
        expected = other.step(q, qd, ref, 1e-4)
        assert status == expected.status == nc.Status.ok
        np.testing.assert_array_equal(tau, expected.tau)
        np.testing.assert_array_equal(out.u2, expected.u2)
    assert np.shares_memory(tau, out.tau)


def test_step_into_checks_its_arrays():
    ctrl, out = nc.HybridController(), nc.ControlOutput()
    ref = nc.ReferenceSample()
    with pytest.raises(TypeError, match="q must have shape"):
        ctrl.step_into(np.zeros(3), np.zeros(2), ref, 1e-4, out)
    with pytest.raises(TypeError, match="qd must have shape"):
        ctrl.step_into(np.zeros(2), np.zeros((2, 1)), ref, 1e-4, out)
    # lists and integer arrays are converted, like everywhere else in the API
    assert ctrl.step_into([0, 0], np.array([0, 0]), ref, 1e-4, out) == nc.Status.ok


def test_step_buffer_matches_step():
    a, b = nc.HybridController(), nc.HybridController()
    ref = nc.SinusoidReference.paper().sample(0.7)
    q, qd = np.array([0.1, 0.2]), np.array([0.3, -0.4])
    inputs = np.concatenate([q, qd, ref.q, ref.qd, ref.qdd, [1e-4]])
    tau = np.empty(2)
    for _ in range(3):
        status = a.step_buffer(inputs, tau)
        expected = b.step(q, qd, ref, 1e-4)
        assert status == int(expected.status)
        np.testing.assert_array_equal(tau, expected.tau)
    with pytest.raises(TypeError, match="inputs"):
        a.step_buffer(inputs[:10], tau)
    with pytest.raises(TypeError, match="tau"):
        a.step_buffer(inputs, np.empty(3))
    with pytest.raises(TypeError, match="tau"):  # a converted copy would swallow the torque
        a.step_buffer(inputs, np.empty(2, dtype=np.float32))
    inputs[0] = np.nan  # a fault still yields a finite torque (the last valid one)
    assert a.step_buffer(inputs, tau) & int(nc.Status.measurement_fault)
    np.testing.assert_array_equal(tau, expected.tau)


def test_logged_qbar_uses_the_lambda_of_the_logged_identifier():
    # a hybrid controller logs its own identifier; an observer with another Λ must not change
    # the logged q̄, or Δ = x̂ - q̄ would mix two definitions of q̄
    s = short(duration=0.05, log_every=1)
    observer = nc.IdentifierConfig(Lambda=[3.0, 3.0])
    r = nc.simulate(dataclasses.replace(s, observer=observer))
    lam = np.asarray(s.controller.identifier.Lambda)
    np.testing.assert_allclose(r.qbar, r.qd + lam * r.q, rtol=0, atol=1e-12)


def test_metrics_refuse_a_settle_time_that_leaves_no_sample():
    r = nc.simulate(short(duration=0.4, settle_time=0.1))
    with pytest.raises(ValueError, match="settle_time = 0.5 s leaves no sample"):
        r.metrics(settle_time=0.5)
    assert r.metrics(settle_time=0.0)["rms_tracking_error"] > 0


def test_paper_controller_names_are_one_literal_type():
    from typing import get_args

    from neurocore import scenario as scenario_module
    from neurocore import studies

    assert get_args(scenario_module.ControllerName) == scenario_module.PAPER_CONTROLLERS
    assert set(get_args(scenario_module.StructureName)) == set(
        nc.IdentifierStructure.__members__)
    assert set(get_args(studies.StudyName)) == set(studies.STUDIES)
    for name in scenario_module.PAPER_CONTROLLERS:  # every name the type allows runs
        assert nc.Scenario.paper(name).name == name


def test_mypy_catches_a_misspelt_controller_name(tmp_path):
    pytest.importorskip("mypy")
    import subprocess
    import sys

    script = tmp_path / "user.py"
    script.write_text(
        "import neurocore as nc\n"
        "from neurocore import studies\n"
        "nc.Scenario.paper('hybird')\n"                      # line 3: an error
        "nc.Scenario.paper('hybrid', structure='paralel')\n"  # line 4: an error
        "studies.run_study('nosie', 'out')\n"                 # line 5: an error
        "nc.Scenario.paper('sliding', structure='series_parallel')\n"
        "nc.Scenario.paper('pd', structure=nc.IdentifierStructure.parallel)\n"
        "studies.animate_study('out', controllers=['pd', 'sign'])\n")
    done = subprocess.run([sys.executable, "-m", "mypy", "--no-incremental", "--cache-dir",
                           str(tmp_path / "cache"), str(script)], capture_output=True, text=True)
    errors = [line for line in done.stdout.splitlines() if ": error:" in line]
    assert [line.split(":")[1] for line in errors] == ["3", "4", "5"], done.stdout
    assert "'hybird'" in errors[0] and '"paper"' in errors[0]


def test_paper_takes_a_controller_config_as_a_field():
    """Scenario.paper(kind, controller=cfg) raised 'got multiple values for argument
    controller' (issue 21): the kind is positional, controller= the config that replaces it."""
    cfg = nc.HybridConfig(k=7.0, delta=0.02)
    s = nc.Scenario.paper("hybrid", controller=cfg, duration=1.0)
    assert s.controller == cfg and s.name == "hybrid" and s.sim.duration == 1.0
    cfg.k = 1.0  # the scenario holds its own copy
    assert s.controller.k == 7.0
    assert nc.Scenario.paper(controller="pd") == nc.Scenario.paper("pd")  # the kind by keyword
    with pytest.raises(ValueError, match="controller must be one of"):
        nc.Scenario.paper(controller="lqr")


def test_registry_names_every_bound_controller():
    """Each bound controller class and its config are one CONTROLLER_TYPES entry, and each
    kind of Scenario.paper names one: found from the modules, not from a list kept here."""
    from neurocore import _core, registry

    # PythonController runs a law of the user's, not a config: no registry entry (a Scenario
    # cannot name one yet, issue 31)
    bound = {name for name, cls in vars(_core).items() if isinstance(cls, type)
             and issubclass(cls, _core.Controller)
             and cls not in (_core.Controller, _core.PythonController)}
    assert bound == {t.controller for t in registry.CONTROLLER_TYPES.values()}
    # the model-based ones (built on a nominal model) are the view MODEL_BASED
    assert registry.MODEL_BASED == {k: t for k, t in registry.CONTROLLER_TYPES.items()
                                    if t.model_based}
    assert set(registry.MODEL_BASED) == {"pd_gravity", "pid_gravity", "computed_torque",
                                         "slotine_li"}
    for t in registry.CONTROLLER_TYPES.values():
        assert t.config == t.controller.replace("Controller", "Config")
        for n in (2, 3):
            assert registry.type_of(getattr(_core, t.config)(n)) is t
    assert set(registry.KINDS) == set(scenario_module_kinds())
    for kind in registry.KINDS.values():
        assert kind.type in registry.CONTROLLER_TYPES
        built = nc.Scenario.paper(kind.name).build()[2]
        assert type(built).__name__ == registry.CONTROLLER_TYPES[kind.type].controller
    with pytest.raises(TypeError, match="a controller config must be one of PDConfig"):
        registry.type_of(nc.SimConfig())


def scenario_module_kinds():
    from neurocore import scenario as scenario_module

    return scenario_module.PAPER_CONTROLLERS


def test_paper_takes_arm_as_an_explicit_keyword():
    # arm= was hidden in **overrides: help() and type checkers now see it, and it behaves as
    # before (the paper's arm when left out, an explicit None refused by the Scenario)
    import inspect

    param = inspect.signature(nc.Scenario.paper).parameters["arm"]
    assert param.kind is inspect.Parameter.KEYWORD_ONLY and repr(param.default) == "ArmParams()"
    assert "arm" in nc.Scenario.paper.__doc__ and "MujocoArm" in nc.Scenario.paper.__doc__
    assert nc.Scenario.paper("pd").arm == nc.ArmParams()
    heavy = nc.ArmParams(m2=3.0)
    scenario = nc.Scenario.paper("pd", arm=heavy)
    assert scenario.arm == heavy and scenario.arm is not heavy and scenario.arm.m2 == 3.0
    assert scenario == nc.Scenario.paper("pd", **{"arm": heavy})
    with pytest.raises(TypeError, match="Scenario.arm must be an ArmParams or a RobotArm, got "
                                        "NoneType"):
        nc.Scenario.paper("pd", arm=None)
