"""Plant uncertainty: PD, sliding-only and hybrid control, with the paper's gains, on the same
Monte-Carlo draw of payloads, frictions and link masses."""

from __future__ import annotations

import time
from typing import Dict, List, Optional, Tuple

import numpy as np

from neurocore import _core, plotting, report
from neurocore.scenario import Scenario
from neurocore.studies.common import StudyData, StudyResult
from neurocore.sweeps import sweep
from neurocore.uncertainty import perturbed_arm

CONTROLLERS = ("pd", "sliding", "hybrid")


def run_payload(*, n_plants: int = 1000, payload=(0.0, 2.0), friction_scale=(0.5, 2.0),
                mass_scale=(0.9, 1.1), duration: float = 4.0, settle_time: float = 2.0,
                seed: int = 0, executor=None, progress: Optional[bool] = None) -> StudyData:
    """Every controller on the same ``n_plants`` arms drawn with :func:`perturbed_arm`. Runs
    start on the reference, so short runs measure tracking under uncertainty rather than the
    start-up transient of the paper's initial state. ``summary["errors"]`` is the RMS tracking
    error, (n_plants, controllers)."""
    if n_plants < 1:
        raise ValueError(f"n_plants must be >= 1, got {n_plants!r}")
    if not 0 <= settle_time < duration:
        raise ValueError(f"settle_time must be in [0, duration), got {settle_time!r}")
    rng = np.random.default_rng(seed)
    arms = [perturbed_arm(rng, payload=payload, friction_scale=friction_scale,
                          mass_scale=mass_scale) for _ in range(n_plants)]
    r0 = _core.SinusoidReference.paper().sample(0.0)
    keys: List[Tuple[int, str]] = [(i, c) for i in range(n_plants) for c in CONTROLLERS]
    # each plant its own noise seed, should a variant add noise (the default has none)
    scenarios = [Scenario.paper(c, duration=duration, log_every=100, settle_time=settle_time,
                                arm=arms[i], q0=tuple(r0.q), qd0=tuple(r0.qd), seed=i)
                 for i, c in keys]
    runs = sweep(scenarios, executor, progress=progress,
                 label="payload: controllers x random arms")
    rows = []
    for (plant, controller), it in zip(keys, runs):
        a = arms[plant]
        rows.append({"plant": plant, "controller": controller, "m_load": a.m_load,
                     "m1": a.m1, "m2": a.m2, "nu_1": a.nu[0], "nu_2": a.nu[1],
                     "kappa_1": a.kappa[0], "kappa_2": a.kappa[1],
                     "rms_tracking_error": it.metrics["rms_tracking_error"],
                     "max_tracking_error": it.metrics["max_tracking_error"],
                     "peak_torque": it.metrics["peak_torque"],
                     "diverged": it.metrics["diverged"]})
    err = runs.metric("rms_tracking_error").reshape(n_plants, len(CONTROLLERS))
    m_load = np.array([a.m_load for a in arms])
    summary: Dict[str, object] = {"errors": err, "m_load": m_load, "controllers": CONTROLLERS}
    for j, c in enumerate(CONTROLLERS):
        e = err[:, j]
        summary[c] = {"median": float(np.nanmedian(e)), "p5": float(np.nanpercentile(e, 5)),
                      "p95": float(np.nanpercentile(e, 95)), "max": float(np.nanmax(e)),
                      "diverged": int(sum(r["diverged"] for r in rows[j::len(CONTROLLERS)]))}
    hybrid, pd_ = CONTROLLERS.index("hybrid"), CONTROLLERS.index("pd")
    summary["hybrid_beats_pd"] = float(np.mean(err[:, hybrid] < err[:, pd_]))
    settings = dict(n_plants=n_plants, payload=payload, friction_scale=friction_scale,
                    mass_scale=mass_scale, duration=duration, settle_time=settle_time, seed=seed)
    return StudyData(rows, summary, settings)


def _figure(data: StudyData):
    err, m_load, cfg = data.summary["errors"], data.summary["m_load"], data.settings
    fig, ax = plotting.new_figure(1, 3, size=(15, 4.5))
    # geometric bins on a log axis, like the error axes of the other two panels
    shown = err[np.isfinite(err) & (err > 0)]
    low, high = (shown.min(), shown.max()) if shown.size else (1e-3, 1.0)
    bins = np.geomspace(low / 1.01, high * 1.01, 41)  # 40 bins, every error inside
    for j, c in enumerate(CONTROLLERS):
        ax[0].hist(err[:, j], bins=bins, alpha=0.6, label=c)
        ax[2].scatter(m_load, err[:, j], s=4, alpha=0.5, label=c)
    ax[0].set_xscale("log")
    ax[0].set_xlabel("RMS tracking error [rad]")
    ax[0].set_ylabel("plants")
    ax[0].set_title(f"{cfg['n_plants']} plants")
    ax[1].boxplot([err[:, j] for j in range(len(CONTROLLERS))], whis=(5, 95))
    ax[1].set_xticks(range(1, len(CONTROLLERS) + 1), CONTROLLERS)
    ax[1].set_yscale("log")
    ax[1].set_ylabel("RMS tracking error [rad]")
    ax[1].set_title("box: quartiles, whiskers: 5-95 %")
    ax[2].set_yscale("log")
    ax[2].set_xlabel("payload m_load [kg]")
    ax[2].set_ylabel("RMS tracking error [rad]")
    ax[2].set_title("error against payload")
    for a in ax:
        a.grid(alpha=0.3, which="both")
    ax[0].legend(fontsize=8)
    ax[2].legend(fontsize=8, markerscale=3)
    payload, friction, mass = cfg["payload"], cfg["friction_scale"], cfg["mass_scale"]
    fig.suptitle(f"Plant uncertainty: payload {payload[0]:g}-{payload[1]:g} kg, friction x "
                 f"{friction[0]:g}-{friction[1]:g}, link masses x {mass[0]:g}-{mass[1]:g}; "
                 f"{cfg['duration']:g} s runs, t >= {cfg['settle_time']:g} s")
    return fig


def write_payload(data: StudyData, out) -> Tuple[List, List[str]]:
    """payload.png, payload.csv and payload.md into ``out``; returns (files, notes)."""
    out = report.prepare(out)
    summary, cfg = data.summary, data.settings
    payload, friction, mass = cfg["payload"], cfg["friction_scale"], cfg["mass_scale"]
    files = [report.save_figure(_figure(data), out / "payload.png"),
             report.write_csv(out / "payload.csv", data.rows)]
    notes = [
        f"{cfg['n_plants']} arms drawn uniformly (seed {cfg['seed']}): payload m_load in "
        f"[{payload[0]:g}, {payload[1]:g}] kg, each of ν1, ν2, κ1, κ2 scaled by a factor in "
        f"[{friction[0]:g}, {friction[1]:g}], each link mass by one in "
        f"[{mass[0]:g}, {mass[1]:g}]. Controllers keep the paper's gains.",
        f"Shortened runs to fit the time budget: {cfg['duration']:g} s (the paper: 20 s), "
        f"tracking error over t >= {cfg['settle_time']:g} s. Runs start on the reference "
        "(q(0) = q*(0), q'(0) = q*'(0)) so the short window measures tracking, not the "
        "start-up transient.",
        f"The hybrid controller beats PD on {100 * summary['hybrid_beats_pd']:.1f} % of the "
        "plants.",
    ]
    header = ["controller", "median [rad]", "5 %", "95 %", "max", "diverged"]
    table = [[c, summary[c]["median"], summary[c]["p5"], summary[c]["p95"], summary[c]["max"],
              summary[c]["diverged"]] for c in CONTROLLERS]
    files.append(report.write_markdown(out / "payload.md", "Study: payload and friction", notes,
                                       header, table, files[:1]))
    return files, notes


def payload_study(out, *, n_plants: int = 1000, payload=(0.0, 2.0), friction_scale=(0.5, 2.0),
                  mass_scale=(0.9, 1.1), duration: float = 4.0, settle_time: float = 2.0,
                  seed: int = 0, executor=None, progress: Optional[bool] = None) -> StudyResult:
    """:func:`run_payload`, then :func:`write_payload` into ``out``."""
    start = time.perf_counter()
    data = run_payload(n_plants=n_plants, payload=payload, friction_scale=friction_scale,
                       mass_scale=mass_scale, duration=duration, settle_time=settle_time,
                       seed=seed, executor=executor, progress=progress)
    files, notes = write_payload(data, out)
    return StudyResult("payload", files, data.rows, data.summary, time.perf_counter() - start,
                       notes)
