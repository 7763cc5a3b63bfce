"""The benchmark study (neurocore.studies.benchmark): a table with every controller x condition
x arm, gains frozen at the tuning's eligible argmin, a tuning of the same log-spaced budget for
every controller that extends a range whose edge holds the best point, a torque-use constraint,
metrics equal to NumPy's on the logged arrays, medians and quartiles over draws of the arm, a
model-free rule that reads no model, and a reading that says what the numbers say, "loses" and
"ties" as readily as "wins". The runs are short, and on the two-link arm wherever the robots
add nothing; the tuning's search is also checked on synthetic score surfaces."""

import dataclasses
import json
import re
from types import SimpleNamespace

import numpy as np
import pytest

import neurocore as nc
from neurocore import _core
from neurocore.reproduce import u2_bound
from neurocore.results import simulate
from neurocore.studies import benchmark as bm

from robot_support import HAVE_DATA, HAVE_ROBOTS, WHY_NOT, needs_data

SHORT = dict(duration=2.0, settle_time=1.0, tune_duration=1.0, tune_settle=0.5)


@pytest.fixture(scope="module")
def two_link():
    return bm.arm_setup("two_link")


@pytest.fixture(scope="module")
def ran(tmp_path_factory):
    out = tmp_path_factory.mktemp("benchmark")
    return out, bm.benchmark_study(out, arms=["two_link"], progress=False, **SHORT)


# --- the table ----------------------------------------------------------------------------------

def test_the_table_has_every_controller_condition_and_arm(ran):
    _, r = ran
    expected = list(bm.LABELS)
    keys = [(row["arm"], row["condition"], row["controller"]) for row in r.rows]
    assert sorted(keys) == sorted(("two_link", cond, c) for cond in bm.CONDITIONS
                                  for c in expected)
    assert all(np.isfinite(row["rms"]) and len(row["rms_per_joint"]) == 2 for row in r.rows)
    # the conditions differ where they should: the heavier arm is tracked differently by PD
    pd = {row["condition"]: row["rms"] for row in r.rows if row["controller"] == "pd"}
    assert pd["masses +20 %"] != pd["exact"] and pd["payload"] != pd["exact"]


def test_the_study_writes_its_files_and_the_summary_is_its_readme_block(ran):
    out, r = ran
    assert sorted(p.name for p in r.files) == sorted([
        "benchmark_two_link.png", "benchmark_tuning_two_link.png", "benchmark.csv",
        "benchmark_draws.csv", "benchmark_tuning.csv", "benchmark_gains.json", "benchmark.md",
        "benchmark_summary.md"])
    # the JSON holds what the tuning chose, the gains the runs used
    chosen = json.loads((out / "benchmark_gains.json").read_text())
    assert chosen["budget_per_controller"] == bm.BUDGET
    for c in bm.LABELS:
        assert chosen["arms"]["two_link"][c]["gains"] == pytest.approx(
            r.summary["gains"][("two_link", c)], rel=1e-15)
        assert chosen["arms"]["two_link"][c]["runs"] == bm.BUDGET
    summary = (out / "benchmark_summary.md").read_text()
    for reading in bm.reading(r.rows, ["two_link"]):
        assert reading in summary and reading in (out / "benchmark.md").read_text()
    assert summary.startswith("- machine: ") and "\n- time: " in summary
    # the runs it states are every tuning run and every draw's run, not the table's rows
    runs = len(r.summary["tuning"]) + len(r.summary["draw_rows"])
    assert runs > len(r.summary["tuning"]) + len(r.rows)
    assert f"(tuning and benchmark, {runs} runs)" in summary
    # one table line per arm and condition, and per torque measure; a column per controller
    lines = [x for x in summary.splitlines() if x.startswith("| two_link")]
    assert len(lines) == len(bm.CONDITIONS) + len(bm.TORQUE_USE)
    exact = {row["controller"]: row for row in r.rows if row["condition"] == "exact"}
    peaks = next(x for x in lines if "peak abs" in x).split("|")[3:-1]
    assert [float(v) for v in peaks] == [float(f"{exact[c]['peak_torque_over_limit']:.3g}")
                                         for c in bm.LABELS]
    assert all(x.count("|") == 3 + len(r.summary["gains"]) for x in lines)


def test_update_readme_replaces_only_the_block_between_the_markers(tmp_path):
    readme = tmp_path / "README.md"
    readme.write_text("# x\n")
    assert not bm.update_readme("new\n", readme)  # no markers: left alone
    readme.write_text(f"a\n{bm.README_START} generated -->\nold\n{bm.README_END}\nb\n")
    assert bm.update_readme("new\n", readme)
    assert readme.read_text() == f"a\n{bm.README_START} generated -->\nnew\n{bm.README_END}\nb\n"


# --- the tuning ---------------------------------------------------------------------------------

def test_frozen_gains_are_the_tuning_conditions_eligible_argmin(ran):
    _, r = ran
    tuning = r.summary["tuning"]
    for (arm, controller), gains in r.summary["gains"].items():
        points = [t for t in tuning if t["arm"] == arm and t["controller"] == controller]
        assert len(points) == bm.BUDGET  # the same budget for every controller
        eligible = [t for t in points if t["eligible"]]
        best = min(eligible or points, key=lambda t: t["score"])
        assert gains == best["gains"]
        # and every condition and draw ran with these gains
        assert all(row["gains"] == gains for row in r.summary["draw_rows"]
                   if row["arm"] == arm and row["controller"] == controller)
    # Slotine-Li's third stage is Γ, nine values at one (Λ, K); the others tune two gains only
    gammas = [t for t in tuning if t["controller"] == "slotine_li" and len(t["exponents"]) == 3]
    assert sorted(t["exponents"][2] for t in gammas) == sorted(bm.GAMMA_EXPONENTS)
    assert len({t["exponents"][:2] for t in gammas}) == 1
    assert all(len(t["gains"]) == 2 for t in tuning if t["controller"] != "slotine_li")


def test_tuning_runs_last_a_period_of_the_reference_after_their_settle_time(two_link):
    for arm in bm.ARM_NAMES:
        assert bm.TUNE_DURATION[arm] - bm.TUNE_SETTLE[arm] >= 2 * np.pi
        assert bm.DURATION[arm] - bm.SETTLE[arm] >= 2 * np.pi  # and the benchmark's runs
    f = np.asarray(two_link.reference.frequency, float)
    assert 2 * np.pi / f.min() == pytest.approx(bm.REFERENCE_PERIOD)


def test_tune_ranks_a_diverged_run_last_and_picks_the_lowest_error():
    def point(k, rms, diverged=False):
        metrics = {"rms_tracking_error": rms, "diverged": diverged}
        return {"arm": "a", "controller": "c", "gains": {"k": k}, "score": bm._score(metrics)}

    rows = [point(1, 0.3), point(2, 0.001, diverged=True), point(3, 0.2), point(4, float("nan"))]
    assert bm.tune(rows) == {("a", "c"): {"k": 3}}
    assert bm._score({}) == float("inf")  # a failed run


def _metrics(rms=0.01, clipped=0, ticks=1000, variation=1.0):
    return {"rms_tracking_error": rms, "diverged": False, "ticks": ticks,
            "fault_ticks": {"torque_limited": clipped}, "clipped_share": clipped / ticks,
            "torque_variation_rate": variation}


def test_the_torque_constraint_excludes_a_better_run_that_breaks_it():
    limit = np.array([100.0, 50.0])
    assert bm.eligible(_metrics(), limit)
    # clipped on more than 1 % of the ticks, or a variation rate above 10 x the top limit /s
    assert not bm.eligible(_metrics(clipped=11), limit)
    assert bm.eligible(_metrics(clipped=10), limit)
    top = bm.MAX_VARIATION_OVER_LIMIT * 100.0
    assert not bm.eligible(_metrics(variation=1.001 * top), limit)
    assert bm.eligible(_metrics(variation=top), limit)
    assert not bm.eligible({}, limit)  # a failed run
    assert not bm.eligible(dict(_metrics(), diverged=True), limit)
    assert not bm.eligible(_metrics(rms=float("nan")), limit)

    def row(k, m):
        return {"arm": "a", "controller": "c", "gains": {"k": k}, "score": bm._score(m),
                "eligible": bm.eligible(m, limit)}

    rows = [row(1, _metrics(rms=0.001, variation=5 * top)), row(2, _metrics(rms=0.01)),
            row(3, _metrics(rms=0.0001, clipped=500)), row(4, _metrics(rms=0.02))]
    assert bm.tune(rows) == {("a", "c"): {"k": 2}}
    # none eligible: the lowest score, flagged by tuning_choices; a diverged run is never
    # preferred to a finite one that breaks the constraint
    assert bm.tune([rows[0], rows[2]]) == {("a", "c"): {"k": 3}}
    gone = row(5, dict(_metrics(), diverged=True))
    assert bm.tune([rows[0], gone]) == {("a", "c"): {"k": 1}}


def test_the_grid_is_log_spaced_over_two_decades_with_the_same_budget_for_everyone(two_link):
    assert bm.COARSE == pytest.approx(np.linspace(-1, 1, 5))
    assert bm.BUDGET == 25 + 9 + 9
    for controller in bm.LABELS:
        a, b, va, vb = bm.start_gains(two_link, controller)
        points = bm.grid(two_link, controller)
        assert len(points) == 25
        fa = np.log10(sorted({p[a] / va for p in points}))
        fb = np.log10(sorted({p[b] / vb for p in points}))
        # log-spaced: equal steps of half a decade, 10^-1 .. 10^1; computed torque's kp = ω²
        # over four decades (ω over two: its own range)
        wide = 2 if (controller, a) == ("computed_torque", "kp") else 1
        np.testing.assert_allclose(fa, wide * np.array([-1, -0.5, 0, 0.5, 1]), atol=1e-12)
        np.testing.assert_allclose(fb, [-1, -0.5, 0, 0.5, 1], atol=1e-12)
        config = bm.controller_config(two_link, controller, bm.gains_at(two_link, controller,
                                                                        (0.0, 0.0)))
        np.testing.assert_array_equal(config.safety.torque_limit, two_link.design.torque_limit)
    gamma = bm.controller_config(two_link, "slotine_li", bm.gains_at(
        two_link, "slotine_li", (0.0, 0.0, 1.0)))
    np.testing.assert_allclose(gamma.Gamma, 10 * bm.SLOTINE_GAMMA * np.eye(
        two_link.parameter_count))


def test_next_stage_refines_inside_the_range_and_extends_on_its_edge():
    explored = bm.coarse_exponents()
    half = 0.5
    points, steps = bm.next_exponents((0.0, 1.0), explored, (half, half))
    xs, ys = sorted({p[0] for p in points}), sorted({p[1] for p in points})
    np.testing.assert_allclose(xs, [-0.25, 0, 0.25])  # inside: refine
    np.testing.assert_allclose(ys, [1.5, 2.0, 2.5])  # upper edge: 1.5 decades on
    assert steps == pytest.approx([0.25, 0.5]) and len(points) == 9
    points, _ = bm.next_exponents((-1.0, -1.0), explored, (half, half))
    np.testing.assert_allclose(sorted({p[0] for p in points}), [-2.5, -2.0, -1.5])
    assert bm.on_edge((0.0, 1.0), explored) == [False, True]


def _synthetic_tuning(monkeypatch, two_link, surface, controllers=("pd",)):
    """run_tuning on ``two_link`` with every run's metrics from ``surface(exponents)``
    instead of a simulation: (rms, clipped share)."""
    from neurocore.studies.benchmark import running

    def fake_sweep(scenarios, executor=None, **kwargs):
        out = []
        for s in scenarios:
            c = s.name.split("/")[-1]
            a, b, va, vb = bm.start_gains(two_link, c)
            cfg = s.controller
            ga = float(np.max(getattr(cfg, "kp" if a == "kp" else a)))
            gb = float(np.max(getattr(cfg, "kd" if b == "kd" else b)))
            rms, clipped = surface((np.log10(ga / va), np.log10(gb / vb)))
            # in mrad: an RMS error of 1 rad or more is lost (bm.LOST_RMS)
            out.append(SimpleNamespace(metrics=_metrics(rms=1e-3 * rms,
                                                        clipped=int(clipped * 1000))))
        return out

    monkeypatch.setattr(running, "sweep", fake_sweep)
    rows, gains = running.run_tuning({"two_link": two_link}, list(controllers),
                                     duration={"two_link": 1.0}, settle_time={"two_link": 0.5})
    return rows, gains, running.tuning_choices(rows)


def test_the_tuning_extends_a_range_towards_an_optimum_outside_it(monkeypatch, two_link):
    # the optimum at 10^1.6 x kp (beyond stage 1's 10^1) and 10^-0.1 x kd: stage 2 extends kp
    # by 1.5 decades, stage 3 refines around the new best; nothing is left on an edge
    rows, gains, choices = _synthetic_tuning(
        monkeypatch, two_link, lambda e: (1 + (e[0] - 1.6) ** 2 + (e[1] + 0.1) ** 2, 0.0))
    chosen = choices[("two_link", "pd")]
    assert len(rows) == bm.BUDGET and chosen["runs"] == bm.BUDGET
    assert max(r["exponents"][0] for r in rows) == pytest.approx(2.5)
    # within half the last spacing (a quarter decade) of the optimum
    assert abs(chosen["exponents"][0] - 1.6) <= 0.125 + 1e-12
    assert abs(chosen["exponents"][1] + 0.1) <= 0.125 + 1e-12
    assert chosen["on_edge"] == []


def test_the_tuning_flags_a_gain_whose_optimum_lies_beyond_two_extensions(monkeypatch,
                                                                          two_link):
    rows, _, choices = _synthetic_tuning(
        monkeypatch, two_link, lambda e: (1 + (e[0] + 6) ** 2 + e[1] ** 2, 0.0))
    chosen = choices[("two_link", "pd")]
    # kp extended twice downwards (1.5 decades each), still best on the edge: flagged
    assert chosen["exponents"][0] == pytest.approx(-4.0)
    assert chosen["on_edge"] == ["kp"]


def test_the_tuning_picks_no_run_that_breaks_the_torque_constraint(monkeypatch, two_link):
    # the lower the kd the better, but below 10^-0.5 x kd the torque is clipped on 5 % of ticks
    rows, _, choices = _synthetic_tuning(
        monkeypatch, two_link, lambda e: (1 + e[0] ** 2 + (e[1] + 3), 0.05 if e[1] < -0.5 else 0))
    chosen = choices[("two_link", "pd")]
    assert chosen["eligible"] and chosen["exponents"][1] >= -0.5
    assert min(r["score"] for r in rows) < chosen["rms"]  # a better, ineligible run existed


# --- the rules ----------------------------------------------------------------------------------

def test_model_free_rule_gives_the_sliding_term_half_of_each_torque_limit():
    limit = np.array([150.0, 150.0, 28.0])
    rule = bm.model_free_gains(limit)
    config = _core.HybridConfig(3, k=rule["k"], delta=rule["delta"], Qc=rule["Qc"])
    # the controller's own Pc (Lyapunov with A = -2 I), not the rule's formula
    bound = u2_bound(rule["k"], _core.HybridController(config).Pc)
    np.testing.assert_allclose(bound, 0.5 * limit, rtol=1e-12)
    assert rule["delta"] == 0.1


@pytest.mark.parametrize("limit, a, share, match", [
    ([100.0, np.inf], 2.0, 0.5, "torque_limit"), ([100.0, 0.0], 2.0, 0.5, "torque_limit"),
    ([100.0], 0.0, 0.5, "a "), ([100.0], 2.0, 0.0, "share"), ([100.0], 2.0, 1.5, "share")])
def test_model_free_rule_refuses_bad_inputs(limit, a, share, match):
    with pytest.raises(ValueError, match=match):
        bm.model_free_gains(limit, a=a, share=share)


def test_model_free_rule_reads_no_model_and_the_model_rule_does(two_link):
    # the same arm twice as heavy: the model rule's k follows the masses, the free rule's not
    heavy = nc.ArmParams(m1=2 * nc.ArmParams().m1, m2=2 * nc.ArmParams().m2)
    other = dataclasses.replace(two_link, design=bm.two_link_design(heavy))
    for controller in ("hybrid_free", "sliding"):
        assert bm.start_gains(other, controller) == bm.start_gains(two_link, controller)
    assert bm.start_gains(other, "hybrid_model")[2] > 1.5 * bm.start_gains(
        two_link, "hybrid_model")[2]


def test_two_link_model_rule_is_theorem_2_on_the_exact_inverse_dynamics(two_link):
    d = two_link.design
    t = np.linspace(0, 2 * np.pi, 400)
    q = np.stack([np.sin(t), np.cos(t)], 1)
    qd = np.stack([np.cos(t), -np.sin(t)], 1)
    qdd = -q
    plant = nc.TwoLinkArm(nc.ArmParams())
    u1 = (qdd + qd) + 2 * (qd + q)  # φ − A x* with A = −2 I, Λ = I
    tau = np.array([plant.inverse_dynamics(a, b, c) for a, b, c in zip(q, qd, qdd)])
    d_sup = np.linalg.norm(tau - u1, axis=1).max()
    assert d.d_sup == pytest.approx(d_sup, rel=1e-3)  # the grids differ
    assert d.k == pytest.approx(2 * 0.25 * d.d_sup, rel=1e-12)  # λmax(Pc) = 1/4
    np.testing.assert_array_equal(d.torque_limit, [100.0, 100.0])  # the shipped URDF's


def test_heavier_urdf_scales_every_mass_and_inertia_and_nothing_else():
    from neurocore.robots import urdf_path

    text = urdf_path("two_link").read_text()
    heavy = bm.heavier_urdf(text, 1.2)
    number = r'"([-0-9.e+]+)"'
    for tag in (r"<mass\s+value=", r"ixx=", r"iyy=", r"izz="):
        before = [float(x) for x in re.findall(tag + number, text)]
        after = [float(x) for x in re.findall(tag + number, heavy)]
        assert before and np.allclose(after, 1.2 * np.array(before), rtol=1e-15)
    assert re.findall(r'<origin[^>]*>', heavy) == re.findall(r'<origin[^>]*>', text)


@pytest.mark.skipif(not HAVE_ROBOTS, reason=f"no RobotArm here: {WHY_NOT}")
def test_the_heavier_robot_has_its_mass_matrix_and_gravity_scaled():
    from neurocore import robots

    arm = robots.load("two_link")
    heavy = robots._extension().RobotArm.from_urdf_string(
        bm.heavier_urdf(robots.urdf_path("two_link").read_text(), 1.2))
    q = np.array([0.3, -0.7])
    np.testing.assert_allclose(heavy.mass_matrix(q), 1.2 * arm.mass_matrix(q), rtol=1e-12)
    np.testing.assert_allclose(heavy.gravity(q), 1.2 * arm.gravity(q), rtol=1e-12)


def test_conditions_change_what_they_say(two_link):
    gains = bm.gains_at(two_link, "pd", (0.0, 0.0))
    run = {c: bm.scenario(two_link, "pd", c, gains, duration=2.0, settle_time=1.0)
           for c in bm.CONDITIONS}
    assert run["masses +20 %"].arm.m1 == pytest.approx(1.2 * nc.ArmParams().m1)
    assert run["payload"].arm.m_load == 0.5 and run["exact"].arm == nc.ArmParams()
    np.testing.assert_array_equal(run["noise"].sim.noise_std_q, [1e-3, 1e-3])
    np.testing.assert_array_equal(run["exact"].sim.noise_std_q, [0, 0])
    # the disturbance: 20 % (step) and 10 % (sine) of each joint's peak reference torque, the
    # exact inverse dynamics along q* = (sin t, cos t) over a period, not of its torque limit
    plant = nc.TwoLinkArm(nc.ArmParams())
    t = np.linspace(0, 2 * np.pi, 2001)
    q, qd = np.stack([np.sin(t), np.cos(t)], 1), np.stack([np.cos(t), -np.sin(t)], 1)
    tau = np.array([plant.inverse_dynamics(a, b, -a) for a, b in zip(q, qd)])
    peak = np.abs(tau).max(axis=0)
    np.testing.assert_allclose(two_link.reference_torque, peak, rtol=1e-3)
    np.testing.assert_allclose(run["disturbance"].sim.disturbance.step,
                               0.2 * two_link.reference_torque, rtol=1e-15)
    np.testing.assert_allclose(run["disturbance"].sim.disturbance.sine_amplitude,
                               0.1 * two_link.reference_torque, rtol=1e-15)
    # friction x2: the truth's friction twice the nominal's, the model told half of it
    np.testing.assert_allclose(run["friction x2"].arm.nu, 2 * np.asarray(nc.ArmParams().nu))
    np.testing.assert_allclose(run["friction x2"].arm.kappa,
                               2 * np.asarray(nc.ArmParams().kappa))
    assert bm.model_errors("friction x2").friction_scale == pytest.approx(0.5)
    # combined: the heavier arm, the payload, twice the friction and the noise at once
    both = run["combined"]
    assert both.arm.m1 == pytest.approx(1.2 * nc.ArmParams().m1) and both.arm.m_load == 0.5
    np.testing.assert_allclose(both.arm.nu, 2 * np.asarray(nc.ArmParams().nu))
    np.testing.assert_array_equal(both.sim.noise_std_qd, [1e-2, 1e-2])
    e = bm.model_errors("combined")
    assert (e.mass_scale, e.payload_known, e.friction_scale) == (pytest.approx(1 / 1.2), False,
                                                                 pytest.approx(0.5))
    # actuator: 1 kHz control over the 10 kHz plant, a 200 Hz torque lag, a 17-bit encoder;
    # the ideal conditions have none of them
    real = run["actuator"].sim
    assert real.control_every == 10 and real.dt == 1e-4
    assert real.actuator_time_constant == pytest.approx(1 / (2 * np.pi * 200))
    assert real.encoder_resolution == pytest.approx(2 * np.pi / 2**17)
    assert run["actuator"].arm == nc.ArmParams()
    for c in ("exact", "noise", "combined"):
        assert (run[c].sim.control_every, run[c].sim.actuator_time_constant,
                run[c].sim.encoder_resolution) == (1, 0.0, 0.0)
    assert bm.model_errors("masses +20 %").mass_scale == pytest.approx(1 / 1.2)
    assert bm.model_errors("payload").payload_known is False
    assert bm.model_errors("exact") == _core.ModelErrors()
    with pytest.raises(ValueError, match="condition must be one of"):
        bm.model_errors("wind")


def test_point_to_point_moves_over_the_sinusoids_swing_from_rest(two_link):
    gains = bm.gains_at(two_link, "pd", (0.0, 0.0))
    s = bm.scenario(two_link, "pd", "point-to-point", gains, duration=2.0, settle_time=1.0)
    other = bm.scenario(two_link, "pd", "exact", gains, duration=2.0, settle_time=1.0)
    ref, sine = s.reference, two_link.reference
    assert isinstance(ref, nc.PointToPointReference) and other.reference == sine
    lo = np.asarray(sine.offset) - np.asarray(sine.amplitude)
    hi = np.asarray(sine.offset) + np.asarray(sine.amplitude)
    np.testing.assert_array_equal(ref.start, lo)
    np.testing.assert_array_equal(ref.goal, hi)
    assert (ref.move_time, ref.hold_time) == (bm.POINT_TO_POINT_MOVE, bm.POINT_TO_POINT_HOLD)
    # the run starts at rest at the move's start; every other condition on the sinusoid
    np.testing.assert_array_equal(s.sim.q0, lo)
    np.testing.assert_array_equal(s.sim.qd0, [0.0, 0.0])
    np.testing.assert_allclose(other.sim.q0, sine.sample(0.0).q, rtol=1e-15)
    # the exact arm, model and sensor
    assert s.arm == other.arm and s.sim.noise_std_q.tolist() == [0, 0]
    # the run starts on it, and the same gains track it about as well as the sinusoid (the
    # same swing at a similar peak speed: 1.19 a against a)
    run, sine_run = simulate(s), simulate(other)
    np.testing.assert_array_equal(run.q[0], run.q_ref[0])
    np.testing.assert_allclose(run.q_ref[0], lo, atol=1e-12)
    ratio = run.metrics()["rms_tracking_error"] / sine_run.metrics()["rms_tracking_error"]
    assert 0.3 < ratio < 3, ratio


def _sliding_config(setup, k):
    return bm.controller_config(setup, "sliding", {"k": k, "delta": 0.1})


def test_sliding_reach_compares_the_u2_bound_with_the_inverse_dynamics_less_u1(two_link):
    from neurocore.robot_design import sliding_u1
    from neurocore.scenario import nominal_model_of

    config = _sliding_config(two_link, 10.0)
    need, reach = bm.sliding_reach(two_link, config, "masses +20 %")
    # reach: k Pc⁻¹'s row sums; for A and Qc diagonal, Aᵀ Pc + Pc A = -Qc gives
    # Pc_ii = Qc_ii / (2 (-A_ii))
    A, Qc = np.asarray(config.identifier.A), np.asarray(config.Qc)
    assert np.count_nonzero(A - np.diag(np.diag(A))) == 0
    assert np.count_nonzero(Qc - np.diag(np.diag(Qc))) == 0
    np.testing.assert_allclose(reach, 10.0 * 2 * -np.diag(A) / np.diag(Qc), rtol=1e-12)
    # need: an independent sampling of the heavier truth's inverse dynamics, less u1
    t = np.linspace(0.0, 2 * np.pi, 1601)
    q, qd, qdd = two_link.design.reference(t)
    model = nominal_model_of(two_link.truths["masses +20 %"])
    tau = np.array([model.inverse_dynamics(x, y, z) for x, y, z in zip(q, qd, qdd)])
    u1 = sliding_u1(q, qd, qdd, np.asarray(config.identifier.A),
                    np.asarray(config.identifier.Lambda))
    np.testing.assert_allclose(need, np.abs(tau - u1).max(axis=0), rtol=2e-3)
    # the heavier truth takes more than the exact one
    assert np.all(need > bm.sliding_reach(two_link, config, "exact")[0])
    # a controller with a neural term is not bounded by its gains
    assert bm.sliding_reach(two_link, bm.controller_config(
        two_link, "hybrid_free", {"k": 10.0, "delta": 0.1}), "exact") is None


def test_the_summary_names_where_sliding_only_cannot_hold_the_arm(two_link):
    cols = bm.columns()
    cols = [cols["sliding"], cols["hybrid_free"], cols["pd"]]
    need, _ = bm.sliding_reach(two_link, _sliding_config(two_link, 1.0), "exact")
    # a k whose reach falls short on the exact arm, and one that covers every condition
    gains = {("two_link", c.name): {"k": 1.0, "delta": 0.1} if c.name != "pd"
             else {"kp": 1.0, "kd": 1.0} for c in cols}
    short = [r for r in bm.sliding_checks({"two_link": two_link}, cols, gains, bm.CONDITIONS)
             if r["check"] == "reach"]
    assert short and {r["controller"] for r in short} == {"sliding"}
    assert any(r["condition"] == "exact" and r["need"] == pytest.approx(need[r["joint"]])
               for r in short)
    assert all(r["need"] > r["reach"] for r in short)
    line, = bm.sliding_check_lines({"sliding_checks": short})
    assert line.startswith("sliding only cannot hold the arm") and "two_link joint" in line
    big = bm.sliding_checks({"two_link": two_link}, cols[:1],
                            {("two_link", "sliding"): {"k": 1e4, "delta": 1e4}}, bm.CONDITIONS)
    assert big == [] and bm.sliding_check_lines({"sliding_checks": big}) == []


def test_the_summary_names_a_boundary_layer_too_thin_for_the_control_rate(two_link):
    from neurocore.studies.gains import layer_limit

    cols = [bm.columns()["hybrid_free"]]
    k = 50.0
    config = bm.controller_config(two_link, "hybrid_free", {"k": k, "delta": 1.0})
    Pc = np.asarray(_core.HybridController(config).Pc)
    fast = layer_limit(k, Pc, two_link.design.m_inv_max, 1e-4)  # the 10 kHz ticks
    slow = layer_limit(k, Pc, two_link.design.m_inv_max, 1e-3)  # the actuator's 1 kHz
    assert slow == pytest.approx(10 * fast)
    # δ between the two limits: too thin at 1 kHz only, so the actuator condition alone
    delta = np.sqrt(fast * slow)
    rows = bm.sliding_checks({"two_link": two_link}, cols,
                             {("two_link", "hybrid_free"): {"k": k, "delta": delta}},
                             bm.CONDITIONS)
    assert [(r["conditions"], r["check"]) for r in rows] == [(["actuator"], "layer")]
    assert rows[0]["limit"] == pytest.approx(slow) and rows[0]["rate"] == pytest.approx(1000)
    line, = bm.sliding_check_lines({"sliding_checks": rows})
    assert "boundary layer is thinner" in line and "two_link at 1000 Hz" in line
    # below both: one row per rate, the 10 kHz one naming every condition at that rate
    both = bm.sliding_checks({"two_link": two_link}, cols,
                             {("two_link", "hybrid_free"): {"k": k, "delta": fast / 2}},
                             bm.CONDITIONS)
    assert sorted((r["rate"], len(r["conditions"])) for r in both) == [
        (pytest.approx(1000), 1), (pytest.approx(10000), len(bm.CONDITIONS) - 1)]
    # a layer thicker than both limits: nothing to say
    assert bm.sliding_checks({"two_link": two_link}, cols,
                             {("two_link", "hybrid_free"): {"k": k, "delta": 2 * slow}},
                             bm.CONDITIONS) == []


@pytest.mark.parametrize("condition", bm.CONDITIONS)
def test_the_baselines_believe_the_nominal_arm_under_every_condition(two_link, condition):
    # the truth changes (heavier, a payload), the model-based controllers' model does not:
    # it is the nominal arm's, whatever the condition; the model-free ones carry no model error
    from neurocore.scenario import nominal_model_of

    nominal = nominal_model_of(nc.ArmParams()).parameters
    for controller in bm.MODEL_BASED:
        s = bm.scenario(two_link, controller, condition,
                        bm.gains_at(two_link, controller, (0.0, 0.0)),
                        duration=1.0, settle_time=0.5)
        np.testing.assert_allclose(nominal_model_of(s.arm, s.model_errors).parameters, nominal,
                                   rtol=1e-12)
    free = bm.scenario(two_link, "hybrid_free", condition,
                       bm.gains_at(two_link, "sliding", (0.0, 0.0)),
                       duration=1.0, settle_time=0.5)
    assert free.model_errors == _core.ModelErrors()


# --- the metrics --------------------------------------------------------------------------------

@pytest.mark.parametrize("controller, condition", [("sliding", "noise"), ("pd", "disturbance"),
                                                   ("hybrid_free", "exact")])
def test_metrics_equal_numpy_on_the_logged_arrays(two_link, controller, condition):
    s = bm.scenario(two_link, controller, condition,
                    bm.gains_at(two_link, controller, (0.0, 0.0)), duration=1.0,
                    settle_time=0.4, log_every=1)
    r = simulate(s)
    m = r.metrics()
    m.update(bm.measure(r))
    row = bm._row("two_link", controller, condition, {}, m)
    after = r.t >= 0.4
    e = (r.q - r.q_ref)[after]
    np.testing.assert_allclose(row["rms_per_joint"], np.sqrt((e**2).mean(axis=0)), rtol=1e-12)
    assert row["rms"] == pytest.approx(np.sqrt((e**2).sum(axis=1).mean()), rel=1e-12)
    assert row["peak_torque"] == pytest.approx(np.abs(r.tau).max(), rel=1e-15)
    assert row["peak_torque_over_limit"] == pytest.approx(
        (np.abs(r.tau).max(axis=0) / two_link.design.torque_limit).max(), rel=1e-15)
    assert row["torque_variation_rate"] == pytest.approx(
        np.abs(np.diff(r.tau, axis=0)).sum() / 1.0, rel=1e-9)
    signs = np.sign(r.tau)
    changes = []
    for j in range(2):
        nz = signs[:, j][signs[:, j] != 0]
        changes.append(np.count_nonzero(nz[1:] != nz[:-1]))
    assert row["switching_frequency"] == pytest.approx(max(changes) / 1.0, rel=1e-12)


# --- the reading --------------------------------------------------------------------------------

def _rows(rms):
    """Rows of the exact and the payload conditions with these RMS errors by controller."""
    return [{"arm": "arm", "condition": cond, "controller": c, "label": bm.LABELS[c],
             "rms": v[i], "diverged": False}
            for c, v in rms.items() for i, cond in enumerate(("exact", "payload"))]


def test_the_reading_says_the_hybrid_loses_to_pd_gravity_with_an_exact_model():
    rows = _rows({"pd_gravity": (0.001, 0.05), "hybrid_model": (0.004, 0.01),
                  "hybrid_free": (0.002, 0.02), "pd": (0.1, 0.2)})
    text = bm.reading(rows, ["arm"], ("exact", "payload"))[0]
    assert ("With an exact model PD + gravity tracks better than the hybrid (model rule) "
            "(0.001 rad vs 0.004 rad).") in text
    assert "exact: the hybrid (model rule) (0.004 rad) loses to PD + gravity (0.001 rad), hybrid " \
           "(model-free rule) (0.002 rad)." in text
    assert "payload: the hybrid (model rule) tracks best (0.01 rad; next hybrid " \
           "(model-free rule), 0.02 rad)." in text
    assert "Under model error it beats PD + gravity with payload (0.01 rad vs 0.05 rad)." in text
    assert "The model-free rule's hybrid is better than the model rule's" in text
    # absolute errors, not ratios
    assert ("Model error takes the error of PD + gravity (the best model-based controller "
            "on the exact model) from 0.001 rad to 0.05 rad (payload); the hybrid (model "
            "rule)'s from 0.004 rad to 0.01 rad (payload).") in text


def test_the_reading_flips_when_the_numbers_do():
    rows = _rows({"pd_gravity": (0.004, 0.01), "hybrid_model": (0.001, 0.05),
                  "hybrid_free": (0.002, 0.02), "pd": (0.1, 0.2)})
    text = bm.reading(rows, ["arm"], ("exact", "payload"))[0]
    assert ("With an exact model the hybrid (model rule) tracks better than PD + gravity "
            "(0.001 rad vs 0.004 rad).") in text
    assert "exact: the hybrid (model rule) tracks best" in text
    assert "payload: the hybrid (model rule) (0.05 rad) loses to PD + gravity (0.01 rad), hybrid " \
           "(model-free rule) (0.02 rad)." in text
    assert "Under model error (payload) it does not beat PD + gravity." in text
    assert "The model-free rule's hybrid is worse than the model rule's" in text
    assert "PD + gravity (the best model-based controller on the exact model) from 0.004 rad " \
           "to 0.01 rad (payload); the hybrid (model rule)'s from 0.001 rad to 0.05 rad " \
           "(payload)." in text


_WHY_SCRIPT = """
from neurocore.studies import benchmark as bm
inf = float("inf")
rows = [{"arm": "arm", "condition": cond, "controller": c, "label": bm.LABELS[c], "rms": v,
         "diverged": v == inf}
        for c, v in {"hybrid_model": 0.004, "pd_gravity": inf, "pid_gravity": inf,
                     "computed_torque": inf, "slotine_li": inf}.items()
        for cond in ("exact", "payload")]
print(bm.reading(rows, ["arm"], ("exact", "payload"))[0])
"""


def test_the_reading_names_the_same_baseline_in_every_process():
    # every model-based baseline diverged on the exact model: they rank alike, and the one the
    # reading names is the first in table order, whatever the process's hash seed (seeds 0
    # and 1 named computed torque and PID + gravity when the candidates were a set)
    import os
    import subprocess
    import sys

    texts = set()
    for seed in ("0", "1"):
        env = dict(os.environ, PYTHONHASHSEED=seed)
        texts.add(subprocess.run([sys.executable, "-c", _WHY_SCRIPT], env=env, check=True,
                                 capture_output=True, text=True).stdout)
    assert len(texts) == 1
    assert "Model error takes the error of PD + gravity (the best model-based" in texts.pop()


def test_the_reading_calls_a_tie_where_the_spreads_over_the_draws_overlap():
    rows = _rows({"pd_gravity": (0.001, 0.05), "hybrid_model": (0.004, 0.01),
                  "hybrid_free": (0.002, 0.02)})
    for r in rows:  # five draws each: quartiles around the median
        r.update(draws=5, rms_q25=0.8 * r["rms"], rms_q75=1.25 * r["rms"])
    by = {(r["controller"], r["condition"]): r for r in rows}
    by[("hybrid_free", "exact")].update(rms=0.0035, rms_q25=0.003, rms_q75=0.0045)
    text = bm.reading(rows, ["arm"], ("exact", "payload"))[0]
    # PD + gravity's [0.0008, 0.00125] lies below the hybrid's [0.0032, 0.005]: a loss; the
    # model-free hybrid's [0.003, 0.0045] overlaps it: a tie, not a win or a loss
    assert ("exact: the hybrid (model rule) (0.004 rad [0.0032, 0.005]) loses to PD + gravity "
            "(0.001 rad [0.0008, 0.00125]) and ties with hybrid (model-free rule) (0.0035 rad "
            "[0.003, 0.0045]) (spreads overlap).") in text
    assert "The model-free rule's hybrid is level with the model rule's" in text
    assert bm.beats(by[("pd_gravity", "exact")], by[("hybrid_model", "exact")])
    assert not bm.beats(by[("hybrid_free", "exact")], by[("hybrid_model", "exact")])
    assert not bm.beats(by[("hybrid_model", "exact")], by[("hybrid_free", "exact")])


def test_aggregate_takes_medians_and_quartiles_over_the_draws():
    def row(draw, rms, diverged=False):
        return {"arm": "a", "condition": "exact", "controller": "pd", "label": "PD",
                "gains": {"kp": 1.0}, "rms": rms, "rms_per_joint": [rms, 2 * rms],
                "peak_torque": draw, "peak_torque_over_limit": 0.1 * draw,
                "torque_variation_rate": 1.0, "switching_frequency": 0.0,
                "clipped_share": 0.0, "diverged": diverged, "draw": draw}

    rms = [0.5, 0.1, 0.3, 0.2, 0.4]
    (agg,) = bm.aggregate([row(d, v) for d, v in enumerate(rms)])
    assert agg["rms"] == 0.3 and (agg["rms_q25"], agg["rms_q75"]) == (0.2, 0.4)
    assert agg["rms_per_joint"] == pytest.approx([0.3, 0.6]) and agg["peak_torque"] == 2.0
    assert agg["draws"] == 5 and agg["diverged_draws"] == 0 and not agg["diverged"]
    # diverged draws count as infinite: three of five diverged is a diverged median
    rows = [row(d, v, diverged=d < 3) for d, v in enumerate(rms)]
    (agg,) = bm.aggregate(rows)
    assert agg["diverged"] and agg["diverged_draws"] == 3 and agg["rms_q25"] == 0.4


def test_draws_perturb_the_arm_and_the_model_knows_the_drawn_arm(two_link):
    from neurocore.scenario import nominal_model_of

    assert bm.draw_factors(0) == {"mass": 1.0, "friction": 1.0, "payload": 1.0}
    f = bm.draw_factors(1)
    assert f != bm.draw_factors(0) and f == bm.draw_factors(1)  # seeded: reproducible
    assert 0.9 <= f["mass"] <= 1.1 and 0.5 <= f["friction"] <= 2 and 0.5 <= f["payload"] <= 1.5
    truths = bm.draw_truths("two_link", 1)
    base = nc.ArmParams()
    assert truths["exact"].m1 == pytest.approx(f["mass"] * base.m1)
    np.testing.assert_allclose(truths["exact"].nu, f["friction"] * np.asarray(base.nu))
    assert truths["masses +20 %"].m2 == pytest.approx(1.2 * f["mass"] * base.m2)
    assert truths["payload"].m_load == pytest.approx(0.5 * f["payload"])
    s = bm.scenario(two_link, "pd_gravity", "masses +20 %",
                    bm.gains_at(two_link, "pd_gravity", (0.0, 0.0)), duration=1.0,
                    settle_time=0.5, draw=1)
    assert s.sim.seed == bm.SEED + 1 and s.arm.m1 == truths["masses +20 %"].m1
    # the model-based controllers believe the drawn arm, not the heavier truth
    np.testing.assert_allclose(nominal_model_of(s.arm, s.model_errors).parameters,
                               nominal_model_of(truths["exact"]).parameters, rtol=1e-12)
    with pytest.raises(ValueError, match="draw must be"):
        bm.draw_factors(-1)


def test_the_reading_counts_a_diverged_run_as_the_worst():
    rows = _rows({"pd_gravity": (0.001, 0.05), "hybrid_model": (0.004, 0.01)})
    rows[0]["diverged"] = True  # PD + gravity, exact
    text = bm.reading(rows, ["arm"], ("exact", "payload"))[0]
    assert "exact: the hybrid (model rule) tracks best (0.004 rad; next PD + gravity, " \
           "diverged)." in text


# --- the guards ---------------------------------------------------------------------------------

@pytest.mark.parametrize("kwargs, match", [
    (dict(arms=[]), "arms must name"), (dict(arms=["scara"]), "arms must name"),
    (dict(conditions=["noise"]), "including 'exact'"),
    (dict(conditions=["exact", "wind"]), "conditions must be"),
    (dict(controllers=["lqr"]), "controllers must name"), (dict(controllers=[]), "controllers"),
    (dict(duration=float("nan")), "duration must be"),
    (dict(duration=2.0, settle_time=2.0),
     r"settle_time must be in \[0, duration\) for two_link, got 2.0 with duration 2.0"),
    (dict(tune_duration=1.0, tune_settle=1.0),
     r"tune_settle must be in \[0, tune_duration\) for two_link, got 1.0 with tune_duration"),
    # no time: the duration named, not the settle time it leaves no room for
    (dict(duration=0.0), "duration must be finite and > 0, got 0.0"),
    (dict(tune_duration=0.0), "tune_duration must be finite and > 0, got 0.0"),
    (dict(settle_time=-1.0), "settle_time must be finite and >= 0, got -1.0"),
    (dict(draws=0), "draws must be"), (dict(draws=1.5), "draws must be"),
    (dict(draws=True), "draws must be")])
def test_run_benchmark_refuses_bad_settings(kwargs, match):
    with pytest.raises(ValueError, match=match):
        bm.run_benchmark(**{"arms": ["two_link"], **kwargs})


def test_unknown_arm_and_controller_are_refused(two_link):
    with pytest.raises(ValueError, match="arm must be one of"):
        bm.arm_setup("scara")
    with pytest.raises(ValueError, match="controller must be one of"):
        bm.start_gains(two_link, "lqr")
    with pytest.raises(ValueError, match="controller must be one of"):
        bm.controller_config(two_link, "lqr", {})


def test_robots_are_skipped_with_a_note_where_they_cannot_run(monkeypatch):
    monkeypatch.setattr(bm.robots_study, "unavailable_reason", lambda: "no Pinocchio")
    assert bm.unavailable_arms(bm.ARM_NAMES) == {"ur5": "no Pinocchio", "panda": "no Pinocchio"}
    with pytest.raises(bm.robots_study.StudyUnavailable, match="no Pinocchio"):
        bm.run_benchmark(arms=["ur5"])


@needs_data
@pytest.mark.skipif(not HAVE_DATA, reason="no robot data")
def test_robot_setups_use_the_robots_studys_reference_and_limits():
    from neurocore.studies import robots as robots_study

    s = bm.arm_setup("ur5", duration=2.0)
    d = robots_study.design(robots_study.load_robot("ur5"), "ur5", horizon=2.0)
    np.testing.assert_array_equal(s.design.amplitude, d.amplitude)
    np.testing.assert_array_equal(s.design.torque_limit, d.torque_limit)
    assert s.truths["payload"].config.payload_mass == 1.0
    q = d.nominal
    np.testing.assert_allclose(s.truths["masses +20 %"].mass_matrix(q),
                               1.2 * s.truths["exact"].mass_matrix(q), rtol=1e-10)


def test_a_failed_run_is_a_row_of_nan_ranked_worst():
    row = bm._row("arm", "pd", "exact", {"kp": 1.0}, {})
    assert row["diverged"] and np.isnan(row["rms"]) and np.isnan(row["peak_torque"])
    rows = _rows({"pd_gravity": (0.001, 0.05), "hybrid_model": (0.004, 0.01)})
    rows[0].update(rms=float("nan"), diverged=True)  # PD + gravity, exact, failed
    text = bm.reading(rows, ["arm"], ("exact", "payload"))[0]
    assert "exact: the hybrid (model rule) tracks best (0.004 rad; next PD + gravity, " \
           "diverged)." in text


def test_publish_copies_the_summary_and_refuses_a_readme_without_the_block(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    summary = ("- machine: x\n- load average: 1\n- time: 2 s\n\nRMS:\n\n"
               "| arm | condition | PD | hybrid |\n|:--|:--|:--|:--|\n"
               "| a | exact | **1** | ≈ 2 |\n| a | noise | 3 | **1** |\n"
               "| b | exact | 3 | **1** |\n\n"
               "reading\n")
    (out / "benchmark_summary.md").write_text(summary)
    docs, readme = tmp_path / "summary.md", tmp_path / "README.md"
    readme.write_text(f"a\n{bm.README_START} c -->\nold\n{bm.README_END}\nb\n")
    bm.publish(out, docs=docs, readme=readme)
    assert docs.read_text() == summary  # docs: the whole summary; the README: its headline
    headline = ("- machine: x\n- time: 2 s\n"
                "- lowest median RMS tracking error, of 3 arm and condition rows: hybrid in 2, "
                "PD in 1; ties (interquartile ranges that overlap the lowest's): 1 rows\n"
                "\nThe whole table (every controller, arm and condition), the torque each uses "
                "and the reading: [docs/benchmark/summary.md](docs/benchmark/summary.md).\n")
    assert bm.readme_headline(summary) == headline
    assert readme.read_text() == f"a\n{bm.README_START} c -->\n{headline}{bm.README_END}\nb\n"
    readme.write_text("no block\n")
    with pytest.raises(ValueError, match="has no <!-- benchmark:"):
        bm.publish(out, docs=docs, readme=readme)


# --- the quick run and the progress bars --------------------------------------------------------

TINY = dict(arms=["two_link"], controllers=["pd", "hybrid_model"], conditions=["exact"])


def test_the_two_progress_bars_name_what_each_sweep_runs(tmp_path, monkeypatch):
    from neurocore import sweeps

    labels = []

    class Bar:
        def update(self, n):
            pass

        def close(self):
            pass

    def bar(total, label="neurocore sweep"):
        labels.append((label, total))
        return Bar()

    monkeypatch.setattr(sweeps, "_progress_bar", bar)
    bm.run_benchmark(progress=True, **TINY, **SHORT)
    # the tuning: 2 controllers x 25 grid points, then twice 2 x 9; then 2 controllers x 1
    # condition x DRAWS draws
    assert labels == [(bm.TUNING_LABELS[0], 50), (bm.TUNING_LABELS[1], 18),
                      (bm.TUNING_LABELS[2], 18), (bm.RUNS_LABEL, 2 * bm.DRAWS)]
    for i, label in enumerate(bm.TUNING_LABELS):
        assert "tuning" in label and f"{i + 1}/4" in label
    assert "conditions" in bm.RUNS_LABEL and "4/4" in bm.RUNS_LABEL


def test_a_quick_run_is_shorter_says_so_everywhere_and_is_never_published(tmp_path, ran):
    out = tmp_path / "quick"
    r = bm.benchmark_study(out, quick=True, progress=False, **TINY)
    assert {row["rms"] > 0 for row in r.rows} == {True}
    tuning = r.summary["tuning"]
    assert len(tuning) == 2 * bm.BUDGET and len(r.rows) == 2
    assert len(r.summary["draw_rows"]) == 2 * bm.QUICK["draws"]
    summary = (out / "benchmark_summary.md").read_text()
    assert summary.startswith(bm.QUICK_MARK + ": runs of 4 s, tuning runs of 1 s")
    assert "`neurocore study benchmark --quick`" in summary
    assert "quick run" in (out / "benchmark.md").read_text()
    assert any(n.startswith("quick run") for n in r.notes)  # the CLI prints the notes
    # the runs are QUICK's: 4 s measured after 2 s (ticks of a 4 s run at dt 1e-4)
    assert bm.QUICK == dict(duration=4.0, settle_time=2.0, tune_duration=1.0, tune_settle=0.5,
                            draws=3)
    setup, gains = bm.arm_setup("two_link", duration=4.0), r.summary["gains"][("two_link", "pd")]
    rms = [simulate(bm.scenario(setup, "pd", "exact", gains, duration=4.0, settle_time=2.0,
                                draw=d)).metrics()["rms_tracking_error"] for d in range(3)]
    pd = next(row for row in r.rows if row["controller"] == "pd")
    assert pd["rms_draws"] == pytest.approx(rms, rel=1e-12)
    assert pd["rms"] == pytest.approx(np.median(rms), rel=1e-12)
    assert (pd["rms_q25"], pd["rms_q75"]) == pytest.approx((min(rms), max(rms)), rel=1e-12)
    docs, readme = tmp_path / "summary.md", tmp_path / "README.md"
    docs.write_text("published")
    readme.write_text(f"x\n{bm.README_START} b -->\nold\n{bm.README_END}\n")
    before = readme.read_text()
    with pytest.raises(ValueError, match="quick run"):
        bm.publish(out, docs=docs, readme=readme)
    assert docs.read_text() == "published" and readme.read_text() == before
    # a full run carries no such line
    full_out, _ = ran
    assert bm.QUICK_MARK not in (full_out / "benchmark_summary.md").read_text()


# --- the lost bound, the new rules, the ideal actuator ----------------------------------------

def test_a_run_whose_error_passes_the_bound_is_lost_everywhere():
    ok, far = _metrics(rms=0.5 * bm.LOST_RMS), _metrics(rms=1.5 * bm.LOST_RMS)
    assert bm.LOST_RMS == 1.0 and not bm.lost(ok) and bm.lost(far)
    assert bm.lost(dict(ok, diverged=True))
    # in the tuning: ranked with the diverged runs; in the table: "diverged", not a number
    assert bm._score(far) == float("inf") and bm._score(ok) == 0.5
    m = dict(far, rms_tracking_error_per_joint=[1.5, 0.0], peak_torque=1.0,
             peak_torque_over_limit=0.1, torque_variation_rate=1.0, switching_frequency=[0.0])
    rows = [dict(bm._row("a", "pd", "exact", {}, m), draw=d) for d in range(3)]
    assert all(r["diverged"] for r in rows) and rows[0]["rms"] == 1.5
    (agg,) = bm.aggregate(rows)
    assert agg["diverged"] and agg["diverged_draws"] == 3
    from neurocore.studies.benchmark.publishing import _cell

    assert _cell(agg, agg) == "**diverged**"


def test_computed_torque_has_its_own_bandwidth_and_pid_its_triple_pole(two_link):
    # computed torque: kp = ω², kd = 2 ω at ω = BANDWIDTH, whatever the PD rules' kd cap
    capped = dataclasses.replace(two_link, bandwidth=1.0)
    assert bm.start_gains(capped, "computed_torque") == ("kp", "kd", 100.0, 20.0)
    assert bm.start_gains(capped, "pd")[2] == pytest.approx(two_link.design.m_heavy)
    # PID + gravity: the triple pole at ω, its ki = kp kd / (9 m) for any tuned pair
    m = two_link.design.m_heavy
    a, b, kp, kd = bm.start_gains(two_link, "pid_gravity")
    assert (kp, kd) == pytest.approx((3 * 100 * m, 3 * 10 * m))
    config = bm.controller_config(two_link, "pid_gravity", {"kp": 2 * kp, "kd": 5 * kd})
    np.testing.assert_allclose(config.ki, 10 * kp * kd / (9 * m), rtol=1e-12)
    np.testing.assert_allclose(config.kp, 2 * kp, rtol=1e-15)


def _actuator_rows(real_pd):
    rows = []
    for c, (ideal, real) in {"computed_torque": (1e-5, 0.01), "pd": (0.001, real_pd),
                             "hybrid_model": (0.004, 0.02)}.items():
        for cond, v in (("exact", ideal), ("actuator", real)):
            rows.append({"arm": "arm", "condition": cond, "controller": c,
                         "label": bm.LABELS[c], "rms": v, "diverged": False})
    return rows


def test_the_reading_says_who_wins_only_on_an_ideal_actuator():
    text = bm.reading(_actuator_rows(0.002), ["arm"], ("exact", "actuator"))[0]
    assert ("On the ideal actuator computed torque (1e-05 rad) tracks best, but on a real one "
            "(1000 Hz control, a 200 Hz torque lag, a 17-bit encoder) it loses to PD "
            "(0.002 rad vs 0.01 rad): it wins only on an ideal actuator.") in text
    # the numbers flip: the ideal actuator's best keeps its place
    text = bm.reading(_actuator_rows(0.05), ["arm"], ("exact", "actuator"))[0]
    assert "what tracks best on the ideal one still does: computed torque (0.01 rad)" in text
    assert "only on an ideal actuator" not in text
    rows = _actuator_rows(0.05)
    rows[1].update(diverged=True)  # computed torque lost on the real actuator
    text = bm.reading(rows, ["arm"], ("exact", "actuator"))[0]
    assert "Lost on the real actuator only: computed torque." in text


# --- the registry's columns and your controller -------------------------------------------------

QUICK_ONE = dict(arms=["two_link"], conditions=["exact"], quick=True, draws=1,
                 tune_duration=1.0, tune_settle=0.5, duration=2.0, settle_time=1.0)


def test_the_columns_are_the_registrys():
    from neurocore import registry

    cols = bm.columns()
    assert list(cols) == list(registry.benchmark_columns()) == list(bm.LABELS)
    assert "pid_gravity" in cols and cols["pid_gravity"].label == "PID + gravity"
    assert set(bm.MODEL_BASED) == {"pd_gravity", "pid_gravity", "computed_torque",
                                   "slotine_li"}
    assert [c for c in cols.values() if c.paper] == [cols[bm.PAPER]]
    assert cols["slotine_li"].third.name == "Gamma"


def test_a_factory_adds_a_column_tuned_like_the_builtin_one(tmp_path):
    # benchmark_factory.make is PD in Python with PD's starting rule: the same tuning, the
    # same gains, the same error as the built-in PD column; untuned: its own gains, marked
    r = bm.benchmark_study(tmp_path, controllers=["pd"],
                           factories=["benchmark_factory:make", "benchmark_factory:untuned"],
                           progress=False, **QUICK_ONE)
    by = {row["controller"]: row for row in r.rows}
    mine, pd = by["benchmark_factory:make"], by["pd"]
    assert mine["label"] == "PD in Python"
    assert mine["gains"] == pytest.approx(pd["gains"], rel=1e-12)
    assert mine["rms"] == pytest.approx(pd["rms"], rel=1e-9)
    tuning = [t for t in r.summary["tuning"] if t["controller"] == "benchmark_factory:make"]
    assert len(tuning) == bm.BUDGET
    untuned = by["benchmark_factory:untuned"]
    assert untuned["label"] == "benchmark_factory:untuned (untuned)" and untuned["gains"] == {}
    assert not [t for t in r.summary["tuning"] if t["controller"].endswith("untuned")]
    assert np.isfinite(untuned["rms"]) and untuned["rms"] != pd["rms"]
    summary = (tmp_path / "benchmark_summary.md").read_text()
    assert "| PD in Python " in summary and "| benchmark_factory:untuned (untuned) " in summary
    assert "benchmark_factory:untuned (untuned): its factory's own gains" in summary
    chosen = json.loads((tmp_path / "benchmark_gains.json").read_text())["arms"]["two_link"]
    assert chosen["benchmark_factory:untuned"] == {"untuned": True}


def test_a_factory_may_return_a_builtin_config_which_gets_the_model():
    from neurocore.scenario import nominal_model_of

    setup = bm.arm_setup("two_link")
    col = bm.factories.column("benchmark_factory:builtin", {"two_link": setup})
    assert [g.name for g in col.gains] == ["kp", "kd"]
    assert (col.gains[0].lo, col.gains[0].hi) == pytest.approx((-1.0, 1.0))
    s = bm.scenario(setup, col, "masses +20 %", {"kp": 300.0, "kd": 60.0}, duration=1.0,
                    settle_time=0.5)
    assert type(s.controller).__name__ == "PDGravityConfig"
    assert s.model_errors.mass_scale == pytest.approx(1 / 1.2)
    np.testing.assert_allclose(nominal_model_of(s.arm, s.model_errors).parameters,
                               nominal_model_of(nc.ArmParams()).parameters, rtol=1e-12)


def test_a_python_controller_goes_to_threads_when_the_executor_is_a_process_pool():
    from concurrent.futures import ProcessPoolExecutor

    with ProcessPoolExecutor(max_workers=1) as pool:
        data = bm.run_benchmark(controllers=[], factories=["benchmark_factory:untuned"],
                                executor=pool, progress=False, **QUICK_ONE)
    (row,) = data.rows
    assert np.isfinite(row["rms"])
    assert any("PythonController cannot be sent to another process" in n
               for n in data.settings["notes"])


@pytest.mark.parametrize("path, match", [
    ("benchmark_factory", "package.module:function"),
    ("a:b:c", "package.module:function"),
    ("no_such_module_xyz:make", "no module named 'no_such_module_xyz'"),
    ("benchmark_factory:missing", "'benchmark_factory' has no attribute 'missing'"),
    ("benchmark_factory:not_a_function", "'not_a_function' is a int, not a callable")])
def test_a_bad_factory_path_is_refused_naming_what_is_missing(path, match):
    with pytest.raises(ValueError, match=match):
        bm.run_benchmark(factories=[path], **QUICK_ONE)


def test_a_bad_factory_is_refused_before_it_runs(two_link):
    import benchmark_factory as f

    def make(arm, kp=1.0):
        return f.make(arm, kp, 1.0)

    setups = {"two_link": two_link}
    for gains, match in (({"kp": (1.0, 0.1, 10.0)}, "two gains"),
                         ({"kp": (1.0, 2.0, 10.0), "kd": (1.0, 0.1, 10.0)}, "0 < lo < start"),
                         ({"kp": (1.0, 0.1, 10.0), "kd": "x"}, "must be \\(start, lo, hi\\)")):
        make.gains = gains
        with pytest.raises(ValueError, match=match):
            bm.factories.column(make, setups)
    col = bm.factories.column("benchmark_factory:wrong_limit", setups)
    with pytest.raises(ValueError, match="safety.torque_limit = arm.torque_limit"):
        bm.scenario(two_link, col, "exact", {}, duration=1.0, settle_time=0.5)
    with pytest.raises(ValueError, match="must return a neurocore.PythonController"):
        bm.scenario(two_link, bm.factories.column(lambda arm: 3, setups), "exact", {},
                    duration=1.0, settle_time=0.5)


def test_the_command_line_passes_controller_to_the_benchmark(monkeypatch, tmp_path, capsys):
    from neurocore import cli, studies

    seen = []

    def fake(out, executor, progress, **kwargs):
        seen.append(kwargs)
        return studies.StudyResult("benchmark", [], [], {}, 0.0, [])

    monkeypatch.setitem(studies.STUDIES, "benchmark", (fake, {}))
    assert cli.main(["study", "benchmark", "--quick", "--controller", "a.b:make",
                     "--controller", "c:d", "--out", str(tmp_path / "q"), "--quiet"]) == 0
    assert seen == [{"quick": True, "factories": ["a.b:make", "c:d"]}]
    monkeypatch.undo()
    code = cli.main(["study", "benchmark", "--quick", "--controller", "no_such_module_xyz:f",
                     "--out", str(tmp_path / "bad"), "--quiet"])
    assert code == 2
    assert "neurocore: error: --controller no_such_module_xyz:f: no module named" \
        in capsys.readouterr().err
