"""Studies beyond the paper, each a sweep of C++ runs that writes PNG figures, a CSV of every
run and a markdown summary: ``neurocore study NAME --out DIR [--large]``.

- ``noise``: parallel against series-parallel identifier under rising measurement noise
- ``payload``: PD, sliding-only and hybrid over a Monte-Carlo range of payloads and frictions
- ``gains``: tracking error and chattering over a grid of the sliding gain k and layer δ
- ``animate``: the arm following the reference, as a GIF (or MP4)

The default sizes run in well under two minutes on two cores; ``large=True`` runs more.
"""

from __future__ import annotations

import csv
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, List, Optional, Sequence

import numpy as np

from neurocore import _core, plotting
from neurocore.results import SimResult
from neurocore.scenario import Scenario
from neurocore.sweeps import sweep
from neurocore.uncertainty import perturbed_arm


@dataclass
class StudyResult:
    """What a study wrote and what it found."""

    name: str
    files: List[Path]
    rows: List[Dict[str, object]]  # one per run, as in the CSV
    summary: Dict[str, object]  # the study's headline numbers (arrays for grids)
    seconds: float = 0.0
    notes: List[str] = field(default_factory=list)


# --- writing --------------------------------------------------------------------------------


def _write_csv(path: Path, rows: List[Dict[str, object]]) -> Path:
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    return path


def _g(v) -> str:
    if v is None or (isinstance(v, float) and np.isnan(v)):
        return "n/a"
    if isinstance(v, (bool, np.bool_)):
        return "yes" if v else "no"
    if isinstance(v, (float, np.floating)):
        return f"{v:.3g}"
    return str(v)


def _write_markdown(path: Path, title: str, notes: Sequence[str], header: Sequence[str],
                    table: Sequence[Sequence[object]], files: Sequence[Path]) -> Path:
    lines = [f"# {title}", ""] + [f"{n}  " for n in notes] + [""]
    lines += ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(_g(v) for v in row) + " |" for row in table]
    lines += ["", "Figures: " + ", ".join(f"[{p.name}]({p.name})" for p in files), ""]
    path.write_text("\n".join(lines))
    return path


def _save(fig, path: Path) -> Path:
    fig.savefig(path, dpi=110)
    return path


def _prepare(out) -> Path:
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    return out


# --- noise ----------------------------------------------------------------------------------

NOISE_LEVELS = (0.0, 1e-3, 3e-3, 1e-2, 3e-2, 1e-1)
LOOPS = ("pd", "hybrid")
STRUCTURES = ("parallel", "series_parallel")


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


def noise_study(out, *, levels: Sequence[float] = NOISE_LEVELS, seeds: int = 3,
                velocity_ratio: float = 10.0, duration: float = 20.0, executor=None,
                progress: Optional[bool] = None) -> StudyResult:
    """Both identifier structures, in the PD loop (the identifier observing, the paper's
    identification experiment) and inside the hybrid controller, under Gaussian measurement
    noise of std σ on q [rad] and velocity_ratio·σ on q' [rad/s], ``seeds`` noise draws each."""
    levels = [float(v) for v in levels]
    if not levels or any(not np.isfinite(v) or v < 0 for v in levels):
        raise ValueError(f"levels must be finite noise stds >= 0, got {levels!r}")
    if seeds < 1:
        raise ValueError(f"seeds must be >= 1, got {seeds!r}")
    if 0.0 not in levels:
        levels = [0.0] + levels  # the noise-free run is the reference of the bias shift
    levels.sort()
    out = _prepare(out)
    start = time.perf_counter()
    settle = min(5.0, duration / 2)
    scenarios = [
        Scenario.paper(loop, structure=structure, duration=duration, log_every=10,
                       settle_time=settle, noise_std_q=(s, s),
                       noise_std_qd=(velocity_ratio * s, velocity_ratio * s), seed=seed,
                       name=f"{loop}/{structure}")
        for loop in LOOPS for structure in STRUCTURES for s in levels for seed in range(seeds)
    ]
    runs = sweep(scenarios, executor, progress=progress, measure=identification_truth)
    rows = [{"loop": it.scenario.name.split("/")[0], "structure": it.scenario.name.split("/")[1],
             "noise_std_q": it.scenario.sim.noise_std_q[0],
             "noise_std_qd": it.scenario.sim.noise_std_qd[0],
             "seed": it.seed, "id_bias_1": it.metrics["id_bias_1"],
             "id_bias_2": it.metrics["id_bias_2"], "id_rms_true": it.metrics["id_rms_true"],
             "id_rms_measured": it.metrics["rms_identification_error"],
             "rms_tracking_error": it.metrics["rms_tracking_error"],
             "diverged": it.metrics["diverged"]} for it in runs]

    # summary[loop/structure][quantity] is an array over levels (mean over the seeds)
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

    x = np.array(levels)
    x_plot = np.where(x > 0, x, x[x > 0].min() / 3 if (x > 0).any() else 1e-4)  # σ = 0 at left
    fig, ax = plotting.new_figure(2, 2, size=(11, 8))
    panels = (("bias_norm", "‖mean(x̂ - q̄_true)‖: identification bias"),
              ("bias_shift", "‖bias(σ) - bias(0)‖: bias caused by the noise"),
              ("id_rms_true", "RMS of x̂ - q̄_true"),
              ("tracking", "RMS tracking error ‖q - q*‖ [rad]"))
    names = [f"{lp}/{st}" for lp in LOOPS for st in STRUCTURES]
    for a, (key, title) in zip(ax, panels):
        for color, name in enumerate(names):
            y = summary[name][key]
            style = dict(fmt="-o" if name.endswith("/parallel") else "--s", color=f"C{color}")
            if key == "tracking":
                if name == "pd/series_parallel":
                    continue  # the PD loop does not use its observer: same runs as parallel
                a.errorbar(x_plot, y, yerr=summary[name]["tracking_std"], ms=4, capsize=2,
                           label="PD" if name.startswith("pd") else name, **style)
            else:
                shown = x > 0 if key == "bias_shift" else slice(None)  # shift(0) = 0
                a.plot(x_plot[shown], y[shown], style["fmt"], color=style["color"], ms=4,
                       label=name)
        a.set_xscale("log")
        a.set_yscale("log")
        a.set_title(title, fontsize=10)
        a.set_xlabel(f"noise std σ on q [rad] (q': {velocity_ratio:g} σ); leftmost point σ = 0")
        a.grid(alpha=0.3, which="both")
        a.legend(fontsize=7)
    fig.suptitle("Measurement noise: parallel against series-parallel identifier "
                 f"({seeds} seed(s) per point, {duration:g} s runs, t >= {settle:g} s)")
    files = [_save(fig, out / "noise.png")]
    files.append(_write_csv(out / "noise.csv", rows))
    notes = [
        f"Gaussian noise of std σ on q [rad] and {velocity_ratio:g} σ on q' [rad/s], white at "
        f"the 10 kHz control rate; {seeds} seed(s) per level; {duration:g} s runs, errors over "
        f"t >= {settle:g} s.",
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
             for name in (f"{lp}/{st}" for lp in LOOPS for st in STRUCTURES)
             for k, lv in enumerate(levels)]
    files.append(_write_markdown(out / "noise.md", "Study: measurement noise", notes, header,
                                 table, files[:1]))
    return StudyResult("noise", files, rows, summary, time.perf_counter() - start, notes)


# --- payload and friction -------------------------------------------------------------------

CONTROLLERS = ("pd", "sliding", "hybrid")


def payload_study(out, *, n_plants: int = 1000, payload=(0.0, 2.0), friction_scale=(0.5, 2.0),
                  mass_scale=(0.9, 1.1), duration: float = 4.0, settle_time: float = 2.0,
                  seed: int = 0, executor=None, progress: Optional[bool] = None) -> StudyResult:
    """Every controller, with the paper's gains, on the same ``n_plants`` arms drawn with
    :func:`perturbed_arm`. Runs start on the reference, so short runs measure tracking under
    uncertainty rather than the start-up transient of the paper's initial state."""
    if n_plants < 1:
        raise ValueError(f"n_plants must be >= 1, got {n_plants!r}")
    if not 0 <= settle_time < duration:
        raise ValueError(f"settle_time must be in [0, duration), got {settle_time!r}")
    out = _prepare(out)
    start = time.perf_counter()
    rng = np.random.default_rng(seed)
    arms = [perturbed_arm(rng, payload=payload, friction_scale=friction_scale,
                          mass_scale=mass_scale) for _ in range(n_plants)]
    reference = _core.SinusoidReference.paper()
    r0 = reference.sample(0.0)
    scenarios = [Scenario.paper(c, duration=duration, log_every=100, settle_time=settle_time,
                                arm=arm, q0=tuple(r0.q), qd0=tuple(r0.qd), seed=i)
                 for i, arm in enumerate(arms) for c in CONTROLLERS]
    runs = sweep(scenarios, executor, progress=progress)
    rows = []
    for it in runs:
        a = it.scenario.arm
        rows.append({"plant": it.seed, "controller": it.scenario.name, "m_load": a.m_load,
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

    fig, ax = plotting.new_figure(1, 3, size=(15, 4.5))
    log_e = np.log10(np.maximum(err, 1e-12))
    bins = np.linspace(log_e.min(), log_e.max(), 40)
    for j, c in enumerate(CONTROLLERS):
        ax[0].hist(log_e[:, j], bins=bins, alpha=0.6, label=c)
        ax[2].scatter(m_load, err[:, j], s=4, alpha=0.5, label=c)
    ax[0].set_xlabel("log10 RMS tracking error [rad]")
    ax[0].set_ylabel("plants")
    ax[0].set_title(f"{n_plants} plants")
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
    fig.suptitle(f"Plant uncertainty: payload {payload[0]:g}-{payload[1]:g} kg, friction x "
                 f"{friction_scale[0]:g}-{friction_scale[1]:g}, link masses x "
                 f"{mass_scale[0]:g}-{mass_scale[1]:g}; {duration:g} s runs, t >= "
                 f"{settle_time:g} s")
    files = [_save(fig, out / "payload.png"), _write_csv(out / "payload.csv", rows)]
    notes = [
        f"{n_plants} arms drawn uniformly (seed {seed}): payload m_load in "
        f"[{payload[0]:g}, {payload[1]:g}] kg, each of ν1, ν2, κ1, κ2 scaled by a factor in "
        f"[{friction_scale[0]:g}, {friction_scale[1]:g}], each link mass by one in "
        f"[{mass_scale[0]:g}, {mass_scale[1]:g}]. Controllers keep the paper's gains.",
        f"Shortened runs to fit the time budget: {duration:g} s (the paper: 20 s), tracking "
        f"error over t >= {settle_time:g} s. Runs start on the reference (q(0) = q*(0), "
        "q'(0) = q*'(0)) so the short window measures tracking, not the start-up transient.",
        f"The hybrid controller beats PD on {100 * summary['hybrid_beats_pd']:.1f} % of the "
        "plants.",
    ]
    header = ["controller", "median [rad]", "5 %", "95 %", "max", "diverged"]
    table = [[c, summary[c]["median"], summary[c]["p5"], summary[c]["p95"], summary[c]["max"],
              summary[c]["diverged"]] for c in CONTROLLERS]
    files.append(_write_markdown(out / "payload.md", "Study: payload and friction", notes,
                                 header, table, files[:1]))
    return StudyResult("payload", files, rows, summary, time.perf_counter() - start, notes)


# --- gains ----------------------------------------------------------------------------------

#: a run has lost the reference when it diverged or its RMS error exceeds this [rad]
LOST_THRESHOLD = 0.1


def discrete_gain_limit(k: float, dt: float = 1e-4, arm: Optional[_core.ArmParams] = None,
                        Qc: Optional[np.ndarray] = None) -> float:
    """The δ below which the boundary layer stops being a smooth layer at step dt.

    Inside the layer u2 = -(k/δ) Pc⁻¹ Δ*, and Δ*' ≈ M⁻¹ u2, so Δ* decays at rate up to
    (k/δ) λmax(Pc⁻¹) λmax(M⁻¹); an explicit step of dt is stable only while that rate times
    dt is below 2, beyond which u2 switches every tick like the sign law."""
    config = _core.HybridConfig(k=k)
    if Qc is not None:
        config.Qc = Qc
    pc_inv = np.linalg.eigvalsh(np.linalg.inv(_core.HybridController(config).Pc)).max()
    plant = _core.TwoLinkArm(arm if arm is not None else _core.ArmParams())
    m_inv = max(np.linalg.eigvalsh(np.linalg.inv(plant.mass_matrix([0.0, q2]))).max()
                for q2 in np.linspace(-np.pi, np.pi, 73))
    return k * pc_inv * m_inv * dt / 2


def _log_edges(v: np.ndarray) -> tuple:
    """Outer edges of the cells centred on the log-spaced values v (half a step beyond)."""
    v = np.sort(v)
    if len(v) == 1:
        return v[0] / 2, v[0] * 2
    return v[0] ** 1.5 / v[1] ** 0.5, v[-1] ** 1.5 / v[-2] ** 0.5


def gains_study(out, *, k_values: Optional[Sequence[float]] = None,
                delta_values: Optional[Sequence[float]] = None, n: int = 16,
                duration: float = 20.0, executor=None,
                progress: Optional[bool] = None) -> StudyResult:
    """The hybrid controller over an n x n log grid of k in [0.3, 1000] and δ in
    [1e-4, 3], or over the values given."""
    ks = np.asarray(k_values if k_values is not None else np.logspace(-0.5, 3, n), dtype=float)
    ds = np.asarray(delta_values if delta_values is not None else np.logspace(-4, 0.5, n),
                    dtype=float)
    for name, v in (("k_values", ks), ("delta_values", ds)):
        if v.ndim != 1 or len(v) < 1 or not np.all(np.isfinite(v) & (v > 0)):
            raise ValueError(f"{name} must be positive finite numbers, got {v!r}")
    out = _prepare(out)
    start = time.perf_counter()
    settle = min(5.0, duration / 2)
    scenarios = [Scenario.paper("hybrid", k=float(k), delta=float(d), duration=duration,
                                log_every=100, settle_time=settle) for k in ks for d in ds]
    runs = sweep(scenarios, executor, progress=progress)
    shape = (len(ks), len(ds))
    err = runs.metric("rms_tracking_error").reshape(shape)
    chatter = (runs.metric("torque_variation") / duration).reshape(shape)  # [N m / s]
    diverged = np.array([it.metrics["diverged"] for it in runs]).reshape(shape)
    lost = diverged | ~(err <= LOST_THRESHOLD)  # NaN errors count as lost
    limit = np.array([discrete_gain_limit(k) for k in ks])  # δ at the discrete-time limit
    rows = [{"k": float(k), "delta": float(d), "rms_tracking_error": err[i, j],
             "max_tracking_error": runs[i * len(ds) + j].metrics["max_tracking_error"],
             "chattering": chatter[i, j], "diverged": bool(diverged[i, j]),
             "lost": bool(lost[i, j]), "delta_discrete_limit": limit[i]}
            for i, k in enumerate(ks) for j, d in enumerate(ds)]
    ok = np.where(lost, np.inf, err)
    best = np.unravel_index(np.argmin(ok), shape) if np.isfinite(ok).any() else None
    summary = {"k": ks, "delta": ds, "rms_tracking_error": err, "chattering": chatter,
               "diverged": diverged, "lost": lost, "delta_discrete_limit": limit,
               "best": None if best is None else (float(ks[best[0]]), float(ds[best[1]]),
                                                  float(err[best]))}

    fig, ax = plotting.new_figure(1, 2, size=(13, 5))
    from matplotlib.colors import LogNorm

    for a, values, title, unit in ((ax[0], err, "RMS tracking error", "rad"),
                                   (ax[1], chatter, "chattering: torque variation / time",
                                    "N m / s")):
        v = np.where(np.isfinite(values) & (values > 0), values, np.nan)
        finite = v[np.isfinite(v)]
        norm = LogNorm(finite.min(), finite.max()) if finite.size and finite.min() < finite.max() \
            else None
        mesh = a.pcolormesh(ds, ks, v, norm=norm, shading="nearest", cmap="viridis")
        fig.colorbar(mesh, ax=a, label=unit)
        li, lj = np.nonzero(lost)
        a.scatter(ds[lj], ks[li], marker="x", color="red", s=25,
                  label=f"lost: diverged or RMS > {LOST_THRESHOLD:g} rad")
        a.plot(limit, ks, color="white", lw=1.5, ls="--",
               label="discrete-time limit of the layer")
        a.plot([0.1], [10.0], marker="*", color="orange", ms=14, ls="none",
               label="neurocore default (k 10, δ 0.1)")
        a.set_xscale("log")
        a.set_yscale("log")
        a.set_xlim(*_log_edges(ds))
        a.set_ylim(*_log_edges(ks))
        a.set_xlabel("boundary layer δ")
        a.set_ylabel("sliding gain k")
        a.set_title(title)
        a.legend(fontsize=7, loc="lower right")
    fig.suptitle(f"Hybrid controller over k and δ ({duration:g} s runs, errors over "
                 f"t >= {settle:g} s)")
    files = [_save(fig, out / "gains.png"), _write_csv(out / "gains.csv", rows)]
    notes = [
        f"{len(ks)} x {len(ds)} grid, paper's hybrid setup otherwise; {duration:g} s runs, "
        f"tracking error over t >= {settle:g} s; chattering is Σ|τ_k - τ_(k-1)| over every "
        "tick, per second.",
        f"Lost: the run diverged or its RMS error exceeds {LOST_THRESHOLD:g} rad "
        f"({int(lost.sum())} of {lost.size} cells). Left of the dashed line (δ below "
        "k λmax(Pc⁻¹) λmax(M⁻¹) dt / 2) the layer is too thin for the 10 kHz step and u2 "
        "switches like the sign law.",
        "Best cell: " + ("none" if best is None else
                         f"k = {ks[best[0]]:.3g}, δ = {ds[best[1]]:.3g}, RMS {err[best]:.3g} "
                         "rad"),
    ]
    header = ["k", "δ", "RMS error [rad]", "chattering [N m/s]", "lost"]
    table = [[r["k"], r["delta"], r["rms_tracking_error"], r["chattering"], r["lost"]]
             for r in rows]
    files.append(_write_markdown(out / "gains.md", "Study: sliding gain k and boundary layer δ",
                                 notes, header, table, files[:1]))
    return StudyResult("gains", files, rows, summary, time.perf_counter() - start, notes)


# --- animation ------------------------------------------------------------------------------


def arm_points(q: np.ndarray, arm: _core.ArmParams) -> np.ndarray:
    """Shoulder, elbow and tip (3, 2) [m] for joint angles q (2,), q1 from the horizontal."""
    elbow = arm.l1 * np.array([np.cos(q[0]), np.sin(q[0])])
    tip = elbow + arm.l2 * np.array([np.cos(q[0] + q[1]), np.sin(q[0] + q[1])])
    return np.array([[0.0, 0.0], elbow, tip])


def _pick_format(fmt: Optional[str]) -> str:
    from matplotlib import animation

    if fmt not in (None, "gif", "mp4"):
        raise ValueError(f"fmt must be 'gif', 'mp4' or None (whichever works), got {fmt!r}")
    if fmt in (None, "gif"):
        try:
            import PIL  # noqa: F401  (the GIF is written by pillow)

            return "gif"
        except ImportError:
            if fmt == "gif":
                raise RuntimeError("a GIF needs pillow: pip install pillow") from None
    if animation.writers.is_available("ffmpeg"):
        return "mp4"
    raise RuntimeError("no animation writer: install pillow (GIF) or ffmpeg (MP4)")


def animate_study(out, *, controllers: Sequence[str] = ("pd", "hybrid"), duration: float = 8.0,
                  fps: int = 15, fmt: Optional[str] = None, executor=None,
                  progress: Optional[bool] = None) -> StudyResult:
    """Side by side, each controller's arm (solid) against the reference arm (dashed), with
    the tip's trace, from the paper's initial state. GIF when pillow is there, else MP4 by
    ffmpeg."""
    if duration <= 0 or fps < 1:
        raise ValueError(f"duration and fps must be positive, got {duration!r}, {fps!r}")
    ext = _pick_format(fmt)
    out = _prepare(out)
    start = time.perf_counter()
    scenarios = [Scenario.paper(c, duration=duration, log_every=100, settle_time=0.0)
                 for c in controllers]
    results = sweep(scenarios, executor, keep="results", progress=progress).results
    frame_times = np.arange(0.0, duration, 1.0 / fps)
    fig, ax = plotting.new_figure(1, len(results), size=(4.2 * len(results), 4.4))
    panels = []
    for a, r in zip(ax, results):
        reach = r.scenario.arm.l1 + r.scenario.arm.l2
        a.set_xlim(-1.1 * reach, 1.1 * reach)
        a.set_ylim(-1.1 * reach, 1.1 * reach)
        a.set_aspect("equal")
        a.grid(alpha=0.3)
        a.set_title(r.scenario.name)
        actual, = a.plot([], [], "-o", color="C0", lw=3, ms=6, label="arm q")
        ref, = a.plot([], [], "--o", color="0.3", lw=1.5, ms=4, label="reference q*", zorder=3)
        trace, = a.plot([], [], "-", color="C1", lw=0.8, alpha=0.7, label="tip, last 3 s")
        label = a.text(0.02, 0.97, "", transform=a.transAxes, fontsize=9, va="top")
        a.legend(loc="lower right", fontsize=7)
        panels.append((r, ref, actual, trace, label, []))
    moving = [art for p in panels for art in p[1:5]]

    def update(t: float) -> None:
        for r, ref, actual, trace, label, tips in panels:
            k = min(int(np.searchsorted(r.t, t)), len(r.t) - 1)
            p, p_ref = arm_points(r.q[k], r.scenario.arm), arm_points(r.q_ref[k], r.scenario.arm)
            ref.set_data(p_ref[:, 0], p_ref[:, 1])
            actual.set_data(p[:, 0], p[:, 1])
            tips.append(p[2])
            tail = np.array(tips[-3 * fps:])
            trace.set_data(tail[:, 0], tail[:, 1])
            e = np.linalg.norm(r.q[k] - r.q_ref[k])
            label.set_text(f"t = {r.t[k]:4.1f} s   ‖q - q*‖ = {e:.3f} rad")

    path = out / f"animate.{ext}"
    if ext == "gif":
        # blitting: the axes, ticks and legends are drawn once, each frame only redraws the
        # moving artists over a copy of that background (a full redraw costs ~100x more)
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from PIL import Image

        fig.set_dpi(80)
        canvas = FigureCanvasAgg(fig)
        for art in moving:
            art.set_animated(True)
        canvas.draw()
        fig.set_layout_engine("none")  # the layout is settled; keep it fixed
        background = canvas.copy_from_bbox(fig.bbox)
        frames = []
        for t in frame_times:
            canvas.restore_region(background)
            update(t)
            for art in moving:
                fig.draw_artist(art)
            rgb = np.asarray(canvas.buffer_rgba())[..., :3]
            # a fast octree palette per frame: the adaptive one costs 10x more for no visible gain
            frames.append(Image.fromarray(rgb).quantize(128, method=Image.Quantize.FASTOCTREE))
        frames[0].save(path, save_all=True, append_images=frames[1:],
                       duration=int(round(1000 / fps)), loop=0)
    else:
        from matplotlib import animation

        writer = animation.FFMpegWriter(fps=fps)
        with writer.saving(fig, str(path), dpi=80):
            for t in frame_times:
                update(t)
                writer.grab_frame()
    notes = [f"{', '.join(controllers)}; {duration:g} s at {fps} frames/s "
             f"({len(frame_times)} frames), from the paper's initial state."]
    final = {r.scenario.name: float(np.linalg.norm(r.tracking_error[-1])) for r in results}
    summary = {"frames": len(frame_times), "format": ext, "final_error": final}
    rows = [{"controller": name, "final_error": e} for name, e in final.items()]
    return StudyResult("animate", [path], rows, summary, time.perf_counter() - start, notes)


# --- registry -------------------------------------------------------------------------------

#: name -> (function, keyword arguments of the large run)
STUDIES: Dict[str, tuple] = {
    "noise": (noise_study, dict(levels=(0.0, 3e-4, 1e-3, 3e-3, 1e-2, 3e-2, 0.1, 0.3), seeds=10)),
    "payload": (payload_study, dict(n_plants=5000, duration=10.0, settle_time=5.0)),
    "gains": (gains_study, dict(n=32)),
    "animate": (animate_study, dict(duration=20.0, fps=25)),
}


def run_study(name: str, out, *, large: bool = False, executor=None,
              progress: Optional[bool] = None, **kwargs) -> StudyResult:
    """Run one study by name into ``out``; ``large`` picks the bigger configuration, keywords
    override either."""
    if name not in STUDIES:
        raise ValueError(f"study must be one of {', '.join(STUDIES)}, got {name!r}")
    function, large_kwargs = STUDIES[name]
    options = dict(large_kwargs) if large else {}
    options.update(kwargs)
    return function(out, executor=executor, progress=progress, **options)
