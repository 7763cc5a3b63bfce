"""The figures of `neurocore reproduce`: the paper's Figs. 2-8 and the comparisons that show what
the verdicts rest on (tick-by-tick torque of both switching laws, ‖W‖ over the long horizon,
the identifier structures and u1's regressor over k)."""

from __future__ import annotations

from pathlib import Path
from typing import Dict, List, Sequence, Tuple

from matplotlib.ticker import NullFormatter

from neurocore import plotting
from neurocore.claims import weight_norm
from neurocore.report import save_figure
from neurocore.results import SimResult


def figures(results: Dict[str, SimResult], out: Path, gains: Sequence[float],
            variants: Sequence[Tuple[str, ...]], horizon: float) -> List[Path]:
    """variants: the (name, ..., label) rows of reproduce.K_VARIANTS, run as hybrid_NAME_kK;
    horizon: the longest run of the boundedness claims, PREFIX_{horizon}s [s]."""
    written = []

    def save(fig, name):
        written.append(save_figure(fig, out / name))

    pd, hybrid, sign = results["pd"], results["hybrid"], results["sign"]
    for j, fig_no in ((0, 2), (1, 3)):
        fig, ax = plotting.new_figure()
        plotting.identification(ax[0], pd, j)
        ax[0].set_title(f"Fig. {fig_no}: identification of q{j + 1} (parallel DNN, PD loop)")
        save(fig, f"fig{fig_no}_identification_q{j + 1}.png")
    for j, fig_no in ((0, 4), (1, 5)):
        fig, ax = plotting.new_figure()
        plotting.tracking(ax[0], pd, j)
        ax[0].set_title(f"Fig. {fig_no}: PD control, q{j + 1}")
        save(fig, f"fig{fig_no}_pd_tracking_q{j + 1}.png")
    fig, ax = plotting.new_figure(2, 1, size=(8, 6))
    for j in range(2):
        plotting.tracking(ax[j], hybrid, j)
    fig.suptitle("Fig. 6: response of the hybrid neurocontrol")
    save(fig, "fig6_hybrid_response.png")
    fig, ax = plotting.new_figure()
    plotting.torque(ax[0], hybrid)
    ax[0].set_title("Fig. 7: control input of the hybrid neurocontrol")
    save(fig, "fig7_control_input.png")
    fig, ax = plotting.new_figure()
    plotting.weights(ax[0], hybrid)
    ax[0].set_title("Fig. 8: weights W of the parallel DNN (hybrid loop)")
    save(fig, "fig8_weights.png")

    fig, ax = plotting.new_figure()
    plotting.tracking_error(ax[0], pd, "PD")
    plotting.tracking_error(ax[0], hybrid, "hybrid (boundary layer)")
    plotting.tracking_error(ax[0], results["hybrid_no_learning"], "hybrid, learning off")
    ax[0].set_title("Tracking error: PD against the hybrid controller")
    save(fig, "compare_pd_vs_hybrid.png")

    save(switching_laws(hybrid, sign), "compare_boundary_vs_sign.png")
    save(long_horizon_weights(results, horizon), "long_horizon_weights.png")
    save(structures_over_k(results, gains, variants), "series_parallel_over_k.png")
    return written


def switching_laws(layer: SimResult, sign: SimResult, start: float = 10.0, width: float = 0.02):
    """τ over a short window from every tick (both runs log every tick: a decimated log would
    alias the sign law's switching into a slow wave), on one y-scale for both laws."""
    fig, ax = plotting.new_figure(2, 1, size=(8, 6))
    for a, r, label in ((ax[0], layer, "boundary layer, eq. (35)"),
                        (ax[1], sign, "sign law, eq. (34)")):
        if r.scenario.sim.log_every != 1:
            raise ValueError(f"{r.scenario.name} must log every tick for this figure")
        w = (r.t >= start) & (r.t < start + width)
        for j in range(2):
            a.step(r.t[w], r.tau[w, j], where="post", lw=0.8, label=f"τ{j + 1}")
        f = r.metrics()["switching_frequency"]
        a.set_title(f"{label}: switching {f[0]:.3g} / {f[1]:.3g} Hz (joint 1 / 2), "
                    f"torque variation {r.torque_variation:.3g} N m over 20 s", fontsize=9)
        a.set_xlabel("t [s]")
        a.set_ylabel("τ [N m]")
        a.grid(alpha=0.3)
        plotting.legend(a)
    lo = min(a.get_ylim()[0] for a in ax)
    hi = max(a.get_ylim()[1] for a in ax)
    for a in ax:
        a.set_ylim(lo, hi)
    fig.suptitle(f"Torque tick by tick (every 0.1 ms), {start:g}-{start + width:g} s")
    return fig


def long_horizon_weights(results: Dict[str, SimResult], horizon: float):
    """‖W‖_F over the long horizon (runs PREFIX_{horizon}s), against log t as the boundedness
    verdicts read it: the printed law (PD and hybrid loop) and the σ-modification, side by
    side."""
    fig, ax = plotting.new_figure(1, 2, size=(11, 4.5))
    for name, label in (("pd", "PD loop, printed law"), ("hybrid", "hybrid loop, printed law")):
        r = results[f"{name}_{horizon:g}s"]
        ax[0].plot(r.t[1:], weight_norm(r.W)[1:], label=label)  # t = 0 has no log
    r = results[f"hybrid_leakage_{horizon:g}s"]
    ax[1].plot(r.t[1:], weight_norm(r.W)[1:], color="C2",
               label="hybrid loop, σ-modification σ_w = 0.01")
    for a, title in ((ax[0], "printed learning law"), (ax[1], "σ-modification")):
        a.set_title(f"‖W‖_F, {title}")
        a.set_xscale("log")
        a.set_xlabel("t [s] (log scale)")
        a.set_ylabel("‖W‖_F [rad/s²]")
        a.grid(alpha=0.3)
        a.legend(loc="lower right", fontsize=8)
    return fig


def structures_over_k(results: Dict[str, SimResult], gains: Sequence[float],
                      variants: Sequence[Tuple[str, ...]]):
    fig, ax = plotting.new_figure()
    for (name, *_, label), marker in zip(variants, "os^v"):
        rms = [results[f"hybrid_{name}_k{k:g}"].metrics()["rms_tracking_error"] for k in gains]
        ax[0].loglog(gains, rms, marker=marker, label=label)
    ax[0].set_xticks(list(gains), [f"{k:g}" for k in gains])  # the gains run, not 10^n
    ax[0].xaxis.set_minor_formatter(NullFormatter())
    ax[0].set_xlabel("sliding-mode gain k")
    ax[0].set_ylabel("RMS tracking error, t >= 5 s [rad]")
    ax[0].set_title("Hybrid controller: identifier structure and u1's σ against k")
    ax[0].grid(alpha=0.3, which="both")
    plotting.legend(ax[0])
    return fig
