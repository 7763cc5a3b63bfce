"""What a user can type at the command line: a file named after a scenario stays in --out, a run
never deletes what neurocore did not write, studies write side by side, and every failure is
one line with exit code 2 (Ctrl-C: 130), never a traceback."""

import json
import math
import os
import signal
import subprocess
import sys
import textwrap
import threading
import time
from pathlib import Path

import pytest

from cli_support import one_error_line, run
from neurocore import cli, report, results, studies
from neurocore.scenario import Scenario

SIM = ["simulate", "--controller", "pd", "--duration", "0.05", "--settle-time", "0"]


def scenario_file(tmp_path, name=None, **sim):
    sim = {"duration": 0.05, **sim}
    lines = ([f"name = {json.dumps(name)}"] if name is not None else []) + ["settle_time = 0.0",
                                                                             "[sim]"]
    lines += [f"{k} = {json.dumps(v)}" for k, v in sim.items()]
    path = tmp_path / "scenario.toml"
    path.write_text("\n".join(lines) + "\n")
    return path


# file names from scenario names

@pytest.mark.parametrize("name, expected", [
    ("../x", "_x"), ("/etc/passwd", "_etc_passwd"), ("a/../../b", "a_.._.._b"),
    ("..", None), ("", None), ("hybrid k=20", "hybrid_k_20"), (".hidden", "hidden"),
    ("ü" * 300, None), ("x" * 300, "x" * 100),
])
def test_safe_file_name(name, expected):
    if expected is None:
        with pytest.raises(ValueError, match="no usable file name"):
            report.safe_file_name(name)
    else:
        safe = report.safe_file_name(name)
        assert safe == expected and "/" not in safe and not safe.startswith(".")


@pytest.mark.parametrize("name", ["../escaped", "/tmp/neurocore-escaped", "a/../../escaped"])
def test_a_scenario_name_never_writes_outside_out(tmp_path, capsys, name):
    out = tmp_path / "work" / "out"
    path = scenario_file(tmp_path, name)
    code, _, err = run(["simulate", "--config", str(path), "--out", str(out)], capsys)
    assert code == 0, err
    written = sorted(p.relative_to(tmp_path).as_posix() for p in tmp_path.rglob("*")
                     if p.is_file() and p.name != "scenario.toml")
    stem = report.safe_file_name(name)
    assert written == [f"work/out/{report.OUTPUT_MARKER}", f"work/out/{stem}.json",
                       f"work/out/{stem}.png"]
    assert not Path("/tmp/neurocore-escaped.png").exists()


# what a run may delete

def test_a_second_run_keeps_the_users_files(tmp_path, capsys):
    out = tmp_path / "out"
    assert run(SIM + ["--out", str(out)], capsys)[0] == 0
    (out / "notes.txt").write_text("mine")
    (out / "my_data").mkdir()
    (out / "my_data" / "a.csv").write_text("1,2")
    code, _, err = run(["simulate", "--controller", "sliding", "--duration", "0.05",
                        "--settle-time", "0", "--out", str(out)], capsys)
    assert code == 0, err
    assert (out / "notes.txt").read_text() == "mine"
    assert (out / "my_data" / "a.csv").read_text() == "1,2"
    assert (out / "sliding.json").exists()


def test_runs_of_differently_named_scenarios_keep_each_others_files(tmp_path, capsys):
    """Each scenario name is a writer: a run replaces the files of its own name only."""
    out = tmp_path / "out"
    for path, name in ((tmp_path / "a.toml", "first"), (tmp_path / "b.toml", "second")):
        path.write_text(f'name = "{name}"\nsettle_time = 0.0\n[sim]\nduration = 0.05\n')
        code, _, err = run(["simulate", "--config", str(path), "--out", str(out)], capsys)
        assert code == 0, err
    names = sorted(p.name for p in out.iterdir())
    assert names == sorted([report.OUTPUT_MARKER, "first.json", "first.png", "second.json",
                            "second.png"])
    # a rerun of one replaces its own files and leaves the other's
    before = (out / "second.json").stat().st_mtime_ns
    code, _, err = run(["simulate", "--config", str(tmp_path / "a.toml"), "--out", str(out)],
                       capsys)
    assert code == 0, err
    assert (out / "second.json").stat().st_mtime_ns == before
    assert sorted(p.name for p in out.iterdir()) == names


def test_a_run_refuses_to_replace_a_users_file_of_the_same_name(tmp_path, capsys):
    out = tmp_path / "out"
    assert run(SIM + ["--out", str(out)], capsys)[0] == 0
    (out / "sliding.json").write_text("the user's")
    code, _, err = run(["simulate", "--controller", "sliding", "--duration", "0.05",
                        "--settle-time", "0", "--out", str(out)], capsys)
    assert code == 2 and "neurocore did not write it" in one_error_line(err)
    assert (out / "sliding.json").read_text() == "the user's"
    assert (out / "pd.json").exists()  # nothing moved: the checks come first


def test_an_edited_manifest_cannot_point_a_run_outside_its_folder(tmp_path, capsys):
    out = tmp_path / "out"
    assert run(SIM + ["--out", str(out)], capsys)[0] == 0
    victim = tmp_path / "victim.txt"
    victim.write_text("keep me")
    marker = out / report.OUTPUT_MARKER
    marker.write_text(marker.read_text() + "simulate\t../victim.txt\nsimulate\t"
                      + str(victim) + "\n")
    assert run(SIM + ["--out", str(out)], capsys)[0] == 0
    assert victim.read_text() == "keep me"


def test_a_folder_of_an_older_neurocore_is_taken_over(tmp_path, capsys):
    out = tmp_path / "out"
    out.mkdir()
    (out / report.OUTPUT_MARKER).write_text("written by neurocore; replaced by the next run\n")
    (out / "pd.json").write_text("{}")
    (out / "notes.txt").write_text("mine")
    assert run(SIM + ["--out", str(out)], capsys)[0] == 0
    assert json.loads((out / "pd.json").read_text())["ticks"] == 500
    assert (out / "notes.txt").read_text() == "mine"


def test_studies_write_side_by_side(tmp_path, capsys, monkeypatch):
    def fake(name):
        def study(out, executor, progress):
            files = [Path(out) / f"{name}.csv", Path(out) / f"{name}.md"]
            for f in files:
                f.write_text(name)
            return studies.StudyResult(name, files, [], {}, 0.0, [])
        return study

    monkeypatch.setitem(studies.STUDIES, "noise", (fake("noise"), {}))
    monkeypatch.setitem(studies.STUDIES, "payload", (fake("payload"), {}))
    out = tmp_path / "studies"
    assert run(["study", "noise", "--out", str(out), "--quiet"], capsys)[0] == 0
    assert run(["study", "payload", "--out", str(out), "--quiet"], capsys)[0] == 0
    assert run(["study", "noise", "--out", str(out), "--quiet"], capsys)[0] == 0
    assert sorted(p.name for p in out.iterdir()) == sorted(
        [report.OUTPUT_MARKER, "noise.csv", "noise.md", "payload.csv", "payload.md"])


def test_the_cli_knows_the_study_names_without_importing_them():
    assert cli._STUDY_NAMES == tuple(studies.STUDIES)


# the one-line contract

def test_config_that_is_no_regular_file(tmp_path, capsys):
    code, _, err = run(["simulate", "--config", os.devnull], capsys)
    assert code == 2 and "is not a regular file" in one_error_line(err)
    code, _, err = run(["simulate", "--config", str(tmp_path)], capsys)
    assert code == 2 and "is not a regular file" in one_error_line(err)
    code, _, err = run(["simulate", "--config", str(tmp_path / "missing.toml")], capsys)
    assert code == 2 and "no such file" in one_error_line(err)


def test_deeply_nested_toml_is_one_line(tmp_path, capsys):
    path = tmp_path / "deep.toml"
    path.write_text("x = " + "[" * 100_000 + "]" * 100_000 + "\n")
    code, _, err = run(["simulate", "--config", str(path)], capsys)
    assert code == 2 and "too deeply" in one_error_line(err)


def test_a_string_settle_time_names_the_field(tmp_path, capsys):
    path = tmp_path / "s.toml"
    path.write_text('settle_time = "5"\n[sim]\nduration = 0.05\n')
    code, _, err = run(["simulate", "--config", str(path)], capsys)
    assert code == 2 and "settle_time" in one_error_line(err)


def test_a_log_larger_than_memory_is_one_line(tmp_path, capsys, monkeypatch):
    path = scenario_file(tmp_path, max_log_bytes=2**62, duration=1e6, dt=1e-4, log_every=1)

    def out_of_memory(scenario):
        raise MemoryError

    monkeypatch.setattr(results, "simulate", out_of_memory)
    code, _, err = run(["simulate", "--config", str(path)], capsys)
    line = one_error_line(err)
    assert code == 2 and "not enough memory" in line and "log_every" in line


def test_a_run_diverged_on_its_first_tick_says_so(tmp_path, capsys, monkeypatch):
    real = results.simulate

    def diverged(scenario):
        r = real(scenario)
        cut = {n: getattr(r, n)[:1] for n in ("t", "q", "qd", "q_ref", "qd_ref", "tau", "u1",
                                             "u2", "xhat", "qbar", "W", "s", "status")}
        return results.SimResult(scenario=scenario, **cut, ticks=1, diverged=True,
                                 flag_ticks={"diverged": 1})

    monkeypatch.setattr(results, "simulate", diverged)
    code, _, err = run(["simulate", "--duration", "1"], capsys)
    line = one_error_line(err)
    assert code == 2 and "diverged" in line and "lower settle_time" not in line


def test_short_runs_work_with_the_default_settle_time(capsys):
    code, out, err = run(["simulate", "--duration", "2", "--json"], capsys)
    assert code == 0, err
    assert json.loads(out)["settle_time"] == 1.0  # half of the run
    assert results.simulate(Scenario.paper(duration=1)).metrics()["settle_time"] == 0.5
    assert Scenario.paper().settle_time == 5.0  # the paper's 20 s run: its 5 s
    assert Scenario.paper(duration=100).settle_time == 5.0
    assert Scenario.paper(duration=10).settle_time == 5.0  # every run of 10 s or more: 5 s


def test_metrics_json_holds_no_nan_or_infinity(tmp_path, capsys, monkeypatch):
    real = results.SimResult.metrics

    def with_non_finite(self, settle_time=None):
        m = real(self, settle_time)
        m["peak_torque"], m["switching_frequency"] = math.inf, [math.nan, 1.0]
        return m

    monkeypatch.setattr(results.SimResult, "metrics", with_non_finite)
    code, out, err = run(SIM + ["--json", "--out", str(tmp_path / "out")], capsys)
    assert code == 0, err
    for text in (out, (tmp_path / "out" / "pd.json").read_text()):
        assert "Infinity" not in text and "NaN" not in text
        m = json.loads(text)
        assert m["peak_torque"] is None and m["switching_frequency"] == [None, 1.0]


def test_reproduce_prints_only_paths_that_exist(tmp_path, capsys, monkeypatch):
    from neurocore import reproduce

    def fake(out, verbose=True):
        (Path(out) / "report.md").write_text("#")
        print(f"working in {Path(out).resolve()}")
        return {"all_claims_hold": True}

    monkeypatch.setattr(reproduce, "reproduce", fake)
    code, out, err = run(["reproduce", "--out", str(tmp_path / "out")], capsys)
    assert code == 0, err
    for line in out.splitlines():
        for word in line.split():
            if word.startswith("/"):
                assert Path(word).exists() or "working in" in line, line
    assert f"into {(tmp_path / 'out').resolve()}" in out


def test_reproduce_itself_does_not_print_its_folder(tmp_path):
    import inspect

    from neurocore import reproduce

    source = inspect.getsource(reproduce.reproduce)
    assert "out.resolve()" not in source  # the CLI's out is a staging folder, gone afterwards


def test_the_package_no_longer_calls_itself_a_two_link_manipulator():
    import neurocore

    assert "two-link manipulator" not in neurocore.__doc__
    assert "two-link manipulator" not in cli.build_parser().description


@pytest.mark.skipif(sys.platform == "win32", reason="POSIX signals")
def test_sigterm_during_a_study_cleans_up_and_exits_143(tmp_path):
    """`timeout` or `kill` during a study: the staging folder beside --out is removed, --out is
    left as it was, one line, exit code 128 + 15 (as Ctrl-C gives 130)."""
    out = tmp_path / "studies"
    proc = subprocess.Popen([sys.executable, "-m", "neurocore", "study", "gains", "--large",
                             "--workers", "2", "--out", str(out), "--quiet"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while not any(p.name.startswith(".studies.new-") for p in tmp_path.iterdir()):
        assert proc.poll() is None and time.monotonic() < deadline, proc.communicate()
        time.sleep(0.05)
    time.sleep(1.0)  # into the runs
    proc.send_signal(signal.SIGTERM)
    stdout, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 143, stderr
    assert stderr.strip() == "neurocore: terminated"
    assert sorted(p.name for p in tmp_path.iterdir()) == [], "staging left beside --out"


@pytest.mark.skipif(sys.platform == "win32", reason="POSIX signals")
def test_ctrl_c_is_one_line_and_exit_code_130(tmp_path):
    code = textwrap.dedent("""
        import os, signal, sys, threading
        from neurocore import cli
        threading.Timer(1.0, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
        sys.exit(cli.main(["simulate", "--controller", "pd", "--duration", "5000",
                           "--log-every", "100000", "--settle-time", "0"]))
    """)
    env = dict(os.environ)
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=120, env=env,
                          preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    assert proc.returncode == 130, proc.stderr
    assert proc.stderr.strip() == "neurocore: interrupted"


@pytest.fixture
def not_a_scheduler():
    """A TCP server that greets like an SSH server: there is something at the address, but no
    Dask scheduler (distributed reads a frame length from its bytes)."""
    import socket

    server = socket.socket()
    server.bind(("127.0.0.1", 0))
    server.listen()
    server.settimeout(0.2)
    stop = threading.Event()

    def serve():
        while not stop.is_set():
            try:
                conn, _ = server.accept()
            except OSError:
                continue
            with conn:
                conn.sendall(b"SSH-2.0-OpenSSH_9.2p1 Debian-2\r\n" + b"\xff" * 64)

    thread = threading.Thread(target=serve, daemon=True)
    thread.start()
    yield f"tcp://127.0.0.1:{server.getsockname()[1]}"
    stop.set()
    thread.join()
    server.close()


def test_dask_at_an_address_without_a_scheduler_says_it_cannot_connect(
        tmp_path, capsys, not_a_scheduler):
    pytest.importorskip("distributed")
    for address in (not_a_scheduler, "127.0.0.1:99999999999999999999", "inproc://x"):
        code, _, err = run(["study", "gains", "--dask", address, "--out", str(tmp_path / "o"),
                            "--quiet"], capsys)
        line = one_error_line(err)
        assert code == 2 and "cannot connect" in line and repr(address) in line, line
        assert "memory" not in line
    assert list(tmp_path.iterdir()) == []
