"""The command line takes its choices and defaults from where they are defined."""

import inspect
import json
import re

import pytest

from neurocore import _core, cli, results, scenario, studies


def _choices(parser, command, option):
    sub = next(a for a in parser._actions if a.dest == "command").choices[command]
    return next(a for a in sub._actions if a.dest == option)


def test_choices_are_the_registries():
    parser = cli.build_parser()
    assert tuple(_choices(parser, "simulate", "controller").choices) == \
        scenario.PAPER_CONTROLLERS
    assert tuple(_choices(parser, "simulate", "structure").choices) == \
        tuple(_core.IdentifierStructure.__members__)
    assert tuple(_choices(parser, "study", "name").choices) == (*studies.STUDIES, "all")


def test_a_study_added_to_the_registry_is_a_cli_choice(tmp_path, monkeypatch):
    seen = []

    def extra(out, executor, progress):
        seen.append(out)
        return studies.StudyResult("extra", [], [], {}, 0.0, [])

    monkeypatch.setitem(studies.STUDIES, "extra", (extra, {}))
    assert cli.main(["study", "extra", "--out", str(tmp_path), "--quiet"]) == 0
    # the study wrote into a staging folder beside --out, which then replaced it
    assert len(seen) == 1 and seen[0].parent == tmp_path.parent and not seen[0].exists()
    assert (tmp_path / ".neurocore-output").exists()


class Stop(Exception):
    pass


def test_simulate_runs_scenario_paper_with_its_own_defaults(monkeypatch):
    ran = []

    def capture(s):
        ran.append(s)
        raise Stop  # no need to run it

    monkeypatch.setattr(results, "simulate", capture)
    with pytest.raises(Stop):
        cli.main(["simulate"])
    with pytest.raises(Stop):
        cli.main(["simulate", "--controller", "pd", "--duration", "3", "--settle-time", "1",
                  "--log-every", "2", "--structure", "series_parallel", "--no-learning"])
    assert ran[0] == scenario.Scenario.paper()
    assert ran[1] == scenario.Scenario.paper("pd", duration=3.0, settle_time=1.0, log_every=2,
                                             structure="series_parallel", learning=False)
    args = cli.build_parser().parse_args(["simulate"])
    assert args.log_every == inspect.signature(scenario.Scenario.paper).parameters[
        "log_every"].default
    assert args.duration is None and args.settle_time is None  # left to Scenario.paper()


def file_scenario():
    return scenario.Scenario.paper(
        "hybrid", duration=0.2, settle_time=0.05, seed=99, noise_std_q=[1e-3, 2e-3],
        disturbance=_core.Disturbance(step=[0.5, 0.0], random_std=[0.2, 0.2]),
        arm=_core.ArmParams(m_load=0.7), name="from_file")


def test_simulate_config_runs_the_file_with_every_field(monkeypatch, tmp_path):
    s = file_scenario()
    s.to_toml(tmp_path / "s.toml")
    ran = []

    def capture(sc):
        ran.append(sc)
        raise Stop

    monkeypatch.setattr(results, "simulate", capture)
    with pytest.raises(Stop):
        cli.main(["simulate", "--config", str(tmp_path / "s.toml")])
    assert ran == [s]  # noise, disturbance, arm and seed included
    assert ran[0].sim.seed == 99 and ran[0].arm.m_load == 0.7


def test_simulate_config_prints_and_writes_the_files_metrics(capsys, tmp_path):
    s = file_scenario()
    s.to_toml(tmp_path / "s.toml")
    assert cli.main(["simulate", "--config", str(tmp_path / "s.toml"), "--json",
                     "--out", str(tmp_path / "out")]) == 0
    printed = json.loads(capsys.readouterr().out)
    assert printed == json.loads(json.dumps(results.simulate(s).metrics()))
    assert json.loads((tmp_path / "out" / "from_file.json").read_text()) == printed
    assert (tmp_path / "out" / "from_file.png").read_bytes()[:4] == b"\x89PNG"


@pytest.mark.parametrize("extra", [["--duration", "3"], ["--controller", "pd"], ["--no-learning"],
                                   ["--structure", "series_parallel"], ["--log-every", "3"]])
def test_simulate_config_refuses_the_paper_options(extra, capsys, tmp_path):
    file_scenario().to_toml(tmp_path / "s.toml")
    assert cli.main(["simulate", "--config", str(tmp_path / "s.toml"), *extra]) == 2
    assert f"--config sets the whole scenario: drop {extra[0]}" in capsys.readouterr().err


def test_simulate_config_reports_a_bad_file_without_a_traceback(capsys, tmp_path):
    assert cli.main(["simulate", "--config", str(tmp_path / "missing.toml")]) == 2
    assert "no such file" in capsys.readouterr().err
    (tmp_path / "bad.toml").write_text("[controller]\nkk = 1\n")
    assert cli.main(["simulate", "--config", str(tmp_path / "bad.toml")]) == 2
    assert "unknown key 'controller.kk'" in capsys.readouterr().err


# each study's own help

def _help(argv, capsys):
    with pytest.raises(SystemExit) as stop:
        cli.main(argv)
    assert stop.value.code == 0
    # argparse wraps at spaces and after hyphens ("torque-" / "use"): both read back as written
    return re.sub(r"-\s+", "-", " ".join(capsys.readouterr().out.split()))


def test_every_study_has_its_own_help_with_what_it_runs_its_time_and_options(capsys):
    assert tuple(cli._STUDY_HELP) == (*studies.STUDIES, "all")
    generic = _help(["study", "--help"], capsys)
    for name in (*studies.STUDIES, "all"):
        text = _help(["study", name, "--help"], capsys)
        short, what, default, large, quick = cli._STUDY_HELP[name]
        assert text != generic and f"usage: neurocore study {name}" in text
        assert " ".join(what.split()) in text and f"Run time: {default}." in text
        assert "--out" in text and "--workers" in text and "--dask" in text
        assert ("--large" in text) == (large is not None)
        assert ("--quick" in text) == (quick is not None)
        assert " ".join(short.split()) in generic  # the list names each study in a line
    # the benchmark's default is its full size: no --large, a --quick instead
    assert cli._STUDY_HELP["benchmark"][3] is None and cli._STUDY_HELP["benchmark"][4]


def test_the_sizes_the_help_states_are_the_studies_own():
    from neurocore.studies import benchmark, gains, noise, payload

    def default(function, name):
        return inspect.signature(function).parameters[name].default

    h = cli._STUDY_HELP
    large = {name: kwargs for name, (_, kwargs) in studies.STUDIES.items()}
    assert f"{len(noise.NOISE_LEVELS)} noise levels" in h["noise"][2]
    assert f"{default(noise.run_noise, 'seeds')} seeds" in h["noise"][2]
    assert f"{len(large['noise']['levels'])} levels" in h["noise"][3]
    assert f"{large['noise']['seeds']} seeds" in h["noise"][3]
    assert f"{default(payload.run_payload, 'n_plants')} arms" in h["payload"][2]
    assert f"{large['payload']['n_plants']} arms" in h["payload"][3]
    assert f"{large['payload']['duration']:g} s runs" in h["payload"][3]
    n = default(gains.run_gains, "n")
    assert f"{n} x {n} grid" in h["gains"][2]
    assert f"{large['gains']['n']} x {large['gains']['n']} grid" in h["gains"][3]
    assert f"{large['animate']['duration']:g} s, a frame every " \
           f"{large['animate']['frame_ms']} ms" in h["animate"][3]
    assert f"{large['robots']['duration']:g} s runs" in h["robots"][3]
    assert f"runs of {benchmark.QUICK['duration']:g} s (tuning runs of " \
           f"{benchmark.QUICK['tune_duration']:g} s)" in h["benchmark"][4]
    runs = len(benchmark.ARM_NAMES) * len(benchmark.LABELS)
    assert f"{runs * benchmark.BUDGET} tuning runs" in h["benchmark"][2]
    assert f"the same {benchmark.BUDGET} runs" in h["benchmark"][1]
    cells = runs * len(benchmark.CONDITIONS)
    assert f"and {cells * benchmark.DRAWS} runs ({cells} runs x {benchmark.DRAWS} draws" \
        in h["benchmark"][2]
    assert f"on {benchmark.DRAWS} draws of the arm" in h["benchmark"][1]
    assert f"on {benchmark.QUICK['draws']} draws" in h["benchmark"][4]
    durations = sorted({f"{d:g} s" for d in benchmark.TUNE_DURATION.values()})
    assert all(d in h["benchmark"][2] for d in durations)


def test_quick_reaches_the_benchmark_and_only_it(monkeypatch, tmp_path, capsys):
    seen = []

    def fake(out, executor, progress, **kwargs):
        seen.append(kwargs)
        return studies.StudyResult("benchmark", [], [], {}, 0.0, [])

    monkeypatch.setitem(studies.STUDIES, "benchmark", (fake, {}))
    assert cli.main(["study", "benchmark", "--quick", "--out", str(tmp_path / "q"),
                     "--quiet"]) == 0
    assert cli.main(["study", "benchmark", "--out", str(tmp_path / "f"), "--quiet"]) == 0
    assert seen == [{"quick": True}, {}]
    for argv in (["study", "noise", "--quick"], ["study", "benchmark", "--large"]):
        with pytest.raises(SystemExit) as stop:
            cli.main(argv)
        assert stop.value.code == 2
        assert "unrecognized arguments" in capsys.readouterr().err
