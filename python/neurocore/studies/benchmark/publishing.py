"""The benchmark's output: figures, tables, the summary (the README's block) and
:func:`publish`, which copies a full run's summary to docs/ and the README."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

from neurocore import plotting, report
from neurocore.studies.benchmark.reading import _by, _rank_key, beats, reading
from neurocore.studies.benchmark.running import run_benchmark
from neurocore.studies.benchmark.setups import (
    ARM_NAMES,
    CONDITIONS,
    DRAW_FRICTION,
    DRAW_MASS,
    DRAW_PAYLOAD,
    EXACT,
    LOST_RMS,
    QUICK_MARK,
    condition_lines,
)
from neurocore.studies.benchmark.tuning import BUDGET
from neurocore.studies.benchmark.tuning_output import (
    _labels,
    choice_lines,
    method_line,
    write_choices,
    write_tuning_figures,
)
from neurocore.studies.common import StudyData, StudyResult

README_START, README_END = "<!-- benchmark:", "<!-- end benchmark -->"


def summary_block(data: StudyData) -> str:
    """The README's benchmark block (also docs/benchmark/summary.md): the machine and time,
    how the gains were tuned and what each controller's tuning chose, the RMS tracking error
    of every controller (columns) per arm and condition (rows), the torque use of each on the
    exact model, and the reading."""
    cfg = data.settings
    lines = [_quick_line(cfg)] if cfg.get("quick") else []
    lines += [f"- machine: {cfg['machine']}",
             f"- load average (1, 5, 15 min) at the end: {cfg['load']}",
             f"- time: {cfg['seconds']:.0f} s wall, {cfg['cpu_seconds']:.0f} s of CPU, for the "
             f"whole study (tuning and benchmark, "
             f"{len(data.summary['tuning']) + len(data.summary['draw_rows'])} runs), "
             f"`neurocore study benchmark{' --quick' if cfg.get('quick') else ''}`",
             f"- {method_line()}", f"- {draws_line(cfg.get('draws', 1))}"]
    lines += [f"- {x}" for x in condition_lines(cfg["conditions"])]
    lines += [f"- {x}" for x in choice_lines(data)]
    lines += [f"- {x}" for x in sliding_check_lines(cfg)] + [""]
    for note in cfg["notes"]:
        lines.append(f"- note: {note}")
    if cfg["notes"]:
        lines.append("")
    labels = _labels(cfg)
    header = ["arm", "condition"] + [labels[c] for c in cfg["controllers"]]
    table = []
    for arm in cfg["arms"]:
        for condition in cfg["conditions"]:
            by = _by(data.rows, arm, condition)
            best = min(by.values(), key=_rank_key)
            table.append([arm, condition] + [_cell(by[c], best) for c in cfg["controllers"]])
    draws = cfg.get("draws", 1)
    lines += [f"RMS tracking error ‖e‖ [rad] after the settle time, the median over {draws} "
              f"draw{'s' if draws > 1 else ''} of the arm (bold: the lowest; ≈: a tie with "
              "it, their interquartile ranges overlap; diverged: the run diverged or its RMS "
              f"error passed {LOST_RMS:g} rad; the ranges: benchmark.md):", ""]
    lines += report.markdown_table(header, table)
    use = []
    for arm in cfg["arms"]:
        by = _by(data.rows, arm, EXACT)
        for key, what in TORQUE_USE:
            use.append([arm, what] + [by[c][key] for c in cfg["controllers"]])
    lines += ["", f"Torque use on the {EXACT} condition, medians over the draws "
              "(every condition: benchmark.md):", ""]
    lines += report.markdown_table(["arm", "measure"] + header[2:], use)
    for paragraph in reading(data.rows, cfg["arms"], cfg["conditions"]):
        lines += ["", paragraph]
    return "\n".join(lines) + "\n"


def sliding_check_lines(cfg) -> List[str]:
    """What the sliding terms' frozen gains cannot do (``cfg["sliding_checks"]``,
    :func:`~neurocore.studies.benchmark.running.sliding_checks`): per column, one line where
    its u2 cannot hold the arm, one where its boundary layer is too thin for the control rate;
    none where nothing was found (or no such column ran)."""
    reach: Dict[str, List[Dict]] = {}
    layer: Dict[str, List[Dict]] = {}
    for r in cfg.get("sliding_checks", []):
        (reach if r["check"] == "reach" else layer).setdefault(r["label"], []).append(r)
    out = [f"{label} cannot hold the arm on the reference where its u2's reach (k Σ_j "
           "abs((Pc⁻¹)_ij) with the frozen k) is below what the reference takes from it "
           "(the truth's inverse dynamics less u1): " + "; ".join(
               f"{r['arm']} joint {r['joint'] + 1} under {r['condition']} ({r['reach']:.3g} "
               f"vs {r['need']:.3g} N m)" for r in rows) for label, rows in reach.items()]
    out += [f"{label}'s boundary layer is thinner than its discrete-time limit at the control "
            "rate (δ_dt = k λmax(Pc⁻¹) sup λmax(M⁻¹) T_c / 2: below it the layer's gain is too "
            "fast for the rate and u2 chatters): " + "; ".join(
                f"{r['arm']} at {r['rate']:g} Hz (δ = {r['delta']:.3g} vs {r['limit']:.3g}; "
                f"{', '.join(r['conditions'])})" for r in rows) for label, rows in layer.items()]
    return out


def draws_line(draws: int) -> str:
    """What the draws of the arm are, in one line."""
    return (f"draws: every cell runs on {draws} draw{'s' if draws > 1 else ''} of the arm, "
            f"draw 0 the nominal arm, the others with its link masses and inertias times "
            f"U({1 - DRAW_MASS:g}, {1 + DRAW_MASS:g}), its friction times "
            f"{DRAW_FRICTION:g}^U(-1, 1) and the payload times U({1 - DRAW_PAYLOAD:g}, "
            f"{1 + DRAW_PAYLOAD:g}), each with its own noise seed (what the model-based "
            "controllers know is the drawn arm; the gains are tuned on the nominal one)")


def _cell(r, best) -> str:
    """A summary cell: the median error, bold for the row's lowest, ≈ before one that ties
    with it."""
    text = "diverged" if r["diverged"] or not np.isfinite(r["rms"]) else f"{r['rms']:.3g}"
    if r is best:
        return f"**{text}**"
    return f"≈ {text}" if not beats(best, r) else text


def _quick_line(cfg) -> str:
    durations = sorted(set(cfg["durations"].values()))
    tuning = sorted(set(cfg["tune_durations"].values()))
    return (f"{QUICK_MARK}: runs of {', '.join(f'{d:g}' for d in durations)} s, tuning runs of "
            f"{', '.join(f'{d:g}' for d in tuning)} s, shorter than the benchmark's; a quick "
            "look, not the published benchmark (`make benchmark` runs that)")


#: the torque-use rows of the summary: (row key, what it is)
TORQUE_USE = (("peak_torque_over_limit", "peak abs(τ_i) / limit"),
              ("clipped_share", "share of ticks clipped"),
              ("torque_variation_rate", "torque variation [N m/s]"),
              ("switching_frequency", "switching, max over joints [Hz]"))


def _figure(data: StudyData, arm: str):
    cfg = data.settings
    conditions, controllers = cfg["conditions"], cfg["controllers"]
    labels = _labels(cfg)
    fig, ax = plotting.new_figure(2, 2, size=(16, 9))
    ax = ax.ravel()
    panels = (("rms", "RMS ‖e‖ [rad]", "log"), ("peak_torque_over_limit",
                                                 "peak abs(τ_i) / limit", "linear"),
              ("torque_variation_rate", "torque variation [N m/s]", "log"),
              ("switching_frequency", "sign changes of τ_i per second [Hz]", "symlog"))
    width = 0.8 / len(controllers)
    for a, (key, label, scale) in zip(ax, panels):
        for j, c in enumerate(controllers):
            values = [_by(data.rows, arm, cond)[c][key] for cond in conditions]
            a.bar(np.arange(len(conditions)) + (j - (len(controllers) - 1) / 2) * width,
                  values, width, label=labels[c], color=f"C{j}")
        a.set_xticks(np.arange(len(conditions)), conditions)
        a.set_ylabel(label)
        if scale == "symlog":
            a.set_yscale("symlog", linthresh=1.0)
        else:
            a.set_yscale(scale)
        a.grid(alpha=0.3, axis="y", which="both")
    ax[1].axhline(1.0, color="k", ls="--", lw=1)
    plotting.legend(ax[0])
    quick = "quick run (--quick), " if cfg.get("quick") else ""
    fig.suptitle(f"{quick}{arm}: {len(controllers)} controllers, gains tuned on the exact model "
                 "under noise "
                 f"({BUDGET} runs each) then frozen; {cfg['durations'][arm]:g} s runs, errors "
                 f"after {cfg['settle_times'][arm]:g} s")
    return fig


def write_benchmark(data: StudyData, out) -> Tuple[List, List[str]]:
    """benchmark_ARM.png and benchmark_tuning_ARM.png per arm, benchmark.csv,
    benchmark_tuning.csv, benchmark_gains.json (what the tuning chose), benchmark.md (the full
    table, the chosen gains, the reading) and benchmark_summary.md (the README block) into
    ``out``; returns (files, notes)."""
    out = report.prepare(out)
    cfg = data.settings
    files = [report.save_figure(_figure(data, arm), out / f"benchmark_{arm}.png")
             for arm in cfg["arms"]]
    files += write_tuning_figures(data, out)
    figures = list(files)
    files.append(report.write_csv(out / "benchmark.csv", data.rows))
    files.append(report.write_csv(out / "benchmark_draws.csv", data.summary["draw_rows"]))
    files.append(report.write_csv(out / "benchmark_tuning.csv", data.summary["tuning"]))
    files.append(write_choices(data, out / "benchmark_gains.json"))
    notes = ([_quick_line(cfg)[2:]] if cfg.get("quick") else []) + list(cfg["notes"]) + [
        method_line()[0].upper() + method_line()[1:] + ". Frozen for every condition "
        "(rules: neurocore.studies.benchmark, docs/studies.md). Torque limits: the URDF "
        "effort limits, for every controller."]
    draws = draws_line(cfg.get("draws", 1))
    notes += choice_lines(data) + sliding_check_lines(cfg) + [draws[0].upper() + draws[1:] + "."]
    notes += reading(data.rows, cfg["arms"], cfg["conditions"])
    notes.append(f"The whole study took {cfg['seconds']:.0f} s wall ({cfg['cpu_seconds']:.0f} s "
                 f"of CPU) on {cfg['machine']}, load average {cfg['load']} at the end.")
    header = ["arm", "condition", "controller", "RMS ‖e‖ [rad]", "25 %", "75 %",
              "RMS per joint [rad]", "peak abs(τ) [N m]", "peak / limit",
              "torque variation [N m/s]", "switching max [Hz]", "ticks clipped",
              "diverged draws"]
    table = [[r["arm"], r["condition"], r["label"], r["rms"], r["rms_q25"], r["rms_q75"],
              r["rms_per_joint"], r["peak_torque"], r["peak_torque_over_limit"],
              r["torque_variation_rate"], r["switching_frequency"], r["clipped_share"],
              f"{r['diverged_draws']} of {r['draws']}"] for r in data.rows]
    files.append(report.write_markdown(out / "benchmark.md",
                                       "Study: a benchmark of every controller", notes, header,
                                       table, figures))
    summary = out / "benchmark_summary.md"
    summary.write_text(summary_block(data))
    files.append(summary)
    return files, notes


def benchmark_study(out, *, arms: Sequence[str] = ARM_NAMES,
                    controllers: Optional[Sequence[str]] = None,
                    conditions: Sequence[str] = CONDITIONS, duration: Optional[float] = None,
                    settle_time: Optional[float] = None, tune_duration: Optional[float] = None,
                    tune_settle: Optional[float] = None, quick: bool = False,
                    draws: Optional[int] = None, factories: Sequence = (), executor=None,
                    progress: Optional[bool] = None) -> StudyResult:
    """:func:`run_benchmark`, then :func:`write_benchmark` into ``out``."""
    start = time.perf_counter()
    data = run_benchmark(arms=arms, controllers=controllers, conditions=conditions,
                         duration=duration, settle_time=settle_time,
                         tune_duration=tune_duration, tune_settle=tune_settle, quick=quick,
                         draws=draws, factories=factories, executor=executor,
                         progress=progress)
    files, notes = write_benchmark(data, out)
    return StudyResult("benchmark", files, data.rows, data.summary,
                       time.perf_counter() - start, notes)


def update_readme(summary: str, readme) -> bool:
    """Put ``summary`` between the README's benchmark markers; False when it has none."""
    readme = Path(readme)
    text = readme.read_text()
    if README_START not in text:
        return False
    before, rest = text.split(README_START, 1)
    comment, rest = rest.split("\n", 1)
    after = rest.split(README_END, 1)[1]
    readme.write_text(f"{before}{README_START}{comment}\n{summary}{README_END}{after}")
    return True


def readme_headline(summary: str, link: str = "docs/benchmark/summary.md") -> str:
    """The README's benchmark block, a headline of ``summary`` (the text of
    benchmark_summary.md): its machine and time lines, and how many of the arm and condition
    rows of its RMS table each controller has the lowest error in (its bold cells), linking
    the whole summary (table, torque use, reading) at ``link``."""
    lines = summary.splitlines()
    keep = [x for x in lines if x.startswith(("- machine:", "- time:"))]
    table = next(t for t in _markdown_tables(lines))
    header = [c.strip() for c in table[0].strip("|").split("|")]
    wins: Dict[str, int] = {}
    for row in table[2:]:
        cells = [c.strip() for c in row.strip("|").split("|")]
        for name, cell in zip(header[2:], cells[2:]):
            if cell.startswith("**"):
                wins[name] = wins.get(name, 0) + 1
    ranked = sorted(wins.items(), key=lambda kv: (-kv[1], header.index(kv[0])))
    best = ", ".join(f"{name} in {count}" for name, count in ranked)
    ties = sum(1 for row in table[2:] if "≈" in row)
    return "\n".join(keep + [
        f"- lowest median RMS tracking error, of {len(table) - 2} arm and condition rows: "
        f"{best}; ties (interquartile ranges that overlap the lowest's): {ties} rows",
        "",
        f"The whole table (every controller, arm and condition), the torque each uses and the "
        f"reading: [{link}]({link}).",
        ""])


def _markdown_tables(lines):
    current: list = []
    for line in lines + [""]:
        if line.startswith("|"):
            current.append(line)
        elif current:
            yield current
            current = []


def publish(out, docs="docs/benchmark/summary.md", readme="README.md") -> None:
    """Copy the summary a run wrote in ``out`` to its tracked place (``docs``) and its
    headline (:func:`readme_headline`) into the README's benchmark block (``make benchmark``
    calls this after the study)."""
    summary = (Path(out) / "benchmark_summary.md").read_text()
    if QUICK_MARK in summary:
        raise ValueError(f"{out} holds a quick run (--quick): the published benchmark is the "
                         "full one, `neurocore study benchmark` without --quick")
    Path(docs).write_text(summary)
    if not update_readme(readme_headline(summary), readme):
        raise ValueError(f"{readme} has no {README_START} ... {README_END} block")
