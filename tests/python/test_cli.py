"""The command line takes its choices and defaults from where they are defined."""

import inspect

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
