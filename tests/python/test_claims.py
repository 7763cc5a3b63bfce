"""The paper's claims (SPEC section 4), asserted on the simulated numbers of the paper's setup."""

import numpy as np
import pytest

import neurocore as nc


@pytest.fixture(scope="module")
def runs():
    kinds = {
        "pd": nc.Scenario.paper("pd"),
        "hybrid": nc.Scenario.paper("hybrid"),
        "no_learning": nc.Scenario.paper("hybrid", learning=False),
        "sign": nc.Scenario.paper("sign"),
    }
    return {name: nc.simulate(s) for name, s in kinds.items()}


def rms(r):
    return r.metrics()["rms_tracking_error"]


def test_hybrid_tracks_at_least_100_times_better_than_pd(runs):
    assert rms(runs["pd"]) >= 100 * rms(runs["hybrid"])


def test_learning_on_beats_learning_off(runs):
    assert rms(runs["hybrid"]) < rms(runs["no_learning"])
    # learning really changed W; without it W stays at W(0)
    np.testing.assert_array_equal(runs["no_learning"].W[-1], np.ones((2, 2)))
    assert np.abs(runs["hybrid"].W[-1] - 1).max() > 1


def test_boundary_layer_cuts_chattering_100_fold_at_similar_tracking(runs):
    hybrid, sign = runs["hybrid"], runs["sign"]
    assert sign.torque_variation >= 100 * hybrid.torque_variation
    assert rms(hybrid) <= 5 * rms(sign)


def test_no_training_phase_is_needed(runs):
    # from W(0) = ones and no pretraining, the hybrid error drops below a tenth of PD's RMS
    # error within 5 s and stays there
    r = runs["hybrid"]
    e = np.linalg.norm(r.tracking_error, axis=1)
    assert e[r.t >= 5.0].max() <= 0.1 * rms(runs["pd"])


def weight_rises(r):
    """Rise of max ‖W‖_F over the first and over the second half of the run."""
    w = np.linalg.norm(r.W.reshape(len(r.t), 4), axis=1)
    half = r.t >= r.t[-1] / 2
    return w[~half].max() - w[0], w[half].max() - w[~half].max()


@pytest.mark.parametrize("kind", ["pd", "hybrid"])
def test_identification_error_and_weights_stay_bounded_over_60_s(kind):
    r = nc.simulate(nc.Scenario.paper(kind, duration=60.0, log_every=100))
    assert not r.diverged and np.isfinite(r.W).all() and np.isfinite(r.xhat).all()
    half = r.t >= 30.0
    delta = np.linalg.norm(r.identification_error, axis=1)
    # Δ: the second half stays below the first (which holds the start-up transient)
    assert delta[half].max() <= delta[~half].max()
    # W under the printed dead-zone law drifts while ‖Δ‖ stays above the threshold (Theorem 1
    # assumes η̄ bounds the modelling error; η̄ = 1 does not), but the drift slows down: the
    # second 30 s add less than a quarter of what the first 30 s added
    first, second = weight_rises(r)
    assert first > 0 and second <= 0.25 * first


def test_sigma_modification_stops_the_weight_drift():
    s = nc.Scenario.paper("hybrid", duration=60.0, log_every=100)
    s.controller.identifier.leakage = 0.01
    r = nc.simulate(s)
    first, second = weight_rises(r)
    assert second <= 0.01 * first
    # and costs nothing in tracking against the paper's law
    plain = nc.simulate(nc.Scenario.paper("hybrid", duration=60.0, log_every=100))
    assert r.metrics()["rms_tracking_error"] <= 1.1 * plain.metrics()["rms_tracking_error"]
