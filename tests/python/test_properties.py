"""Property tests on the Python API: whatever is passed in (NaN, inf, huge floats, wrong shapes,
wrong types), construction either raises ValueError/TypeError naming the bad field and what it
got, or gives an object that works (the arm, identifier, controller or simulator it configures
runs a step with finite results), and the per-tick calls give finite results (a controller's
torque is always finite)."""

import copy
import math
import pickle
import re

import numpy as np
import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from neurocore import _core

SETTINGS = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
REJECTED = (ValueError, TypeError)

# --- value strategies ----------------------------------------------------------------------

any_float = st.floats(allow_nan=True, allow_infinity=True)
huge = st.sampled_from([1e300, -1e300, 1e308, -1e308, 5e-324, math.nan, math.inf, -math.inf])
plausible = st.floats(-10, 10, allow_nan=False)
float_like = st.one_of(plausible, plausible.map(abs), any_float, huge)
garbage = st.one_of(st.none(), st.text(max_size=3), st.booleans(), st.integers(-2**70, 2**70),
                    st.lists(any_float, max_size=3), st.just([[1.0, 2.0], [3.0]]),
                    hnp.arrays(np.float64, hnp.array_shapes(min_dims=0, max_dims=3, max_side=3),
                               elements=any_float))


def array_of(shape):
    elements = st.one_of(plausible, plausible.map(abs), any_float, huge)
    return st.one_of(hnp.arrays(np.float64, shape, elements=elements),
                     hnp.arrays(np.float64, shape, elements=elements).map(lambda a: a.tolist()))


def field_values(default):
    """Values for one field: mostly of the right kind (so that valid objects come up often),
    sometimes of the wrong kind."""
    if isinstance(default, bool):
        right = st.booleans()
    elif isinstance(default, int):
        right = st.one_of(st.integers(0, 100), st.integers(-2**70, 2**70))
    elif isinstance(default, float):
        right = st.one_of(st.just(default), float_like)
    elif isinstance(default, np.ndarray):
        right = st.one_of(st.just(default), array_of(default.shape),
                          (st.just(default) if default.ndim == 1 else
                           plausible.map(lambda x, d=default: d + x * np.eye(2))))
    elif hasattr(type(default), "__members__"):  # a pybind11 enum
        right = st.sampled_from(list(type(default).__members__.values()))
    else:  # a nested config: its default, or one built from random fields
        right = st.one_of(st.just(default), valid_config(type(default)))
    return st.one_of(right, right, right, garbage)


def kwargs_for(cls):
    """Up to three fields set, so that valid objects come up as often as rejected ones."""
    fields = cls().__getstate__()
    fields.pop("n_joints", None)  # two joints, as the steps below: test_joint_counts.py sizes
    names = st.lists(st.sampled_from(sorted(fields)), max_size=3, unique=True)
    return names.flatmap(lambda chosen: st.fixed_dictionaries(
        {name: field_values(fields[name]) for name in chosen}))


def build(cls, kwargs):
    """Construct, allowing only ValueError or TypeError; None when rejected."""
    try:
        return cls(**kwargs)
    except REJECTED:
        return None


def config_or_none(cls):
    return kwargs_for(cls).map(lambda kw: build(cls, kw))


def valid_config(cls):
    """A random valid instance, to use as a nested field or to build a controller from: a
    rejected draw is replaced by the default (no filtering, so no health-check failures)."""
    return config_or_none(cls).map(lambda obj: cls() if obj is None else obj)


CONFIG_TYPES = [_core.ArmParams, _core.IdentifierConfig, _core.HybridConfig, _core.PDConfig,
                _core.SafetyConfig, _core.SimConfig, _core.Disturbance]
FIELD = re.compile(r"\b(" + "|".join(c.__name__ for c in CONFIG_TYPES) + r")((?:\.\w+)+)")


def named_field(message):
    """The field an error message names ("HybridConfig.safety.torque_limit"), when it is one of
    the config types' real fields, else None."""
    match = FIELD.search(message)
    if match is None:
        return None
    value = getattr(_core, match.group(1))()
    for part in match.group(2).split(".")[1:]:
        state = value.__getstate__() if hasattr(value, "validate") else {}
        if part not in state:
            return None
        value = state[part]
    return match.group(0)


def assert_rejection_names_a_field(err):
    message = str(err)
    assert named_field(message), f"{type(err).__name__} names no field: {message}"
    assert "got" in message, f"{type(err).__name__} does not say what it got: {message}"


Q, QD = np.array([0.1, -0.2]), np.array([0.5, 0.3])
REF = _core.ReferenceSample(q=[0.0, 1.0], qd=[1.0, 0.0], qdd=[0.0, -1.0])


def assert_runs_a_step(obj):
    """Builds what the config configures and runs one step: the outputs are finite."""
    if isinstance(obj, _core.ArmParams):
        x = _core.ArmState(q=Q, qd=QD)
        status = _core.TwoLinkArm(obj).step(x, [1.0, -1.0], 1e-4)
        assert status in (_core.Status.ok, _core.Status.plant_fault)
        assert np.all(np.isfinite(x.q)) and np.all(np.isfinite(x.qd))
        return
    if isinstance(obj, (_core.SimConfig, _core.Disturbance)):
        sim = obj if isinstance(obj, _core.SimConfig) else _core.SimConfig(disturbance=obj)
        sim = copy.copy(sim)
        sim.duration = 3 * sim.dt  # three ticks are enough to run every part of the loop
        log = _core.simulate(sim, _core.TwoLinkArm(), _core.PDController(),
                             _core.SinusoidReference.paper())
        assert log.samples >= 1 and np.all(np.isfinite(log.tau))
        assert log.diverged or np.all(np.isfinite(log.q))
        return
    if isinstance(obj, _core.IdentifierConfig):
        try:
            ident = _core.DnnIdentifier(obj)
        except ValueError as err:  # a combination of fields the gain's equation cannot solve
            assert re.match(r"solve_(riccati|lyapunov): ", str(err)), str(err)
            return
        ident.step(Q, QD, [1.0, -1.0], 1e-4)
        assert np.all(np.isfinite(ident.xhat)) and np.all(np.isfinite(ident.W))
        return
    if isinstance(obj, _core.SafetyConfig):
        obj = _core.PDConfig(safety=obj)
    if isinstance(obj, _core.PDConfig):
        controller = _core.PDController(obj)
    else:
        try:
            controller = _core.HybridController(obj)
        except ValueError as err:
            assert re.match(r"solve_(riccati|lyapunov): ", str(err)), str(err)
            return
    out = controller.step(Q, QD, REF, 1e-4)
    assert np.all(np.isfinite(out.tau))
    assert np.all(np.abs(out.tau) <= obj.safety.torque_limit)


@pytest.mark.parametrize("cls", CONFIG_TYPES, ids=lambda c: c.__name__)
@SETTINGS
@given(data=st.data())
def test_every_draw_is_refused_naming_a_field_or_builds_a_working_object(cls, data):
    kwargs = data.draw(kwargs_for(cls))
    try:
        obj = cls(**kwargs)
    except REJECTED as err:
        event(f"rejected: {type(err).__name__}")
        assert_rejection_names_a_field(err)
        return
    event("valid")
    for name, value in obj.__getstate__().items():  # nothing invalid got past validation
        if isinstance(value, (float, np.ndarray)):
            assert not np.any(np.isnan(value)), name
    assert pickle.loads(pickle.dumps(obj)) == obj
    assert_runs_a_step(obj)


@pytest.mark.parametrize("kwargs", [
    dict(D_sigma=[[0.0, 0.0], [0.0, math.nan]]), dict(K=[[math.inf, 0.0], [0.0, 1.0]]),
    dict(gain_source=_core.GainSource.solved, K_bar=[[math.nan, 0.0], [0.0, 1.0]]),
])
def test_unused_gain_fields_are_validated_too(kwargs):
    with pytest.raises(ValueError, match=f"IdentifierConfig.{list(kwargs)[-1]}"):
        _core.IdentifierConfig(**kwargs)


# --- the arm --------------------------------------------------------------------------------


vec2 = array_of((2,))


moderate = st.floats(1e-2, 1e2)
state = hnp.arrays(np.float64, (2,), elements=st.floats(-1e3, 1e3))


@SETTINGS
@given(m1=moderate, m2=moderate, l1=moderate, l2=moderate, r1=moderate, r2=moderate,
       m_load=st.floats(0, 1e2), q=state, qd=state, tau=state)
def test_arm_methods_are_finite_and_consistent_on_finite_inputs(m1, m2, l1, l2, r1, r2, m_load,
                                                                 q, qd, tau):
    arm = _core.TwoLinkArm(_core.ArmParams(m1=m1, m2=m2, l1=l1, l2=l2, r1=r1, r2=r2,
                                           m_load=m_load))
    M = arm.mass_matrix(q)
    assert np.all(np.isfinite(M)) and M[0, 1] == M[1, 0] and np.linalg.eigvalsh(M).min() > 0
    for value in (arm.coriolis_matrix(q, qd), arm.gravity(q), arm.friction(qd),
                  arm.forward_dynamics(q, qd, tau), arm.inverse_dynamics(q, qd, tau),
                  arm.energy(q, qd)):
        assert np.all(np.isfinite(value))
    assert arm.kinetic_energy(q, qd) >= 0


arm_input = st.one_of(vec2, garbage)


@SETTINGS
@given(q=arm_input, qd=arm_input, tau=arm_input, dt=st.one_of(float_like, garbage))
def test_arm_step_raises_type_error_or_keeps_a_finite_state(q, qd, tau, dt):
    arm = _core.TwoLinkArm()
    x = _core.ArmState(q=[0.1, -0.2], qd=[0.5, 0.3])
    try:
        status = arm.step(x, tau, dt)
    except TypeError:
        return
    assert status in (_core.Status.ok, _core.Status.plant_fault)
    assert np.all(np.isfinite(x.q)) and np.all(np.isfinite(x.qd))
    # the dynamics functions accept the same inputs: wrong shapes and types raise TypeError
    for call in (lambda: arm.mass_matrix(q), lambda: arm.forward_dynamics(q, qd, tau)):
        try:
            call()
        except TypeError:
            pass


# --- controllers ----------------------------------------------------------------------------


def reference_samples():
    def sample(q, qd, qdd):
        return _core.ReferenceSample(q=q, qd=qd, qdd=qdd)
    return st.one_of(st.just(_core.ReferenceSample()),
                     st.builds(sample, sane_vec2, sane_vec2, sane_vec2),
                     st.builds(sample, vec2, vec2, vec2))


sane_vec2 = hnp.arrays(np.float64, (2,), elements=st.floats(-5, 5))
measurement = st.one_of(sane_vec2, sane_vec2, sane_vec2, vec2, garbage)
period = st.one_of(st.just(1e-4), st.floats(1e-6, 1e-2), float_like, garbage)


def controllers():
    def make_hybrid(cfg):
        try:
            return _core.HybridController(cfg)
        except ValueError:  # e.g. a Riccati equation without solution for a solved gain
            return None
    hybrid = valid_config(_core.HybridConfig).map(make_hybrid)
    pd = valid_config(_core.PDConfig).map(_core.PDController)
    return st.one_of(st.just(None), hybrid, pd).map(
        lambda c: _core.HybridController() if c is None else c)


@SETTINGS
@given(ctl=controllers(), ticks=st.lists(
    st.tuples(measurement, measurement, reference_samples(), period), min_size=1, max_size=8))
def test_controller_torque_is_always_finite(ctl, ticks):
    for q, qd, ref, dt in ticks:
        try:
            out = ctl.step(q, qd, ref, dt)
        except TypeError:  # not a vector
            event("TypeError")
            continue
        except ValueError as err:  # a vector of another size, refused naming it
            assert re.match(r"^(q|qd): expected 2 values, got \d+$", str(err)), str(err)
            event("ValueError")
            continue
        event(str(out.status))
        assert np.all(np.isfinite(out.tau)), (q, qd, dt, out.tau)
        limit = ctl.config.safety.torque_limit
        assert np.all(np.abs(out.tau) <= limit)
        ident = getattr(ctl, "identifier", None)
        if ident is not None:  # the identifier never leaves its bounds
            assert np.all(np.isfinite(ident.xhat)) and np.all(np.isfinite(ident.W))
            assert np.abs(ident.xhat).max() <= ident.config.xhat_bound
            assert np.linalg.norm(ident.W) <= ident.config.w_bound


# --- solve_riccati ----------------------------------------------------------------------------


def square(n):
    return st.one_of(hnp.arrays(np.float64, (n, n), elements=plausible),
                     hnp.arrays(np.float64, (n, n), elements=st.one_of(plausible, huge)))


def gram(a):
    with np.errstate(all="ignore"):  # huge entries overflow to inf: inputs the solver must reject
        return a @ a.T / a.shape[0]


def symmetric(n):
    return square(n).map(gram)


def hurwitz(a):
    """Shifted by its absolute row-sum bound, so every Gershgorin disc is in the left half plane."""
    with np.errstate(all="ignore"):
        return a - (np.abs(a).sum() + 1) * np.eye(a.shape[0])


@st.composite
def riccati_inputs(draw):
    n = draw(st.integers(1, 4))
    m = draw(st.sampled_from([n, n, n, n + 1, 0]))
    if draw(st.booleans()):  # likely solvable: very stable A, small R, Q > 0
        sane = hnp.arrays(np.float64, (n, n), elements=plausible)
        return (draw(sane.map(hurwitz)), draw(sane.map(lambda a: 0.01 * gram(a))),
                draw(sane.map(lambda a: gram(a) + np.eye(n))))
    A = draw(st.one_of(square(n), square(n).map(hurwitz)))
    R = draw(st.one_of(symmetric(n), symmetric(n).map(lambda a: 0.1 * a), square(m)))
    Q = draw(st.one_of(symmetric(n), square(n), square(m)))
    return A, R, Q


@SETTINGS
@given(args=st.one_of(riccati_inputs(), st.tuples(garbage, garbage, garbage)))
def test_solve_riccati_raises_or_returns_the_stabilizing_solution(args):
    A, R, Q = args
    try:
        P = _core.solve_riccati(A, R, Q)
    except REJECTED:
        event("rejected")
        return
    event("solved")
    A, R, Q = (np.asarray(x, dtype=float) for x in args)
    assert P.shape == A.shape and np.all(np.isfinite(P))
    assert _core.riccati_residual(A, R, Q, P) < 1e-10
    assert np.abs(P - P.T).max() <= 1e-14 * np.abs(P).max()
    # positive definite relative to its scale (a singular P is rejected, see below)
    assert np.linalg.eigvalsh(P).min() > 0
    assert np.linalg.eigvals(A + R @ P).real.max() < 0


def test_solve_riccati_rejects_a_singular_solution_consistently():
    rng = np.random.default_rng(0)
    for v in rng.uniform(0.1, 3, 300):
        with pytest.raises(ValueError, match="not positive definite"):
            _core.solve_riccati(-np.eye(2), np.zeros((2, 2)), np.full((2, 2), v))
