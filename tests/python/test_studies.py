"""Each study in a tiny configuration: the files it writes, and that its numbers make sense."""

import csv
import sys
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import neurocore as nc
from neurocore import cli, studies


def _csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def _written(result, names):
    assert sorted(p.name for p in result.files) == sorted(names)
    for p in result.files:
        assert p.exists() and p.stat().st_size > 0


@pytest.fixture(scope="module")
def noise(tmp_path_factory):
    out = tmp_path_factory.mktemp("noise")
    return studies.noise_study(out, levels=(0.01, 0.0, 0.1), seeds=1, duration=8.0,
                               progress=False)


def test_noise_study_writes_its_files_and_rows(noise):
    _written(noise, ["noise.png", "noise.csv", "noise.md"])
    rows = _csv(noise.files[1])
    assert len(rows) == len(noise.rows) == 2 * 2 * 3  # loops x structures x levels x seeds
    assert {r["structure"] for r in rows} == {"parallel", "series_parallel"}
    np.testing.assert_array_equal(noise.summary["levels"], [0.0, 0.01, 0.1])  # sorted
    for name in ("pd/parallel", "pd/series_parallel", "hybrid/parallel", "hybrid/series_parallel"):
        for key in ("bias_norm", "bias_shift", "id_rms_true", "tracking"):
            assert noise.summary[name][key].shape == (3,)
            assert np.all(np.isfinite(noise.summary[name][key]))
        assert noise.summary[name]["bias_shift"][0] == 0.0  # σ = 0 is the reference
    assert "noise-free q̄" in noise.files[2].read_text()


def test_noise_study_numbers_are_sane(noise):
    s = noise.summary
    # the tracking error of the hybrid loop grows with the noise level
    assert np.all(np.diff(s["hybrid/parallel"]["tracking"]) > 0)
    # the identifier observing the PD loop does not act on it: same tracking either way
    np.testing.assert_array_equal(s["pd/parallel"]["tracking"], s["pd/series_parallel"]["tracking"])
    # noise-free, the measured Δ is the true error; with noise the measured one is larger
    for name in ("pd/parallel", "hybrid/parallel"):
        assert s[name]["id_rms_measured"][0] == pytest.approx(s[name]["id_rms_true"][0], rel=1e-12)
        assert s[name]["id_rms_measured"][-1] > s[name]["id_rms_true"][-1]
    # σ(q̄) of the series-parallel identifier takes the noise in: its bias moves more
    for loop in ("pd", "hybrid"):
        shift = {st: s[f"{loop}/{st}"]["bias_shift"][-1] for st in ("parallel", "series_parallel")}
        assert shift["series_parallel"] > shift["parallel"]


def test_noise_figure_puts_sigma_zero_on_a_symlog_axis(noise):
    from neurocore.studies import noise as noise_module

    levels = noise.summary["levels"]  # 0, 0.01, 0.1
    data = studies.StudyData(noise.rows, noise.summary, dict(
        levels=list(levels), velocity_ratio=10.0, seeds=1, duration=8.0, settle_time=4.0))
    fig = noise_module._figure(data)
    for ax in fig.axes:
        assert ax.get_xscale() == "symlog"
        assert 0 < ax.xaxis.get_transform().linthresh < levels[levels > 0].min()
        assert "[rad" in ax.get_xlabel() and "[rad" in ax.get_ylabel()
    # σ = 0 is drawn at 0 itself, not moved by hand onto a log axis
    bias = fig.axes[0]
    assert all(line.get_xdata()[0] == 0.0 for line in bias.lines)
    np.testing.assert_array_equal(bias.lines[0].get_xdata(), levels)


def test_payload_histogram_bins_geometrically_on_a_log_axis():
    from neurocore.studies import payload as payload_module

    rng = np.random.default_rng(0)
    err = np.exp(rng.normal(np.log([1e-1, 1e-2, 1e-3]), 0.5, size=(200, 3)))
    data = studies.StudyData([], dict(errors=err, m_load=rng.uniform(0, 2, 200)), dict(
        n_plants=200, payload=(0.0, 2.0), friction_scale=(0.5, 2.0), mass_scale=(0.9, 1.1),
        duration=4.0, settle_time=2.0))
    hist, box, scatter = payload_module._figure(data).axes[:3]
    assert hist.get_xscale() == box.get_yscale() == scatter.get_yscale() == "log"
    for bars in hist.containers:
        left = np.array([p.get_x() for p in bars.patches])
        right = left + np.array([p.get_width() for p in bars.patches])
        np.testing.assert_allclose(right[:-1], left[1:])
        ratio = right / left
        np.testing.assert_allclose(ratio, ratio[0], rtol=1e-9)  # geometric: one ratio
        assert left[0] <= err.min() and err.max() <= right[-1]
    # every plant counted once per controller
    assert [sum(p.get_height() for p in bars.patches) for bars in hist.containers] == [200] * 3


def test_gains_figure_keeps_legend_and_colorbars_off_the_cells():
    from neurocore.studies import gains as gains_module

    ks, ds = np.array([1.0, 10.0, 100.0]), np.array([1e-3, 1e-2, 1e-1])
    err = np.outer(ks, ds) * 1e-3
    lost = np.zeros((3, 3), bool)
    lost[0, 0] = True
    data = studies.StudyData([], dict(k=ks, delta=ds, rms_tracking_error=err, chattering=err * 10,
                                      lost=lost, delta_discrete_limit=ks * 1e-4),
                             dict(duration=6.0, settle_time=3.0))
    fig = gains_module._figure(data)
    fig.draw_without_rendering()
    maps = [ax for ax in fig.axes if ax.collections and ax.get_label() != "<colorbar>"]
    colorbars = [ax for ax in fig.axes if ax.get_label() == "<colorbar>"]
    assert len(maps) == 2 and len(colorbars) == 2
    legend, = fig.legends
    assert len(legend.get_texts()) == 3
    for ax in maps:
        cells = ax.get_window_extent()
        assert ax.get_legend() is None
        assert not legend.get_window_extent().overlaps(cells)
        for bar in colorbars:
            assert not bar.get_window_extent().overlaps(cells)
        assert ax.get_xlabel() == "boundary layer δ [rad/s]"
        assert ax.get_ylabel() == "sliding gain k [N m]"


def test_payload_study(tmp_path):
    r = studies.payload_study(tmp_path, n_plants=30, duration=3.0, settle_time=1.5,
                              payload=(0.5, 1.5), progress=False)
    _written(r, ["payload.png", "payload.csv", "payload.md"])
    rows = _csv(tmp_path / "payload.csv")
    assert len(rows) == 30 * 3
    assert all(0.5 <= float(row["m_load"]) <= 1.5 for row in rows)
    err = r.summary["errors"]
    assert err.shape == (30, 3) and np.all(np.isfinite(err)) and np.all(err > 0)
    median = {c: r.summary[c]["median"] for c in studies.CONTROLLERS}
    assert median["hybrid"] < median["sliding"] < median["pd"]
    assert r.summary["hybrid_beats_pd"] > 0.9
    text = (tmp_path / "payload.md").read_text()
    assert "Shortened runs" in text and "3 s" in text  # says how short the runs were


def test_gains_study(tmp_path):
    ks, ds = [0.3, 10.0, 1000.0], [1e-4, 0.1, 1.0]
    r = studies.gains_study(tmp_path, k_values=ks, delta_values=ds, duration=6.0, progress=False)
    _written(r, ["gains.png", "gains.csv", "gains.md"])
    assert len(_csv(tmp_path / "gains.csv")) == 9
    err, chatter, lost = (r.summary[k] for k in ("rms_tracking_error", "chattering", "lost"))
    assert err.shape == chatter.shape == lost.shape == (3, 3)
    assert lost[0].all()  # k = 0.3 cannot hold the arm on the reference
    assert not lost[1, 1]  # the default k = 10, δ = 0.1 tracks
    assert r.summary["best"][:2] == (10.0, 0.1)
    # the discrete-time limit separates chattering from smooth cells: on the k = 10 row,
    # δ = 1e-4 is below it and δ = 0.1 above
    limit = r.summary["delta_discrete_limit"][1]
    assert ds[0] < limit < ds[1]
    assert chatter[1, 0] > 100 * chatter[1, 1]


def test_animate_study_writes_a_gif_with_the_frame_duration_it_states(tmp_path):
    Image = pytest.importorskip("PIL.Image")
    r = studies.animate_study(tmp_path, duration=0.35, progress=False)  # default: 70 ms
    _written(r, ["animate.gif"])
    assert r.summary["frame_ms"] == 70 and "one frame every 70 ms" in r.notes[0]
    with Image.open(tmp_path / "animate.gif") as gif:
        assert gif.n_frames == r.summary["frames"] == 5
        durations = []
        for i in range(gif.n_frames):
            gif.seek(i)
            durations.append(gif.info["duration"])
    assert durations == [70] * 5  # what the note says, not 60 ms for a stated 67
    assert set(r.summary["final_error"]) == {"pd", "hybrid"}


def test_animation_frames_have_units_and_readable_fonts():
    data = studies.run_animate(duration=0.2, frame_ms=100, progress=False)
    fig, update, moving = studies.animation_figure(data)
    update(0.1)
    assert len(fig.axes) == 2
    for ax in fig.axes:
        assert ax.get_xlabel() == "x [m]" and ax.get_ylabel() == "y [m]"
        texts = [ax.title, ax.xaxis.label, ax.yaxis.label, *ax.texts,
                 *ax.get_legend().get_texts(), *ax.get_xticklabels()]
        assert min(t.get_fontsize() for t in texts) >= 10
        assert "t = " in ax.texts[0].get_text() and "rad" in ax.texts[0].get_text()


def test_animate_without_a_writer_says_what_to_install(tmp_path, monkeypatch):
    from matplotlib import animation

    monkeypatch.setitem(sys.modules, "PIL", None)
    monkeypatch.setattr(animation.writers, "is_available", lambda name: False)
    with pytest.raises(RuntimeError, match="pillow.*ffmpeg"):
        studies.animate_study(tmp_path, duration=0.5)
    with pytest.raises(RuntimeError, match="pip install pillow"):
        studies.animate_study(tmp_path, duration=0.5, fmt="gif")
    with pytest.raises(ValueError, match="fmt"):
        studies.animate_study(tmp_path, fmt="avi")


@pytest.mark.parametrize("name, kwargs, match", [
    ("noise", dict(levels=(-0.1,)), "levels"),
    ("noise", dict(seeds=0), "seeds"),
    ("payload", dict(n_plants=0), "n_plants"),
    ("payload", dict(duration=2.0, settle_time=3.0), "settle_time"),
    ("payload", dict(n_plants=2, payload=(1.0, 0.0)), "payload"),
    ("gains", dict(k_values=[-1.0]), "k_values"),
    ("animate", dict(frame_ms=0), "frame_ms"),
    ("animate", dict(frame_ms=67), "multiple of 10 ms"),
])
def test_bad_study_arguments_are_named(tmp_path, name, kwargs, match):
    with pytest.raises(ValueError, match=match):
        studies.run_study(name, tmp_path, **kwargs)


def test_run_study_names_and_large_presets(tmp_path, monkeypatch):
    with pytest.raises(ValueError, match="study must be one of"):
        studies.run_study("everything", tmp_path)
    seen = {}
    monkeypatch.setitem(studies.STUDIES, "gains",
                        (lambda out, **kw: seen.update(kw), dict(n=32)))
    studies.run_study("gains", tmp_path, large=True, duration=1.0)
    assert seen["n"] == 32 and seen["duration"] == 1.0


def test_cli_study_wires_name_out_large_and_workers(tmp_path, monkeypatch, capsys):
    calls = []

    def fake(name, out, large, executor, progress):
        calls.append((name, out, large, executor, progress))
        return studies.StudyResult(name, [out / f"{name}.png"], [], {}, 0.1, ["a note"])

    monkeypatch.setattr(studies, "run_study", fake)
    assert cli.main(["study", "payload", "--out", str(tmp_path), "--large", "--workers", "1"]) == 0
    (name, out, large, executor, progress), = calls
    assert (name, large, progress) == ("payload", True, None)
    assert out.parent == tmp_path.parent and out.name.startswith(f".{tmp_path.name}.new-")
    assert isinstance(executor, ThreadPoolExecutor) and executor._max_workers == 1
    assert "payload: 0.1 s" in capsys.readouterr().out
    calls.clear()
    monkeypatch.setattr(studies, "unavailable", lambda name: None)
    assert cli.main(["study", "all", "--out", str(tmp_path), "--quiet"]) == 0
    assert [c[0] for c in calls] == list(studies.STUDIES) and calls[0][3] is None
    assert capsys.readouterr().out == ""
    assert cli.main(["study", "gains", "--workers", "0"]) == 2
    assert "--workers" in capsys.readouterr().err


def test_cli_study_skips_what_cannot_run_here_and_says_why(tmp_path, monkeypatch, capsys):
    ran = []
    monkeypatch.setattr(studies, "run_study", lambda name, out, **kw: ran.append(name) or
                        studies.StudyResult(name, [], [], {}, 0.0, []))
    monkeypatch.setattr(studies, "unavailable",
                        lambda name: "no RobotArm here" if name == "robots" else None)
    assert cli.main(["study", "robots", "--out", str(tmp_path / "a")]) == 2
    assert "study robots cannot run here: no RobotArm here" in capsys.readouterr().err
    assert ran == [] and not (tmp_path / "a").exists()
    assert cli.main(["study", "all", "--out", str(tmp_path / "b")]) == 0
    assert ran == [n for n in studies.STUDIES if n != "robots"]
    assert "robots: skipped, no RobotArm here" in capsys.readouterr().err


def test_a_study_runs_without_writing_and_writes_from_its_data(tmp_path):
    data = studies.run_gains(k_values=[10.0], delta_values=[0.1, 1.0], duration=2.0,
                             progress=False)
    assert list(tmp_path.iterdir()) == []  # running writes nothing
    assert [r["delta"] for r in data.rows] == [0.1, 1.0] and data.summary["lost"].shape == (1, 2)
    files, notes = studies.write_gains(data, tmp_path / "figures")
    assert sorted(p.name for p in files) == ["gains.csv", "gains.md", "gains.png"]
    rows = _csv(tmp_path / "figures" / "gains.csv")
    assert [float(r["rms_tracking_error"]) for r in rows] == \
        [r["rms_tracking_error"] for r in data.rows]  # written as run, to the last digit
    assert "2 s runs" in notes[0]


@pytest.mark.parametrize("study, kwargs", [
    ("noise", dict(levels=(0.0, 0.01), seeds=1, duration=1.0)),
    ("payload", dict(n_plants=2, duration=1.0, settle_time=0.5)),
])
def test_rows_say_what_ran_whatever_the_scenarios_are_named(monkeypatch, study, kwargs):
    module = getattr(studies, study)
    paper = module.Scenario.paper
    ran = []

    def renamed(kind, **kw):  # what each run was is no longer in its name
        kw["name"] = "run"
        scenario = paper(kind, **kw)
        ran.append(scenario)
        return scenario

    monkeypatch.setattr(module.Scenario, "paper", renamed)
    rows = getattr(studies, f"run_{study}")(progress=False, **kwargs).rows
    assert len(rows) == len(ran)
    for row, scenario in zip(rows, ran):
        if study == "noise":
            assert row["loop"] == ("pd" if isinstance(scenario.controller, nc.PDConfig)
                                   else "hybrid")
            identifier = scenario.observer or scenario.controller.identifier
            assert row["structure"] == identifier.structure.name
            assert row["noise_std_q"] == scenario.sim.noise_std_q[0]
        else:
            c = scenario.controller
            kind = "pd" if isinstance(c, nc.PDConfig) else "hybrid" if c.neural_term else "sliding"
            assert row["controller"] == kind
            assert row["m_load"] == scenario.arm.m_load


def test_the_report_format_is_shared_by_the_studies_and_the_reproduction():
    from neurocore import report, reproduce
    from neurocore.studies import noise

    assert noise.report.fmt is report.fmt and reproduce.fmt is report.fmt
    assert [report.fmt(v) for v in (None, float("nan"), np.float32(0.5), True, np.bool_(False),
                                    1234.5678, 7, "text")] == \
        ["n/a", "n/a", "0.5", "yes", "no", "1.23e+03", "7", "text"]
    lines = report.markdown_table(["a", "b"], [[1.0, "x"], [None, True], ["1e+03", 2.5]])
    cells = [[c.strip() for c in line.strip("|").split("|")] for line in lines]
    assert cells[0] == ["a", "b"] and all(set(c) <= set(":-") for c in cells[1])
    # cells keep fmt's text: "1e+03" is not parsed back into a number
    assert cells[2:] == [["1", "x"], ["n/a", "yes"], ["1e+03", "2.5"]]


def test_the_csv_writer_keeps_every_column_and_value(tmp_path):
    from neurocore import report

    rows = [{"name": "a", "rms": 0.1234567890123, "ok": True},
            {"name": "b", "rms": float("nan"), "ok": False}]
    back = _csv(report.write_csv(tmp_path / "t.csv", rows))
    assert back == [{"name": "a", "rms": "0.1234567890123", "ok": "True"},
                    {"name": "b", "rms": "nan", "ok": "False"}]
