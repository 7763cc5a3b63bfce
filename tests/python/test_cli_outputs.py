"""The command line writes its outputs atomically: a run that fails leaves the previous results
as they were, a run that succeeds leaves only its own files, and bad output paths give one line
and exit code 2 before anything runs."""

import json

import pytest

from neurocore import cli, report, results

SIM = ["simulate", "--controller", "pd", "--duration", "0.2", "--settle-time", "0"]


def leftovers(parent):
    return [p.name for p in parent.iterdir() if p.name.startswith(".")]


def test_a_successful_run_leaves_only_its_own_files(tmp_path, capsys):
    out = tmp_path / "out"
    assert cli.main(SIM + ["--out", str(out)]) == 0
    assert {p.name for p in out.iterdir()} == {"pd.png", "pd.json", report.OUTPUT_MARKER}
    assert cli.main(["simulate", "--controller", "sliding", "--duration", "0.2",
                     "--settle-time", "0", "--out", str(out)]) == 0
    # another scenario's run adds its files: the earlier run's (another name's) stay
    assert {p.name for p in out.iterdir()} == {"pd.png", "pd.json", "sliding.png",
                                               "sliding.json", report.OUTPUT_MARKER}
    assert cli.main(SIM + ["--out", str(out)]) == 0  # a rerun replaces its own files only
    assert {p.name for p in out.iterdir()} == {"pd.png", "pd.json", "sliding.png",
                                               "sliding.json", report.OUTPUT_MARKER}
    assert leftovers(tmp_path) == []


def test_a_failing_run_leaves_the_previous_results_intact(tmp_path, monkeypatch, capsys):
    out = tmp_path / "out"
    assert cli.main(SIM + ["--out", str(out)]) == 0
    before = (out / "pd.json").read_text()

    def broken_plot(self, *args, **kwargs):
        raise ValueError("the figure could not be drawn")

    monkeypatch.setattr(results.SimResult, "plot", broken_plot)
    assert cli.main(["simulate", "--controller", "hybrid", "--duration", "0.2",
                     "--settle-time", "0", "--out", str(out)]) == 2
    assert "the figure could not be drawn" in capsys.readouterr().err
    assert (out / "pd.json").read_text() == before and not (out / "hybrid.json").exists()
    assert leftovers(tmp_path) == []  # no half-written staging folder either
    assert json.loads(before)["rms_tracking_error"] > 0


@pytest.mark.parametrize("make_bad, message", [
    (lambda tmp: tmp / "afile", "exists and is not a folder"),
    (lambda tmp: tmp / "afile" / "sub", "is not a folder"),
    (lambda tmp: tmp / "mine", "holds files neurocore did not write"),
    (lambda tmp: "", "must not be empty"),
])
def test_bad_output_paths_are_refused_before_the_run(tmp_path, monkeypatch, capsys,
                                                     make_bad, message):
    (tmp_path / "afile").write_text("a file")
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "notes.txt").write_text("the user's own")
    ran = []
    monkeypatch.setattr(results, "simulate", lambda s: ran.append(s))
    for argv in (SIM, ["reproduce", "--quiet"], ["study", "noise", "--quiet"]):
        assert cli.main(argv + ["--out", str(make_bad(tmp_path))]) == 2
        err = capsys.readouterr().err
        assert message in err and "Traceback" not in err and len(err.strip().splitlines()) == 1
    assert ran == []  # simulate --out was checked before the run
    assert (tmp_path / "mine" / "notes.txt").read_text() == "the user's own"
    assert (tmp_path / "afile").read_text() == "a file"


def test_an_os_error_is_one_line_and_exit_code_2(tmp_path, monkeypatch, capsys):
    def full_disk(*args, **kwargs):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(report.tempfile, "mkdtemp", full_disk)
    assert cli.main(SIM + ["--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert "No space left on device" in err and "Traceback" not in err
