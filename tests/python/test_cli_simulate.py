"""`neurocore simulate` as a user types it: a short summary by default (--json: every metric),
--robot, --urdf and --mjcf arms, a --config that is no TOML named with its format, paths
printed as given, and a closed pipe (`| head`) ending quietly."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from robot_support import HAVE_MUJOCO, needs_data, needs_robots

from cli_support import one_error_line, run
from neurocore import cli, results, robots, studies
from neurocore.scenario import Scenario

PD = ["simulate", "--controller", "pd", "--duration", "0.2", "--settle-time", "0.1"]
needs_mujoco = pytest.mark.skipif(not HAVE_MUJOCO, reason="no MujocoArm here")


def summary_fields(out):
    """The summary's lines as {label: text}."""
    fields = {}
    for line in out.splitlines():
        label, _, text = line.partition("  ")
        fields[label.strip()] = text.strip()
    return fields


def test_the_default_output_is_a_short_summary_with_the_runs_numbers(tmp_path, capsys,
                                                                     monkeypatch):
    monkeypatch.chdir(tmp_path)
    code, out, err = run(PD + ["--out", "sim2"], capsys)
    assert code == 0 and err == "", err
    m = results.simulate(Scenario.paper("pd", duration=0.2, settle_time=0.1)).metrics()
    f = summary_fields(out)
    assert list(f) == ["scenario", "arm", "duration", "RMS error", "peak torque", "diverged",
                       "wrote"]
    assert f["scenario"].startswith("pd (PDConfig)")
    assert f["arm"] == "the paper's two-link arm"
    assert f["duration"].startswith("0.2 s simulated (2000 ticks of 0.0001 s)")
    assert f["RMS error"].startswith(f"{m['rms_tracking_error']:.4g} rad")
    assert "after 0.1 s" in f["RMS error"]
    assert f["peak torque"].startswith(f"{m['peak_torque']:.4g} N m")
    assert f["diverged"] == "no"
    # every path in full, relative to the working directory as --out was given
    assert f["wrote"] == "sim2/pd.png, sim2/pd.json"
    assert out.isascii()  # any console's encoding prints it (cp1252 has no ‖ or τ)
    assert json.loads(Path("sim2/pd.json").read_text()) == json.loads(json.dumps(m))


def test_without_out_the_summary_says_nothing_was_written(capsys):
    code, out, _ = run(PD, capsys)
    assert code == 0
    assert summary_fields(out)["wrote"].startswith("nothing (--out DIR writes")


def test_json_prints_every_metric_and_the_files_to_stderr(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code, out, err = run(PD + ["--json", "--out", "sim2"], capsys)
    assert code == 0
    m = results.simulate(Scenario.paper("pd", duration=0.2, settle_time=0.1)).metrics()
    assert json.loads(out) == json.loads(json.dumps(m))
    assert err.strip() == "wrote sim2/pd.png and sim2/pd.json"


def _metrics(argv, capsys):
    code, out, err = run(argv + ["--json"], capsys)
    assert code == 0, err
    return json.loads(out)


@needs_robots
def test_robot_runs_the_paper_setup_on_that_robot(capsys):
    argv = ["simulate", "--robot", "two_link", "--duration", "0.2", "--settle-time", "0.1"]
    expected = results.simulate(Scenario.paper("hybrid", arm=robots.load("two_link"),
                                               duration=0.2, settle_time=0.1)).metrics()
    assert _metrics(argv, capsys) == json.loads(json.dumps(expected))
    code, out, _ = run(argv, capsys)
    f = summary_fields(out)
    assert f["scenario"].startswith("two_link_hybrid") and f["arm"] == \
        "two_link (2 joints, Pinocchio)"


@needs_robots
def test_urdf_runs_the_robot_of_that_file(tmp_path, capsys):
    urdf = tmp_path / "my_arm.urdf"
    urdf.write_text(robots.urdf_path("two_link").read_text())
    argv = ["simulate", "--controller", "pd", "--urdf", str(urdf), "--duration", "0.2",
            "--settle-time", "0.1", "--out", str(tmp_path / "o")]
    expected = results.simulate(Scenario.paper("pd", arm=robots.RobotArm.from_urdf(urdf),
                                               duration=0.2, settle_time=0.1)).metrics()
    assert _metrics(argv, capsys) == json.loads(json.dumps(expected))
    assert (tmp_path / "o" / "my_arm_pd.json").exists()  # named after the arm and the kind


@needs_data
def test_a_robot_of_six_joints_runs_and_says_so(capsys):
    code, out, err = run(["simulate", "--robot", "ur5", "--duration", "0.1",
                          "--settle-time", "0.05"], capsys)
    assert code == 0, err
    f = summary_fields(out)
    assert f["arm"] == "ur5 (6 joints, Pinocchio)" and f["diverged"] == "no"
    assert len(f["RMS error"].split("per joint")[1].split(",")) == 6


@needs_mujoco
@needs_robots
def test_mjcf_runs_mujoco_on_that_file(tmp_path, capsys):
    from neurocore import mujoco

    model = robots.urdf_path("two_link")
    argv = ["simulate", "--mjcf", str(model), "--duration", "0.2", "--settle-time", "0.1"]
    expected = results.simulate(Scenario.paper("hybrid", arm=mujoco.MujocoArm.from_file(model),
                                               duration=0.2, settle_time=0.1)).metrics()
    assert _metrics(argv, capsys) == json.loads(json.dumps(expected))
    # --urdf with --engine mujoco is the same file, simulated by MuJoCo
    argv = ["simulate", "--urdf", str(model), "--engine", "mujoco", "--duration", "0.2",
            "--settle-time", "0.1"]
    assert _metrics(argv, capsys) == json.loads(json.dumps(expected))
    code, out, _ = run(argv, capsys)
    assert summary_fields(out)["arm"] == f"{model} (2 joints, MuJoCo)"


@pytest.mark.parametrize("argv, message", [
    (["--engine", "mujoco"], "--engine needs the arm it simulates"),
    (["--robot", "two_link", "--urdf", "x.urdf"], "give one arm: --robot or --urdf"),
    (["--mjcf", "x.xml", "--engine", "pinocchio"], "--mjcf is MuJoCo's model file"),
    (["--urdf", "missing.urdf"], "--urdf missing.urdf: no such file"),
    (["--urdf", os.devnull], f"--urdf {os.devnull}: not a regular file"),
])
def test_bad_arm_options_are_one_line(argv, message, capsys):
    code, _, err = run(["simulate", "--duration", "0.05", *argv], capsys)
    assert code == 2 and message in one_error_line(err)


def test_robot_names_are_the_robots_of_neurocore_robots():
    sub = next(a for a in cli.build_parser()._actions if a.dest == "command").choices
    robot = next(a for a in sub["simulate"]._actions if a.dest == "robot")
    assert tuple(robot.choices) == tuple(robots.ROBOTS)


def test_config_refuses_the_arm_options(tmp_path, capsys):
    Scenario.paper(duration=0.05).to_toml(tmp_path / "s.toml")
    code, _, err = run(["simulate", "--config", str(tmp_path / "s.toml"), "--robot", "ur5"],
                       capsys)
    assert code == 2 and "--config sets the whole scenario: drop --robot" in one_error_line(err)
    # --json and --out are no part of the scenario
    code, out, err = run(["simulate", "--config", str(tmp_path / "s.toml"), "--json"], capsys)
    assert code == 0 and json.loads(out)["ticks"] == 500


@pytest.mark.parametrize("name, hint", [("arm.urdf", "--urdf"), ("arm.xml", "--mjcf"),
                                        ("notes.txt", None)])
def test_a_config_that_is_no_toml_names_the_file_and_the_format(name, hint, tmp_path, capsys):
    path = tmp_path / name
    path.write_text('<?xml version="1.0"?>\n<robot name="arm"/>\n')
    code, _, err = run(["simulate", "--config", str(path)], capsys)
    line = one_error_line(err)
    assert code == 2 and f"--config: {path} is not TOML" in line
    assert "a scenario file is TOML" in line and "line 1" in line
    if hint is None:
        assert "--urdf" not in line and "--mjcf" not in line
    else:
        assert f"simulate it with {hint} {path}" in line


def test_a_config_of_binary_bytes_is_one_line(tmp_path, capsys):
    path = tmp_path / "s.toml"
    path.write_bytes(b"\xff\xfe\x00garbage")
    code, _, err = run(["simulate", "--config", str(path)], capsys)
    assert code == 2 and f"--config: {path} is not TOML" in one_error_line(err)


def test_study_prints_every_file_under_out_as_given(tmp_path, capsys, monkeypatch):
    def fake(out, executor, progress):
        (Path(out) / "sub").mkdir()
        files = [Path(out) / "fake.csv", Path(out) / "sub" / "fake.png"]
        for f in files:
            f.write_text("x")
        return studies.StudyResult("noise", files, [], {}, 0.5, [])

    monkeypatch.setitem(studies.STUDIES, "noise", (fake, {}))
    monkeypatch.chdir(tmp_path)
    code, out, err = run(["study", "noise", "--out", "st/noise"], capsys)
    assert code == 0, err
    assert "noise: 0.5 s, wrote st/noise/fake.csv, st/noise/sub/fake.png" in out.splitlines()
    assert Path("st/noise/sub/fake.png").read_text() == "x"


# a closed pipe

def _into_a_closed_pipe(argv, cwd):
    read, write = os.pipe()
    os.close(read)  # the reader is gone before anything is written, as `| head` may be
    try:
        return subprocess.run([sys.executable, "-m", "neurocore", *argv], stdout=write,
                              stderr=subprocess.PIPE, text=True, timeout=120, cwd=cwd)
    finally:
        os.close(write)


@pytest.mark.skipif(sys.platform == "win32", reason="POSIX pipes")
@pytest.mark.parametrize("argv, code", [
    (PD + ["--json"], 141), (PD, 141),
    # argparse's help ignores a failed write and exits 0: quiet as well
    (["--help"], 0), (["study", "noise", "--help"], 0),
])
def test_a_closed_pipe_ends_quietly_with_141(argv, code, tmp_path):
    proc = _into_a_closed_pipe(argv, tmp_path)
    assert proc.returncode == code and cli.CLOSED_PIPE == 141
    assert proc.stderr == ""  # no error line, no "Exception ignored", no traceback


@pytest.mark.skipif(sys.platform == "win32", reason="POSIX pipes")
def test_a_closed_pipe_after_the_files_are_written_keeps_them(tmp_path):
    proc = _into_a_closed_pipe(PD + ["--out", "o"], tmp_path)
    assert proc.returncode == 141 and proc.stderr == ""
    assert json.loads((tmp_path / "o" / "pd.json").read_text())["ticks"] == 2000
    assert [p.name for p in tmp_path.iterdir()] == ["o"]  # no staging folder left

