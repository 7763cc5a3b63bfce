"""The C++ closed loop against two independent re-implementations written from docs/theory.md
(the oracle, tests/python/oracle.py): same discretization (RK4 plant with the torque and the
disturbance held over the step, explicit-Euler identifier on the clipped torque, controller on
the state at t_k), so the trajectories must agree to rounding, not to a discretization error.

Norm: the largest absolute difference over every logged sample (log_every = 1: every tick) and
component (max-abs) of q, qd, tau, xhat and W (and u1, u2, q̄), below 1e-8.

- the paper's PD and hybrid scenarios (neurocore.simulate(Scenario.paper(...))) over the full
  20 s, 2·10⁵ ticks, against python_loop, the faster oracle (numpy_loop needs 30-40 s a run
  there; it agrees too, to 7e-13, but is left out of the suite);
- the original 1 s cases (PD observer, boundary layer, sign law) against both loops (the sign
  law only over 1 s: it amplifies rounding, see test_sign_law_is_too_sensitive_...);
- each feature beyond the paper's defaults (series-parallel structure, with either u1
  regressor, solved gains, payload, torque limits, the deterministic disturbances, general
  non-diagonal matrices) over 1-2 s against python_loop, the all-features combinations against
  numpy_loop too, and the series-parallel structure with the printed u1 (W σ(x̂)) over 5 s;
- the oracle's solved matrices (P, K̄, Pc, the dead-zone threshold) against the C++ ones.

The file runs in 20-30 s on a loaded 2-core machine (the 20 s runs take 2-4 s each, the
numpy_loop cases 2-4 s each).
"""

import math

import numpy as np
import pytest

import neurocore
import oracle
from neurocore import _core

DT, DURATION, TOL = 1e-4, 1.0, 1e-8
COMPARED = ("q", "qd", "tau", "xhat", "W")
PARTS = ("u1", "u2", "qbar")

_STRUCTURE = {"parallel": _core.IdentifierStructure.parallel,
              "series_parallel": _core.IdentifierStructure.series_parallel}
_GAIN = {"direct": _core.GainSource.direct, "solved": _core.GainSource.solved}
_LAW = {"boundary_layer": _core.SwitchingLaw.boundary_layer, "sign": _core.SwitchingLaw.sign}
_U1 = {"identifier": _core.U1Regressor.identifier, "xhat": _core.U1Regressor.xhat}


def cpp_objects(p: oracle.Params, duration: float, log_every: int = 1):
    """The C++ objects of one oracle set-up: (SimConfig, arm, controller, reference, observer)."""
    m = np.asarray
    identifier = _core.IdentifierConfig(
        structure=_STRUCTURE[p.structure], gain_source=_GAIN[p.gain_source], A=m(p.A),
        Lambda=m(p.Lambda), K_bar=m(p.K_bar), K=m(p.K), W_bar=m(p.W_bar),
        Lambda_f=m(p.Lambda_f), D_sigma=m(p.D_sigma), Q0=m(p.Q0), eta_bar=p.eta_bar,
        xhat0=m(p.xhat0), W0=m(p.W0))
    safety = _core.SafetyConfig(torque_limit=m(p.torque_limit))
    d = p.disturbance
    disturbance = _core.Disturbance(constant=m(d.constant), sine_amplitude=m(d.sine_amplitude),
                                    sine_frequency=m(d.sine_frequency), step=m(d.step),
                                    step_time=d.step_time)
    config = _core.SimConfig(dt=DT, duration=duration, log_every=log_every,
                             disturbance=disturbance)
    arm = _core.TwoLinkArm(_core.ArmParams(m_load=p.m_load))
    ref = _core.SinusoidReference.paper()
    if p.controller == "pd":
        controller = _core.PDController(_core.PDConfig(kp=p.kp, kd=p.kd, safety=safety))
        return config, arm, controller, ref, _core.DnnIdentifier(identifier)
    controller = _core.HybridController(_core.HybridConfig(
        identifier=identifier, k=p.k, delta=p.delta, Qc=m(p.Qc), switching=_LAW[p.switching],
        neural_term=p.neural_term, u1_regressor=_U1[p.u1_regressor], safety=safety))
    return config, arm, controller, ref, None


def run_cpp(duration: float = DURATION, log_every: int = 1, **params):
    config, arm, controller, ref, observer = cpp_objects(oracle.Params(**params), duration,
                                                         log_every)
    return _core.simulate(config, arm, controller, ref, observer)


def deviations(cpp, ref, fields=COMPARED + PARTS) -> dict:
    """max |C++ - oracle| over every logged sample and component, per field."""
    return {f: float(np.max(np.abs(np.asarray(getattr(cpp, f)) - ref[f]))) for f in fields}


def assert_agree(name: str, cpp, ref, duration: float, log_every: int = 1):
    steps = round(duration / DT)
    assert len(cpp.t) == len(ref["t"]) == -(-steps // log_every), name  # SimLog or SimResult
    assert cpp.ticks == steps and not cpp.diverged, name
    np.testing.assert_allclose(cpp.t, ref["t"], rtol=0, atol=1e-12)
    dev = deviations(cpp, ref)
    bad = {f: e for f, e in dev.items() if not e < TOL}
    assert not bad, f"{name}: max |C++ - oracle| above {TOL:g}: " + ", ".join(
        f"{f} {e:.3g}" for f, e in bad.items())
    # the dead-zone flag agrees tick by tick, and the chattering measure relative to its size
    assert np.array_equal(cpp.s, ref["s"]), \
        f"{name}: s differs at samples {np.flatnonzero(cpp.s != ref['s'])[:5]}"
    assert cpp.torque_variation == pytest.approx(ref["torque_variation"], rel=1e-10), name
    return dev


# ---------------------------------------------------------------------------------------------
# The paper's defaults over 1 s, both loops (the original cases)

PAPER_CASES = {
    # the paper's identification experiment: PD drives the arm, the identifier runs on the side
    "pd_observer": dict(controller="pd"),
    "hybrid_boundary_layer": dict(controller="hybrid", switching="boundary_layer"),
    "hybrid_sign": dict(controller="hybrid", switching="sign"),
}


@pytest.fixture(scope="module", params=list(PAPER_CASES))
def paper_case(request):
    kwargs = PAPER_CASES[request.param]
    return request.param, kwargs, run_cpp(**kwargs)


@pytest.mark.parametrize("loop", [oracle.numpy_loop, oracle.python_loop], ids=["numpy", "python"])
def test_cpp_trajectory_matches_reference_loop(paper_case, loop):
    name, kwargs, cpp = paper_case
    assert_agree(f"{name}/{loop.__name__}", cpp, loop(duration=DURATION, dt=DT, **kwargs),
                 DURATION)


def test_the_runs_are_not_trivial(paper_case):
    """Guards the comparison itself: the runs move, learn and (hybrid) track."""
    name, kwargs, cpp = paper_case
    assert np.ptp(cpp.q[:, 0]) > 0.5 and np.ptp(cpp.tau) > 1.0
    assert cpp.s.sum() > 0 and np.max(np.abs(cpp.W - cpp.W[0])) > 1e-3  # the weights moved
    if kwargs["controller"] == "hybrid":  # q̄ reaches the boundary layer around x*
        x_star = cpp.qd_ref + cpp.q_ref
        assert np.max(np.abs(cpp.qbar[-1000:] - x_star[-1000:])) < 0.2


def test_log_every_subsamples_the_same_trajectory():
    full = run_cpp(controller="hybrid")
    sub = run_cpp(controller="hybrid", log_every=7)
    ref = oracle.python_loop(duration=DURATION, dt=DT, log_every=7)
    assert sub.samples == len(ref["t"]) == -(-round(DURATION / DT) // 7)
    for field in COMPARED:
        np.testing.assert_array_equal(getattr(sub, field), getattr(full, field)[::7])
    assert_agree("hybrid/log_every=7", sub, ref, DURATION, log_every=7)


# ---------------------------------------------------------------------------------------------
# The paper's PD and hybrid scenarios over the full 20 s, as neurocore.simulate runs them


@pytest.mark.parametrize("kind", ["pd", "hybrid"])
def test_paper_scenario_full_horizon(kind):
    scenario = neurocore.Scenario.paper(kind, log_every=1)
    assert scenario.sim.duration == 20.0 and scenario.sim.dt == DT
    result = neurocore.simulate(scenario)
    ref = oracle.python_loop(duration=20.0, dt=DT, controller=kind)
    assert len(result.t) == 200_000
    assert_agree(f"paper {kind} 20 s", result, ref, 20.0)


def test_sign_law_is_too_sensitive_for_a_20_s_comparison():
    """Why the sign law (eq. 34) is compared over 1 s only: its trajectory amplifies rounding.
    The C++ run against itself with q1(0) moved by 1e-15 rad departs by more than the tolerance
    within 20 s (about 1e-8 by 14 s, 1e-4 by 20 s: a switching decision flips), so no
    re-implementation that is not bit-identical can agree to 1e-8 over the full horizon.
    The boundary layer and PD contract instead (the 20 s runs above agree to about 1e-12)."""
    p = oracle.Params(switching="sign")
    runs = []
    for q0 in ((0.0, 0.0), (1e-15, 0.0)):
        config, arm, controller, ref, _ = cpp_objects(p, 20.0, log_every=100)
        config.q0 = np.array(q0)
        runs.append(_core.simulate(config, arm, controller, ref))
    early = np.max(np.abs(runs[0].q[:100] - runs[1].q[:100]))  # first second
    late = np.max(np.abs(runs[0].q - runs[1].q))
    assert early < 1e-12 and late > TOL, (early, late)


# ---------------------------------------------------------------------------------------------
# Features beyond the paper's defaults, each alone and all together

# general matrices: nothing diagonal or a multiple of I, so a transposed A, K P written P K or
# k Pc⁻¹ taken per component would show
GENERAL = dict(
    A=((-2.0, 0.6), (-0.4, -2.5)), Lambda=(1.5, 0.7), K=((1.2, 0.3), (0.3, 0.8)),
    W_bar=((0.6, 0.1), (0.1, 0.4)), Lambda_f=((2.0, -0.3), (-0.3, 1.5)),
    D_sigma=((0.5, 0.1), (0.1, 0.6)), Q0=((1.2, 0.2), (0.2, 0.9)), eta_bar=0.8,
    Qc=((1.0, 0.3), (0.3, 2.0)), W0=((1.0, 0.5), (-0.5, 1.0)), xhat0=(0.2, -0.1))
# a step exactly on a tick (t_5000 = 5000 dt): d switches on at t_k >= step_time
DISTURBANCES = dict(constant=(3.0, -2.0), sine_amplitude=(4.0, 2.5), sine_frequency=(3.0, 7.0),
                    step=(5.0, -3.0), step_time=0.5)
EVERYTHING = dict(structure="series_parallel", gain_source="solved", m_load=1.5,
                  disturbance=DISTURBANCES)

FEATURE_CASES = {
    # name: (oracle parameters, duration)
    "series_parallel_hybrid": (dict(structure="series_parallel"), 2.0),
    "series_parallel_pd": (dict(controller="pd", structure="series_parallel"), 2.0),
    # u1 = φ - A x* - W σ(x̂) as printed, beside the series-parallel identifier's σ(q̄)
    "series_parallel_u1_xhat_hybrid": (dict(structure="series_parallel", u1_regressor="xhat"),
                                       2.0),
    "riccati_gain_hybrid": (dict(gain_source="solved"), 2.0),
    "riccati_gain_pd": (dict(controller="pd", gain_source="solved"), 2.0),
    "lyapunov_gain_hybrid": (dict(structure="series_parallel", gain_source="solved"), 2.0),
    "lyapunov_gain_pd": (dict(controller="pd", structure="series_parallel",
                              gain_source="solved"), 2.0),
    "general_riccati_hybrid": (dict(GENERAL, gain_source="solved"), 1.0),
    "general_riccati_pd": (dict(GENERAL, controller="pd", gain_source="solved"), 1.0),
    "general_lyapunov_hybrid": (dict(GENERAL, structure="series_parallel",
                                     gain_source="solved"), 1.0),
    "payload_hybrid": (dict(m_load=1.5), 1.0),
    "payload_pd": (dict(controller="pd", m_load=1.5), 1.0),
    "torque_limit_hybrid": (dict(torque_limit=(30.0, 8.0)), 1.0),
    "torque_limit_pd": (dict(controller="pd", torque_limit=(12.0, 4.0)), 1.0),
    "disturbance_constant_hybrid": (dict(disturbance=dict(constant=(3.0, -2.0))), 1.0),
    "disturbance_sine_hybrid": (dict(disturbance=dict(sine_amplitude=(4.0, 2.5),
                                                      sine_frequency=(3.0, 7.0))), 1.0),
    "disturbance_step_hybrid": (dict(disturbance=dict(step=(5.0, -3.0), step_time=0.5)), 1.0),
    "disturbances_pd": (dict(controller="pd", disturbance=DISTURBANCES), 1.0),
    "sliding_no_neural_term": (dict(neural_term=False, disturbance=DISTURBANCES), 1.0),
    "everything_hybrid": (dict(EVERYTHING, torque_limit=(35.0, 20.0)), 2.0),
    "everything_sign": (dict(EVERYTHING, switching="sign", torque_limit=(41.5, 40.0)), 1.0),
    "everything_pd": (dict(EVERYTHING, controller="pd", torque_limit=(15.0, 5.0)), 2.0),
    "everything_general_hybrid": (dict(GENERAL, **EVERYTHING, torque_limit=(35.0, 20.0)),
                                  1.0),
    "everything_u1_xhat_hybrid": (dict(GENERAL, **EVERYTHING, u1_regressor="xhat"), 1.0),
}
# the combinations that numpy_loop checks too (1 s each: it is ten times slower)
NUMPY_CASES = ("everything_hybrid", "everything_pd", "everything_general_hybrid",
               "everything_u1_xhat_hybrid")


@pytest.fixture(scope="module", params=list(FEATURE_CASES))
def feature_case(request):
    kwargs, duration = FEATURE_CASES[request.param]
    return request.param, kwargs, duration, run_cpp(duration=duration, **kwargs)


def test_feature_matches_python_loop(feature_case):
    name, kwargs, duration, cpp = feature_case
    ref = oracle.python_loop(duration=duration, dt=DT, **kwargs)
    assert_agree(f"{name}/python_loop", cpp, ref, duration)


@pytest.mark.parametrize("name", NUMPY_CASES)
def test_feature_combination_matches_numpy_loop(name):
    kwargs, _ = FEATURE_CASES[name]
    cpp = run_cpp(duration=1.0, **kwargs)
    assert_agree(f"{name}/numpy_loop", cpp, oracle.numpy_loop(duration=1.0, dt=DT, **kwargs),
                 1.0)


def test_each_feature_changes_the_run(feature_case):
    """Guards the comparison: every feature moves the trajectory far beyond the tolerance
    (against the paper's run of the same controller), and the runs still learn."""
    name, kwargs, duration, cpp = feature_case
    plain = run_cpp(duration=duration, controller=kwargs.get("controller", "hybrid"))
    change = max(np.max(np.abs(np.asarray(getattr(cpp, f)) - getattr(plain, f)))
                 for f in ("q", "tau", "xhat", "W"))
    assert change > 1e-3, f"{name}: the feature changes the run by only {change:.3g}"
    assert cpp.s.sum() > 0 and np.max(np.abs(cpp.W - cpp.W[0])) > 1e-3


def test_series_parallel_with_the_printed_u1_matches_the_oracle_over_5_s():
    """u1_regressor = xhat (u1 = φ - A x* - W σ(x̂), the identifier on σ(q̄)) over 5 s against
    python_loop; the oracle's other reading (W σ(q̄) in u1) departs from this run by far more
    than the tolerance, so the agreement tells the two options apart."""
    kwargs = dict(structure="series_parallel", u1_regressor="xhat")
    cpp = run_cpp(duration=5.0, **kwargs)
    assert_agree("series-parallel, u1 with σ(x̂), 5 s", cpp,
                 oracle.python_loop(duration=5.0, dt=DT, **kwargs), 5.0)
    other = oracle.python_loop(duration=5.0, dt=DT, structure="series_parallel")
    assert np.max(np.abs(cpp.tau - other["tau"])) > 1.0
    assert np.max(np.abs(cpp.xhat - cpp.qbar)) > 0.1  # x̂ ≠ q̄: σ(x̂) and σ(q̄) differ


LIMITED = [name for name, (kwargs, _) in FEATURE_CASES.items() if "torque_limit" in kwargs]


@pytest.mark.parametrize("name", LIMITED)
def test_torque_limits_are_active(name):
    """The limit cases clip for a good part of the run (so the identifier's clipped input is
    exercised), and the clipped torque is what is logged."""
    kwargs, duration = FEATURE_CASES[name]
    cpp = run_cpp(duration=duration, **kwargs)
    limit = np.array(kwargs["torque_limit"])
    at_limit = np.isclose(np.abs(cpp.tau), limit, rtol=0, atol=0)
    assert at_limit.any(axis=0).all() and at_limit.any(axis=1).mean() > 0.01, name
    assert np.all(np.abs(cpp.tau) <= limit)
    flagged = (cpp.status & int(_core.Status.torque_limited)) != 0
    assert np.array_equal(flagged, at_limit.any(axis=1))
    if kwargs.get("controller", "hybrid") == "hybrid":
        unclipped = cpp.u1 + cpp.u2
        np.testing.assert_array_equal(cpp.tau, np.clip(unclipped, -limit, limit))


# ---------------------------------------------------------------------------------------------
# The solved matrices on their own


@pytest.mark.parametrize("kwargs", [
    dict(gain_source="solved"),
    dict(gain_source="solved", structure="series_parallel"),
    dict(GENERAL, gain_source="solved"),
    dict(GENERAL, gain_source="solved", structure="series_parallel"),
], ids=["riccati", "lyapunov", "general_riccati", "general_lyapunov"])
def test_solved_matrices_match(kwargs):
    p = oracle.Params(**kwargs)
    des = oracle.design(p)
    _, _, controller, _, _ = cpp_objects(p, DURATION)
    ident = controller.identifier
    for name, ours, theirs in (("P", des.P, ident.P), ("K_bar", des.K_bar, ident.gain),
                               ("Pc", des.Pc, controller.Pc)):
        np.testing.assert_allclose(theirs, ours, rtol=1e-12, atol=1e-14, err_msg=name)
    assert ident.dead_zone_threshold == pytest.approx(des.threshold, rel=1e-14)


def test_oracle_riccati_has_the_closed_form():
    """Section 3.4: with the defaults R = I, Q = 1.5 I and A = -2 I, P = (2 - sqrt(2.5)) I; the
    series-parallel P solves P A + Aᵀ P = -1.5 I, P = 0.375 I; Pc = I/4."""
    des = oracle.design(gain_source="solved")
    np.testing.assert_allclose(des.P, (2 - math.sqrt(2.5)) * np.eye(2), rtol=1e-14)
    des = oracle.design(gain_source="solved", structure="series_parallel")
    np.testing.assert_allclose(des.P, 0.375 * np.eye(2), rtol=1e-14)
    np.testing.assert_allclose(des.Pc, 0.25 * np.eye(2), rtol=1e-14)
    np.testing.assert_allclose(des.k_Pc_inv, 40 * np.eye(2), rtol=1e-14)
