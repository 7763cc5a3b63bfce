"""The main job: `neurocore reproduce` writes every figure, metrics.json and report.md."""

import json
import subprocess
import sys

import pytest

from neurocore import cli, reproduce

EXPECTED_FIGURES = {
    "fig2_identification_q1.png", "fig3_identification_q2.png",
    "fig4_pd_tracking_q1.png", "fig5_pd_tracking_q2.png",
    "fig6_hybrid_response.png", "fig7_control_input.png", "fig8_weights.png",
    "compare_pd_vs_hybrid.png", "compare_boundary_vs_sign.png",
}


@pytest.fixture(scope="module")
def out(tmp_path_factory):
    out = tmp_path_factory.mktemp("reproduce")
    assert cli.main(["reproduce", "--out", str(out), "--quiet", "--strict"]) == 0
    return out


def test_writes_every_figure_as_png(out):
    pngs = {p.name for p in out.glob("*.png")}
    assert pngs == EXPECTED_FIGURES
    for name in pngs:
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_metrics_json_holds_every_scenario_and_the_claims(out):
    summary = json.loads((out / "metrics.json").read_text())
    assert set(summary["scenarios"]) == set(reproduce.SCENARIOS)
    assert summary["all_claims_hold"] is True
    assert all(c["holds"] for c in summary["claims"]) and len(summary["claims"]) >= 6
    hybrid = summary["scenarios"]["hybrid"]
    assert hybrid["rms_tracking_error"] < summary["scenarios"]["pd"]["rms_tracking_error"] / 100


def test_report_lists_claims_metrics_and_figures(out):
    report = (out / "report.md").read_text()
    assert "## Claims" in report and "## Metrics" in report
    for name in reproduce.SCENARIOS:
        assert f"| {name} |" in report
    for fig in EXPECTED_FIGURES:
        assert f"({fig})" in report
    assert "**no**" not in report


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
                     "--out", str(tmp_path)]) == 0
    metrics = json.loads(capsys.readouterr().out)
    assert metrics["rms_tracking_error"] > 0
    assert (tmp_path / "pd.png").exists() and (tmp_path / "pd.json").exists()
