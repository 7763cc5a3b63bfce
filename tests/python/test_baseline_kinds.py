"""The model-based baselines as Scenario kinds (issue 19): Scenario.paper("pd_gravity", ...) runs
what the low-level _core.simulate gives with the controller built from the nominal model by
hand, model_errors is a field that changes the run, sweeps set it, TOML, pickle, result files
and the command line carry it, and what a baseline cannot run on is refused when the Scenario
is built."""

import copy
import dataclasses
import json
import pickle

import numpy as np
import pytest

import neurocore as nc
from neurocore import _core, cli, registry, results, robot_design
from neurocore.scenario import nominal_model_of

from robot_support import needs_data

BASELINES = ("pd_gravity", "pid_gravity", "computed_torque", "slotine_li")
ERRORS = nc.ModelErrors(mass_scale=1.2, payload_known=False)
ARRAYS = ("t", "q", "qd", "tau", "u1", "u2", "status")


def assert_same_run(result, log):
    for name in ARRAYS:
        np.testing.assert_array_equal(getattr(result, name), getattr(log, name), name)
    assert result.ticks == log.ticks and result.flag_ticks == dict(log.flag_ticks)


def test_the_baselines_are_controller_types_and_kinds():
    for key in BASELINES:
        assert registry.CONTROLLER_TYPES[key].model_based
        assert registry.KINDS[key].type == key
    assert set(registry.MODEL_BASED) == set(BASELINES)
    assert not any(registry.CONTROLLER_TYPES[k].model_based for k in ("pd", "hybrid"))


@pytest.mark.parametrize("kind", BASELINES)
def test_a_two_link_baseline_scenario_is_the_hand_built_run(kind):
    arm = nc.ArmParams(m_load=0.5)
    s = nc.Scenario.paper(kind, arm=arm, model_errors=ERRORS, duration=0.4, log_every=1)
    # by hand, from the docs' recipe: the model, the controller on it, the low-level run
    model = nc.TwoLinkNominalModel.with_errors(nc.ArmParams(m_load=0.5),
                                               nc.ModelErrors(mass_scale=1.2, payload_known=False))
    config = {"pd_gravity": nc.PDGravityConfig(),
              "pid_gravity": nc.PIDGravityConfig(),
              "computed_torque": nc.ComputedTorqueConfig(),
              "slotine_li": nc.SlotineLiConfig(Gamma=np.eye(9))}[kind]
    assert s.controller == config  # paper()'s defaults: the config's, Gamma = I of p = 9
    controller = getattr(nc, registry.CONTROLLER_TYPES[kind].controller)(config, model)
    log = _core.simulate(nc.SimConfig(duration=0.4), nc.TwoLinkArm(arm), controller,
                         nc.SinusoidReference.paper())
    result = nc.simulate(s)
    assert_same_run(result, log)
    assert s.observer is None and np.isnan(result.W).all()  # no identifier observes
    assert result.metrics()["rms_tracking_error"] > 0


@needs_data
@pytest.mark.parametrize("kind", BASELINES)
def test_a_ur5_baseline_scenario_is_the_hand_built_run(kind):
    from neurocore import _robot

    robot = nc.robots.load("ur5")
    s = nc.Scenario.paper(kind, arm=robot, model_errors=ERRORS, duration=0.05, log_every=1,
                          q0=[0.1] * 6)
    model = _robot.RobotNominalModel.of(robot, nc.ModelErrors(mass_scale=1.2,
                                                              payload_known=False))
    assert model.parameter_count == 72  # 12 n
    safety = nc.SafetyConfig(6)
    safety.torque_limit = robot.effort_limits  # the UR5's URDF gives all six
    config = {"pd_gravity": nc.PDGravityConfig(6, safety=safety),
              "pid_gravity": nc.PIDGravityConfig(6, safety=safety),
              "computed_torque": nc.ComputedTorqueConfig(6, safety=safety),
              "slotine_li": nc.SlotineLiConfig(6, Gamma=np.eye(72), safety=safety)}[kind]
    rule = robot_design.scenario_design(robot)  # a robot's gains and reference are the rule's
    rule.apply(config)
    assert s.controller == config
    controller = getattr(nc, registry.CONTROLLER_TYPES[kind].controller)(config, model)
    sim = nc.SimConfig(6, duration=0.05, q0=[0.1] * 6, qd0=rule.start()[1])
    log = _core.simulate(sim, robot, controller, rule.sinusoid())
    assert_same_run(nc.simulate(s), log)


@pytest.mark.parametrize("kind", BASELINES)
def test_model_errors_change_a_baseline_run_and_nothing_else(kind):
    exact = nc.Scenario.paper(kind, duration=0.3)
    wrong = dataclasses.replace(exact, model_errors=nc.ModelErrors(mass_scale=1.2))
    assert exact.model_errors == nc.ModelErrors() and wrong != exact
    assert not np.array_equal(nc.simulate(exact).tau, nc.simulate(wrong).tau)


def test_model_errors_leave_a_kind_without_a_model_as_it_was():
    exact = nc.Scenario.paper("hybrid", duration=0.2)
    wrong = dataclasses.replace(exact, model_errors=ERRORS)
    np.testing.assert_array_equal(nc.simulate(exact).tau, nc.simulate(wrong).tau)


def test_a_sweep_over_model_errors_is_the_scenarios_one_by_one():
    base = nc.Scenario.paper("computed_torque", duration=0.2)
    scales = [0.8, 1.0, 1.2]
    swept = nc.sweep(base, grid={"model_errors.mass_scale": scales}, keep="results",
                     progress=False)
    by_hand = [dataclasses.replace(base, model_errors=nc.ModelErrors(mass_scale=m))
               for m in scales]
    assert [item.scenario for item in swept] == by_hand
    for item, scenario in zip(swept, by_hand):
        np.testing.assert_array_equal(item.result.tau, nc.simulate(scenario).tau)
    assert len({float(np.abs(item.result.tau).sum()) for item in swept}) == 3  # all differ
    df = swept.to_dataframe()
    assert list(df["model_errors.mass_scale"]) == scales
    assert set(df["controller.type"]) == {"ComputedTorqueConfig"}


def test_a_grid_is_the_product_the_last_key_fastest():
    base = nc.Scenario.paper("pd_gravity", duration=0.1)
    grid = nc.scenario_grid(base, {"controller.kp": [[10.0, 10.0], [40.0, 20.0]],
                                   "model_errors.payload_known": [True, False],
                                   "controller.safety.torque_limit": [[5.0, 5.0]]})
    assert [(list(s.controller.kp), s.model_errors.payload_known) for s in grid] == [
        ([10.0, 10.0], True), ([10.0, 10.0], False), ([40.0, 20.0], True), ([40.0, 20.0], False)]
    assert all(list(s.controller.safety.torque_limit) == [5.0, 5.0] for s in grid)
    assert base.controller.kp.tolist() == nc.PDGravityConfig().kp.tolist()  # base unchanged
    assert nc.scenario_grid(base, {"settle_time": [0.01]})[0].settle_time == 0.01


@pytest.mark.parametrize("values, error, message", [
    ({"model_errors.mass": [1.0]}, ValueError, "model_errors.mass: ModelErrors has no field"),
    ({"controller.kp.x": [1.0]}, ValueError, "controller.kp.x: PDGravityConfig.kp has no"),
    ({"modelerrors.mass_scale": [1.0]}, ValueError, "'modelerrors' is no Scenario field"),
    ({"model_errors.mass_scale": [-1.0]}, ValueError, "model_errors.mass_scale: .*mass_scale"),
    ({"controller.kp": [[1.0, 2.0, 3.0]]}, ValueError, "controller.kp: "),
    ({"model_errors.mass_scale": 1.2}, TypeError, "expected a sequence of values"),
    ({"controller.n_joints": [3]}, ValueError, "no field 'n_joints'"),
])
def test_a_bad_grid_names_its_key(values, error, message):
    with pytest.raises(error, match=message):
        nc.scenario_grid(nc.Scenario.paper("pd_gravity"), values)


@needs_data
def test_a_grid_does_not_set_a_robots_parameters():
    s = nc.Scenario.paper("pd_gravity", arm=nc.robots.load("ur5"))
    with pytest.raises(ValueError, match="arm.payload_mass: Scenario.arm is a RobotArm"):
        nc.scenario_grid(s, {"arm.payload_mass": [1.0]})


@pytest.mark.parametrize("kind", BASELINES)
def test_a_baseline_scenario_survives_toml_pickle_and_result_files(kind, tmp_path):
    s = nc.Scenario.paper(kind, model_errors=nc.ModelErrors(mass_scale=0.9, payload_known=False,
                                                            friction_scale=0.5),
                          duration=0.05, arm=nc.ArmParams(m_load=0.3), name=f"{kind}_run")
    text = s.to_toml()
    assert "[model_errors]" in text and f'type = "{kind}"' in text
    assert nc.Scenario.from_toml_string(text) == s
    assert pickle.loads(pickle.dumps(s)) == s
    assert "model_errors=ModelErrors(mass_scale=0.9, payload_known=False, " in repr(s)
    result = nc.simulate(s)
    result.save(tmp_path / "r.npz")
    back = nc.load_result(tmp_path / "r.npz")
    assert back.scenario == s
    np.testing.assert_array_equal(back.tau, result.tau)
    assert back.metrics() == result.metrics()
    fig = result.plot()  # the plots of a run without an identifier
    assert fig.axes


# PD + gravity's and computed torque's configs are one C++ struct (ModelBasedPDConfigT of
# baseline_controllers.hpp) over two laws: Python must keep two classes, each with its own
# defaults, docs, name and registry entry, through every copy and file format.
MODEL_BASED_PD = {"pd_gravity": (nc.PDGravityConfig, (10.0, 5.0), "[N m/rad]"),
                  "computed_torque": (nc.ComputedTorqueConfig, (100.0, 20.0), "[1/s²]")}


@pytest.mark.parametrize("kind", sorted(MODEL_BASED_PD))
def test_the_model_based_pd_configs_stay_two_classes(kind, tmp_path):
    cls, (kp, kd), kp_unit = MODEL_BASED_PD[kind]
    (other,) = {c for c, _, _ in MODEL_BASED_PD.values()} - {cls}
    assert cls is not other and not issubclass(cls, other) and cls.__name__ == \
        registry.CONTROLLER_TYPES[kind].config
    config = cls(3, kp=[1.0, 2.0, 3.0], kd=[0.5, 0.25, 0.125])
    assert cls(3).kp.tolist() == [kp] * 3 and cls(3).kd.tolist() == [kd] * 3
    assert kp_unit in cls.kp.__doc__
    assert not isinstance(config, other) and registry.type_of(config).key == kind
    # the same fields under the other class are another config
    twin = other(3, kp=config.kp, kd=config.kd, safety=config.safety)
    assert config != twin and not config == twin
    copies = [copy.copy(config), copy.deepcopy(config)]
    copies += [pickle.loads(pickle.dumps(config, protocol)) for protocol in range(6)]
    for back in copies:
        assert type(back) is cls and back == config and back != twin
    assert repr(config).startswith(f"{cls.__name__}(")
    with pytest.raises(ValueError, match=f"{cls.__name__}.kd"):
        cls(3, kd=[1.0, -1.0, 1.0]).validate()
    s = nc.Scenario.paper(kind, duration=0.05)
    for back in (nc.Scenario.from_toml_string(s.to_toml()), pickle.loads(pickle.dumps(s))):
        assert type(back.controller) is cls and back == s


def test_the_model_errors_table_refuses_unknown_keys_and_bad_values():
    text = nc.Scenario.paper("pd_gravity").to_toml()
    with pytest.raises(ValueError, match="unknown key 'model_errors.mass'"):
        nc.Scenario.from_toml_string(text.replace("[model_errors]", "[model_errors]\nmass = 1.0"))
    with pytest.raises(ValueError, match="mass_scale"):
        nc.Scenario.from_toml_string(text.replace("mass_scale = 1.0", "mass_scale = 0.0"))


def test_a_scenario_without_the_table_has_the_exact_model():
    text = nc.Scenario.paper("pd_gravity").to_toml()
    start = text.index("[model_errors]")
    assert nc.Scenario.from_toml_string(text[:start]).model_errors == nc.ModelErrors()


class _TwoJoints(_core.Plant):
    def __init__(self):
        super().__init__(2)

    def step(self, q, qd, tau, dt):
        return q, qd


@pytest.mark.parametrize("kind", BASELINES)
def test_a_plant_without_a_nominal_model_is_refused_when_built(kind):
    with pytest.raises(ValueError, match=f"'{kind}' is a model-based controller and a "
                                         "_TwoJoints has no nominal model"):
        nc.Scenario(controller=getattr(nc, registry.CONTROLLER_TYPES[kind].config)(),
                    arm=_TwoJoints())
    with pytest.raises(ValueError, match="_TwoJoints has no nominal model"):
        nominal_model_of(_TwoJoints(), nc.ModelErrors())


def test_a_mujoco_arm_of_a_model_based_kind_is_refused():
    pytest.importorskip("neurocore._mujoco")
    arm = nc.robots.load("two_link", engine="mujoco")
    with pytest.raises(ValueError, match="'pd_gravity' is a model-based controller and a "
                                         "MujocoArm has no nominal model"):
        nc.Scenario.paper("pd_gravity", arm=arm, model_errors=ERRORS)
    with pytest.raises(ValueError, match="'slotine_li' is a model-based controller and a "
                                         "MujocoArm has no nominal model"):
        nc.Scenario.paper("slotine_li", arm=arm)


@pytest.mark.parametrize("errors, field", [
    (dict(mass_scale=-1.0), "mass_scale"), (dict(mass_scale=float("nan")), "mass_scale"),
    (dict(friction_scale=-0.5), "friction_scale"),
])
def test_bad_model_errors_are_refused_naming_the_field(errors, field):
    bad = nc.ModelErrors()
    for name, value in errors.items():
        setattr(bad, name, value)
    for kind in ("pd_gravity", "hybrid"):  # refused for every kind: a bad value is never kept
        with pytest.raises(ValueError, match=field):
            nc.Scenario.paper(kind, model_errors=bad)
    with pytest.raises(TypeError, match="Scenario.model_errors must be a ModelErrors"):
        nc.Scenario.paper("pd_gravity", model_errors={"mass_scale": 1.2})


def test_a_gamma_not_of_the_models_size_is_refused():
    with pytest.raises(ValueError, match="Gamma"):
        nc.Scenario.paper("slotine_li", controller=nc.SlotineLiConfig(Gamma=np.eye(8)))
    with pytest.raises(ValueError, match="Gamma"):  # the default: empty
        nc.Scenario(controller=nc.SlotineLiConfig())
    s = nc.Scenario.paper("slotine_li", controller=nc.SlotineLiConfig(Gamma=np.zeros((9, 9))))
    assert s.controller.Gamma.shape == (9, 9)


def test_paper_options_of_other_kinds_are_refused_for_the_baselines():
    with pytest.raises(ValueError, match="k and delta apply to the hybrid"):
        nc.Scenario.paper("slotine_li", k=3.0)
    with pytest.raises(ValueError, match="learning applies to the kinds with an identifier"):
        nc.Scenario.paper("pd_gravity", learning=False)


def test_the_cli_runs_a_baseline_kind_with_model_errors(monkeypatch, capsys, tmp_path):
    argv = ["simulate", "--controller", "slotine_li", "--duration", "0.1", "--mass-scale", "1.2",
            "--payload-unknown", "--friction-scale", "0.5"]
    asked = nc.Scenario.paper("slotine_li", duration=0.1, model_errors=nc.ModelErrors(
        mass_scale=1.2, payload_known=False, friction_scale=0.5))
    ran = []
    real = results.simulate
    monkeypatch.setattr(results, "simulate", lambda s: ran.append(s) or real(s))
    assert cli.main(argv + ["--json", "--out", str(tmp_path / "out")]) == 0
    assert ran == [asked]
    printed = json.loads(capsys.readouterr().out)
    assert printed == json.loads(json.dumps(real(asked).metrics()))
    assert json.loads((tmp_path / "out" / "slotine_li.json").read_text()) == printed
    assert cli.main(["simulate", "--controller", "pd_gravity", "--duration", "0.1"]) == 0
    assert ran[-1].model_errors == nc.ModelErrors()  # no option: the exact model


def test_a_pickle_from_before_model_errors_loads_with_the_exact_model():
    s = nc.Scenario.paper("pd", duration=0.1)
    state = dict(s.__dict__)
    del state["model_errors"]  # what a Scenario pickled before the field held
    old = object.__new__(nc.Scenario)
    old.__setstate__(state)
    assert old == s and old.model_errors == nc.ModelErrors()


def test_a_grid_runs_on_an_executor_given_and_is_refused_without_one_base():
    from concurrent.futures import ThreadPoolExecutor

    base = nc.Scenario.paper("pd_gravity", duration=0.1)
    grid = {"model_errors.mass_scale": [0.9, 1.1]}
    with ThreadPoolExecutor(1) as pool:
        on_pool = nc.sweep(base, pool, grid=grid, progress=False)
    assert [item.scenario for item in on_pool] == nc.scenario_grid(base, grid)
    with pytest.raises(TypeError, match="needs grid="):
        nc.sweep(base, progress=False)
    with pytest.raises(TypeError, match="the base must be one Scenario, got list"):
        nc.sweep([base], grid=grid, progress=False)
