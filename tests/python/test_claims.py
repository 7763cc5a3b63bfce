"""The paper's claims (neurocore.claims), each on the paper's setup and on its ablation: a
verdict that cannot come out "no" proves nothing, so every claim is shown to flip when the
ingredient it is about is taken away. Thresholds live in neurocore.claims only."""

import numpy as np
import pytest

import neurocore as nc
from neurocore import claims


def run(kind="hybrid", **kw):
    return nc.simulate(nc.Scenario.paper(kind, **kw))


@pytest.fixture(scope="module")
def runs():
    return {
        "pd": run("pd"),
        "hybrid": run(log_every=1),
        "no_learning": run(learning=False),
        "sliding": run("sliding"),
        "sign": run("sign", log_every=1),
    }


def test_hybrid_beats_pd_and_not_without_its_neural_and_sliding_terms(runs):
    assert claims.hybrid_beats_pd(runs["pd"], runs["hybrid"]).holds
    # ablation: no neural term, no learning, no sliding gain: u = φ - A x*, feedforward only
    s = nc.Scenario.paper("sliding", learning=False, k=0.0)
    v = claims.hybrid_beats_pd(runs["pd"], nc.simulate(s))
    assert not v.holds, v


def test_learning_improves_tracking_and_not_when_learning_is_off(runs):
    assert claims.learning_improves_tracking(runs["hybrid"], runs["no_learning"]).holds
    v = claims.learning_improves_tracking(runs["no_learning"], runs["no_learning"])
    assert not v.holds and v.value == pytest.approx(1.0)
    # learning really changed W; without it W stays at W(0)
    np.testing.assert_array_equal(runs["no_learning"].W[-1], np.ones((2, 2)))
    assert np.abs(runs["hybrid"].W[-1] - 1).max() > 1


def test_no_training_phase_only_with_learning(runs):
    v = claims.no_training_phase(runs["hybrid"], runs["no_learning"], runs["pd"])
    assert v.holds and v.value <= claims.TRAINING_DEADLINE, v
    # ablations: learning disabled, and the sliding term alone, never reach the accuracy
    for name in ("no_learning", "sliding"):
        ablated = claims.no_training_phase(runs[name], runs["no_learning"], runs["pd"])
        assert not ablated.holds and np.isinf(ablated.value), (name, ablated)


def test_boundary_layer_removes_chattering_and_the_sign_law_does_not(runs):
    v = claims.boundary_layer_removes_chattering(runs["hybrid"], runs["sign"])
    assert v.holds, v
    assert not claims.boundary_layer_removes_chattering(runs["sign"], runs["sign"]).holds


def test_switching_frequency_counts_every_tick(runs):
    # both runs log every tick: count the sign changes of τ independently
    for name in ("hybrid", "sign"):
        r = runs[name]
        expected = []
        for j in range(2):
            signs = np.sign(r.tau[:, j])
            signs = signs[signs != 0]
            expected.append(np.count_nonzero(signs[1:] != signs[:-1]) / 20.0)
        np.testing.assert_allclose(r.metrics()["switching_frequency"], expected, rtol=1e-12)
    assert min(runs["sign"].metrics()["switching_frequency"]) > 1000  # kHz chattering
    assert max(runs["hybrid"].metrics()["switching_frequency"]) < 10


def test_layer_tracks_like_sign_and_not_with_a_wide_layer(runs):
    assert claims.layer_tracks_like_sign(runs["hybrid"], runs["sign"]).holds
    wide = run(delta=10.0)  # a layer 100 times the paper's: u2 too soft to track
    v = claims.layer_tracks_like_sign(wide, runs["sign"])
    assert not v.holds, v


@pytest.fixture(scope="module")
def long_runs():
    def long(kind, leakage=0.0):
        s = nc.Scenario.paper(kind, duration=600.0, log_every=1000)
        if leakage:
            s.controller.identifier.leakage = leakage
        return nc.simulate(s)

    return {"pd": long("pd"), "hybrid": long("hybrid"), "leakage": long("hybrid", 0.01)}


def test_weights_bounded_only_with_the_sigma_modification(long_runs):
    for name in ("pd", "hybrid"):  # the printed law: W still rising after 600 s
        r = long_runs[name]
        v = claims.weights_bounded(r.t, r.W, name)
        assert not v.holds and v.value > 1 + claims.GROWTH_TOLERANCE, v
        assert "not shown" in v.note
    r = long_runs["leakage"]
    assert claims.weights_bounded(r.t, r.W, "σ-modification").holds


def test_identification_error_bounded_and_the_verdict_flips_on_a_growing_error(long_runs):
    r = long_runs["pd"]
    v = claims.identification_error_bounded(r.t, r.identification_error, "PD")
    assert v.holds, v
    # the same run with an error that keeps growing after the transient must come out "no"
    ramp = r.identification_error * (1 + r.t / r.t[-1])[:, None]
    assert not claims.identification_error_bounded(r.t, ramp, "ramp").holds
    with pytest.raises(ValueError, match="longer than"):
        claims.identification_error_bounded(r.t[:100], ramp[:100], "short")


def test_sigma_modification_costs_nothing_in_tracking(long_runs):
    plain = long_runs["hybrid"].metrics()["rms_tracking_error"]
    assert long_runs["leakage"].metrics()["rms_tracking_error"] <= 1.1 * plain
