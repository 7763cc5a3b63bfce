"""The sliding gain k and the boundary layer δ of the hybrid controller: where the loop loses
the reference, and where the layer is too thin for the control rate and chatters."""

from __future__ import annotations

import time
from typing import List, Optional, Sequence, Tuple

import numpy as np

from neurocore import _core, plotting, report
from neurocore.robot_design import layer_limit  # the robot rule's; importable from here
from neurocore.scenario import Scenario
from neurocore.studies.common import StudyData, StudyResult
from neurocore.sweeps import sweep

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
    plant = _core.TwoLinkArm(arm if arm is not None else _core.ArmParams())
    m_inv = max(np.linalg.eigvalsh(np.linalg.inv(plant.mass_matrix([0.0, q2]))).max()
                for q2 in np.linspace(-np.pi, np.pi, 73))
    return layer_limit(k, _core.HybridController(config).Pc, m_inv, dt)


def _log_edges(v: np.ndarray) -> tuple:
    """Outer edges of the cells centred on the log-spaced values v (half a step beyond)."""
    v = np.sort(v)
    if len(v) == 1:
        return v[0] / 2, v[0] * 2
    return v[0] ** 1.5 / v[1] ** 0.5, v[-1] ** 1.5 / v[-2] ** 0.5


def run_gains(*, k_values: Optional[Sequence[float]] = None,
              delta_values: Optional[Sequence[float]] = None, n: int = 16,
              duration: float = 20.0, executor=None,
              progress: Optional[bool] = None) -> StudyData:
    """The hybrid controller over an n x n log grid of k in [0.3, 1000] and δ in [1e-4, 3],
    or over the values given. Summary arrays are (k, δ) grids."""
    ks = np.asarray(k_values if k_values is not None else np.logspace(-0.5, 3, n), dtype=float)
    ds = np.asarray(delta_values if delta_values is not None else np.logspace(-4, 0.5, n),
                    dtype=float)
    for name, v in (("k_values", ks), ("delta_values", ds)):
        if v.ndim != 1 or len(v) < 1 or not np.all(np.isfinite(v) & (v > 0)):
            raise ValueError(f"{name} must be positive finite numbers, got {v!r}")
    settle = min(5.0, duration / 2)
    scenarios = [Scenario.paper("hybrid", k=float(k), delta=float(d), duration=duration,
                                log_every=100, settle_time=settle) for k in ks for d in ds]
    runs = sweep(scenarios, executor, progress=progress, label="gains: k x δ grid")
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
    return StudyData(rows, summary, dict(duration=duration, settle_time=settle))


def _figure(data: StudyData):
    from matplotlib.colors import LogNorm

    s, cfg = data.summary, data.settings
    ks, ds, lost, limit = s["k"], s["delta"], s["lost"], s["delta_discrete_limit"]
    fig, ax = plotting.new_figure(1, 2, size=(13, 5))
    for a, values, title, unit in ((ax[0], s["rms_tracking_error"], "RMS tracking error", "rad"),
                                   (ax[1], s["chattering"], "chattering: torque variation / time",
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
        a.set_xlabel("boundary layer δ [rad/s]")
        a.set_ylabel("sliding gain k [N m]")
        a.set_title(title)
    # one legend for both panels, below them: inside, it would cover cells
    fig.legend(*ax[0].get_legend_handles_labels(), loc="outside lower center", ncol=3,
               fontsize=8, frameon=False)
    fig.suptitle(f"Hybrid controller over k and δ ({cfg['duration']:g} s runs, errors over "
                 f"t >= {cfg['settle_time']:g} s)")
    return fig


def write_gains(data: StudyData, out) -> Tuple[List, List[str]]:
    """gains.png, gains.csv and gains.md into ``out``; returns (files, notes)."""
    out = report.prepare(out)
    s, cfg = data.summary, data.settings
    ks, ds, lost, best = s["k"], s["delta"], s["lost"], s["best"]
    files = [report.save_figure(_figure(data), out / "gains.png"),
             report.write_csv(out / "gains.csv", data.rows)]
    notes = [
        f"{len(ks)} x {len(ds)} grid, paper's hybrid setup otherwise; {cfg['duration']:g} s "
        f"runs, tracking error over t >= {cfg['settle_time']:g} s; chattering is "
        "Σ|τ_k - τ_(k-1)| over every tick, per second.",
        f"Lost: the run diverged or its RMS error exceeds {LOST_THRESHOLD:g} rad "
        f"({int(lost.sum())} of {lost.size} cells). Left of the dashed line (δ below "
        "k λmax(Pc⁻¹) λmax(M⁻¹) dt / 2) the layer is too thin for the 10 kHz step and u2 "
        "switches like the sign law.",
        "Best cell: " + ("none" if best is None else
                         f"k = {best[0]:.3g}, δ = {best[1]:.3g}, RMS {best[2]:.3g} rad"),
    ]
    header = ["k", "δ", "RMS error [rad]", "chattering [N m/s]", "lost"]
    table = [[r["k"], r["delta"], r["rms_tracking_error"], r["chattering"], r["lost"]]
             for r in data.rows]
    files.append(report.write_markdown(out / "gains.md",
                                       "Study: sliding gain k and boundary layer δ", notes,
                                       header, table, files[:1]))
    return files, notes


def gains_study(out, *, k_values: Optional[Sequence[float]] = None,
                delta_values: Optional[Sequence[float]] = None, n: int = 16,
                duration: float = 20.0, executor=None,
                progress: Optional[bool] = None) -> StudyResult:
    """:func:`run_gains`, then :func:`write_gains` into ``out``."""
    start = time.perf_counter()
    data = run_gains(k_values=k_values, delta_values=delta_values, n=n, duration=duration,
                     executor=executor, progress=progress)
    files, notes = write_gains(data, out)
    return StudyResult("gains", files, data.rows, data.summary, time.perf_counter() - start,
                       notes)
