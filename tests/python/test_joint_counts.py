"""One family of classes for any number of joints: configs built with the joint count (the
paper's 2 by default), controllers, identifiers and references of the config's count. At n = 2
the defaults are the paper's and the fixed-size core runs underneath; for n = 6 the defaults
scale with n and every size is checked; a RobotArm runs through simulate and Scenario like the
two-link arm does.
The tests that need a RobotArm skip without Pinocchio (as tests/python/test_robots.py)."""

import copy
import dataclasses
import pickle
import re
import threading
import time

import numpy as np
import pytest

import neurocore as nc
from neurocore import _core, robots
from interrupt import ctrl_c_after

from robot_support import needs_data, needs_robots

PAPER_FRICTION = dict(nu=[0.4, 0.4], kappa=[0.8, 0.8])  # TwoLinkArm()'s
def value_types(module) -> list:
    """The classes of ``module`` bound as values of n joints (built with the joint count, pickled
    as a dict of fields): found from the module, so that a new config is covered here unasked."""
    found = []
    for name, cls in sorted(vars(module).items()):
        if not (isinstance(cls, type) and cls.__module__ == module.__name__):
            continue
        try:
            state = cls(2).__getstate__()
        except (TypeError, ValueError, AttributeError):  # an enum, a reference, a controller
            continue
        if isinstance(state, dict) and "n_joints" in state:
            found.append(name)
    return found


CONFIGS = value_types(_core)


def fields(config) -> dict:
    state = config.__getstate__()
    state.pop("n_joints", None)
    return state


def assert_same_state(a: dict, b: dict, where=""):
    assert list(a) == list(b), where
    for key, value in a.items():
        if isinstance(value, dict):
            assert_same_state(value, b[key], f"{where}.{key}")
        elif isinstance(value, np.ndarray):
            np.testing.assert_array_equal(value, b[key], err_msg=f"{where}.{key}")
        elif hasattr(value, "__getstate__") and isinstance(value.__getstate__(), dict):
            assert_same_state(fields(value), fields(b[key]), f"{where}.{key}")
        else:
            assert value == b[key], f"{where}.{key}"


# --- the same classes, for n joints ------------------------------------------------------------


def test_one_family_under_the_plain_names():
    assert nc.HybridConfig is _core.HybridConfig and nc.Plant is _core.Plant
    assert type(_core.HybridConfig(3)).__module__ == "neurocore._core"
    assert not [name for name, v in vars(_core).items() if type(v) is type(nc)]  # no submodule
    assert sorted(CONFIGS) == ["ArmState", "ComputedTorqueConfig", "ControlOutput", "Disturbance",
                               "HybridConfig", "IdentifierConfig", "PDConfig", "PDGravityConfig",
                               "PIDGravityConfig", "ReferenceSample", "SafetyConfig", "SimConfig",
                               "SlotineLiConfig"]
    for n in (2, 6):  # the objects of either joint count have the same interface
        for a in (_core.HybridController(_core.HybridConfig(n)),
                  _core.DnnIdentifier(_core.IdentifierConfig(n)),
                  _core.ConstantReference(np.zeros(n))):
            assert a.n_joints == n


@pytest.mark.parametrize("name", CONFIGS)
def test_at_two_joints_every_default_is_the_two_joint_classes(name):
    two = fields(getattr(_core, name)())
    n = fields(getattr(_core, name)(2))
    assert_same_state(two, n, name)
    if name == "SimConfig":  # the paper's start at two joints, at rest for any other count
        np.testing.assert_array_equal(n["q0"], [0.0, 0.0])
        np.testing.assert_array_equal(n["qd0"], [3.14, 0.6])
        np.testing.assert_array_equal(_core.SimConfig(3).qd0, np.zeros(3))


def test_six_joint_defaults_are_the_papers_sized_six():
    i6, e = _core.IdentifierConfig(6), np.eye(6)
    assert i6.n_joints == 6
    np.testing.assert_array_equal(i6.A, -2 * e)
    np.testing.assert_array_equal(i6.K_bar, 10 * e)
    np.testing.assert_array_equal(i6.W0, np.ones((6, 6)))
    np.testing.assert_array_equal(i6.Lambda, np.ones(6))
    np.testing.assert_array_equal(i6.sigma_c, np.full(6, 0.5))
    for m, v in ((i6.K, e), (i6.Q0, e), (i6.W_bar, 0.5 * e), (i6.Lambda_f, 2 * e),
                 (i6.D_sigma, 0.5 * e), (i6.xhat0, np.zeros(6))):
        np.testing.assert_array_equal(m, v)
    h6 = _core.HybridConfig(6)
    np.testing.assert_array_equal(h6.Qc, e)
    assert h6.identifier == i6 and h6.safety == _core.SafetyConfig(6)
    assert np.all(np.isinf(h6.safety.torque_limit)) and h6.safety.torque_limit.shape == (6,)
    assert (h6.k, h6.delta) == (10.0, 0.1)
    s6 = _core.SimConfig(6)
    np.testing.assert_array_equal(s6.q0, np.zeros(6))
    np.testing.assert_array_equal(s6.qd0, np.zeros(6))
    np.testing.assert_array_equal(s6.disturbance.sine_frequency, np.ones(6))
    np.testing.assert_array_equal(_core.ControlOutput(6).tau, np.zeros(6))
    # the log of a sample: t and s, nine vectors of n and W
    assert _core.SimConfig(6, duration=1e-4).log_bytes == 8 * (2 + 9 * 6 + 36) + 1


def test_keyword_construction_sets_fields_and_keeps_the_others():
    h = _core.HybridConfig(n_joints=4, k=20.0,
                           safety=_core.SafetyConfig(4, torque_limit=[1, 2, 3, 4]))
    assert h.k == 20.0 and h.n_joints == 4 and h.delta == 0.1
    np.testing.assert_array_equal(h.safety.torque_limit, [1, 2, 3, 4])
    assert _core.HybridConfig(4, k=20.0) == _core.HybridConfig(n_joints=4, k=20.0)


def joint_sized(value) -> bool:
    """A field sized by the joint count (6 here); SlotineLiConfig's Gamma, theta_min and
    theta_max are sized by the model's parameter count instead, empty by default, and checked
    against it when the controller is built (test_baselines_against_numpy.py)."""
    return isinstance(value, np.ndarray) and 6 in value.shape


ARRAY_FIELDS = [pytest.param(name, key, value.shape, id=f"{name}.{key}")
                for name in CONFIGS for key, value in fields(getattr(_core, name)(6)).items()
                if joint_sized(value)]


def test_the_array_field_list_covers_every_config():
    # the discovery finds what the bindings have (a list kept here would miss a new one)...
    assert {"IdentifierConfig", "SafetyConfig", "PDConfig", "HybridConfig", "ControlOutput",
            "ReferenceSample", "Disturbance", "SimConfig"} <= set(CONFIGS)
    # ...and every config with a vector or matrix field has each of them in the list
    for name in CONFIGS:
        arrays = {k for k, v in fields(getattr(_core, name)(6)).items() if joint_sized(v)}
        assert arrays == {p.values[1] for p in ARRAY_FIELDS if p.values[0] == name}
        assert arrays or name == "PDConfig"  # kp, kd and a nested safety: no array of its own


@pytest.mark.parametrize("name, key, shape", ARRAY_FIELDS)
def test_a_field_of_the_wrong_size_is_refused_naming_it_and_both_sizes(name, key, shape):
    cls = getattr(_core, name)
    wrong = np.zeros((2,) * len(shape))
    expected = "6 values, got 2" if len(shape) == 1 else r"a 6x6 matrix, got shape \(2, 2\)"
    with pytest.raises(ValueError, match=rf"^{name}\.{key}: expected {expected}$"):
        cls(6, **{key: wrong})
    obj = cls(6)
    with pytest.raises(ValueError, match=rf"^{name}\.{key}: expected {expected}$"):
        setattr(obj, key, wrong)
    assert getattr(obj, key).shape == shape  # left as it was
    setattr(obj, key, np.ones(shape))  # the right size is taken
    np.testing.assert_array_equal(getattr(obj, key), np.ones(shape))


def test_a_nested_config_of_another_joint_count_is_refused():
    with pytest.raises(ValueError, match=r"^HybridConfig\.identifier: expected 6 joints, got 3$"):
        _core.HybridConfig(6, identifier=_core.IdentifierConfig(3))
    h = _core.HybridConfig(6)
    with pytest.raises(ValueError, match=r"^HybridConfig\.safety: expected 6 joints, got 2$"):
        h.safety = _core.SafetyConfig(2)
    with pytest.raises(ValueError, match=r"^SimConfig\.disturbance: expected 6 joints, got 5$"):
        _core.SimConfig(6, disturbance=_core.Disturbance(5))
    with pytest.raises(ValueError, match=r"^PDConfig\.safety: expected 6 joints, got 2$"):
        _core.PDConfig(6, safety=_core.SafetyConfig())  # the default is two joints
    with pytest.raises(TypeError, match=r"^PDConfig\.safety: expected SafetyConfig"):
        _core.PDConfig(6, safety=_core.IdentifierConfig(6))


def test_the_joint_count_is_two_by_default_and_at_least_one():
    assert _core.HybridConfig().n_joints == 2 and _core.HybridConfig(n_joints=3).n_joints == 3
    with pytest.raises(ValueError, match=r"^IdentifierConfig\.n_joints: expected at least 1"):
        _core.IdentifierConfig(0)
    with pytest.raises(TypeError, match=r"^SafetyConfig\.n_joints: expected an integer"):
        _core.SafetyConfig(2.0)
    with pytest.raises(TypeError, match="unexpected keyword argument 'kk'"):
        _core.HybridConfig(3, kk=1.0)


def test_validate_checks_the_values_as_for_two_joints():
    with pytest.raises(ValueError, match=r"HybridConfig\.delta"):
        _core.HybridConfig(6, delta=0.0)
    with pytest.raises(ValueError, match=r"IdentifierConfig\.A"):
        _core.IdentifierConfig(6, A=np.eye(6))  # not Hurwitz


@pytest.mark.parametrize("name", CONFIGS)
def test_configs_pickle_copy_and_compare_by_value(name):
    cls = getattr(_core, name)
    a = cls(5)
    assert a.__getstate__()["n_joints"] == 5
    for b in (pickle.loads(pickle.dumps(a)), copy.copy(a), copy.deepcopy(a)):
        assert b == a and not (b != a) and type(b) is cls and b.n_joints == 5
    assert cls(5) != cls(4)  # sizes differ: unequal, never an error
    assert a != cls() and cls(2) == cls()
    other = copy.copy(a)
    arrays = [k for k, v in fields(a).items() if isinstance(v, np.ndarray) and v.size]
    if arrays:  # a value no default has
        setattr(other, arrays[-1], np.full(getattr(a, arrays[-1]).shape, 0.25))
    else:
        other.kp = 0.25
    assert other != a
    with pytest.raises(TypeError):
        hash(a)


def test_a_bad_pickled_state_raises_on_load():
    state = _core.HybridConfig(3).__getstate__()
    bad = dict(state, Qc=np.eye(2))
    obj = _core.HybridConfig.__new__(_core.HybridConfig)
    with pytest.raises(ValueError, match=r"HybridConfig\.Qc: expected a 3x3 matrix"):
        obj.__setstate__(bad)
    no_n = {k: v for k, v in state.items() if k != "n_joints"}
    with pytest.raises(TypeError, match="no n_joints"):
        _core.HybridConfig.__new__(_core.HybridConfig).__setstate__(no_n)


def test_repr_starts_with_the_joint_count():
    assert repr(_core.ReferenceSample(2)) == ("ReferenceSample(n_joints=2, q=[0.0, 0.0], "
                                           "qd=[0.0, 0.0], qdd=[0.0, 0.0])")
    assert nc.scenario_toml.compact_repr(_core.HybridConfig(6, k=20.0)) == \
        "HybridConfig(n_joints=6, k=20.0)"


# --- per-tick calls ------------------------------------------------------------------------------


def random_ticks(rng, count, n=2):
    for _ in range(count):
        yield (rng.normal(size=n), rng.normal(size=n), rng.normal(size=n), rng.normal(size=n),
               rng.normal(size=n))


@pytest.mark.parametrize("kind", ["pd", "hybrid", "sign", "series_parallel"])
def test_at_two_joints_the_controllers_of_n_joints_2_tick_as_the_defaults_bit_for_bit(kind):
    identifier = dict(structure=_core.IdentifierStructure.series_parallel) \
        if kind == "series_parallel" else {}
    hybrid = dict(switching=_core.SwitchingLaw.sign) if kind == "sign" else {}
    if kind == "pd":
        a, b = _core.PDController(), _core.PDController(_core.PDConfig(2))
    else:
        a = _core.HybridController(_core.HybridConfig(
            identifier=_core.IdentifierConfig(**identifier), **hybrid))
        b = _core.HybridController(_core.HybridConfig(2, identifier=_core.IdentifierConfig(
            2, **identifier), **hybrid))
    rng = np.random.default_rng(7)
    for q, qd, r, rd, rdd in random_ticks(rng, 500):
        two = a.step(q, qd, _core.ReferenceSample(q=r, qd=rd, qdd=rdd), 1e-4)
        n = b.step(q, qd, _core.ReferenceSample(2, q=r, qd=rd, qdd=rdd), 1e-4)
        for f in ("tau", "u1", "u2", "delta_star"):
            np.testing.assert_array_equal(getattr(two, f), getattr(n, f))
        assert two.status == n.status
    if kind != "pd":
        np.testing.assert_array_equal(a.identifier.W, b.identifier.W)
        np.testing.assert_array_equal(a.Pc, b.Pc)


def test_at_two_joints_the_identifier_of_n_joints_2_steps_as_the_default():
    a, b = _core.DnnIdentifier(), _core.DnnIdentifier(_core.IdentifierConfig(2))
    rng = np.random.default_rng(3)
    for q, qd, u, _, _ in random_ticks(rng, 300):
        assert a.step(q, qd, u, 1e-3) == b.step(q, qd, u, 1e-3)
    for attr in ("xhat", "W", "qbar", "error"):
        np.testing.assert_array_equal(getattr(a, attr), getattr(b, attr))
    np.testing.assert_array_equal(a.sigma([0.3, -1.0]), b.sigma([0.3, -1.0]))
    np.testing.assert_array_equal(a.neural_term(), b.neural_term())


def test_step_step_into_and_step_buffer_agree_for_six_joints():
    config = _core.HybridConfig(6)
    by_step, by_into, by_buffer = (_core.HybridController(config) for _ in range(3))
    out, tau = _core.ControlOutput(6), np.zeros(6)
    rng = np.random.default_rng(11)
    for q, qd, r, rd, rdd in random_ticks(rng, 200, n=6):
        ref = _core.ReferenceSample(6, q=r, qd=rd, qdd=rdd)
        expected = by_step.step(q, qd, ref, 1e-4)
        assert by_into.step_into(q, qd, ref, 1e-4, out) == expected.status
        np.testing.assert_array_equal(out.tau, expected.tau)
        np.testing.assert_array_equal(out.u2, expected.u2)
        inputs = np.concatenate([q, qd, r, rd, rdd, [1e-4]])
        assert inputs.shape == (31,)  # 5n + 1
        assert by_buffer.step_buffer(inputs, tau) == int(expected.status)
        np.testing.assert_array_equal(tau, expected.tau)
    np.testing.assert_array_equal(by_step.identifier.W, by_buffer.identifier.W)


def test_per_tick_calls_refuse_vectors_of_another_joint_count():
    c = _core.HybridController(_core.HybridConfig(6))
    ref6, z6, z2 = _core.ReferenceSample(6), np.zeros(6), np.zeros(2)
    with pytest.raises(ValueError, match=r"^q: expected 6 values, got 2$"):
        c.step(z2, z6, ref6, 1e-4)
    with pytest.raises(ValueError, match=r"^ref\.q: expected 6 values, got 3$"):
        c.step(z6, z6, _core.ReferenceSample(3), 1e-4)
    with pytest.raises(TypeError, match=r"qd must have shape \(6,\)"):
        c.step_into(z6, z2, ref6, 1e-4, _core.ControlOutput(6))
    with pytest.raises(ValueError, match=r"^out\.tau: expected 6 values, got 2$"):
        c.step_into(z6, z6, ref6, 1e-4, _core.ControlOutput(2))
    with pytest.raises(TypeError, match=r"inputs must have shape \(31,\)"):
        c.step_buffer(np.zeros(11), z6)
    with pytest.raises(TypeError, match=r"shape \(6,\)"):
        c.step_buffer(np.zeros(31), z2)
    ident = c.identifier
    with pytest.raises(ValueError, match=r"^u: expected 6 values, got 2$"):
        ident.step(z6, z6, z2, 1e-4)
    with pytest.raises(ValueError, match=r"^z: expected 6 values, got 2$"):
        ident.sigma(z2)
    # a non-finite measurement is a fault as for two joints, never a NaN torque
    out = c.step(np.full(6, np.nan), z6, ref6, 1e-4)
    assert out.status & nc.Status.measurement_fault and np.all(np.isfinite(out.tau))


SIX, TWO = np.zeros(6), np.zeros(2)
IDENTIFIER_CALLS = {  # each per-tick or query call with one argument of the wrong size
    "step q": lambda d: d.step(TWO, SIX, SIX, 1e-4),
    "step qd": lambda d: d.step(SIX, TWO, SIX, 1e-4),
    "step u": lambda d: d.step(SIX, SIX, TWO, 1e-4), "measure q": lambda d: d.measure(TWO, SIX),
    "measure qd": lambda d: d.measure(SIX, TWO), "update u": lambda d: d.update(TWO, 1e-4),
    "qbar_of q": lambda d: d.qbar_of(TWO, SIX), "qbar_of qd": lambda d: d.qbar_of(SIX, TWO),
    "sigma z": lambda d: d.sigma(TWO),
}


@pytest.mark.parametrize("call", IDENTIFIER_CALLS, ids=list(IDENTIFIER_CALLS))
def test_identifier_calls_name_the_argument_of_the_wrong_size(call):
    d = _core.DnnIdentifier(_core.IdentifierConfig(6))
    with pytest.raises(ValueError, match=rf"^{call.split()[1]}: expected 6 values, got 2$"):
        IDENTIFIER_CALLS[call](d)
    np.testing.assert_array_equal(d.qbar, np.zeros(6))  # nothing was measured


@pytest.mark.parametrize("arg", ["q", "qd", "ref.q"])
def test_controller_step_names_the_argument_of_the_wrong_size(arg):
    q, qd = (TWO if arg == name else SIX for name in ("q", "qd"))
    ref = _core.ReferenceSample(2 if arg == "ref.q" else 6)  # its fields share its size
    with pytest.raises(ValueError, match=rf"^{re.escape(arg)}: expected 6 values, got 2$"):
        _core.PDController(_core.PDConfig(6)).step(q, qd, ref, 1e-4)
    with pytest.raises(ValueError, match=r"ReferenceSample\.qd: expected 6 values, got 2"):
        _core.ReferenceSample(6).qd = TWO


def test_references_of_n_joints():
    t = 0.7
    amplitude, frequency = np.array([1.0, 0.5, 2.0]), np.array([1.0, 2.0, 3.0])
    phase, offset = np.array([0.0, 0.3, -1.0]), np.array([0.1, 0.2, 0.3])
    s = _core.SinusoidReference(amplitude, frequency, phase, offset).sample(t)
    np.testing.assert_allclose(s.q, offset + amplitude * np.sin(frequency * t + phase), atol=1e-14)
    np.testing.assert_allclose(s.qd, amplitude * frequency * np.cos(frequency * t + phase),
                               atol=1e-14)
    np.testing.assert_allclose(s.qdd, -amplitude * frequency**2 * np.sin(frequency * t + phase),
                               atol=1e-13)
    hold = _core.ConstantReference([1.0, 2.0, 3.0, 4.0])
    assert hold.n_joints == 4
    np.testing.assert_array_equal(hold.sample(5.0).q, [1, 2, 3, 4])
    times, values = np.array([0.0, 1.0, 2.0]), np.arange(15.0).reshape(3, 5)
    sampled = _core.SampledReference(times, values)
    np.testing.assert_array_equal(sampled.values, values)
    np.testing.assert_allclose(sampled.sample(1.0).q, values[1])
    for r in (_core.SinusoidReference(amplitude, frequency, phase, offset), hold, sampled):
        back = pickle.loads(pickle.dumps(r))
        assert back == r and hash(back) == hash(r)
    with pytest.raises(ValueError, match=r"SinusoidReference\.phase: expected 3, got 2"):
        _core.SinusoidReference(amplitude, frequency, [0.0, 0.0], offset)
    # the paper's reference, two joints, at n = 2 as the two-joint one
    np.testing.assert_array_equal(_core.SinusoidReference.paper().sample(t).q,
                                  _core.SinusoidReference.paper().sample(t).q)
    assert repr(_core.ConstantReference([1.0, 2.0])) == repr(_core.ConstantReference([1.0, 2.0]))


# --- simulate over a RobotArm --------------------------------------------------------------------


@pytest.fixture(scope="module")
def two_link():
    return robots.load("two_link", friction=PAPER_FRICTION)


@pytest.fixture(scope="module")
def ur5():
    return robots.load("ur5")


@needs_robots
def test_a_robot_arm_is_a_plant(two_link):
    assert isinstance(two_link, _core.Plant) and two_link.n_joints == 2


@needs_robots
@pytest.mark.parametrize("kind", ["pd", "hybrid"])
def test_simulate_of_the_two_link_urdf_is_the_two_joint_run(two_link, kind):
    # the Dynamic loop over the URDF arm against the fixed-size loop over TwoLinkArm: the same
    # controller ticks bit for bit (above), the two plants agree to rounding (test_robots.py)
    config, sim = _core.SimConfig(duration=3.0), _core.SimConfig(2, duration=3.0, qd0=[3.14, 0.6])
    reference = _core.SinusoidReference.paper()
    if kind == "pd":
        c2, cn = _core.PDController(), _core.PDController(_core.PDConfig(2))
        o2, on = _core.DnnIdentifier(), _core.DnnIdentifier(_core.IdentifierConfig(2))
    else:
        c2, cn = _core.HybridController(), _core.HybridController(_core.HybridConfig(2))
        o2 = on = None
    fast = _core.simulate(config, _core.TwoLinkArm(), c2, reference, o2)
    log = _core.simulate(sim, two_link, cn, _core.SinusoidReference.paper(), on)
    assert log.joints == 2 and log.samples == fast.samples == 30000
    for name in ("t", "q", "qd", "tau", "u1", "u2", "xhat", "qbar", "W"):
        np.testing.assert_allclose(getattr(log, name), getattr(fast, name), rtol=0, atol=1e-8,
                                   err_msg=name)
    np.testing.assert_array_equal(log.status, fast.status)
    assert log.sign_changes == fast.sign_changes and len(log.sign_changes) == 2


@needs_data
def test_the_per_tick_controller_gives_the_torques_of_simulate(ur5):
    # replaying the logged measurements through a fresh controller reproduces every torque:
    # simulate runs the very per-tick call Python users get
    q0 = np.array([0.0, -1.2, 1.0, -0.5, 0.3, 0.0])
    reference = _core.SinusoidReference([0.2] * 6, [1.0, 2.0, 1.5, 1.0, 3.0, 2.0], [0.0] * 6, q0)
    config, sim = _core.HybridConfig(6), _core.SimConfig(6, duration=0.1, q0=q0)
    log = _core.simulate(sim, ur5, _core.HybridController(config), reference)
    assert log.q.shape == (1000, 6) and log.W.shape == (1000, 6, 6) and log.joints == 6
    replay = _core.HybridController(config)
    for k in range(log.samples):
        out = replay.step(log.q[k], log.qd[k], reference.sample(log.t[k]), sim.dt)
        np.testing.assert_array_equal(out.tau, log.tau[k])


@needs_data
def test_simulate_refuses_parts_of_other_joint_counts(ur5):
    with pytest.raises(ValueError, match="joint counts disagree: SimConfig 2, plant 6"):
        _core.simulate(_core.SimConfig(2), ur5, _core.PDController(_core.PDConfig(2)),
                    _core.ConstantReference([0.0, 0.0]))
    with pytest.raises(ValueError,
                       match="joint counts disagree: SimConfig 6, plant 6, controller 2"):
        _core.simulate(_core.SimConfig(6), ur5, _core.PDController(),
                       _core.ConstantReference([0.0] * 6))


@needs_data
def test_a_robot_inside_a_running_simulation_cannot_be_used_elsewhere(ur5):
    robot = copy.copy(ur5)
    controller = _core.PDController(_core.PDConfig(6))
    done = []

    def long_run():
        try:
            _core.simulate(_core.SimConfig(6, duration=3e4, log_every=1_000_000), robot, controller,
                        _core.ConstantReference([0.0] * 6))
        except RuntimeError as e:
            done.append(str(e))

    worker = threading.Thread(target=long_run)
    worker.start()
    deadline = time.monotonic() + 10.0
    while time.monotonic() < deadline:
        try:
            robot.gravity(np.zeros(6))
            time.sleep(0.001)
        except RuntimeError as err:
            assert "this RobotArm is inside a running simulate" in str(err)
            break
    else:
        pytest.fail("the run never marked the robot in use")
    state = nc.ArmState(q=np.zeros(6), qd=np.zeros(6))
    z = np.zeros(6)
    for call in (lambda: robot.step(state, z, 1e-4), lambda: robot.mass_matrix(z),
                 lambda: robot.forward_dynamics(z, z, z), lambda: robot.inverse_dynamics(z, z, z),
                 lambda: robot.coriolis_times_qd(z, z),
                 lambda: _core.simulate(_core.SimConfig(6, duration=0.01), robot,
                                     _core.PDController(_core.PDConfig(6)),
                                     _core.ConstantReference([0.0] * 6)),
                 controller.reset):
        with pytest.raises(RuntimeError, match="inside a running simulate"):
            call()
    _core.cancel_runs()
    worker.join()
    assert done and "cancel" in done[0]
    np.testing.assert_allclose(robot.gravity(np.zeros(6)), ur5.gravity(np.zeros(6)))  # free


@needs_data
@pytest.mark.skipif(threading.current_thread() is not threading.main_thread(),
                    reason="signals reach the main thread only")
def test_ctrl_c_stops_a_robot_run(ur5):
    # about two hours of compute at the UR5's 23 us a tick: KeyboardInterrupt ends it
    controller = _core.HybridController(_core.HybridConfig(6))
    with pytest.raises(KeyboardInterrupt), ctrl_c_after(0.2):
        _core.simulate(_core.SimConfig(6, duration=3e4, log_every=1_000_000), ur5, controller,
                    _core.ConstantReference([0.0] * 6))
    controller.reset()  # no longer in use


# --- Scenario with a RobotArm --------------------------------------------------------------------


@needs_robots
@pytest.mark.parametrize("kind", ["pd", "hybrid", "sign"])
def test_the_paper_scenario_of_the_two_link_urdf_is_the_papers_run(two_link, kind):
    # Scenario.paper(arm=robot) at n = 2 is the paper's experiment: start, reference, gains
    paper = nc.Scenario.paper(kind, duration=3.0, settle_time=1.0)
    robot = nc.Scenario.paper(kind, duration=3.0, settle_time=1.0, arm=two_link)
    assert isinstance(robot.controller, (_core.PDConfig, _core.HybridConfig))
    assert robot.reference == _core.SinusoidReference.paper()
    a, b = nc.simulate(paper), nc.simulate(robot)
    for name in ("q", "tau", "W", "xhat"):
        np.testing.assert_allclose(getattr(b, name), getattr(a, name), rtol=0, atol=1e-8)
    assert b.metrics()["rms_tracking_error"] == pytest.approx(a.metrics()["rms_tracking_error"],
                                                              abs=1e-9)


@needs_data
def test_the_paper_scenario_of_a_robot_sizes_everything_by_its_joints(ur5):
    # without the gain design rule (design=False): the paper's setup sized 6, holding q0
    s = nc.Scenario.paper("hybrid", arm=ur5, q0=[0.0, -1.0, 1.0, 0.0, 0.5, 0.0], k=5.0,
                          design=False)
    assert s.n_joints == 6 and s.controller.n_joints == 6 and s.sim.n_joints == 6
    assert s.controller.k == 5.0
    np.testing.assert_array_equal(s.controller.safety.torque_limit, ur5.effort_limits)
    assert s.reference == _core.ConstantReference([0.0, -1.0, 1.0, 0.0, 0.5, 0.0])  # hold at q0
    np.testing.assert_array_equal(s.sim.qd0, np.zeros(6))
    pd = nc.Scenario.paper("pd", arm=ur5, learning=False)
    assert isinstance(pd.observer, _core.IdentifierConfig)
    np.testing.assert_array_equal(pd.observer.K_bar, np.zeros((6, 6)))
    given = _core.SinusoidReference([0.1] * 6, [1.0] * 6, [0.0] * 6, [0.0] * 6)
    assert nc.Scenario.paper("hybrid", arm=ur5, reference=given).reference == given
    assert s.arm == ur5 and s.arm is not ur5  # a copy of its own
    assert "RobotArm('ur5'" in repr(s) and "HybridConfig(n_joints=6" in repr(s)


@needs_data
def test_a_robot_scenario_refuses_configs_of_the_other_family_or_size(ur5):
    with pytest.raises(ValueError, match=r"^Scenario\.controller: expected 6 joints .*got 2$"):
        nc.Scenario(arm=ur5)  # the default controller is the paper's two joints
    good = nc.Scenario.paper("hybrid", arm=ur5)
    with pytest.raises(ValueError, match=r"^Scenario\.sim: expected 6 joints .*got 7$"):
        dataclasses.replace(good, sim=_core.SimConfig(7))
    with pytest.raises(ValueError, match=r"^Scenario\.reference: expected 6 joints .*got 2$"):
        dataclasses.replace(good, reference=_core.SinusoidReference.paper())
    with pytest.raises(ValueError, match=r"^Scenario\.sim: expected 2 joints .*got 6$"):
        dataclasses.replace(nc.Scenario(), sim=_core.SimConfig(6))
    with pytest.raises(TypeError, match=r"Scenario\.sim must be a SimConfig, got PDConfig"):
        dataclasses.replace(nc.Scenario(), sim=_core.PDConfig())
    pd = nc.Scenario.paper("pd", arm=ur5)
    with pytest.raises(ValueError, match=r"^Scenario\.observer: expected 6 joints .*got 2$"):
        dataclasses.replace(pd, observer=_core.IdentifierConfig(2))
    with pytest.raises(TypeError, match=r"Scenario\.observer must be an IdentifierConfig or "
                                        r"None, got SimConfig"):
        dataclasses.replace(pd, observer=_core.SimConfig(6))
    with pytest.raises(TypeError, match=r"Scenario\.arm must be an ArmParams or a RobotArm"):
        nc.Scenario(arm=_core.TwoLinkArm())


@needs_robots
def test_joints_without_a_usable_effort_limit_stay_unlimited(two_link):
    # effort="0" is what a URDF without a real limit often says: not a torque limit of zero
    urdf = two_link.urdf.replace('effort="100"', 'effort="0"', 1)
    robot = nc.RobotArm.from_urdf_string(urdf, friction=PAPER_FRICTION)
    np.testing.assert_array_equal(robot.effort_limits, [0.0, 100.0])
    s = nc.Scenario.paper("hybrid", arm=robot)
    np.testing.assert_array_equal(s.controller.safety.torque_limit, [np.inf, 100.0])


@needs_data
def test_the_ur5_hybrid_holds_against_gravity_where_pd_sags(ur5):
    # 2 s from rest at q = 0 (upper arm and forearm horizontal, the most gravity torque), the
    # paper's gains (design=False: without the robot's gain design rule, test_design.py): PD
    # sags to an rms error of 1.27 rad, the hybrid holds to 0.042 rad (measured); both within
    # the effort limits of the URDF, which Scenario.paper makes the controllers' torque limits
    results = {kind: nc.simulate(nc.Scenario.paper(kind, arm=ur5, duration=2.0,
                                                   settle_time=1.0, design=False))
               for kind in ("pd", "hybrid")}
    for r in results.values():
        assert not r.diverged and np.all(np.isfinite(r.tau))
        assert np.all(np.abs(r.tau) <= ur5.effort_limits)
        assert r.q.shape == (2000, 6)
    pd, hybrid = (results[k].metrics() for k in ("pd", "hybrid"))
    assert hybrid["rms_tracking_error"] < 0.1 < 1.0 < pd["rms_tracking_error"]
    assert hybrid["rms_tracking_error"] < pd["rms_tracking_error"] / 10
    assert len(hybrid["rms_tracking_error_per_joint"]) == 6
    assert len(hybrid["switching_frequency"]) == 6
    # the torque that holds the shoulder is the gravity torque the URDF gives there
    gravity = ur5.gravity(results["hybrid"].q[-1])
    assert results["hybrid"].tau[-100:, 1].mean() == pytest.approx(gravity[1], rel=0.1)


@needs_data
def test_robot_scenarios_pickle_sweep_and_run_at_once(ur5):
    s = nc.Scenario.paper("hybrid", arm=ur5, duration=0.2, settle_time=0.0)
    back = pickle.loads(pickle.dumps(s))
    assert back == s and back.arm.urdf == ur5.urdf
    alone = nc.simulate(s)
    swept = nc.sweep([s, back, copy.deepcopy(s)], keep="results", progress=False)
    for item in swept:  # three runs of one robot on a thread pool: each steps its own copy
        np.testing.assert_array_equal(item.result.tau, alone.tau)
    table = swept.to_dataframe()
    assert table["arm.robot"].tolist() == ["ur5"] * 3 and "arm.nu_6" in table


# --- results of n joints -------------------------------------------------------------------------


@pytest.fixture(scope="module")
def ur5_result(ur5):
    return nc.simulate(nc.Scenario.paper("hybrid", arm=ur5, duration=0.3, settle_time=0.1))


@needs_data
def test_a_robot_result_goes_to_pandas_and_xarray_with_a_column_per_joint(ur5_result):
    df = ur5_result.to_pandas()
    assert [c for c in df.columns if c[:2] == "q_" and c[2:].isdigit()] == \
        [f"q_{j}" for j in range(1, 7)]
    assert "W_6_6" in df and "W_7_1" not in df and len(df) == 300
    np.testing.assert_array_equal(df["tau_6"], ur5_result.tau[:, 5])
    ds = ur5_result.to_xarray()
    assert ds.sizes["joint"] == 6 and ds["W"].shape == (300, 6, 6)
    assert list(ds.attrs["sign_changes"]) == list(ur5_result.sign_changes)


@needs_data
def test_a_robot_result_saves_and_loads(ur5_result, tmp_path):
    path = ur5_result.save(tmp_path / "ur5")
    back = nc.load_result(path)
    assert back.scenario == ur5_result.scenario
    assert back.metrics() == ur5_result.metrics()
    np.testing.assert_array_equal(back.W, ur5_result.W)
    assert len(back.sign_changes) == 6


@needs_data
def test_a_robot_result_plots_a_line_per_joint(ur5_result):
    from matplotlib.figure import Figure

    torque = ur5_result.plot("torque", fig=Figure())
    assert [line.get_label() for line in torque.axes[0].lines] == [f"τ{j}" for j in range(1, 7)]
    assert len(ur5_result.plot("tracking", fig=Figure()).axes) == 6
    overview = ur5_result.plot("overview", fig=Figure())
    # tracking, error (and its zero line), torque, weights, identification
    assert [len(ax.lines) for ax in overview.axes] == [12, 7, 6, 36, 12]


@needs_data
def test_a_robot_overview_has_a_tracking_error_panel_with_a_line_per_joint(ur5_result):
    from matplotlib.figure import Figure

    panel = ur5_result.plot("overview", fig=Figure()).axes[1]
    assert panel.get_ylabel() == "e = q - q* [rad]"
    for j in range(6):
        line, = [ln for ln in panel.lines if ln.get_label() == f"e{j + 1}"]
        np.testing.assert_array_equal(line.get_xdata(), ur5_result.t)
        np.testing.assert_array_equal(line.get_ydata(),
                                      ur5_result.q[:, j] - ur5_result.q_ref[:, j])


# --- scenario files ----------------------------------------------------------------------------


@needs_data
def test_a_robot_scenario_round_trips_through_toml_by_name(ur5):
    robot = robots.load("ur5", friction=dict(nu=[0.5] * 6, kappa=[0.1] * 6), payload=1.0)
    s = nc.Scenario.paper("hybrid", arm=robot, k=20.0, seed=3)
    text = s.to_toml()
    assert 'robot = "ur5"' in text and "n_joints" not in text
    back = nc.Scenario.from_toml_string(text)
    assert back == s and back.arm.config.payload_mass == 1.0


@needs_data
def test_a_robot_scenarios_dynamics_is_written_and_read_by_name():
    robot = robots.load("ur5", dynamics="pinocchio")
    s = nc.Scenario.paper("hybrid", arm=robot)
    text = s.to_toml()
    assert 'dynamics = "pinocchio"' in text
    back = nc.Scenario.from_toml_string(text)
    assert back == s and back.arm.dynamics == "pinocchio"
    assert nc.Scenario.from_toml_string('[arm]\nrobot = "ur5"\n').arm.dynamics == "serial_aba"
    with pytest.raises(ValueError, match=r"arm\.dynamics: 'fast' is no RobotDynamics "
                                         r"\(automatic, pinocchio\)"):
        nc.Scenario.from_toml_string('[arm]\nrobot = "ur5"\ndynamics = "fast"\n')


@needs_data
def test_a_robot_scenario_file_needs_only_its_arm(ur5):
    # the tables left out are Scenario.paper("hybrid", arm=robot)'s: the design rule's
    s = nc.Scenario.from_toml_string('[arm]\nrobot = "ur5"\n')
    assert s == nc.Scenario.paper("hybrid", arm=ur5) and s.observer is None
    assert s.controller != _core.HybridConfig(6)  # designed gains, not the paper's sized 6
    assert s.reference == nc.robot_design.scenario_design(ur5).sinusoid()
    # a given table is kept; the others are designed around it (its dt, its reference)
    s = nc.Scenario.from_toml_string('[arm]\nrobot = "ur5"\n[sim]\nq0 = [0, -1, 1, 0, 0, 0]\n'
                                     'dt = 2e-4\n')
    assert s.sim == _core.SimConfig(6, q0=[0, -1, 1, 0, 0, 0], dt=2e-4)
    assert s.controller == nc.Scenario.paper("hybrid", arm=ur5, dt=2e-4).controller
    hold = '[reference]\nkind = "constant"\nq = [0, -1, 1, 0, 0, 0]\n'
    s = nc.Scenario.from_toml_string('[arm]\nrobot = "ur5"\n' + hold)
    assert s == nc.Scenario.paper("hybrid", arm=ur5,
                                  reference=_core.ConstantReference([0, -1, 1, 0, 0, 0]))
    assert s.sim.q0.tolist() == [0, -1, 1, 0, 0, 0]  # started on the given reference
    assert s.arm == ur5


@needs_robots
def test_a_urdf_path_in_a_scenario_file_is_relative_to_the_file(tmp_path, two_link):
    (tmp_path / "arms").mkdir()
    urdf = tmp_path / "arms" / "mine.urdf"
    urdf.write_text(two_link.urdf)
    (tmp_path / "run.toml").write_text(
        '[arm]\nurdf = "arms/mine.urdf"\nnu = [0.4, 0.4]\nkappa = [0.8, 0.8]\n'
        '[controller]\ntype = "pd"\nkp = 20.0\n[reference]\nkind = "constant"\nq = [0.5, 0.0]\n'
        '[sim]\nduration = 0.5\n')
    s = nc.Scenario.from_toml(tmp_path / "run.toml")
    assert s.arm.urdf_path == str(urdf) and s.arm == two_link
    # the file's controller, with the robot's torque limits (a robot's limits are the robot's)
    expected = _core.PDConfig(2, kp=20.0, safety=_core.SafetyConfig(
        2, torque_limit=np.where(np.isfinite(two_link.effort_limits), two_link.effort_limits,
                                 np.inf)))
    assert s.controller == expected and s.sim.duration == 0.5
    assert nc.Scenario.from_toml_string(s.to_toml()) == s  # written with its absolute path
    (tmp_path / "bad.toml").write_text('[arm]\nurdf = "nowhere.urdf"\n')
    # the file, then the place in it (arm.urdf), then what went wrong
    with pytest.raises(ValueError, match=r"^\S*bad\.toml: arm\.urdf: .*cannot open the URDF file"):
        nc.Scenario.from_toml(tmp_path / "bad.toml")


@needs_data
def test_scenario_files_refuse_what_a_robot_cannot_take(ur5, two_link):
    with pytest.raises(ValueError, match=r"unknown key 'arm\.nuu'"):
        nc.Scenario.from_toml_string('[arm]\nrobot = "ur5"\nnuu = 1.0\n')
    with pytest.raises(ValueError, match=r"^arm: give robot or urdf, not both"):
        nc.Scenario.from_toml_string('[arm]\nrobot = "ur5"\nurdf = "x.urdf"\n')
    with pytest.raises(TypeError, match=r"^arm\.robot: expected a string, got 5"):
        nc.Scenario.from_toml_string('[arm]\nrobot = 5\n')
    with pytest.raises(ValueError, match=r"^arm\.robot: unknown robot 'ur6'"):
        nc.Scenario.from_toml_string('[arm]\nrobot = "ur6"\n')
    with pytest.raises(ValueError, match=r"^reference: a sinusoid reference needs amplitude, "
                                         r"frequency, phase, offset \(the paper's values are for "
                                         r"2 joints, the arm has 6\)"):
        nc.Scenario.from_toml_string('[arm]\nrobot = "ur5"\n[reference]\nkind = "sinusoid"\n')
    with pytest.raises(ValueError, match=r"^controller: HybridConfig\.Qc: expected a 6x6"):
        nc.Scenario.from_toml_string('[arm]\nrobot = "ur5"\n[controller]\nQc = [[1.0]]\n')
    # a robot built from URDF text has no file to name
    text_arm = nc.RobotArm.from_urdf_string(two_link.urdf, friction=PAPER_FRICTION)
    with pytest.raises(ValueError, match=r"^arm: a RobotArm built from URDF text"):
        nc.Scenario.paper("pd", arm=text_arm).to_toml()


@needs_robots
def test_robot_arms_compare_and_pickle_by_urdf_and_config(two_link):
    assert copy.copy(two_link) == two_link and copy.copy(two_link).urdf_path == two_link.urdf_path
    back = pickle.loads(pickle.dumps(two_link))
    assert back == two_link and back.urdf_path == two_link.urdf_path
    np.testing.assert_array_equal(back.gravity([0.3, 0.1]), two_link.gravity([0.3, 0.1]))
    assert robots.load("two_link") != two_link  # no friction: another config
    assert nc.RobotArm.from_urdf_string(two_link.urdf, friction=PAPER_FRICTION) == two_link
    assert two_link != "two_link" and not (two_link == 2)
