"""Every field of every bound value type survives every way a value is copied: copy.copy,
copy.deepcopy, pickle, the scenario files' dicts and TOML (config_to_dict / config_from_dict),
and, for a controller's config, the copy into the fixed-size two-joint controller and back
(copy_fields in bindings/either.hpp, driven by the same field list as the bindings,
neurocore/fields.hpp). The types and their fields are found by introspection, so a new config
or field is covered without a change here."""

import copy
import pickle
import sys
import tomllib

import numpy as np
import pytest
import tomli_w

from neurocore import _core, registry
from neurocore.scenario_toml import config_from_dict, config_to_dict
from robot_support import HAVE_ROBOTS, WHY_NOT
from test_every_kind_everywhere import chain_urdf
from test_field_docs import modules  # the extension modules built here

N_PARAMETERS = 9  # the two-link nominal model's p (SlotineLiConfig's Gamma, theta bounds)


def value_types():
    """The classes bound with value_type(): default-constructible, their pickle state a dict of
    their fields."""
    found = []
    for m in modules():
        for name, cls in sorted(vars(m).items()):
            if not (isinstance(cls, type) and cls.__module__ == m.__name__
                    and "__getstate__" in vars(cls) and not hasattr(cls, "__members__")):
                continue
            try:
                state = cls().__getstate__()
            except TypeError:  # no default constructor (the references)
                continue
            if isinstance(state, dict):
                found.append(pytest.param(cls, id=f"{m.__name__}.{name}"))
    return found


def fields(value):
    state = value.__getstate__()
    state.pop("n_joints", None)
    return state


def is_value(v):
    return isinstance(getattr(v, "__getstate__", lambda: None)(), dict) and not isinstance(v, dict)


def blank(cls, n):
    return cls(n_joints=n) if hasattr(cls, "n_joints") else cls()


def changed(name, default, n):
    """A valid value of the field other than its default."""
    if is_value(default):
        return perturbed(type(default), n)
    if hasattr(type(default), "__members__"):  # an enum: the next member
        members = list(type(default).__members__.values())
        return members[(members.index(default) + 1) % len(members)]
    if isinstance(default, bool):
        return not default
    if isinstance(default, int):
        return default + 3
    if isinstance(default, float):
        return 1e3 if np.isinf(default) else (default * 1.25 if default else 0.125)
    if isinstance(default, str):
        return default + "tool0"
    if isinstance(default, list):
        return default + ["finger_joint"]
    a = np.asarray(default, dtype=float)
    if a.size == 0:  # a field of the model's parameter count p, not n (SlotineLiConfig)
        if a.ndim == 2:
            return 0.5 * np.eye(N_PARAMETERS)
        return np.full(N_PARAMETERS, -1e3 if name.endswith("min") else 1e3)
    # stays Hurwitz, positive definite, finite and within the torque limits
    return np.where(np.isinf(a), 1e3, a * 1.25 + 0.125)


#: fields that cannot all differ from their defaults at once, which the config refuses: a
#: quantized encoder gives the velocity, so velocity noise must be zero beside it
EXCLUSIVE = {"SimConfig": ("encoder_resolution", "noise_std_qd")}


def perturbed(cls, n=2, leave=()):
    """Every field of a ``cls`` changed, but those named in ``leave``."""
    value = blank(cls, n)
    defaults = fields(blank(cls, n))  # another value: arrays and nested configs read as views
    for name, default in defaults.items():
        if name not in leave:
            setattr(value, name, changed(name, default, n))
    for name, default in defaults.items():
        now = getattr(value, name)
        assert same(now, default) == (name in leave), f"{cls.__name__}.{name} kept its default"
    return value


def perturbations(cls, n=2):
    """``perturbed`` values that together change every field: one, or for a config with
    EXCLUSIVE fields one leaving each of them at its default."""
    pair = EXCLUSIVE.get(cls.__name__)
    if pair is None:
        return [perturbed(cls, n)]
    return [perturbed(cls, n, leave=(name,)) for name in pair]


def same(a, b):
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return np.shape(a) == np.shape(b) and np.array_equal(a, b)
    if is_value(a):
        return type(a) is type(b) and all(same(x, y) for x, y in
                                          zip(fields(a).values(), fields(b).values()))
    return a == b


def assert_same(got, expected, where):
    assert type(got) is type(expected)
    for (name, x), y in zip(fields(got).items(), fields(expected).values()):
        if is_value(x):
            assert_same(x, y, f"{where}.{name}")
        else:
            assert same(x, y), f"{where}.{name}: {x!r} != {y!r}"
    assert got == expected


def joint_counts(cls):
    return [2, 3] if hasattr(cls, "n_joints") else [2]


def test_the_walk_finds_every_config():
    found = {p.values[0].__name__ for p in value_types()}
    assert {"ArmParams", "SafetyConfig", "IdentifierConfig", "PDConfig", "HybridConfig",
            "PDGravityConfig", "ComputedTorqueConfig", "SlotineLiConfig", "ModelErrors",
            "SimConfig", "Disturbance", "ArmState", "ControlOutput", "ReferenceSample"} <= found


@pytest.mark.parametrize("cls", value_types())
def test_every_field_survives_copies_and_pickles(cls):
    for n, value in ((k, v) for k in joint_counts(cls) for v in perturbations(cls, k)):
        assert_same(copy.copy(value), value, f"copy.copy({cls.__name__})")
        assert_same(copy.deepcopy(value), value, f"copy.deepcopy({cls.__name__})")
        for protocol in range(pickle.HIGHEST_PROTOCOL + 1):
            assert_same(pickle.loads(pickle.dumps(value, protocol)), value,
                        f"pickle {protocol} of {cls.__name__}")
        assert_same(cls(**({"n_joints": n} if hasattr(cls, "n_joints") else {}), **fields(value)),
                    value, f"{cls.__name__}(**fields)")


@pytest.mark.parametrize("cls", value_types())
def test_every_field_survives_the_scenario_files(cls):
    for n, value in ((k, v) for k in joint_counts(cls) for v in perturbations(cls, k)):
        data = config_to_dict(value)
        assert set(data) == set(fields(value))
        text = tomli_w.dumps({"table": data})
        back = config_from_dict(cls, tomllib.loads(text)["table"], "table",
                                n if hasattr(cls, "n_joints") else None)
        assert_same(back, value, f"TOML of {cls.__name__}")


def nominal_model(n):
    """The model a model-based controller of n joints is built on: the two-link arm's
    closed-form one for two, a chain robot's RobotNominalModel (Pinocchio) for 6 and 7."""
    if n == 2:
        return _core.TwoLinkNominalModel(_core.ArmParams())
    if not HAVE_ROBOTS:
        pytest.skip(f"a model-based controller of {n} joints needs a robot's model: {WHY_NOT}")
    from neurocore import RobotArm
    from neurocore._robot import RobotNominalModel
    return RobotNominalModel.of(RobotArm.from_urdf_string(chain_urdf(n)), _core.ModelErrors())


@pytest.mark.parametrize("n", [2, 6, 7])
@pytest.mark.parametrize("key", sorted(registry.CONTROLLER_TYPES))
def test_every_field_survives_the_fixed_size_controller(key, n, monkeypatch):
    """A controller of 2, 6 or 7 joints runs a fixed-size copy of its config; its config
    property copies that back: a field the copy dropped would read as its default."""
    kind = registry.CONTROLLER_TYPES[key]
    cls = getattr(_core, kind.controller)
    model = nominal_model(n) if kind.model_based else None
    if model is not None:  # SlotineLiConfig's Gamma and theta bounds are of the model's p
        monkeypatch.setattr(sys.modules[__name__], "N_PARAMETERS", model.parameter_count)
    config = perturbed(getattr(_core, kind.config), n)
    controller = cls(config, model) if model is not None else cls(config)
    assert controller.n_joints == n
    assert_same(controller.config, config, f"{kind.controller}.config")
    if hasattr(config, "identifier"):
        assert_same(controller.identifier.config, config.identifier,
                    f"{kind.controller}.identifier.config")


@pytest.mark.parametrize("n", [2, 6, 7])
def test_every_field_survives_the_fixed_size_identifier(n):
    config = perturbed(_core.IdentifierConfig, n)
    assert_same(_core.DnnIdentifier(config).config, config, "DnnIdentifier.config")


def test_a_three_joint_controller_keeps_its_config():
    config = perturbed(_core.PDConfig, 3)
    assert_same(_core.PDController(config).config, config, "PDController.config")
