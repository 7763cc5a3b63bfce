"""Every field of every bound value type says what it is and in which unit (the docstrings come
from each config's one list of fields, its fields() in cpp/include/neurocore/*.hpp)."""

import importlib
import re
import types
from pathlib import Path

import numpy as np
import pytest

from neurocore import _core

# a unit in brackets has a letter in it ([N m], [1/s], [rad/s²]; not [0, 1])
UNIT = re.compile(r"\[[^\]]*[^\W\d_][^\]]*\]")
UNITLESS = ("dimensionless", "count")


def modules():
    """neurocore._core, neurocore._robot and neurocore._mujoco when built, and their
    submodules."""
    found = [_core]
    for optional in ("_robot", "_mujoco"):
        try:
            found.append(importlib.import_module(f"neurocore.{optional}"))
        except ImportError:
            pass
    for m in list(found):
        found += [v for v in vars(m).values() if isinstance(v, types.ModuleType)
                  and v.__name__.startswith(m.__name__ + ".")]
    return found


def value_types():
    """The classes bound as values: picklable and compared by value (configs, states, the
    references' parameters), not the enums."""
    return [pytest.param(cls, id=f"{m.__name__}.{name}")
            for m in modules() for name, cls in sorted(vars(m).items())
            if isinstance(cls, type) and cls.__module__ == m.__name__
            and "__getstate__" in vars(cls) and "__eq__" in vars(cls)
            and not hasattr(cls, "__members__")]


def properties(cls):
    return {name: p for name, p in vars(cls).items() if isinstance(p, property)}


def example_of(cls):
    """An instance to read field types from: the default one, or for RobotArm (built from a
    URDF) the shipped two-link arm."""
    if cls.__name__ == "RobotArm":
        from neurocore import robots

        return robots.load("two_link")
    if cls.__name__ == "MujocoArm":
        from neurocore import mujoco

        return mujoco.load("two_link")
    return cls()


def default_of(cls, name):
    try:
        return getattr(example_of(cls), name)
    except TypeError:  # no default constructor (the references): their fields are numbers
        return 0.0


def test_the_walk_finds_the_value_types():
    found = {p.values[0].__name__ for p in value_types()}
    assert {"ArmParams", "ArmState", "SafetyConfig", "ControlOutput", "PDConfig", "HybridConfig",
            "IdentifierConfig", "SimConfig", "Disturbance", "ReferenceSample",
            "SinusoidReference", "ConstantReference", "SampledReference"} <= found


@pytest.mark.parametrize("cls", value_types())
def test_every_field_has_a_docstring_with_its_unit(cls):
    props = properties(cls)
    assert props, f"{cls.__name__} has no properties"
    for name, prop in props.items():
        doc = (prop.__doc__ or "").strip()
        where = f"{cls.__name__}.{name}"
        assert doc, f"{where} has no docstring: add it to its entry in the fields() of its header"
        assert "|" not in doc, f"{where}: write abs(x), not |x| (Sphinx)"
        value = default_of(cls, name)
        if isinstance(value, bool):
            assert "flag" in doc, f"{where} (a bool) should say it is a flag: {doc!r}"
        elif isinstance(value, (int, float, np.ndarray)):
            assert UNIT.search(doc) or any(w in doc for w in UNITLESS), \
                f"{where} states no unit ([...], dimensionless or count): {doc!r}"
        # enums, nested configs and names need no unit, only the docstring


def test_the_docs_carry_the_papers_symbols_and_units():
    assert _core.HybridConfig.k.__doc__.startswith("k in eqs. (34)/(35)")
    assert "[N m]" in _core.HybridConfig.k.__doc__
    assert "λmax(Pc)·sup‖d‖" in _core.HybridConfig.k.__doc__
    assert "(n, n) [1/s]" in _core.IdentifierConfig.A.__doc__
    assert "[rad/s]" in _core.SinusoidReference.frequency.__doc__
    # read-only properties get theirs from the same table (document_fields)
    assert _core.ConstantReference.value.__doc__ == "q*: the set point, (n,) [rad]"
    assert "[s]" in _core.SampledReference.times.__doc__


def test_disturbance_frequencies_state_their_different_units():
    # the sine's frequency is angular, the random part's bandwidth is in Hz: both say so
    sine, bandwidth = (getattr(_core.Disturbance, n).__doc__
                       for n in ("sine_frequency", "random_bandwidth"))
    assert "[rad/s]" in sine and "not Hz" in sine
    assert "[Hz]" in bandwidth and "not rad/s" in bandwidth


def test_the_type_stubs_carry_the_field_docs():
    # `make stubs` copies the docstrings into the _core stub, where editors show them
    text = (Path(__file__).resolve().parents[2] / "python" / "neurocore" / "_core.pyi").read_text()
    for cls, name in ((_core.HybridConfig, "k"), (_core.IdentifierConfig, "A"),
                      (_core.Disturbance, "random_bandwidth"), (_core.SimConfig, "dt")):
        assert getattr(cls, name).__doc__ in text, f"{cls.__name__}.{name}: run make stubs"


def test_field_docs_of_the_joint_count_types_give_shapes_in_n_not_two():
    """The classes serve any joint count: their docs say (n,) and (n, n), never a two-joint
    shape (ArmParams, of the two-link arm only, aside)."""
    classes = [cls for cls in vars(_core).values() if isinstance(cls, type)
               and cls not in (_core.ArmParams, _core.TwoLinkArm)]
    docs = {f"{cls.__name__}.{name}": p.__doc__ or ""
            for cls in classes for name, p in properties(cls).items()}
    assert "SimConfig.q0" in docs and "Disturbance.constant" in docs and "ArmState.q" in docs
    bad = {k: d for k, d in docs.items() if "(2," in d or "(2, 2)" in d}
    assert not bad, bad
