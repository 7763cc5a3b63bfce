"""The paper's claims (neurocore.claims), each on the reproduction's runs and on its ablation: a
verdict that cannot come out "no" proves nothing, so every claim that holds is shown to flip on
a different run without the ingredient it is about. Thresholds live in neurocore.claims only.
The runs are the reproduction's own (reproduction_runs), simulated once per session."""

import math

import numpy as np
import pytest
from reproduction_runs import all_runs, run

from neurocore import claims, reproduce


def test_distinct_shows_the_digits_that_separate_value_and_threshold():
    assert claims.distinct(1.0096, 1.01) == "1.0096"  # not "1.01 <= 1.01"
    assert claims.distinct(1.0063, 1.01) == "1.006"
    assert claims.distinct(0.0555, 0.05) == "0.0555"
    assert claims.distinct(0.05004, 0.05) == "0.05004"
    assert claims.distinct(251.3, 100.0) == "251"
    assert claims.distinct(0.05, 0.05) == "0.05"  # equal: no digits can separate them
    assert claims.distinct(math.inf, 1.0) == "inf"
    for value in (0.04999999, 0.0500001, 1.00999, 0.99999):  # the side is always kept
        text = claims.distinct(value, 0.05 if value < 0.5 else 1.01 if value > 1 else 1.0)
        threshold = 0.05 if value < 0.5 else 1.01 if value > 1 else 1.0
        assert (float(text) > threshold) == (value > threshold), (value, text)


def _signal(duration, level, dt=0.05):
    t = np.arange(0.0, duration + dt / 2, dt)
    return t, level(t) + 0.3 * np.sin(t) ** 2  # a ripple at the reference's period


def test_growth_against_numpy_per_period_maxima_and_a_log_fit():
    t, x = _signal(600.0, lambda t: 2.0 + 0.5 * np.log1p(t))
    g = claims.growth(t, x)
    # independent: whole periods by index, their maxima, the fit on the second half
    period = 2 * np.pi
    whole = int(600.0 // period)
    maxima = np.array([x[(t >= k * period) & (t < (k + 1) * period)].max()
                       for k in range(whole)])
    mid = (np.arange(whole) + 0.5) * period
    half = mid - period / 2 >= 300.0
    slope, _ = np.polyfit(np.log10(mid[half]), maxima[half], 1)
    assert g["periods"] == np.count_nonzero(half) >= claims.MIN_PERIODS
    assert g["slope"] == pytest.approx(slope, rel=1e-12)
    assert g["per_decade"] == pytest.approx(slope / maxima[half].mean(), rel=1e-12)
    # 0.5 ln t rises by 0.5 ln 10 a decade
    assert g["slope"] == pytest.approx(0.5 * np.log(10), rel=0.02)


def test_growth_tells_a_bound_from_logarithmic_growth():
    bounded = claims.growth(*_signal(600.0, lambda t: 3.0 - 2.0 * np.exp(-t / 30.0)))
    rising = claims.growth(*_signal(600.0, lambda t: 1.0 + 0.5 * np.log1p(t)))
    assert abs(bounded["per_decade"]) < 1e-3
    assert rising["per_decade"] > claims.GROWTH_PER_DECADE
    with pytest.raises(ValueError, match="periods"):
        claims.growth(*_signal(60.0, lambda t: t))


def test_bounded_is_yes_no_or_not_shown_from_both_horizons():
    flat = [_signal(h, lambda t: 1.0 + 0 * t) for h in (120.0, 600.0)]
    log = [_signal(h, lambda t: 1.0 + 0.5 * np.log1p(t)) for h in (120.0, 600.0)]
    v = claims._bounded("c", "x", flat, "")
    assert (v.holds, v.decided, v.outcome) == (True, True, "yes")
    v = claims._bounded("c", "x", log, "")
    assert (v.holds, v.decided, v.outcome) == (False, True, "no")
    assert v.value == max(claims.growth(*r)["per_decade"] for r in log)
    v = claims._bounded("c", "x", [flat[0], log[1]], "")
    assert (v.holds, v.decided, v.outcome) == (False, False, "not shown")
    assert v.note.startswith("not shown: the horizons disagree")
    # a loop that left its law on some run shows no bound, however flat the signal
    v = claims._bounded("c", "x", flat, "", ["", "measurement_fault on 7 ticks"])
    assert (v.holds, v.decided, v.outcome) == (False, True, "no")
    assert "600 s: measurement_fault on 7 ticks" in v.note


@pytest.fixture(scope="module")
def found():
    return {v.claim: (v, ablated, what) for v, ablated, what in reproduce.verdicts(all_runs())}


def test_every_claim_says_no_on_its_ablation(found):
    assert len(found) == 10
    for claim, (v, ablated, what) in found.items():
        if v.holds:
            assert ablated is not None and what, claim
        if ablated is not None:
            assert ablated.outcome == "no", (claim, ablated)
    # only the printed law's weights go without one: they are the σ-modification's ablation
    assert [c for c, (_, a, _) in found.items() if a is None] == [
        "the weights stay bounded (PD loop, printed law)",
        "the weights stay bounded (hybrid loop, printed law)"]


def test_hybrid_beats_pd_and_not_with_the_feedforward_alone():
    pd = run("pd")
    assert claims.hybrid_beats_pd(pd, run("hybrid")).holds
    ablation = run("feedforward_only")  # no neural term, no learning, k = 0
    c = ablation.scenario.controller
    assert (c.k, c.neural_term, c.learning) == (0.0, False, False)
    assert not claims.hybrid_beats_pd(pd, ablation).holds


def test_learning_improves_tracking_and_not_where_w_does_not_enter_u():
    v = claims.learning_improves_tracking(run("hybrid"), run("hybrid_no_learning"))
    assert v.holds, v
    on, off = run("sliding"), run("sliding_no_learning")
    assert on.scenario.controller.learning and not off.scenario.controller.learning
    assert np.abs(on.W[-1] - 1).max() > 1  # learning changed W, which u1 does not use
    np.testing.assert_array_equal(off.W[-1], np.ones((2, 2)))
    v = claims.learning_improves_tracking(on, off)
    assert not v.holds and v.value == pytest.approx(1.0, abs=1e-12), v


def test_no_training_phase_against_trained_weights_and_not_with_slow_learning():
    pd, hybrid, trained = run("pd"), run("hybrid"), run("hybrid_trained")
    np.testing.assert_array_equal(trained.W[0], hybrid.W[-1])  # started from what it learned
    v = claims.no_training_phase(hybrid, trained, pd)
    assert v.holds and v.value <= claims.TRAINING_DELAY, v
    slow = run("hybrid_slow_learning")
    np.testing.assert_allclose(slow.scenario.controller.identifier.K_bar, 0.1 * np.eye(2))
    v = claims.no_training_phase(slow, run("hybrid_slow_learning_trained"), pd)
    assert not v.holds and v.value > claims.TRAINING_DELAY, v
    # learning off never reaches the accuracy: an infinite delay
    assert math.isinf(claims.no_training_phase(run("hybrid_no_learning"), trained, pd).value)


def test_the_training_accuracy_alone_needs_no_learning():
    """Why the claim is measured against trained weights: 2 % of PD's error is reached by the
    sign law with W frozen at W(0) as well, so reaching it says nothing about learning."""
    from neurocore import Scenario, simulate

    tolerance = claims.TRAINING_TOLERANCE * run("pd").metrics()["rms_tracking_error"]
    frozen_sign = simulate(Scenario.paper("sign", learning=False))
    assert claims.time_within(frozen_sign, tolerance) < 4.0  # docs/theory.md section 10


def test_boundary_layer_removes_chattering_and_not_when_it_is_thin():
    sign, thin = run("sign"), run("hybrid_thin_layer")
    assert claims.boundary_layer_removes_chattering(run("hybrid"), sign).holds
    assert thin.scenario.controller.delta == pytest.approx(1e-3)
    v = claims.boundary_layer_removes_chattering(thin, sign)
    assert not v.holds, v


def test_switching_frequency_counts_every_tick():
    # both runs log every tick: count the sign changes of τ independently
    for name in ("hybrid", "sign"):
        r = run(name)
        expected = []
        for j in range(2):
            signs = np.sign(r.tau[:, j])
            signs = signs[signs != 0]
            expected.append(np.count_nonzero(signs[1:] != signs[:-1]) / 20.0)
        np.testing.assert_allclose(r.metrics()["switching_frequency"], expected, rtol=1e-12)
    assert min(run("sign").metrics()["switching_frequency"]) > 1000  # kHz chattering
    assert max(run("hybrid").metrics()["switching_frequency"]) < 10


def test_layer_tracks_like_sign_and_not_with_a_wide_layer():
    assert claims.layer_tracks_like_sign(run("hybrid"), run("sign")).holds
    wide = run("hybrid_wide_layer")  # a layer 100 times the paper's: u2 too soft to track
    assert wide.scenario.controller.delta == pytest.approx(10.0)
    assert not claims.layer_tracks_like_sign(wide, run("sign")).holds


def _two(prefix, horizons=(reproduce.LONG, reproduce.LONGER)):
    return [run(f"{prefix}_{h:g}s") for h in horizons]


ABLATION = (reproduce.ABLATION_LONG, reproduce.ABLATION_LONGER)


def test_the_long_runs_are_one_loop_on_two_horizons():
    for prefix in ("pd", "hybrid", "hybrid_leakage"):
        short, long = _two(prefix)
        assert (short.scenario.sim.duration, long.scenario.sim.duration) == (600.0, 3000.0)
        # the same loop: the longer run starts as the shorter one did
        n = len(short.t)
        np.testing.assert_array_equal(long.q[:n], short.q)


def test_weights_bounded_only_with_the_sigma_modification():
    for prefix in ("pd", "hybrid"):  # the printed law: ‖W‖_F still rising
        v = claims.weights_bounded(_two(prefix), prefix)
        assert not v.holds and v.value > claims.GROWTH_PER_DECADE, v
    v = claims.weights_bounded(_two("hybrid_leakage"), "σ-modification")
    assert v.holds and v.decided, v
    assert run("hybrid_leakage_600s").scenario.controller.identifier.leakage == 0.01


def test_identification_error_bounded_pd_loop_and_not_without_learning_on_a_run_away_reference():
    assert claims.identification_error_bounded(_two("pd"), "PD").holds
    ramp = _two("pd_ramp_no_learning", ABLATION)
    # q* = (RAMP t, 1): q̄ grows without bound, x̂ (bounded for a bounded torque and frozen W)
    # cannot follow
    np.testing.assert_allclose(ramp[1].q_ref[-1], [reproduce.RAMP * ABLATION[1], 1.0],
                               rtol=1e-3)
    np.testing.assert_array_equal(ramp[1].W[-1], np.ones((2, 2)))
    v = claims.identification_error_bounded(ramp, "PD, learning off, ramp")
    assert v.outcome == "no", v


def test_identification_error_hybrid_loop_and_not_without_learning_on_a_run_away_reference():
    runs = _two("hybrid")
    v = claims.identification_error_bounded(runs, "hybrid")
    # the outcome is the two horizons' trends read against the threshold, whatever they are
    rising = [claims.growth(r.t, np.linalg.norm(r.identification_error, axis=1))["per_decade"]
              > claims.GROWTH_PER_DECADE for r in runs]
    expected = "no" if all(rising) else "not shown" if any(rising) else "yes"
    assert v.outcome == expected != "no", v
    ablation = _two("hybrid_ramp_no_learning", ABLATION)
    assert not ablation[0].scenario.controller.learning
    v = claims.identification_error_bounded(ablation, "hybrid, learning off, ramp")
    assert v.outcome == "no", v
    # tracking is lost: q leaves the measurement bound and the fault protocol takes over, which
    # holds ‖Δ‖ still; that is no bound of the law
    assert claims.faults(runs[1]) == ""
    assert "measurement_fault" in claims.faults(ablation[1])
    assert "fault protocol" in v.note


def test_sigma_modification_costs_nothing_in_tracking():
    plain = run("hybrid_600s").metrics()["rms_tracking_error"]
    assert run("hybrid_leakage_600s").metrics()["rms_tracking_error"] <= 1.1 * plain


def test_theory_states_the_thresholds_and_ablations_the_code_uses():
    """docs/theory.md section 10 explains the verdicts in words: its numbers are these."""
    from pathlib import Path

    theory = (Path(__file__).resolve().parents[2] / "docs" / "theory.md").read_text()
    section = theory.split("## 10. How the reproduction judges the paper's claims")[1]
    for text in (f"at most {claims.GROWTH_PER_DECADE:.0%}".replace("%", " %"),
                 f"{claims.TRAINING_TOLERANCE:.0%}".replace("%", " %") + " of PD's",
                 f"at most {claims.TRAINING_DELAY:g} s",
                 f"{reproduce.LONG:g} s and {reproduce.LONGER:g} s",
                 f"{reproduce.ABLATION_LONG:g} s and {reproduce.ABLATION_LONGER:g} s",
                 f"q* = ({reproduce.RAMP:g} t, 1)"):
        assert text in section, text
    for name, field, value in (("hybrid_thin_layer", "delta", "δ = 0.001"),
                               ("hybrid_wide_layer", "delta", "δ = 10")):
        assert value == f"δ = {getattr(reproduce.SCENARIOS[name]().controller, field):g}"
        assert value in section
    gain = reproduce.SCENARIOS["hybrid_slow_learning"]().controller.identifier.K_bar[0, 0]
    assert f"K̄ = {gain:g} I" in section
