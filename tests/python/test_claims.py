"""The paper's claims (neurocore.claims), each on the reproduction's runs and on its ablation: a
verdict that cannot come out "no" proves nothing, so every claim that holds is shown to flip on
a different run without the ingredient it is about (and a claim that comes out "no" to flip to
"yes" on its control). Thresholds live in neurocore.claims only. The runs are the
reproduction's own (reproduction_runs), simulated once per session."""

import copy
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


def test_bounded_judges_the_level_against_the_scale_as_well_as_the_trend():
    flat = [_signal(h, lambda t: 1.0 + 0 * t) for h in (120.0, 600.0)]
    # the scale's per-period maximum is 1.3 (1 + the ripple's 0.3): x's level is 1.3 too
    near, far = (np.ones_like(t) for t, _ in flat), (0.1 * np.ones_like(t) for t, _ in flat)
    v = claims._bounded("c", "x", flat, "", (), list(near), "s")
    assert (v.outcome, v.level) == ("yes", pytest.approx(1.3, rel=1e-3))  # sampled ripple
    assert v.level_threshold == claims.IDENTIFICATION_RANGE and "level <= 2" in v.needs
    # flat, so the trend alone passes; 13 times the scale is out of range
    v = claims._bounded("c", "x", flat, "", (), list(far), "s")
    assert v.value <= claims.GROWTH_PER_DECADE
    assert (v.holds, v.decided, v.outcome) == (False, True, "no")
    assert v.level == pytest.approx(13.0, rel=1e-3) and v.note.startswith("out of range")
    assert v.text == f"{v.value_text}, level 13"
    # in range on one horizon only: the horizons disagree
    scales = [np.ones_like(flat[0][0]), 0.1 * np.ones_like(flat[1][0])]
    assert claims._bounded("c", "x", flat, "", (), scales, "s").outcome == "not shown"
    # without a scale there is no level
    v = claims._bounded("c", "x", flat, "")
    assert math.isnan(v.level) and v.text == v.value_text and "level" not in v.needs
    assert v.as_dict()["level"] is None
    # a scale for each horizon or none: one of two would leave a horizon's level unjudged
    with pytest.raises(ValueError, match="1 scales for 2 runs"):
        claims._bounded("c", "x", flat, "", (), scales[:1], "s")


@pytest.fixture(scope="module")
def found():
    return {c.verdict.claim: c for c in reproduce.verdicts(all_runs())}


def test_every_claim_flips_on_its_ablation(found):
    assert len(found) == 10
    for claim, c in found.items():
        assert c.run, claim
        # a claim that holds (or is not shown) must come out "no" on its ablation; one that
        # comes out "no" must come out "yes" on its control
        assert c.expected == ("yes" if c.verdict.outcome == "no" else "no"), claim
        assert c.flips and c.ablation.outcome == c.expected, (claim, c.ablation)
    # the controls: the printed law's weights, which are "no" on the claim's own runs
    assert [claim for claim, c in found.items() if c.expected == "yes"] == [
        "the weights stay bounded (PD loop, printed law)",
        "the weights stay bounded (hybrid loop, printed law)"]


def test_a_check_that_does_not_flip_says_so():
    v = claims.Verdict("c", "m", 1.0, ">= 2", False)
    assert not claims.Checked(v, v, "the same run").flips  # "no" on both
    assert not claims.Checked(v, v, "a control", expected="yes").flips
    yes = claims.Verdict("c", "m", 3.0, ">= 2", True)
    assert claims.Checked(yes, v, "an ablation").flips
    assert not claims.Checked(yes, yes, "an ablation").flips


def test_hybrid_beats_pd_and_not_with_the_feedforward_alone():
    pd = run("pd")
    assert claims.hybrid_beats_pd(pd, run("hybrid")).holds
    ablation = run("feedforward_only")  # no neural term, no learning, k = 0
    c = ablation.scenario.controller
    assert (c.k, c.neural_term, c.learning) == (0.0, False, False)
    assert not claims.hybrid_beats_pd(pd, ablation).holds


def test_learning_improves_tracking_and_not_from_the_weights_it_learned():
    v = claims.learning_improves_tracking(run("hybrid"), run("hybrid_no_learning"))
    assert v.holds, v
    # the ablation: the same pair of runs, learning on and off, started from the weights the
    # learning run ended with, where little is left to learn
    on, off = run("hybrid_trained"), run("hybrid_trained_no_learning")
    learned = run("hybrid").W[-1]
    assert on.scenario.controller.learning and not off.scenario.controller.learning
    for r in (on, off):
        np.testing.assert_array_equal(r.W[0], learned)
    assert np.abs(on.W[-1] - learned).max() > 1  # learning is on, and changes W ...
    np.testing.assert_array_equal(off.W[-1], learned)  # ... which stays put without it
    # the two runs differ: learning enters u (the ablation is no bitwise copy of its pair)
    assert np.abs(on.q - off.q).max() > 1e-3 and np.abs(on.tau - off.tau).max() > 1e-2
    v = claims.learning_improves_tracking(on, off)
    assert not v.holds and 1.0 < v.value < claims.LEARNING_GAIN, v
    # one change from the claim's pair: W(0); everything else is the claim's runs' setup
    for ablation, claim in ((on, run("hybrid")), (off, run("hybrid"))):
        s = copy.copy(ablation.scenario)
        s.controller.identifier.W0 = claim.scenario.controller.identifier.W0
        s.controller.learning = True
        s.name = claim.scenario.name
        assert s == claim.scenario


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
PAIRS = [("pd", None), ("hybrid", None), ("hybrid_leakage", None), ("pd_no_learning", ABLATION),
         ("hybrid_no_learning", ABLATION), ("hybrid_no_leakage", ABLATION)]


def _setup(scenario, duration=None):
    """The scenario with its name, start and duration set aside (those of the claim's longer
    run): what is left is the loop."""
    s = copy.copy(scenario)
    s.name = "loop"
    s.sim.q0, s.sim.qd0 = np.array([0.0, 0.0]), np.array([3.14, 0.6])
    s.sim.duration = duration or s.sim.duration
    return s


@pytest.mark.parametrize("prefix, horizons", PAIRS)
def test_the_two_horizons_are_two_runs_not_one_and_its_prefix(prefix, horizons):
    short, long = _two(prefix, *([horizons] if horizons else []))
    expected = horizons or (600.0, 3000.0)
    assert (short.scenario.sim.duration, long.scenario.sim.duration) == expected
    # the shorter starts elsewhere: it is not the longer run's beginning
    np.testing.assert_array_equal(short.scenario.sim.q0, reproduce.OTHER_START["q0"])
    np.testing.assert_array_equal(long.scenario.sim.q0, [0.0, 0.0])
    np.testing.assert_array_equal(long.scenario.sim.qd0, [3.14, 0.6])
    n = len(short.t)
    np.testing.assert_array_equal(long.t[:n], short.t)
    assert np.abs(long.q[:n] - short.q).max() > 0.1
    assert np.abs(long.q[1] - short.q[1]).max() > 0.1  # apart from the first logged sample
    # ... of the same loop
    assert _setup(short.scenario, long.scenario.sim.duration) == _setup(long.scenario)


def test_weights_bounded_only_with_the_sigma_modification():
    for prefix in ("pd", "hybrid"):  # the printed law: ‖W‖_F still rising
        v = claims.weights_bounded(_two(prefix), prefix)
        assert not v.holds and v.value > claims.GROWTH_PER_DECADE, v
        # its control: learning off, W frozen at W(0) = ones, ‖W‖_F = 2 throughout: "yes"
        control = _two(f"{prefix}_no_learning", ABLATION)
        for r in control:
            np.testing.assert_array_equal(r.W[-1], np.ones((2, 2)))
        v = claims.weights_bounded(control, prefix)
        assert (v.outcome, v.decided) == ("yes", True), v
    v = claims.weights_bounded(_two("hybrid_leakage"), "σ-modification")
    assert v.holds and v.decided, v
    assert run("hybrid_leakage_600s").scenario.controller.identifier.leakage == \
        reproduce.LEAKAGE == 0.01


def test_the_sigma_modification_has_its_own_ablation_runs():
    ablation = _two("hybrid_no_leakage", ABLATION)
    v = claims.weights_bounded(ablation, "σ-modification")
    assert v.outcome == "no" and v.value > claims.GROWTH_PER_DECADE, v
    # its own runs, not the printed-law rows' (other horizons), of the claim's loop with one
    # change: σ_w = 0
    printed = {id(r) for r in _two("hybrid")}
    assert not printed & {id(r) for r in ablation}
    leak = _two("hybrid_leakage")
    for r, claim in zip(ablation, leak):
        assert r.scenario.controller.identifier.leakage == 0.0
        s = _setup(r.scenario, claim.scenario.sim.duration)
        s.controller.identifier.leakage = reproduce.LEAKAGE
        assert s == _setup(claim.scenario)


def _one_change_learning_off(ablation, claim):
    """The ablation's scenario is the claim's loop with learning off, and nothing else."""
    s = _setup(ablation.scenario, claim.scenario.sim.duration)
    if s.observer is not None:  # PD: the observing identifier's K̄ = 0
        np.testing.assert_array_equal(s.observer.K_bar, np.zeros((2, 2)))
        s.observer.K_bar = claim.scenario.observer.K_bar
    else:
        assert not s.controller.learning
        s.controller.learning = True
    assert s == _setup(claim.scenario)


@pytest.mark.parametrize("loop", ["pd", "hybrid"])
def test_identification_error_bounded_and_not_without_learning_by_its_level(loop):
    runs = _two(loop)
    v = claims.identification_error_bounded(runs, loop)
    # the outcome is the two horizons' trends read against the threshold, whatever they are
    rising = [claims.growth(r.t, np.linalg.norm(r.identification_error, axis=1))["per_decade"]
              > claims.GROWTH_PER_DECADE for r in runs]
    expected = "no" if all(rising) else "not shown" if any(rising) else "yes"
    assert v.outcome == expected != "no", v
    assert v.level <= claims.IDENTIFICATION_RANGE
    if loop == "pd":
        assert v.outcome == "yes"
    assert all(claims.faults(r) == "" for r in runs)
    # the ablation: learning off on the paper's reference, one change
    ablation = _two(f"{loop}_no_learning", ABLATION)
    for r, claim in zip(ablation, runs):
        _one_change_learning_off(r, claim)
        np.testing.assert_array_equal(r.W[-1], np.ones((2, 2)))
        assert claims.faults(r) == ""
    a = claims.identification_error_bounded(ablation, f"{loop}, learning off")
    # ‖Δ‖ is as flat as with learning: the trend alone would say "yes" ...
    assert abs(a.value) <= claims.GROWTH_PER_DECADE / 10, a
    # ... but it is flat at many times ‖q̄‖, some 10 times the level with learning
    assert a.level > claims.IDENTIFICATION_RANGE and a.level > 5 * v.level, a
    assert (a.outcome, a.decided) == ("no", True), a
    assert "out of range" in a.note
    # the level, independently: the mean of the per-period maxima of ‖Δ‖ over ‖q̄‖'s, on the
    # whole periods of each run's second half; the verdict's is the larger of the two runs
    period, levels = 2 * np.pi, []
    for r in ablation:
        t = r.t
        d, q = np.linalg.norm(r.identification_error, axis=1), np.linalg.norm(r.qbar, axis=1)
        keep = [k for k in range(int(t[-1] // period)) if k * period >= t[-1] / 2]
        windows = [(t >= k * period) & (t < (k + 1) * period) for k in keep]
        levels.append(np.mean([d[w].max() for w in windows]) /
                      np.mean([q[w].max() for w in windows]))
    assert a.level == pytest.approx(max(levels), rel=1e-12)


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
                 f"at most {claims.IDENTIFICATION_RANGE:g} times",
                 "q(0) = ({:g}, {:g})".format(*reproduce.OTHER_START["q0"]),
                 f"σ_w = {reproduce.LEAKAGE:g}"):
        assert text in section, text
    for name, field, value in (("hybrid_thin_layer", "delta", "δ = 0.001"),
                               ("hybrid_wide_layer", "delta", "δ = 10")):
        assert value == f"δ = {getattr(reproduce.SCENARIOS[name]().controller, field):g}"
        assert value in section
    gain = reproduce.SCENARIOS["hybrid_slow_learning"]().controller.identifier.K_bar[0, 0]
    assert f"K̄ = {gain:g} I" in section
