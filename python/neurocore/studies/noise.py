"""Measurement noise: the parallel against the series-parallel identifier, in the PD loop (the
identifier observing: the paper's identification experiment) and inside the hybrid controller,
under Gaussian noise on q and q'."""

from __future__ import annotations

import time
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

from neurocore import _core, plotting, report
from neurocore.results import SimResult
from neurocore.scenario import Scenario
from neurocore.studies.common import StudyData, StudyResult
from neurocore.sweeps import sweep

NOISE_LEVELS = (0.0, 1e-3, 3e-3, 1e-2, 3e-2, 1e-1)
LOOPS = ("pd", "hybrid")
STRUCTURES = ("parallel", "series_parallel")
#: the curves of the study, "loop/structure"
CURVES = tuple(f"{loop}/{structure}" for loop in LOOPS for structure in STRUCTURES)


def identification_truth(result: SimResult) -> Dict[str, object]:
    """The identifier against the noise-free q̄ = q' + Λ q of the true state, over
    t >= settle_time. Δ = x̂ - q̄ of the metrics uses the measured q̄, so its RMS carries the
    noise itself; its mean is the same as here (the noise has zero mean), and the mean is the
    bias: a systematic offset of x̂ from the truth, which averaging over time does not remove.
    (Run on the sweep's workers: module level, so that it pickles.)"""
    s = result.scenario
    identifier = s.observer if s.observer is not None else s.controller.identifier
    after = result.t >= s.settle_time
    ident = _core.DnnIdentifier(identifier)
    truth = np.array([ident.qbar_of(q, qd) for q, qd in zip(result.q, result.qd)])
    err = (result.xhat - truth)[after]
    bias = err.mean(axis=0)
    return {"id_bias_1": float(bias[0]), "id_bias_2": float(bias[1]),
            "id_rms_true": float(np.sqrt(np.mean(np.sum(err**2, axis=1))))}


def run_noise(*, levels: Sequence[float] = NOISE_LEVELS, seeds: int = 3,
              velocity_ratio: float = 10.0, duration: float = 20.0, executor=None,
              progress: Optional[bool] = None) -> StudyData:
    """Every loop and structure at every noise std σ on q [rad] (velocity_ratio·σ on q'
    [rad/s]), ``seeds`` noise draws each. The summary holds, per curve ("pd/parallel", ...),
    arrays over the levels (means over the seeds)."""
    levels = [float(v) for v in levels]
    if not levels or any(not np.isfinite(v) or v < 0 for v in levels):
        raise ValueError(f"levels must be finite noise stds >= 0, got {levels!r}")
    if seeds < 1:
        raise ValueError(f"seeds must be >= 1, got {seeds!r}")
    if 0.0 not in levels:
        levels = [0.0] + levels  # the noise-free run is the reference of the bias shift
    levels.sort()
    settle = min(5.0, duration / 2)
    # what each run is, beside its scenario (not packed into its name)
    keys: List[Tuple[str, str, float, int]] = [
        (loop, structure, s, seed)
        for loop in LOOPS for structure in STRUCTURES for s in levels for seed in range(seeds)]
    scenarios = [
        Scenario.paper(loop, structure=structure, duration=duration, log_every=10,
                       settle_time=settle, noise_std_q=(s, s),
                       noise_std_qd=(velocity_ratio * s, velocity_ratio * s), seed=seed,
                       name=f"{loop}/{structure}")
        for loop, structure, s, seed in keys]
    runs = sweep(scenarios, executor, progress=progress, measure=identification_truth,
                 label="noise: loops x structures x noise levels x seeds")
    rows = [{"loop": loop, "structure": structure, "noise_std_q": s,
             "noise_std_qd": velocity_ratio * s, "seed": seed,
             "id_bias_1": it.metrics["id_bias_1"], "id_bias_2": it.metrics["id_bias_2"],
             "id_rms_true": it.metrics["id_rms_true"],
             "id_rms_measured": it.metrics["rms_identification_error"],
             "rms_tracking_error": it.metrics["rms_tracking_error"],
             "diverged": it.metrics["diverged"]}
            for (loop, structure, s, seed), it in zip(keys, runs)]

    shape = (len(LOOPS), len(STRUCTURES), len(levels), seeds)

    def grid(key):
        return np.array([r[key] for r in rows], dtype=float).reshape(shape)

    bias = np.stack([grid("id_bias_1"), grid("id_bias_2")], axis=-1).mean(axis=3)
    summary: Dict[str, object] = {"levels": np.array(levels), "velocity_ratio": velocity_ratio}
    for i, loop in enumerate(LOOPS):
        for j, structure in enumerate(STRUCTURES):
            summary[f"{loop}/{structure}"] = {
                "bias_norm": np.linalg.norm(bias[i, j], axis=1),
                "bias_shift": np.linalg.norm(bias[i, j] - bias[i, j, 0], axis=1),
                "id_rms_true": grid("id_rms_true")[i, j].mean(axis=1),
                "id_rms_measured": grid("id_rms_measured")[i, j].mean(axis=1),
                "tracking": grid("rms_tracking_error")[i, j].mean(axis=1),
                "tracking_std": grid("rms_tracking_error")[i, j].std(axis=1),
            }
    settings = dict(levels=levels, seeds=seeds, velocity_ratio=velocity_ratio,
                    duration=duration, settle_time=settle)
    return StudyData(rows, summary, settings)


def _figure(data: StudyData):
    summary, cfg = data.summary, data.settings
    x = np.array(cfg["levels"])
    # symlog: σ = 0 sits at 0, on the linear stretch below the smallest non-zero level
    linthresh = x[x > 0].min() / 3 if (x > 0).any() else 1e-4
    fig, ax = plotting.new_figure(2, 2, size=(11, 8))
    panels = (("bias_norm", "‖mean(x̂ - q̄_true)‖: identification bias", "‖bias‖ [rad/s]"),
              ("bias_shift", "‖bias(σ) - bias(0)‖: bias caused by the noise",
               "bias shift [rad/s]"),
              ("id_rms_true", "RMS of x̂ - q̄_true", "RMS x̂ - q̄_true [rad/s]"),
              ("tracking", "RMS tracking error ‖q - q*‖", "RMS ‖q - q*‖ [rad]"))
    for a, (key, title, ylabel) in zip(ax, panels):
        for color, name in enumerate(CURVES):
            y = summary[name][key]
            style = dict(fmt="-o" if name.endswith("/parallel") else "--s", color=f"C{color}")
            if key == "tracking":
                if name == "pd/series_parallel":
                    continue  # the PD loop does not use its observer: same runs as parallel
                a.errorbar(x, y, yerr=summary[name]["tracking_std"], ms=4, capsize=2,
                           label="PD" if name.startswith("pd") else name, **style)
            else:
                shown = x > 0 if key == "bias_shift" else slice(None)  # shift(0) = 0
                a.plot(x[shown], y[shown], style["fmt"], color=style["color"], ms=4,
                       label=name)
        a.set_xscale("symlog", linthresh=linthresh)
        a.set_yscale("log")
        a.set_title(title, fontsize=10)
        a.set_ylabel(ylabel)
        a.set_xlabel(f"noise std σ on q [rad] (q': {cfg['velocity_ratio']:g} σ); linear below "
                     f"{linthresh:.2g} rad")
        a.grid(alpha=0.3, which="both")
        a.legend(fontsize=7)
    fig.suptitle("Measurement noise: parallel against series-parallel identifier "
                 f"({cfg['seeds']} seed(s) per point, {cfg['duration']:g} s runs, "
                 f"t >= {cfg['settle_time']:g} s)")
    return fig


def write_noise(data: StudyData, out) -> Tuple[List, List[str]]:
    """noise.png, noise.csv and noise.md into ``out``; returns (files, notes)."""
    out = report.prepare(out)
    summary, cfg = data.summary, data.settings
    files = [report.save_figure(_figure(data), out / "noise.png")]
    files.append(report.write_csv(out / "noise.csv", data.rows))
    notes = [
        f"Gaussian noise of std σ on q [rad] and {cfg['velocity_ratio']:g} σ on q' [rad/s], "
        f"white at the 10 kHz control rate; {cfg['seeds']} seed(s) per level; "
        f"{cfg['duration']:g} s runs, errors over t >= {cfg['settle_time']:g} s.",
        "Truth for the identifier: the noise-free q̄ = q' + Λ q of the true state. Bias is the "
        "time mean of x̂ - q̄_true (the noise averages out of it, a systematic error does not); "
        "the bias shift is how far the noise moves it from the noise-free run's.",
        "PD loop: the identifier observes the PD loop (the paper's identification "
        "experiment); hybrid: the identifier inside the hybrid controller.",
    ]
    header = ["loop / structure", "σ_q [rad]", "‖bias‖", "bias shift", "RMS x̂ - q̄_true",
              "RMS Δ measured", "RMS tracking [rad]"]
    table = [[name, lv, summary[name]["bias_norm"][k], summary[name]["bias_shift"][k],
              summary[name]["id_rms_true"][k], summary[name]["id_rms_measured"][k],
              summary[name]["tracking"][k]]
             for name in CURVES for k, lv in enumerate(cfg["levels"])]
    files.append(report.write_markdown(out / "noise.md", "Study: measurement noise", notes,
                                       header, table, files[:1]))
    return files, notes


def noise_study(out, *, levels: Sequence[float] = NOISE_LEVELS, seeds: int = 3,
                velocity_ratio: float = 10.0, duration: float = 20.0, executor=None,
                progress: Optional[bool] = None) -> StudyResult:
    """:func:`run_noise`, then :func:`write_noise` into ``out``."""
    start = time.perf_counter()
    data = run_noise(levels=levels, seeds=seeds, velocity_ratio=velocity_ratio,
                     duration=duration, executor=executor, progress=progress)
    files, notes = write_noise(data, out)
    return StudyResult("noise", files, data.rows, data.summary, time.perf_counter() - start,
                       notes)
