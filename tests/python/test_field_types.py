"""Types at the binding boundary: every config field converts what it is given itself, so that
wrong types and shapes raise errors naming the field, and the enums refuse values that are none
of their members (py::enum_ alone constructs any integer: Integrator(7) ran RK4)."""

import pickle

import numpy as np
import pytest

from neurocore import _core

CONFIGS = [_core.ArmParams, _core.ArmState, _core.IdentifierConfig, _core.SafetyConfig,
           _core.PDConfig, _core.HybridConfig, _core.Disturbance, _core.SimConfig,
           _core.ReferenceSample, _core.ControlOutput]
ENUMS = [_core.FrictionModel, _core.Integrator, _core.FaultTorque, _core.SwitchingLaw,
         _core.IdentifierStructure, _core.GainSource, _core.U1Regressor]


def fields_where(test):
    """(class, field name, default) of every config field whose default passes test."""
    return [pytest.param(cls, name, value, id=f"{cls.__name__}.{name}")
            for cls in CONFIGS for name, value in cls().__getstate__().items()
            if test(value) and name != "n_joints"]  # the joint count: test_joint_counts.py


FLOATS = fields_where(lambda v: isinstance(v, float))
ARRAYS = fields_where(lambda v: isinstance(v, np.ndarray))
INTS = fields_where(lambda v: isinstance(v, int) and not isinstance(v, bool))
BOOLS = fields_where(lambda v: isinstance(v, bool))


def test_the_field_lists_cover_every_kind():
    assert len(FLOATS) > 20 and len(ARRAYS) > 30 and len(INTS) == 6 and len(BOOLS) == 2


# --- numbers -----------------------------------------------------------------------------------


@pytest.mark.parametrize("bad", ["1.0", b"1", 1 + 0j, np.complex128(2.0), np.array([1.0]),
                                 None, [1.0]], ids=repr)
@pytest.mark.parametrize("cls, name, default", FLOATS)
def test_float_fields_refuse_non_real_values_naming_the_field(cls, name, default, bad):
    with pytest.raises(TypeError, match=rf"^{cls.__name__}\.{name}: expected a real number, got"):
        cls(**{name: bad})
    obj = cls()
    with pytest.raises(TypeError, match=rf"{cls.__name__}\.{name}"):
        setattr(obj, name, bad)  # attribute writes convert the same way
    assert getattr(obj, name) == default or np.isnan(default)


@pytest.mark.parametrize("cls, name, default", FLOATS)
def test_float_fields_take_ints_numpy_scalars_and_0d_arrays(cls, name, default):
    for good in (2, np.float32(2.0), np.int64(2), np.array(2.0)):
        obj = cls()
        setattr(obj, name, good)
        assert getattr(obj, name) == 2.0 and isinstance(getattr(obj, name), float)


def test_a_float_too_large_is_a_value_error():
    with pytest.raises(ValueError, match=r"ArmParams\.m1: .* is too large for a float"):
        _core.ArmParams(m1=2**2000)


@pytest.mark.parametrize("cls, name, default", INTS)
def test_integer_fields_refuse_floats_and_out_of_range_values(cls, name, default):
    for bad in (2.0, "3", np.float64(3.0), None):
        with pytest.raises(TypeError, match=rf"^{cls.__name__}\.{name}: expected an integer"):
            cls(**{name: bad})
    for bad in (-2**63 - 1, 2**64):
        with pytest.raises(ValueError, match=rf"^{cls.__name__}\.{name}: expected an integer in"):
            cls(**{name: bad})
    # a NumPy integer is an integer (default + 1 is valid for every one of them)
    assert getattr(cls(**{name: np.int64(default + 1)}), name) == default + 1


def test_a_negative_seed_is_a_value_error_naming_it():
    with pytest.raises(ValueError, match=r"SimConfig\.seed: expected an integer in \[0, .*got -1"):
        _core.SimConfig(seed=-1)


@pytest.mark.parametrize("cls, name, default", BOOLS)
def test_bool_fields_take_only_true_or_false(cls, name, default):
    for bad in (None, 0, 1, "yes", 0.0, np.array([True])):
        with pytest.raises(TypeError, match=rf"^{cls.__name__}\.{name}: expected True or False"):
            cls(**{name: bad})
    assert getattr(cls(**{name: np.bool_(not default)}), name) is (not default)


# --- vectors and matrices -------------------------------------------------------------------


def expected_size(default):
    return (f"{default.shape[0]} values" if default.ndim == 1
            else f"a {default.shape[0]}x{default.shape[1]} matrix")


@pytest.mark.parametrize("cls, name, default", ARRAYS)
def test_array_fields_refuse_strings_complex_and_objects(cls, name, default):
    for bad in (np.full(default.shape, "1"), default.astype(complex) + 1j,
                np.array(default.tolist(), dtype=object), "ab", None):
        with pytest.raises(TypeError, match=rf"^{cls.__name__}\.{name}: expected"):
            cls(**{name: bad})


@pytest.mark.parametrize("cls, name, default", ARRAYS)
def test_array_fields_name_the_expected_size(cls, name, default):
    size = expected_size(default)
    if default.ndim == 1:
        cases = [([1, 2, 3], "3"), ([1.0], "1"), ([[1, 2], [3, 4]], r"shape \(2, 2\)"),
                 (np.zeros((2, 1)), r"shape \(2, 1\)")]
    else:
        cases = [([1, 2], r"shape \(2,\)"), (np.eye(3).tolist(), r"shape \(3, 3\)"),
                 ([[1, 2], [3]], r"\[\[1, 2\], \[3\]\]")]
    # ArmState takes its joint count from a lone vector (test_arm_state.py): given the count,
    # a vector of another size is refused like any field's
    sized = {"n_joints": 2} if cls is _core.ArmState else {}
    for bad, got in cases:
        message = rf"^{cls.__name__}\.{name}: expected {size}, got {got}"
        with pytest.raises(ValueError, match=message):
            cls(**sized, **{name: bad})
        with pytest.raises(ValueError, match=message):
            setattr(cls(), name, bad)


@pytest.mark.parametrize("cls, name, default", ARRAYS)
def test_array_fields_take_lists_tuples_and_any_real_dtype(cls, name, default):
    for good in (default.tolist(), tuple(default.tolist()), default.astype(np.float32),
                 np.ones(default.shape, dtype=np.int64)):
        obj = cls()
        setattr(obj, name, good)  # (ones need not be valid: attribute writes are not checked)
        value = getattr(obj, name)
        assert value.dtype == np.float64 and value.shape == default.shape
        np.testing.assert_array_equal(value, np.asarray(good, dtype=float))


def test_the_example_message_of_the_issue():
    with pytest.raises(ValueError, match=r"^ArmParams\.nu: expected 2 values, got 3$"):
        _core.ArmParams(nu=[0.1, 0.2, 0.3])


# --- enums and nested configs ---------------------------------------------------------------


@pytest.mark.parametrize("enum", ENUMS, ids=lambda e: e.__name__)
def test_enums_refuse_values_that_are_no_member(enum):
    values = [int(m) for m in enum.__members__.values()]
    for m in enum.__members__.values():
        assert enum(int(m)) == m and pickle.loads(pickle.dumps(m)) == m
    for bad in (max(values) + 1, -1, 200):
        with pytest.raises(ValueError, match=rf"^{enum.__name__}\({bad}\): not a value of"):
            enum(bad)
        blank = enum.__new__(enum)
        with pytest.raises(ValueError, match=enum.__name__):
            blank.__setstate__(bad)  # what a crafted pickle would do


def test_the_status_flags_take_any_combination_of_their_bits_only():
    for value in range(32):
        assert int(_core.Status(value)) == value
    for bad in (32, 33, -1, 255):
        with pytest.raises(ValueError, match=r"bits that are no flag of Status"):
            _core.Status(bad)


@pytest.mark.parametrize("cls, name, default", fields_where(
    lambda v: type(v).__module__ == "neurocore._core"))
def test_enum_and_nested_fields_refuse_other_types_naming_the_field(cls, name, default):
    expected = type(default).__name__
    for bad in ("sign", 1, 1.0, None, object()):
        if isinstance(default, _core.Status) and isinstance(bad, int):
            continue  # a Status takes the int of its bits (test_status.py)
        with pytest.raises(TypeError, match=rf"^{cls.__name__}\.{name}: expected {expected}, got"):
            cls(**{name: bad})
