"""One checked conversion (bindings/fields.hpp) takes every number, vector and matrix the bindings
receive from Python: a bool where a number is meant, a bool array, a masked array (whose mask
would be dropped) and a complex value (whose imaginary part would be dropped) are refused, with
an error naming the argument, for config fields, joint counts, the solvers and RobotArm's
arguments alike."""

import copy
import pickle
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from robot_support import needs_data

import neurocore as nc
from neurocore import _core

#: values no number may be: (value, what the test calls it)
NOT_A_NUMBER = [
    (True, "True"),
    (np.True_, "np.True_"),
    (1 + 0j, "complex"),
    (np.complex128(2.0), "np.complex128"),
    (np.ma.masked, "np.ma.masked"),
    (np.ma.masked_array(1.0, mask=False), "a 0-d masked array"),
]
NOT_A_VECTOR = [
    (np.array([True, False]), "a bool array"),
    ([True, False], "a list of bools"),
    (np.ma.masked_array([1.0, 2.0], mask=[False, True]), "a masked array"),
    (np.ma.masked_array([1.0, 2.0], mask=[False, False]), "a masked array, nothing masked"),
    (np.array([1.0, 2.0 + 1e-3j]), "a complex array"),
]
NOT_A_MATRIX = [
    (np.eye(2, dtype=bool), "a bool matrix"),
    (np.ma.masked_array(np.eye(2), mask=np.eye(2, dtype=bool)), "a masked matrix"),
    (np.eye(2) * (1 + 1j), "a complex matrix"),
]


@pytest.mark.parametrize("value", [v for v, _ in NOT_A_NUMBER],
                         ids=[n for _, n in NOT_A_NUMBER])
@pytest.mark.parametrize("cls, field", [
    (nc.SimConfig, "duration"), (nc.HybridConfig, "k"), (nc.ArmParams, "m1"),
    (nc.SimConfig, "log_every"), (nc.SimConfig, "seed"), (nc.SafetyConfig, "max_hold_ticks"),
])
def test_a_number_field_refuses_bools_complex_and_masks(cls, field, value):
    with pytest.raises(TypeError, match=f"{cls.__name__}.{field}: expected"):
        cls(**{field: value})
    config = cls()
    with pytest.raises(TypeError, match=f"{cls.__name__}.{field}"):
        setattr(config, field, value)
    assert getattr(config, field) == getattr(cls(), field)  # unchanged


def test_numbers_that_are_numbers_still_convert():
    assert nc.SimConfig(duration=np.float32(2.5)).duration == 2.5
    assert nc.SimConfig(duration=3).duration == 3.0
    assert nc.SimConfig(log_every=np.int64(7)).log_every == 7
    assert nc.HybridConfig(learning=np.True_).learning is True  # a bool field takes bools
    np.testing.assert_array_equal(nc.ArmParams(nu=np.array([1, 2], dtype=np.int32)).nu, [1, 2])


@pytest.mark.parametrize("value", [v for v, _ in NOT_A_VECTOR],
                         ids=[n for _, n in NOT_A_VECTOR])
def test_a_vector_field_refuses_bool_complex_and_masked_arrays(value):
    with pytest.raises(TypeError, match="ArmParams.nu"):
        nc.ArmParams(nu=value)
    with pytest.raises(TypeError, match="SimConfig.q0"):
        _core.SimConfig(2, q0=value)


@pytest.mark.parametrize("value", [v for v, _ in NOT_A_MATRIX],
                         ids=[n for _, n in NOT_A_MATRIX])
def test_a_matrix_field_refuses_bool_complex_and_masked_arrays(value):
    with pytest.raises(TypeError, match="HybridConfig.Qc"):
        nc.HybridConfig(Qc=value)


@pytest.mark.parametrize("n", [True, False, np.True_, 2.0, "2"])
def test_a_joint_count_is_an_integer_not_a_bool(n):
    for cls in (_core.HybridConfig, _core.PDConfig, _core.IdentifierConfig, _core.SimConfig):
        with pytest.raises(TypeError, match=f"{cls.__name__}.n_joints: expected an integer"):
            cls(n)


def test_scenario_paper_refuses_a_bool_duration():
    with pytest.raises(TypeError, match="SimConfig.duration"):
        nc.Scenario.paper(duration=True)


@pytest.mark.parametrize("value", ["5", True, None, [5.0]])
def test_settle_time_must_be_a_number_and_the_error_names_it(value):
    with pytest.raises(TypeError, match="Scenario.settle_time must be a number"):
        nc.Scenario(settle_time=value) if value is not None else _none_after_construction()


def _none_after_construction():
    s = nc.Scenario()
    s.settle_time = None
    s._check()


def test_a_string_settle_time_in_toml_names_the_field():
    with pytest.raises(TypeError, match="settle_time"):
        nc.Scenario.from_toml_string('settle_time = "5"\n')


@pytest.mark.parametrize("bad, what", [
    (np.eye(2) * (1 + 1e-9j), "complex"), (np.eye(2, dtype=bool), "bool"),
    (np.ma.masked_array(-np.eye(2), mask=np.eye(2, dtype=bool)), "masked"),
])
@pytest.mark.parametrize("argument", ["A", "R", "Q"])
def test_the_solvers_refuse_complex_bool_and_masked_matrices(argument, bad, what):
    good = {"A": -2 * np.eye(2), "R": np.eye(2), "Q": 1.5 * np.eye(2)}
    with pytest.raises(TypeError, match=f"solve_riccati.{argument}"):
        nc.solve_riccati(**{**good, argument: bad})
    if argument != "R":
        with pytest.raises(TypeError, match=f"solve_lyapunov.{argument}"):
            nc.solve_lyapunov(good["A"] if argument == "Q" else bad,
                              good["Q"] if argument == "A" else bad)
    with pytest.raises(TypeError, match=f"frequency_condition.{argument}"):
        nc.frequency_condition(**{**good, argument: bad})


def test_the_solvers_still_take_lists_and_integer_arrays():
    P = nc.solve_riccati([[-2]], np.array([[1]], dtype=np.int8), [[3.0]])
    assert P.shape == (1, 1) and P[0, 0] > 0
    # the wrong shape is a ValueError naming the argument, as for config fields
    with pytest.raises(ValueError, match="solve_riccati.A: expected a matrix"):
        nc.solve_riccati(np.zeros(3), np.eye(2), np.eye(2))


# RobotArm: the keywords of from_urdf and the arguments of its methods


@pytest.fixture(scope="module")
def ur5():
    return nc.robots.load("ur5")


@needs_data
@pytest.mark.parametrize("keywords, match", [
    (dict(friction=dict(nu=["a"] * 6)), r"friction\['nu'\]"),
    (dict(friction=dict(nu=[True] * 6)), r"friction\['nu'\]"),
    (dict(friction=dict(kappa=np.ones(6) * 1j)), r"friction\['kappa'\]"),
    (dict(friction=dict(epsilon="small")), r"friction\['epsilon'\]"),
    (dict(friction=dict(model=3)), r"friction\['model'\]"),
    (dict(friction=[0.1] * 6), "friction: expected a dict"),
    (dict(payload="heavy"), "payload"),
    (dict(payload=True), "payload"),
    (dict(payload=dict(mass="1")), r"payload\['mass'\]"),
    (dict(payload=dict(frame=3)), r"payload\['frame'\]"),
    (dict(payload=dict(offset=[0, 0])), r"payload\['offset'\]"),
    (dict(locked_joints="x"), "locked_joints"),
    (dict(locked_joints=[1, 2]), "locked_joints"),
    (dict(config="ur5"), "config"),
])
def test_from_urdf_names_the_bad_keyword(keywords, match):
    with pytest.raises((TypeError, ValueError), match=match) as caught:
        nc.robots.load("ur5", **keywords)
    assert "Unable to cast" not in str(caught.value)
    assert not isinstance(caught.value, RuntimeError) or isinstance(caught.value, ValueError)


@needs_data
def test_robot_methods_refuse_wrong_sizes_and_types_from_python(ur5):
    state = nc.ArmState(q=np.zeros(6), qd=np.zeros(6))
    with pytest.raises(ValueError, match="RobotArm.step.tau: expected 6 values, got 5"):
        ur5.step(state, np.zeros(5), 1e-3)
    with pytest.raises(TypeError, match="RobotArm.step.dt"):
        ur5.step(state, np.zeros(6), True)
    with pytest.raises(ValueError, match="RobotArm.step.state.q"):
        ur5.step(nc.ArmState(q=np.zeros(2), qd=np.zeros(2)), np.zeros(6), 1e-3)
    np.testing.assert_array_equal(state.q, np.zeros(6))  # nothing stepped
    with pytest.raises(TypeError, match="RobotArm.forward_dynamics.tau"):
        ur5.forward_dynamics(np.zeros(6), np.zeros(6), np.zeros(6) + 1j)
    with pytest.raises(TypeError, match="RobotArm.mass_matrix.q"):
        ur5.mass_matrix(np.ma.masked_array(np.zeros(6), mask=True))
    with pytest.raises(ValueError, match="RobotArm.gravity.q: expected 6 values, got 7"):
        ur5.gravity(np.zeros(7))
    with pytest.raises(ValueError, match="RobotArm.friction.qd"):
        ur5.friction(np.zeros(3))
    # the right sizes still run, and agree with each other: M q'' + rest = tau
    q, qd, tau = np.full(6, 0.1), np.full(6, 0.2), np.arange(6.0)
    qdd = ur5.forward_dynamics(q, qd, tau)
    np.testing.assert_allclose(ur5.inverse_dynamics(q, qd, qdd), tau, atol=1e-9)
    assert ur5.step(state, tau, 1e-3) == nc.Status.ok


# A tampered RobotArm pickle: rebuilt from what is checked, or refused


def _reload(arm, **attributes):
    cls_fn, args, (urdf, config, state) = arm.__reduce__()[:3]
    obj = cls_fn(*args)
    obj.__setstate__((urdf, config, {**state, **attributes}))
    return obj


@needs_data
def test_an_honest_robot_pickle_round_trips(ur5):
    again = pickle.loads(pickle.dumps(ur5))
    assert again == ur5 and again.urdf_path == ur5.urdf_path
    assert again._robot_name == "ur5"
    assert copy.copy(ur5) == ur5


@needs_data
def test_a_robot_pickle_claiming_another_urdf_or_robot_is_refused(ur5, tmp_path):
    with pytest.raises(ValueError, match="_urdf is not the URDF"):
        _reload(ur5, _urdf="<robot name='other'/>")
    other = tmp_path / "other.urdf"
    other.write_text(nc.robots.urdf_path("two_link").read_text())
    with pytest.raises(ValueError, match="holds another URDF"):
        _reload(ur5, _urdf_path=str(other))
    with pytest.raises(ValueError, match="claims to be 'panda'"):
        _reload(ur5, _robot_name="panda")
    with pytest.raises(ValueError, match="unknown robot name"):
        _reload(ur5, _robot_name="../../etc/passwd")
    with pytest.raises(ValueError, match="absolute path"):
        _reload(ur5, _urdf_path="relative.urdf")
    with pytest.raises(ValueError, match="pickle state"):
        type(ur5).__new__(type(ur5)).__setstate__(("<robot/>",))


@needs_data
def test_a_robot_pickle_naming_a_missing_file_keeps_no_path(ur5, tmp_path):
    arm = nc.RobotArm.from_urdf(nc.robots.urdf_path("ur5"))
    again = _reload(arm, _urdf_path=str(tmp_path / "gone.urdf"))
    assert again.urdf_path is None and again == arm  # built from the text, claims no file


def test_every_pickle_protocol_pickles_or_refuses_never_aborts():
    """Protocols 0 and 1 (and obj.__reduce__()) went through copyreg._reduce_ex, which aborted
    the process for every bound type; now each bound class reduces as protocol 2 does."""
    code = textwrap.dedent("""
        import pickle, neurocore as nc
        from neurocore import _core
        objects = [_core.SimConfig(), _core.HybridConfig(), _core.ArmParams(),
                   _core.SimConfig(3), _core.HybridConfig(3), _core.Status.torque_limited,
                   _core.Integrator.rk4, _core.PDController(), _core.TwoLinkArm(),
                   _core.SinusoidReference.paper()]
        try:
            objects.append(nc.robots.load("two_link"))
        except ImportError:
            pass
        for obj in objects:
            for protocol in range(pickle.HIGHEST_PROTOCOL + 1):
                try:
                    again = pickle.loads(pickle.dumps(obj, protocol=protocol))
                except TypeError as err:  # a type without a pickle state: refused
                    assert "pickle" in str(err), err
                    continue
                assert type(again) is type(obj)
                if type(obj).__eq__ is not object.__eq__:  # the types that compare by value
                    assert again == obj, (obj, protocol)
            try:
                obj.__reduce__()
            except TypeError as err:
                assert "cannot pickle" in str(err), err
        print("ok")
    """)
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert proc.returncode == 0 and proc.stdout.strip() == "ok", proc.stderr[-2000:]


# A pickle state reaches __setstate__ from any file: each part is converted as a field is and
# named when bad, never pybind11's "Unable to cast ... to C++ type '?'" (issue 30).
@pytest.mark.parametrize("cls, state, error, match", [
    ("SinusoidReference", ([1.0], [1.0], [0.0]), ValueError,
     r"SinusoidReference.__setstate__: expected a state \(amplitude, frequency, phase, offset\)"),
    ("SinusoidReference", ([1.0], [1.0], "x", [0.0]), TypeError,
     "SinusoidReference.__setstate__: phase: expected a vector"),
    ("ConstantReference", (), ValueError, r"expected a state \(q,\)"),
    ("ConstantReference", ([1j],), TypeError, "ConstantReference.__setstate__: q"),
    ("SampledReference", ([0.0, 1.0], "q"), TypeError, "SampledReference.__setstate__: q"),
    ("SampledReference", ([0.0, 1.0],), ValueError, r"expected a state \(t, q\)"),
    ("PointToPointReference", ([0.0], [1.0], 1.0), ValueError,
     r"expected a state \(start, goal, move_time, hold_time\)"),
    ("PointToPointReference", ([0.0], [1.0], "x", 0.0), TypeError,
     "PointToPointReference.__setstate__: move_time"),
])
def test_a_bad_reference_pickle_state_is_named(cls, state, error, match):
    obj = getattr(_core, cls).__new__(getattr(_core, cls))  # as pickle makes it
    with pytest.raises(error, match=match):
        obj.__setstate__(state)
