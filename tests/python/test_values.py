"""Every config type of the bindings behaves as a value: copies are independent, equal values
compare equal (and unequal ones differ in each field), pickling round trips and validates on
load. References compare by their parameters; scenarios by their fields, and their copies hold
their own configs."""

import copy
import dataclasses
import math
import pickle

import numpy as np
import pytest

import neurocore as nc
from neurocore import _core


def non_default_values():
    """One instance of every config type with fields away from their defaults."""
    ident = _core.IdentifierConfig(structure=_core.IdentifierStructure.series_parallel,
                                   A=[[-3.0, 0.5], [0.0, -1.5]], Lambda=[2.0, 0.5],
                                   K_bar=[[4.0, 0.0], [0.0, 5.0]], eta_bar=0.3,
                                   xhat0=[0.1, -0.2], W0=[[0.5, 0.0], [0.25, 1.0]], leakage=0.01)
    safety = _core.SafetyConfig(torque_limit=[50.0, math.inf], measurement_bound=10.0,
                                fault_torque=_core.FaultTorque.zero)
    return [
        _core.ArmParams(m1=1.1, m_load=0.2, nu=[0.1, 0.3],
                        friction_model=_core.FrictionModel.smooth),
        ident,
        _core.PDConfig(kp=20.0, kd=1.0 / 3.0, safety=safety),
        _core.HybridConfig(identifier=ident, k=7.5, delta=0.05, Qc=[[2.0, 0.1], [0.1, 1.0]],
                           switching=_core.SwitchingLaw.sign, learning=False, neural_term=False,
                           safety=safety, u1_regressor=_core.U1Regressor.xhat),
        safety,
        _core.SimConfig(dt=2e-4, duration=3.0, log_every=5,
                        integrator=_core.Integrator.semi_implicit_euler, q0=[0.1, 0.2],
                        qd0=[0.0, -1.0], noise_std_q=[1e-3, 0.0], seed=42,
                        disturbance=_core.Disturbance(constant=[1.0, -1.0], step_time=2.0)),
        _core.Disturbance(constant=[0.5, 0.0], sine_amplitude=[1.0, 2.0], sine_frequency=[3.0, 4.0],
                          step=[0.0, 1.0], step_time=1.5, random_std=[0.1, 0.2],
                          random_bandwidth=5.0),
        _core.ArmState(q=[1.0, 2.0], qd=[3.0, 4.0]),
        _core.ReferenceSample(q=[1.0, 2.0], qd=[3.0, 4.0], qdd=[5.0, 6.0]),
        _core.ControlOutput(tau=[1.0, 2.0], status=_core.Status.torque_limited),
    ]


VALUES = non_default_values()


def _ids(obj):
    return type(obj).__name__


def is_value_type(v):
    return type(v).__module__ == "neurocore._core" and isinstance(
        getattr(v, "__getstate__", lambda: None)(), dict)


def state_of(obj):
    """Every field, recursively, as plain Python values (repr of floats is exact)."""
    out = {}
    for name, value in obj.__getstate__().items():
        if is_value_type(value):
            value = state_of(value)
        elif isinstance(value, np.ndarray):
            value = value.tolist()
        out[name] = value
    return out


def changed(value):
    """Another value of the same kind: attribute writes are not validated, so any will do."""
    if is_value_type(value):
        other = copy.copy(value)
        name = sorted(value.__getstate__())[0]
        setattr(other, name, changed(getattr(value, name)))
        return other
    if hasattr(type(value), "__members__"):  # a pybind11 enum
        return next(v for v in type(value).__members__.values() if v != value)
    if isinstance(value, bool):
        return not value
    if isinstance(value, np.ndarray):
        other = value.copy()
        other.flat[-1] = changed(float(other.flat[-1]))
        return other
    if isinstance(value, float) and not math.isfinite(value):
        return 1.0
    return value + 1


@pytest.mark.parametrize("obj", VALUES, ids=_ids)
def test_pickle_and_copies_round_trip_to_equal_values(obj):
    for clone in (pickle.loads(pickle.dumps(obj)), copy.copy(obj), copy.deepcopy(obj)):
        assert type(clone) is type(obj) and clone is not obj
        assert clone == obj and not clone != obj
        assert state_of(clone) == state_of(obj)
        assert repr(clone) == repr(obj)
    assert state_of(type(obj)()) != state_of(obj)  # the values were not the defaults
    assert type(obj)() != obj


@pytest.mark.parametrize("obj", VALUES, ids=_ids)
def test_equal_values_compare_equal_and_are_unhashable(obj):
    cls = type(obj)
    assert cls() == cls() and not cls() != cls()
    assert cls(**obj.__getstate__()) == obj  # equal field by field, not by identity
    assert obj != "not a config" and not obj == None  # noqa: E711
    with pytest.raises(TypeError, match="unhashable"):
        hash(obj)  # mutable: a dict key could change under the dict


@pytest.mark.parametrize("obj", VALUES, ids=_ids)
def test_values_that_differ_in_any_one_field_are_unequal(obj):
    for name, value in obj.__getstate__().items():
        if name == "n_joints":  # the joint count, read-only: a value of another count differs
            assert type(obj)(n_joints=3) != obj
            continue
        other = copy.copy(obj)
        setattr(other, name, changed(value))
        assert other != obj and not other == obj, name


def test_nested_fields_take_part_in_equality():
    a, b = _core.HybridConfig(), _core.HybridConfig()
    b.identifier.W0 = np.full((2, 2), 2.0)
    assert a != b
    b.identifier.W0 = np.ones((2, 2))
    assert a == b


def test_copies_are_independent_down_to_nested_configs():
    config = _core.HybridConfig()
    for clone in (copy.copy(config), copy.deepcopy(config), pickle.loads(pickle.dumps(config))):
        clone.k = 3.0
        clone.identifier.eta_bar = 2.0  # a nested field is writable in place
        clone.safety.measurement_bound = 5.0
        assert (config.k, config.identifier.eta_bar, config.safety.measurement_bound) == \
            (10.0, 1.0, 1e3)
        assert (clone.k, clone.identifier.eta_bar) == (3.0, 2.0)


@pytest.mark.parametrize("make, field", [
    (lambda: _core.ArmParams(), "ArmParams.m1"),
    (lambda: _core.SimConfig(), "SimConfig.dt"),
])
def test_a_bad_pickled_state_raises_on_load(make, field):
    obj = make()
    setattr(obj, field.split(".")[1], -1.0)  # attribute writes are checked on use, not here
    data = pickle.dumps(obj)
    with pytest.raises(ValueError, match=rf"{field} .*-1"):
        pickle.loads(data)


def test_a_bad_nested_pickled_state_raises_on_load():
    config = _core.HybridConfig()
    config.identifier.eta_bar = -1.0
    with pytest.raises(ValueError, match=r"IdentifierConfig\.eta_bar"):
        pickle.loads(pickle.dumps(config))
    config = _core.PDConfig()  # the nested value is loaded, and checked, first
    config.safety.torque_limit = [0.0, 1.0]
    with pytest.raises(ValueError, match=r"SafetyConfig\.torque_limit"):
        pickle.loads(pickle.dumps(config))


def test_a_pickled_state_with_an_unknown_field_raises():
    obj = _core.ArmParams.__new__(_core.ArmParams)
    with pytest.raises(TypeError, match="unknown field 'mass'"):
        obj.__setstate__({"mass": 1.0})


# --- references -------------------------------------------------------------------------------


def sampled(shift=0.0):
    return _core.SampledReference([0.0, 0.5, 2.0], [[0.0, 1.0], [0.3 + shift, -1.0], [1.0, 0.0]])


def sinusoid(**changes):
    params = dict(amplitude=[1.0, 0.5], frequency=[2.0, 3.0], phase=[0.1, 0.2], offset=[0.0, -1.0])
    params.update(changes)
    return _core.SinusoidReference(**params)


REFERENCES = {
    "sinusoid": sinusoid, "paper": _core.SinusoidReference.paper,
    "constant": lambda: _core.ConstantReference([0.25, -1.0 / 3.0]), "sampled": sampled,
    "point to point": lambda: _core.PointToPointReference([0.1, -0.2], [1.0 / 3.0, 0.5], 1.5, 0.25),
    "point to point, 6 joints": lambda: _core.PointToPointReference(np.zeros(6), np.ones(6), 0.5),
}


@pytest.mark.parametrize("make", REFERENCES.values(), ids=REFERENCES.keys())
def test_reference_pickle_round_trip_samples_identically_and_compares_equal(make):
    ref = make()
    clone = pickle.loads(pickle.dumps(ref))
    assert type(clone) is type(ref) and clone is not ref
    assert clone == ref and make() == ref and hash(clone) == hash(ref)
    for t in (-1.0, 0.0, 0.3, 0.77, 1.9, 5.0):
        a, b = ref.sample(t), clone.sample(t)
        for part in ("q", "qd", "qdd"):
            np.testing.assert_array_equal(getattr(a, part), getattr(b, part))


@pytest.mark.parametrize("other", [
    sinusoid(amplitude=[1.0, 0.6]), sinusoid(frequency=[2.5, 3.0]), sinusoid(phase=[0.1, 0.0]),
    sinusoid(offset=[1.0, -1.0]), _core.ConstantReference([1.0, 0.5]),
], ids=["amplitude", "frequency", "phase", "offset", "other type"])
def test_references_with_other_parameters_are_unequal(other):
    assert other != sinusoid() and not other == sinusoid()


def test_constant_and_sampled_references_compare_their_values():
    assert _core.ConstantReference([1.0, 2.0]) == _core.ConstantReference([1.0, 2.0])
    assert _core.ConstantReference([1.0, 2.0]) != _core.ConstantReference([1.0, 2.5])
    assert sampled() != sampled(shift=1e-12)
    longer = _core.SampledReference([0.0, 0.5, 2.0, 3.0], np.zeros((4, 2)))
    assert longer != _core.SampledReference([0.0, 0.5, 2.0], np.zeros((3, 2)))
    assert len({sampled(), sampled(), _core.SinusoidReference.paper()}) == 2  # hashable values


def test_point_to_point_references_compare_every_parameter():
    def move(**changes):
        p = dict(start=[0.0, 1.0], goal=[1.0, -1.0], move_time=2.0, hold_time=0.5)
        p.update(changes)
        return _core.PointToPointReference(**p)

    assert move() == move() and hash(move()) == hash(move())
    for change in (dict(start=[0.0, 1.5]), dict(goal=[1.0, -0.5]), dict(move_time=2.5),
                   dict(hold_time=0.0)):
        assert move(**change) != move(), change
    assert repr(move()) == ("PointToPointReference(start=[0.0, 1.0], goal=[1.0, -1.0], "
                            "move_time=2.0, hold_time=0.5)")
    r = move()
    assert (r.move_time, r.hold_time) == (2.0, 0.5) and r.n_joints == 2
    np.testing.assert_array_equal(r.goal, [1.0, -1.0])
    # half-way through the move: the midpoint at 15/8 of the mean speed, no acceleration
    mid = r.sample(1.0)
    np.testing.assert_allclose(mid.q, [0.5, 0.0], atol=1e-15)
    np.testing.assert_allclose(mid.qd, 15 / 8 * np.array([1.0, -2.0]) / 2.0, atol=1e-14)
    np.testing.assert_allclose(mid.qdd, 0.0, atol=1e-14)
    with pytest.raises(ValueError, match="PointToPointReference.move_time"):
        move(move_time=0.0)
    with pytest.raises(ValueError, match="PointToPointReference.hold_time"):
        move(hold_time=-1.0)
    with pytest.raises(ValueError, match="PointToPointReference.goal"):
        move(goal=[1.0, 2.0, 3.0])


# --- scenarios ------------------------------------------------------------------------------

COPIES = {
    "replace": dataclasses.replace, "copy": copy.copy, "deepcopy": copy.deepcopy,
    "pickle": lambda s: pickle.loads(pickle.dumps(s)),
}


@pytest.mark.parametrize("kind", ["pd", "hybrid"])
@pytest.mark.parametrize("make_copy", COPIES.values(), ids=COPIES.keys())
def test_a_copied_scenario_has_its_own_nested_configs(make_copy, kind):
    original = nc.Scenario.paper(kind)
    clone = make_copy(original)
    assert clone == original
    if kind == "hybrid":
        clone.controller.k = 99.0
        clone.controller.identifier.leakage = 0.5
    else:
        clone.controller.safety.measurement_bound = 3.0
        clone.observer.eta_bar = 0.25
    clone.arm.nu = [1.0, 1.0]
    clone.sim.seed = 7
    clone.sim.disturbance.step_time = 2.0
    assert clone != original
    assert original == nc.Scenario.paper(kind)  # untouched


def test_a_scenario_keeps_its_own_copy_of_the_configs_it_is_given():
    config, sim = nc.HybridConfig(), nc.SimConfig(duration=1.0)
    scenario = nc.Scenario(controller=config, sim=sim)
    config.k, sim.duration = 3.0, 2.0
    assert scenario.controller.k == 10.0 and scenario.sim.duration == 1.0


def test_scenarios_compare_by_value():
    assert nc.Scenario.paper() == nc.Scenario.paper()
    assert nc.Scenario.paper("pd") == nc.Scenario.paper("pd")
    assert nc.Scenario() == nc.Scenario()
    for other in (nc.Scenario.paper(k=11.0), nc.Scenario.paper(seed=1),
                  nc.Scenario.paper(arm=nc.ArmParams(m_load=0.1)), nc.Scenario.paper("sliding"),
                  nc.Scenario.paper(reference=nc.ConstantReference([0.0, 1.0])),
                  nc.Scenario.paper(settle_time=1.0), nc.Scenario.paper(name="other")):
        assert other != nc.Scenario.paper()
    with pytest.raises(TypeError):
        hash(nc.Scenario.paper())


def test_unpickling_a_scenario_validates_it():
    scenario = nc.Scenario.paper()
    scenario.settle_time = -1.0  # changed after construction: not checked until used
    data = pickle.dumps(scenario)
    with pytest.raises(ValueError, match=r"Scenario\.settle_time"):
        pickle.loads(data)
    scenario = nc.Scenario.paper()
    scenario.sim.log_every = 0
    with pytest.raises(ValueError, match=r"SimConfig\.log_every"):
        pickle.loads(pickle.dumps(scenario))


def test_copies_never_judge():
    scenario = nc.Scenario.paper()
    scenario.settle_time = -1.0
    assert copy.copy(scenario).settle_time == copy.deepcopy(scenario).settle_time == -1.0
    with pytest.raises(ValueError, match="settle_time"):
        dataclasses.replace(scenario)  # replace constructs, and construction checks
