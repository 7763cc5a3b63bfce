"""The arm bindings mirror the C++ API (theory §2): dynamics against first principles,
validated keyword construction of ArmParams (test_values.py covers every config type as a value).
"""

import math

import numpy as np
import pytest

from neurocore import _core

RNG_SEED = 20240611
PAYLOAD = dict(m_load=0.7)  # a tip payload exercises the m_L terms of M, V and G


def random_states(n, seed=RNG_SEED):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        yield rng.uniform(-math.pi, math.pi, 2), rng.uniform(-3, 3, 2), rng.uniform(-5, 5, 2)


# --- independent first-principles formulas -------------------------------------------------


def energy_first_principles(p, q, qd):
    """Kinetic energy from the velocities of the centres of mass plus each cylinder's spin about its
    centre (I = m (r²/4 + l²/12)), and potential m g y summed; zero with both links horizontal.
    Built from geometry, not from the M of docs/theory.md, so it checks M, G and energy at once."""
    q1, q2 = q
    w1, w12 = qd[0], qd[0] + qd[1]
    # positions and velocities of the link-1 centre, link-2 centre and the tip
    y1 = p.l1 / 2 * math.sin(q1)
    v1 = p.l1 / 2 * w1 * np.array([-math.sin(q1), math.cos(q1)])
    elbow_v = p.l1 * w1 * np.array([-math.sin(q1), math.cos(q1)])
    y2 = p.l1 * math.sin(q1) + p.l2 / 2 * math.sin(q1 + q2)
    v2 = elbow_v + p.l2 / 2 * w12 * np.array([-math.sin(q1 + q2), math.cos(q1 + q2)])
    y_tip = p.l1 * math.sin(q1) + p.l2 * math.sin(q1 + q2)
    v_tip = elbow_v + p.l2 * w12 * np.array([-math.sin(q1 + q2), math.cos(q1 + q2)])
    I1 = p.m1 * (p.r1**2 / 4 + p.l1**2 / 12)
    I2 = p.m2 * (p.r2**2 / 4 + p.l2**2 / 12)
    kinetic = (0.5 * p.m1 * v1 @ v1 + 0.5 * I1 * w1**2 + 0.5 * p.m2 * v2 @ v2 + 0.5 * I2 * w12**2
               + 0.5 * p.m_load * v_tip @ v_tip)
    potential = p.g * (p.m1 * y1 + p.m2 * y2 + p.m_load * y_tip)
    return kinetic, potential


def theory_friction(p, qd):
    return np.asarray(p.nu) * qd + np.asarray(p.kappa) * np.sign(qd)


# --- dynamics --------------------------------------------------------------------------------


@pytest.mark.parametrize("params", [{}, PAYLOAD], ids=["paper", "payload"])
def test_energy_matches_first_principles(params):
    arm = _core.TwoLinkArm(_core.ArmParams(**params))
    for q, qd, _ in random_states(25):
        kinetic, potential = energy_first_principles(arm.params, q, qd)
        assert arm.kinetic_energy(q, qd) == pytest.approx(kinetic, rel=1e-13, abs=1e-13)
        assert arm.potential_energy(q) == pytest.approx(potential, rel=1e-13, abs=1e-13)
        assert arm.energy(q, qd) == pytest.approx(kinetic + potential, rel=1e-13, abs=1e-13)
    assert arm.potential_energy([0.0, 0.0]) == 0.0  # both links horizontal


@pytest.mark.parametrize("params", [{}, PAYLOAD], ids=["paper", "payload"])
def test_mass_matrix_symmetric_positive_definite(params):
    arm = _core.TwoLinkArm(_core.ArmParams(**params))
    for q2 in np.linspace(-2 * math.pi, 2 * math.pi, 73):
        M = arm.mass_matrix([0.3, q2])
        assert M.shape == (2, 2)
        assert M[0, 1] == M[1, 0]
        assert np.linalg.eigvalsh(M).min() > 0.1  # well away from singular for the paper arm


@pytest.mark.parametrize("params", [{}, PAYLOAD], ids=["paper", "payload"])
def test_gravity_is_gradient_of_potential_and_Mdot_minus_2V_skew(params):
    arm = _core.TwoLinkArm(_core.ArmParams(**params))
    h = 1e-6
    for q, qd, _ in random_states(10):
        grad = [(arm.potential_energy(q + h * e) - arm.potential_energy(q - h * e)) / (2 * h)
                for e in np.eye(2)]
        np.testing.assert_allclose(arm.gravity(q), grad, rtol=1e-7, atol=1e-7)
        # M depends on q2 only: M' = ∂M/∂q2 q2'
        M_dot = (arm.mass_matrix(q + [0, h]) - arm.mass_matrix(q - [0, h])) / (2 * h) * qd[1]
        N = M_dot - 2 * arm.coriolis_matrix(q, qd)
        np.testing.assert_allclose(N + N.T, 0, atol=1e-7)


def test_inverse_then_forward_dynamics_round_trip():
    arm = _core.TwoLinkArm(_core.ArmParams(**PAYLOAD))
    for q, qd, qdd in random_states(50):
        tau = arm.inverse_dynamics(q, qd, qdd)
        np.testing.assert_allclose(arm.forward_dynamics(q, qd, tau), qdd, rtol=0, atol=1e-12)
        # and the terms are the ones docs/theory.md section 2 names
        expected = (arm.mass_matrix(q) @ qdd + arm.coriolis_matrix(q, qd) @ qd + arm.gravity(q)
                    + theory_friction(arm.params, qd))
        np.testing.assert_allclose(tau, expected, rtol=1e-14, atol=1e-12)


def test_friction_sign_model_has_sign_zero_equal_zero():
    arm = _core.TwoLinkArm()
    np.testing.assert_array_equal(arm.friction([0.0, 0.0]), [0.0, 0.0])
    np.testing.assert_allclose(arm.friction([2.0, -1e-12]), [0.4 * 2 + 0.8, -0.4e-12 - 0.8])
    smooth = _core.TwoLinkArm(_core.ArmParams(friction_model=_core.FrictionModel.smooth,
                                              friction_epsilon=0.1))
    np.testing.assert_allclose(smooth.friction([0.05, -1.0]),
                               [0.4 * 0.05 + 0.8 * math.tanh(0.5), -0.4 - 0.8 * math.tanh(10)])


def test_rk4_step_matches_hand_rk4_and_modifies_state_in_place():
    arm = _core.TwoLinkArm()
    q, qd, tau, dt = np.array([0.2, -0.4]), np.array([1.0, 0.5]), np.array([3.0, -1.0]), 1e-3

    def f(x):
        return np.concatenate([x[2:], arm.forward_dynamics(x[:2], x[2:], tau)])

    x = np.concatenate([q, qd])
    k1 = f(x)
    k2 = f(x + dt / 2 * k1)
    k3 = f(x + dt / 2 * k2)
    k4 = f(x + dt * k3)
    expected = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    state = _core.ArmState(q=q, qd=qd)
    assert arm.step(state, tau, dt) == _core.Status.ok
    np.testing.assert_allclose(np.concatenate([state.q, state.qd]), expected, rtol=0, atol=1e-15)

    euler = _core.ArmState(q=q, qd=qd)
    arm.step(euler, tau, dt, _core.Integrator.semi_implicit_euler)
    qd_next = qd + dt * arm.forward_dynamics(q, qd, tau)
    np.testing.assert_allclose(euler.qd, qd_next, atol=1e-15)
    np.testing.assert_allclose(euler.q, q + dt * qd_next, atol=1e-15)


def test_step_with_non_finite_torque_keeps_the_state():
    arm = _core.TwoLinkArm()
    state = _core.ArmState(q=[0.1, 0.2], qd=[0.3, 0.4])
    for tau in ([math.nan, 0.0], [0.0, math.inf]):
        assert arm.step(state, tau, 1e-3) == _core.Status.plant_fault
        np.testing.assert_array_equal(state.q, [0.1, 0.2])
        np.testing.assert_array_equal(state.qd, [0.3, 0.4])


# --- construction and validation ------------------------------------------------------------


@pytest.mark.parametrize("field,value", [
    ("m1", -1.0), ("m2", 0.0), ("l1", math.nan), ("l2", math.inf), ("r1", -0.5), ("r2", 0.0),
    ("m_load", -1e-9), ("g", -9.81), ("nu", [0.4, -0.1]), ("kappa", [math.nan, 0.8]),
    ("friction_epsilon", 0.0),
])
def test_arm_params_reject_bad_values_naming_the_field(field, value):
    with pytest.raises(ValueError, match=rf"ArmParams\.{field}\b"):
        _core.ArmParams(**{field: value})


def test_config_error_is_a_value_error_and_validate_rechecks():
    assert issubclass(_core.ConfigError, ValueError)
    with pytest.raises(_core.ConfigError, match="m1"):
        _core.ArmParams(m1=-1)
    p = _core.ArmParams()
    p.m1 = -1.0  # attribute writes are not checked; validate() and use are
    with pytest.raises(ValueError, match=r"ArmParams\.m1 .*-1"):
        p.validate()
    with pytest.raises(ValueError, match=r"ArmParams\.m1"):
        _core.TwoLinkArm(p)


def test_unknown_keyword_and_positional_arguments_raise_type_error():
    with pytest.raises(TypeError, match="unexpected keyword argument 'mass'"):
        _core.ArmParams(mass=1.0)
    with pytest.raises(TypeError):
        _core.ArmParams(1.0)
    with pytest.raises(TypeError):
        _core.ArmParams(m1="heavy")


@pytest.mark.parametrize("bad", [[1.0, 2.0, 3.0], [1.0], np.zeros((2, 2)), "ab", None])
def test_wrong_shape_arrays_raise(bad):
    arm = _core.TwoLinkArm()
    with pytest.raises((TypeError, ValueError), match=r"ArmParams\.nu: expected 2 values"):
        _core.ArmParams(nu=bad)
    with pytest.raises((TypeError, ValueError)):
        arm.mass_matrix(bad)
    with pytest.raises((TypeError, ValueError)):
        arm.forward_dynamics([0.0, 0.0], bad, [0.0, 0.0])
    with pytest.raises((TypeError, ValueError)):
        arm.step(_core.ArmState(), bad, 1e-3)


def test_arm_exposes_its_params():
    arm = _core.TwoLinkArm(_core.ArmParams(m2=1.5, nu=[0.1, 0.2]))
    assert arm.params.m2 == 1.5
    np.testing.assert_array_equal(arm.params.nu, [0.1, 0.2])
    assert "m2=1.5" in repr(arm)


def test_paper_reference_is_sin_cos():
    for t in (0.0, 0.4, 2.0):
        r = _core.SinusoidReference.paper().sample(t)
        np.testing.assert_allclose(r.q, [math.sin(t), math.cos(t)], atol=1e-15)
        np.testing.assert_allclose(r.qd, [math.cos(t), -math.sin(t)], atol=1e-15)
        np.testing.assert_allclose(r.qdd, [-math.sin(t), -math.cos(t)], atol=1e-15)


def core_stub():
    """The parsed stub of neurocore._core, python/neurocore/_core.pyi, regenerated by
    `make stubs`."""
    import ast
    from pathlib import Path

    stub = Path(_core.__file__).with_name("_core.pyi")
    if not stub.exists():  # editable installs serve the stub from the source tree
        stub = Path(__file__).resolve().parents[2] / "python" / "neurocore" / stub.name
    return ast.parse(stub.read_text())


def test_type_stubs_cover_the_extension():
    # a binding added without `make stubs` fails
    import ast

    tree = core_stub()
    declared = {n.name for n in tree.body if isinstance(n, (ast.ClassDef, ast.FunctionDef))}
    declared |= {a.name for n in tree.body if isinstance(n, ast.ImportFrom) for a in n.names}
    public = {n for n in dir(_core) if not n.startswith("_")}
    assert public <= declared, sorted(public - declared)


def test_type_stubs_give_config_constructors_their_fields():
    # `make stubs` writes one keyword-only parameter per field (bindings/stub_signatures.py),
    # after the joint count for the configs built with one
    import ast

    classes = {n.name: n for n in core_stub().body if isinstance(n, ast.ClassDef)}
    checked = sized = 0
    for name, node in classes.items():
        cls = getattr(_core, name)
        if "field values by keyword" not in (cls.__init__.__doc__ or "") and \
                "Keyword construction" not in (cls.__init__.__doc__ or ""):
            continue  # not a config type
        init = next(f for f in node.body if isinstance(f, ast.FunctionDef)
                    and f.name == "__init__")
        fields = cls().__getstate__()
        has_joints = fields.pop("n_joints", None) is not None
        assert [a.arg for a in init.args.kwonlyargs] == list(fields), name
        assert [a.arg for a in init.args.args] == (["self", "n_joints"] if has_joints
                                                   else ["self"]), name
        checked += 1
        sized += has_joints
    # ArmParams, ModelErrors; ArmState, the eight joint-count templates and the four model-based
    # baselines (PD + gravity, PID + gravity, computed torque, Slotine-Li)
    assert checked >= 12 and sized == 13


def test_mypy_catches_a_misspelt_config_field(tmp_path):
    pytest.importorskip("mypy")
    import subprocess
    import sys

    script = tmp_path / "user.py"
    script.write_text("import neurocore as nc\nnc.ArmParams(mload=1.0)\nnc.ArmParams(m_load=1.0)\n")
    done = subprocess.run([sys.executable, "-m", "mypy", "--no-incremental", "--cache-dir",
                           str(tmp_path / "cache"), str(script)], capture_output=True, text=True)
    assert 'Unexpected keyword argument "mload" for "ArmParams"' in done.stdout, done.stdout
    assert done.stdout.count("error:") == 1  # the correct spelling passes
