"""The main job: `neurocore reproduce` writes every figure, metrics.json and report.md."""

import json
import subprocess
import sys

import numpy as np
import pytest
import reproduction_runs

from neurocore import Scenario, U1Regressor, _core, cli, reproduce, simulate

EXPECTED_FIGURES = {
    "fig2_identification_q1.png", "fig3_identification_q2.png",
    "fig4_pd_tracking_q1.png", "fig5_pd_tracking_q2.png",
    "fig6_hybrid_response.png", "fig7_control_input.png", "fig8_weights.png",
    "compare_pd_vs_hybrid.png", "compare_boundary_vs_sign.png", "long_horizon_weights.png",
    "series_parallel_over_k.png",
}


@pytest.fixture(scope="module", autouse=True)
def shared_runs():
    """Every reproduction in this module simulates through the session's shared runs: the
    scenarios are the same each time, and test_claims uses them too."""
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(reproduce, "simulate", reproduction_runs.simulate)
        yield


@pytest.fixture(scope="module")
def out(tmp_path_factory, shared_runs):
    out = tmp_path_factory.mktemp("reproduce")
    assert cli.main(["reproduce", "--out", str(out), "--quiet"]) == 0
    return out


def test_writes_every_figure_as_png(out):
    pngs = {p.name for p in out.glob("*.png")}
    assert pngs == EXPECTED_FIGURES
    for name in pngs:
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_metrics_json_holds_every_scenario_and_the_claims(out):
    summary = json.loads((out / "metrics.json").read_text())
    assert set(summary["scenarios"]) == set(reproduce.SCENARIOS) | set(reproduce.WARM_STARTS)
    verdicts = summary["claims"]
    assert len(verdicts) >= 10 and all(isinstance(v["holds"], bool) for v in verdicts)
    assert summary["all_claims_hold"] == all(v["holds"] for v in verdicts)
    for key in ("claim", "measured", "value", "value_text", "needs", "note", "outcome",
                "threshold", "ablation"):
        assert all(key in v for v in verdicts)
    for v in verdicts:  # each claim is measured on its ablation (or control), where it flips
        assert v["holds"] == (v["outcome"] == "yes")
        a = v["ablation"]
        assert a["run"] and a["claim"] == v["claim"] and a["flips"] is True
        assert a["outcome"] == a["expected"] == ("yes" if v["outcome"] == "no" else "no")
        assert ("level" in v["needs"]) == (v["level"] is not None)
    hybrid = summary["scenarios"]["hybrid"]
    assert hybrid["rms_tracking_error"] < summary["scenarios"]["pd"]["rms_tracking_error"] / 100
    # both forms of the error: the norm is the root sum of squares of the per-joint RMS
    per_joint = hybrid["rms_tracking_error_per_joint"]
    assert hybrid["rms_tracking_error"] == pytest.approx(sum(v * v for v in per_joint) ** 0.5)
    assert len(summary["findings"]["structures"]) == len(reproduce.GAINS)


def test_report_lists_claims_metrics_definitions_and_figures(out):
    report = (out / "report.md").read_text()
    summary = json.loads((out / "metrics.json").read_text())
    assert "## Claims" in report and "## Metrics" in report and "## Findings" in report
    assert "sqrt(mean_k ‖e_k‖²)" in report and "docs/theory.md" in report  # definitions
    for name in reproduce.SCENARIOS:
        assert f"| {name} |" in report
    for fig in EXPECTED_FIGURES:
        assert f"({fig})" in report
    # a verdict that fails is shown as such, and said plainly
    for outcome, cell, text in (("no", "**no**", "Not supported by the measurement"),
                                ("not shown", "**not shown**", "Not shown (the horizons")):
        listed = [v["claim"] for v in summary["claims"] if v["outcome"] == outcome]
        assert (f"| {cell} |" in report) == bool(listed)
        assert (text in report) == bool(listed)
        for claim in listed:
            assert claim in report.split(text)[1].split("\n\n")[0]
    # each row is the verdict of metrics.json, its value with the digits that separate it
    # from the threshold
    for v in summary["claims"]:
        row = next(line for line in report.splitlines() if line.startswith(f"| {v['claim']} |"))
        cells = [c.strip() for c in row.strip("|").split("|")]
        assert cells[2] == v["value_text"] and cells[3] == v["needs"]
        if v["threshold"] is not None and v["value"] != v["threshold"]:
            assert float(cells[2]) != v["threshold"]


def test_report_claims_table_is_claims_table_of_the_verdicts(out):
    report = (out / "report.md").read_text()
    found = reproduce.verdicts(reproduction_runs.all_runs())
    assert "\n".join(reproduce.claims_table(found)) in report


def test_k_curve_holds_the_series_parallel_run_with_the_printed_u1(out):
    """The k-curve compares three loops at each k, the series-parallel structure with both u1
    regressors; each row of the report is the numbers of metrics.json, which are the runs'."""
    summary = json.loads((out / "metrics.json").read_text())
    report = (out / "report.md").read_text()
    rows = summary["findings"]["structures"]
    assert [row["k"] for row in rows] == list(reproduce.GAINS)
    for row in rows:
        k = row["k"]
        for variant, structure, regressor, _ in reproduce.K_VARIANTS:
            name = f"hybrid_{variant}_k{k:g}"
            scenario = reproduce.SCENARIOS[name]()
            assert scenario.controller.k == k
            assert scenario.controller.identifier.structure.name == structure
            assert scenario.controller.u1_regressor == U1Regressor.__members__[regressor]
            toml = (out / "scenarios" / f"{name}.toml").read_text()
            assert f'u1_regressor = "{regressor}"' in toml
            assert row["rms"][variant] == summary["scenarios"][name]["rms_tracking_error"]
            assert 0 <= row["saturated"][variant] <= 1
        rms = row["rms"]
        p, s, x = rms["parallel"], rms["series_parallel"], rms["series_parallel_u1_xhat"]
        assert x != s  # the two u1 regressors are different loops
        assert all(g > 0 for g in row["gap_rms"]) and 0 <= row["gap_above_bound"] <= 1
        assert (f"| {k:g} | {p:.3g} | {s:.3g} | {x:.3g} | {s / p:.3g} | {x / s:.3g} | "
                in report)
    assert "σ(x̂) in u1" in report and "`HybridConfig.u1_regressor`" in report


def test_regressor_gap_is_the_difference_of_the_two_u1_terms():
    """regressor_gap() against W (σ(q̄) - σ(x̂)) from the log, with σ of eq. (6) written out for
    the paper's a = b = 2, c = 0.5, and u2's bound k Pc⁻¹ = 4 k I."""
    s = Scenario.paper("hybrid", structure="series_parallel", duration=1.0, settle_time=0.5)
    s.controller.u1_regressor = U1Regressor.xhat
    r = simulate(s)
    rms, above = reproduce.regressor_gap(r)

    def sigma(z):
        return 2.0 / (1.0 + np.exp(-2.0 * z)) - 0.5

    after = r.t >= 0.5
    gap = np.einsum("nij,nj->ni", r.W, sigma(r.qbar) - sigma(r.xhat))[after]
    np.testing.assert_allclose(rms, np.sqrt(np.mean(gap**2, axis=0)), rtol=1e-12)
    assert above == np.mean(np.any(np.abs(gap) > 4 * s.controller.k, axis=1))
    assert rms.min() > 0.1  # x̂ ≠ q̄: the two terms differ on this run


def test_u2_bound_is_the_largest_u2_the_law_can_give():
    # u2 = -k Pc⁻¹ sw, abs(sw_j) <= 1: the paper's Pc = I/4 gives 4k; for Pc = [[2, 1], [1, 2]],
    # Pc⁻¹ = [[2, -1], [-1, 2]] / 3, the largest abs(u2_i) is k (2 + 1) / 3 = k (sw = ±(1, -1))
    Pc = _core.HybridController(_core.HybridConfig()).Pc
    np.testing.assert_allclose(reproduce.u2_bound(5.0, Pc), [20.0, 20.0], rtol=1e-15)
    np.testing.assert_allclose(reproduce.u2_bound(5.0, [[2.0, 1.0], [1.0, 2.0]]), [5.0, 5.0],
                               rtol=1e-14)


def test_strict_fails_exactly_when_a_claim_does_not_hold(out, tmp_path):
    summary = json.loads((out / "metrics.json").read_text())
    code = cli.main(["reproduce", "--out", str(tmp_path), "--quiet", "--strict"])
    assert code == (0 if summary["all_claims_hold"] else 1)


def test_running_twice_overwrites_cleanly(out):
    assert cli.main(["reproduce", "--out", str(out), "--quiet"]) == 0
    assert {p.name for p in out.glob("*.png")} == EXPECTED_FIGURES


def test_module_entry_point_and_version():
    done = subprocess.run([sys.executable, "-m", "neurocore", "--version"], capture_output=True,
                          text=True, check=True)
    import neurocore

    assert done.stdout.strip() == f"neurocore {neurocore.__version__}"


def test_cli_reports_bad_input_without_a_traceback(capsys):
    assert cli.main(["simulate", "--duration", "-1"]) == 2
    err = capsys.readouterr().err
    assert "duration" in err and "Traceback" not in err


def test_cli_simulate_prints_metrics(capsys, tmp_path):
    assert cli.main(["simulate", "--controller", "pd", "--duration", "1", "--settle-time", "0.5",
                     "--json", "--out", str(tmp_path)]) == 0
    metrics = json.loads(capsys.readouterr().out)
    assert metrics["rms_tracking_error"] > 0
    assert json.loads((tmp_path / "pd.json").read_text()) == metrics
    assert (tmp_path / "pd.png").exists()


def test_writes_every_scenario_it_ran_as_toml(out):
    from neurocore import Scenario

    files = {p.stem: p for p in (out / "scenarios").glob("*.toml")}
    assert set(files) == set(reproduce.SCENARIOS) | set(reproduce.WARM_STARTS)
    for name, make in reproduce.SCENARIOS.items():
        assert Scenario.from_toml(files[name]) == make()
    for name, source in reproduce.WARM_STARTS.items():  # started from the weights it learned
        learned = reproduction_runs.run(source)
        assert Scenario.from_toml(files[name]) == reproduce.warm_start(name, learned)


def test_a_check_that_does_not_flip_is_shown_as_such(out):
    """An ablation that comes out as its claim did is bold in the table, with the outcome it
    must have, and listed in the report as not shown to be able to fail."""
    from neurocore.claims import Checked, Verdict

    summary = json.loads((out / "metrics.json").read_text())
    no = Verdict("a claim", "m", 1.0, ">= 2", False, threshold=2.0)
    found = [Checked(no, no, "a control that is no control", expected="yes")]
    table = "\n".join(reproduce.claims_table(found))
    assert "a control that is no control: 1, **no** (must be yes)" in table
    text = reproduce.report(summary["scenarios"], found, summary["findings"], [], 1.0)
    assert "Not shown to be able to fail (the ablation came out as the claim did): a claim." \
        in text
    good = Checked(Verdict("b", "m", 3.0, ">= 2", True, threshold=2.0), no, "an ablation")
    text = reproduce.report(summary["scenarios"], [good], summary["findings"], [], 1.0)
    assert "Not shown to be able to fail" not in text
