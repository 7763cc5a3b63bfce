"""The C++ closed loop against two independent re-implementations from SPEC.md (the oracle,
tests/python/oracle.py):
same discretization (RK4 plant with torque held, explicit-Euler identifier, controller on the
state at t_k), so the trajectories must agree to rounding, not to a discretization error.

Norm: the largest absolute difference over every logged sample and component (max-abs) of
q, qd, tau, xhat and W, below 1e-8 over 1 s at dt = 1e-4."""

import numpy as np
import pytest

import oracle
from neurocore import _core

DT, DURATION, TOL = 1e-4, 1.0, 1e-8
COMPARED = ("q", "qd", "tau", "xhat", "W")

CASES = {
    # the paper's identification experiment: PD drives the arm, the identifier runs on the side
    "pd_observer": dict(controller="pd"),
    "hybrid_boundary_layer": dict(controller="hybrid", switching="boundary_layer"),
    "hybrid_sign": dict(controller="hybrid", switching="sign"),
}


def run_cpp(controller: str, switching: str = "boundary_layer", log_every: int = 1):
    config = _core.SimConfig(dt=DT, duration=DURATION, log_every=log_every)
    arm = _core.TwoLinkArm()
    ref = _core.SinusoidReference.paper()
    if controller == "pd":
        return _core.simulate(config, arm, _core.PDController(), ref, _core.DnnIdentifier())
    law = _core.SwitchingLaw.boundary_layer if switching == "boundary_layer" \
        else _core.SwitchingLaw.sign
    return _core.simulate(config, arm, _core.HybridController(_core.HybridConfig(switching=law)),
                          ref)


@pytest.fixture(scope="module", params=list(CASES))
def case(request):
    kwargs = CASES[request.param]
    return request.param, kwargs, run_cpp(**kwargs)


@pytest.mark.parametrize("loop", [oracle.numpy_loop, oracle.python_loop], ids=["numpy", "python"])
def test_cpp_trajectory_matches_reference_loop(case, loop):
    name, kwargs, cpp = case
    ref = loop(duration=DURATION, dt=DT, **kwargs)
    assert cpp.samples == len(ref["t"]) == round(DURATION / DT)
    assert not cpp.diverged
    np.testing.assert_allclose(cpp.t, ref["t"], rtol=0, atol=1e-12)
    for field in COMPARED:
        err = np.max(np.abs(getattr(cpp, field) - ref[field]))
        assert err < TOL, f"{name}/{loop.__name__}: max |{field} C++ - {field} ref| = {err:.3g}"
    # the controller's parts and the dead-zone flag agree too
    for field in ("u1", "u2", "qbar"):
        assert np.max(np.abs(getattr(cpp, field) - ref[field])) < TOL, field
    assert np.array_equal(cpp.s, ref["s"])
    # the chattering measure sums |Δτ| over every tick: agreement relative to its size
    assert cpp.torque_variation == pytest.approx(ref["torque_variation"], rel=1e-10)


def test_the_runs_are_not_trivial(case):
    """Guards the comparison itself: the runs move, learn and (hybrid) track."""
    name, kwargs, cpp = case
    assert np.ptp(cpp.q[:, 0]) > 0.5 and np.ptp(cpp.tau) > 1.0
    assert cpp.s.sum() > 0 and np.max(np.abs(cpp.W - cpp.W[0])) > 1e-3  # the weights moved
    if kwargs["controller"] == "hybrid":  # q̄ reaches the boundary layer around x*
        x_star = cpp.qd_ref + cpp.q_ref
        assert np.max(np.abs(cpp.qbar[-1000:] - x_star[-1000:])) < 0.2


def test_log_every_subsamples_the_same_trajectory():
    full = run_cpp("hybrid")
    sub = run_cpp("hybrid", log_every=7)
    ref = oracle.python_loop(duration=DURATION, dt=DT, log_every=7)
    assert sub.samples == len(ref["t"]) == -(-round(DURATION / DT) // 7)
    for field in COMPARED:
        np.testing.assert_array_equal(getattr(sub, field), getattr(full, field)[::7])
        assert np.max(np.abs(getattr(sub, field) - ref[field])) < TOL, field
