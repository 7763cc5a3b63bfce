"""The registries own behaviour: a controller type's paper config and gain design, a plant
engine's plant, nominal model and scenario-file codec are read from neurocore.registry and
neurocore.engines, not from lists of type names elsewhere. Each test changes an entry and
checks that the code reading it follows."""

import dataclasses
import pickle
import sys
import types

import numpy as np
import pytest

import neurocore as nc
from neurocore import _core, engines, registry, scenario_toml
from robot_support import HAVE_MUJOCO, needs_data


class _TwoJoints(nc.Plant):
    """The paper's arm stepped in Python: a Python Plant."""

    def __init__(self):
        super().__init__(2)
        self.arm = nc.TwoLinkArm()

    def step(self, x, tau, dt, integrator):
        return self.arm.step(x, tau, dt, integrator)


def _arms():
    arms = {"paper": nc.ArmParams(), "python": _TwoJoints()}
    try:
        arms["pinocchio"] = nc.robots.load("two_link")
    except ImportError:
        pass
    if HAVE_MUJOCO:
        arms["mujoco"] = nc.mujoco.load("two_link")
    return arms


def test_every_engine_owns_its_arms_and_no_other():
    arms = _arms()
    for key, arm in arms.items():
        assert engines.engine_of(arm) is engines.ENGINES[key]
        for other in engines.ENGINES.values():
            assert other.owns(arm) == (other.key == key), (key, other.key)
    assert engines.engine_of(nc.TwoLinkArm()) is None  # a built plant is no scenario arm


def test_the_plant_a_run_steps_is_the_engines():
    for key, arm in _arms().items():
        plant = engines.plant_of(arm)
        expected = nc.TwoLinkArm if key == "paper" else type(arm)
        assert type(plant) is expected and plant is not arm


def test_a_nominal_model_exists_exactly_for_the_engines_that_have_one():
    for key, arm in _arms().items():
        if engines.ENGINES[key].nominal_model is None:
            with pytest.raises(ValueError, match="has no nominal model: the model-based "
                                                 "controllers run on the paper's arm"):
                engines.nominal_model_of(arm)
        else:
            model = engines.nominal_model_of(arm, nc.ModelErrors())
            assert model.parameter_count > 0


def test_a_new_engine_is_one_entry_the_scenario_file_reads_and_writes(monkeypatch, tmp_path):
    """An engine registered with a file form is loaded from an [arm] table and written back,
    without the codec naming it."""
    module = types.ModuleType("neurocore_fake_engine")

    class FakeArm(_TwoJoints):
        config = nc.ArmParams()  # a config whose fields the [arm] table holds

        @classmethod
        def from_file(cls, path, config=None):
            arm = cls()
            arm.model_path, arm.config = str(path), config
            return arm

    module.FakeArm, module.FakeArmConfig = FakeArm, _core.ArmParams
    monkeypatch.setitem(sys.modules, module.__name__, module)
    fake = engines.PlantEngine(
        "fake", "a fake arm", module.__name__, "FakeArm", plant=engines.copy_of_arm,
        toml="fake", file_key="model", path_attribute="model_path", config="FakeArmConfig",
        recognise=lambda arm: isinstance(arm, FakeArm))
    monkeypatch.setattr(engines, "ENGINES", {"fake": fake, **engines.ENGINES})
    monkeypatch.setattr(scenario_toml, "ROBOT_KEYS", scenario_toml.ROBOT_KEYS + ("model",))

    model = tmp_path / "arm.fake"
    model.write_text("a model")
    arm = scenario_toml.arm_from_dict({"engine": "fake", "model": "arm.fake", "m_load": 0.5},
                                      base=tmp_path)
    assert isinstance(arm, FakeArm) and arm.model_path == str(model)
    assert arm.config.m_load == 0.5
    table = scenario_toml.arm_to_dict(arm, base=tmp_path)
    assert table["engine"] == "fake" and table["model"] == "arm.fake"
    assert table["m_load"] == 0.5
    with pytest.raises(ValueError, match="arm.engine: expected 'fake' or 'pinocchio' or "
                                         "'mujoco', got 'bullet'"):
        scenario_toml.arm_from_dict({"engine": "bullet", "model": "x"})


def test_an_engine_without_a_file_form_is_refused_by_the_scenario_file():
    with pytest.raises(ValueError, match="a Python Plant .* is code"):
        scenario_toml.arm_to_dict(_TwoJoints())


def test_robots_load_hands_another_engine_to_its_entry(monkeypatch):
    seen = {}
    fake = dataclasses.replace(engines.ENGINES["mujoco"], facade=None, key="fake", toml="fake")
    monkeypatch.setattr(engines.PlantEngine, "load",
                        lambda self, name, config=None, **options: seen.update(
                            engine=self.key, name=name, options=options) or "an arm")
    monkeypatch.setattr(engines, "ENGINES", {**engines.ENGINES, "fake": fake})
    assert nc.robots.load("ur5", engine="fake", timestep=1e-3) == "an arm"
    assert seen == {"engine": "fake", "name": "ur5", "options": {"timestep": 1e-3}}
    with pytest.raises(ValueError, match="unknown engine 'bullet'; known: pinocchio, mujoco, "
                                         "fake"):
        nc.robots.load("ur5", engine="bullet")


# --- controllers ------------------------------------------------------------------------------

def test_every_kind_of_the_paper_is_its_types_paper_config_with_its_preset():
    """Scenario.paper's controller on the paper's arm is kind_config's, field for field."""
    for kind in registry.KINDS:
        n = 2
        ctype = registry.CONTROLLER_TYPES[registry.KINDS[kind].type]
        setup = registry.PaperSetup(
            n, _core.SafetyConfig(n), _core.IdentifierConfig(n),
            parameter_count=lambda: engines.nominal_model_of(nc.ArmParams()).parameter_count)
        config = registry.kind_config(kind, setup)
        assert type(config).__name__ == ctype.config
        assert pickle.dumps(config) == pickle.dumps(nc.Scenario.paper(kind).controller), kind


def test_a_types_paper_fields_reach_the_scenario(monkeypatch):
    """Scenario.paper takes the type's paper_fields: a changed entry changes the scenario."""
    entry = registry.CONTROLLER_TYPES["slotine_li"]
    monkeypatch.setitem(registry.CONTROLLER_TYPES, "slotine_li", dataclasses.replace(
        entry, paper_fields=lambda setup: dict(Gamma=3 * np.eye(setup.parameter_count()))))
    gamma = nc.Scenario.paper("slotine_li").controller.Gamma
    np.testing.assert_array_equal(gamma, 3 * np.eye(9))  # p = 9 on the paper's arm


def test_learning_off_is_refused_exactly_for_the_types_that_learn_nothing():
    for kind, entry in registry.KINDS.items():
        ctype = registry.CONTROLLER_TYPES[entry.type]
        if ctype.learns:
            scenario = nc.Scenario.paper(kind, learning=False)
            identifier = (scenario.controller.identifier if ctype.own_identifier
                          else scenario.observer)
            frozen = (not scenario.controller.learning) if ctype.own_identifier else \
                not identifier.K_bar.any()
            assert frozen, kind
        else:
            with pytest.raises(ValueError, match="learning applies to the kinds with an "
                                                 "identifier"):
                nc.Scenario.paper(kind, learning=False)


@needs_data
def test_the_design_sets_the_gains_its_type_entry_names(monkeypatch):
    ur5 = nc.robots.load("ur5")
    design = nc.robot_design.scenario_design(ur5)
    for key, ctype in registry.CONTROLLER_TYPES.items():
        config = ctype.config_class()(6)
        design.apply(config)
        expected = ctype.config_class()(6)
        ctype.design_gains(design, expected)
        assert pickle.dumps(config) == pickle.dumps(expected), key
    monkeypatch.setitem(registry.CONTROLLER_TYPES, "pd", dataclasses.replace(
        registry.CONTROLLER_TYPES["pd"], design_gains=None))
    with pytest.raises(TypeError, match="the design has no gains for a PDConfig"):
        design.apply(_core.PDConfig(6))


def test_set_gains_broadcasts_a_number_to_a_per_joint_gain_and_names_a_missing_one():
    config = _core.PDGravityConfig(3)
    registry.set_gains(config, kp=7.0, kd=np.array([1.0, 2.0, 3.0]))
    np.testing.assert_array_equal(config.kp, [7.0, 7.0, 7.0])
    np.testing.assert_array_equal(config.kd, [1.0, 2.0, 3.0])
    with pytest.raises(AttributeError, match="PDGravityConfig has no gain 'ki'"):
        registry.set_gains(config, ki=1.0)


def test_a_kind_with_a_benchmark_entry_is_a_column_of_the_benchmark(monkeypatch):
    """The benchmark's columns are the registry's: a kind registered with a benchmark entry
    (its label, the gains it tunes with their starting rules and ranges) is a column, tuned
    and run like every other, without the benchmark naming it."""
    from neurocore.studies import benchmark as bm

    gains = (registry.BenchmarkGain("kp", lambda arm: 50.0, -0.5, 0.5),
             registry.BenchmarkGain("kd", lambda arm: 10.0))
    monkeypatch.setitem(registry.KINDS, "pd_slow", registry.ControllerKind(
        "pd_slow", "pd", "PD at fixed gains", benchmark=(
            registry.BenchmarkColumn("pd_slow", "slow PD", gains),)))
    assert bm.columns()["pd_slow"].label == "slow PD"
    assert bm.start_gains(bm.arm_setup("two_link"), "pd_slow") == ("kp", "kd", 50.0, 10.0)
    data = bm.run_benchmark(arms=["two_link"], controllers=["pd_slow"], conditions=["exact"],
                            duration=2.0, settle_time=1.0, tune_duration=1.0, tune_settle=0.5,
                            draws=1, progress=False)
    (row,) = data.rows
    assert (row["controller"], row["label"]) == ("pd_slow", "slow PD")
    tuning = data.summary["tuning"]
    assert len(tuning) == bm.BUDGET
    # stage 1 spans its entry's range: kp over 10^-0.5 .. 10^0.5 of 50, kd over 10^±1 of 10
    first = tuning[:len(bm.COARSE) ** 2]
    np.testing.assert_allclose(sorted({t["gains"]["kp"] for t in first}),
                               50.0 * 10.0 ** np.linspace(-0.5, 0.5, 5), rtol=1e-12)
    np.testing.assert_allclose(sorted({t["gains"]["kd"] for t in first}),
                               10.0 * 10.0 ** np.linspace(-1, 1, 5), rtol=1e-12)
    assert np.max(data.summary["setups"]["two_link"].design.torque_limit) == 100.0
    # a name no kind registers is refused, naming the columns there are
    with pytest.raises(ValueError, match="pd_slow"):
        bm.run_benchmark(arms=["two_link"], controllers=["lqr"])
