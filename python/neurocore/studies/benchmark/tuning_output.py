"""What the benchmark's tuning chose, in words (the summary's lines), in a JSON file and as a
figure per arm: every controller's score over the gains it tried."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Dict, List

import numpy as np

from neurocore import plotting, report
from neurocore.studies.benchmark.setups import (
    LABELS,
    LOST_RMS,
    NOISE_STD_Q,
    NOISE_STD_QD,
    TUNING_CONDITION,
)
from neurocore.studies.benchmark.tuning import (
    BUDGET,
    COARSE,
    GAMMA_EXPONENTS,
    MAX_CLIPPED_SHARE,
    MAX_VARIATION_OVER_LIMIT,
)
from neurocore.studies.common import StudyData


def method_line() -> str:
    """How every controller is tuned, in one line."""
    return (f"tuning: the same {BUDGET} runs for every controller on the {TUNING_CONDITION} "
            f"condition (the exact model under the measurement noise, σ_q = {NOISE_STD_Q:g} "
            f"rad, σ_q' = {NOISE_STD_QD:g} rad/s, which bounds the gains the way a sensor "
            "does), each at least one period of the reference (2π s) after its settle "
            f"time: a {len(COARSE)} x {len(COARSE)} grid of factors 10^-1 .. 10^1 "
            "(log-spaced; computed torque's kp 10^-2 .. 10^2, its ω over two decades) on its "
            "two main gains around its starting rule, then two 3 x 3 "
            "grids around the best point so far, each refining a gain (half the spacing) or, "
            "where the best point lies on the edge of the range, extending it by three more "
            "steps (1.5 decades from stage 1); Slotine-Li's third stage is its adaptation gain Γ "
            f"instead ({len(GAMMA_EXPONENTS)} factors 10^-2 .. 10^2 on Γ = 10 I). Score: the "
            "RMS tracking error after the settle time, among the runs that meet the torque "
            f"constraint: torque clipped on at most {MAX_CLIPPED_SHARE:.0%} of the ticks and a "
            f"torque variation of at most {MAX_VARIATION_OVER_LIMIT:g} times the largest torque "
            f"limit per second (diverged runs, and runs whose RMS error passes {LOST_RMS:g} rad, "
            "rank last)")


def _gains_text(choice: Dict) -> str:
    return " ".join(f"{k} = {v:.3g}" for k, v in choice["gains"].items())


def _labels(cfg) -> Dict[str, str]:
    return {c: cfg.get("labels", {}).get(c, LABELS.get(c, c)) for c in cfg["controllers"]}


def choice_lines(data: StudyData) -> List[str]:
    """Per arm, the frozen gains of every controller, with a flag where a gain lies on the edge
    of its explored range or no tuning run met the constraint; a column whose factory declares
    no gains is "untuned"."""
    cfg, choices = data.settings, data.summary["choices"]
    labels = _labels(cfg)
    out = []
    for arm in cfg["arms"]:
        parts = []
        for c in cfg["controllers"]:
            if (arm, c) not in choices:
                parts.append(f"{labels[c]}: its factory's own gains")
                continue
            ch = choices[(arm, c)]
            flags = ([f"on the edge: {', '.join(ch['on_edge'])}"] if ch["on_edge"] else []) + (
                ["no run met the torque constraint"] if not ch["eligible"] else [])
            parts.append(f"{labels[c]} {_gains_text(ch)}"
                         + (f" (**{'; '.join(flags)}**)" if flags else ""))
        out.append(f"tuned gains, {arm}: " + ", ".join(parts))
    return out


def write_choices(data: StudyData, path: Path) -> Path:
    """benchmark_gains.json: the constraint, the budget and, per arm and controller, the chosen
    gains, their log10 factors on the starting rule, the score, the edge flags and how many of
    its runs were eligible."""
    choices = data.summary["choices"]
    payload = {"budget_per_controller": BUDGET, "tuning_condition": TUNING_CONDITION,
               "max_clipped_share": MAX_CLIPPED_SHARE,
               "max_torque_variation_over_limit_per_second": MAX_VARIATION_OVER_LIMIT,
               "arms": {arm: {c: choices.get((arm, c), {"untuned": True})
                              for c in data.settings["controllers"]}
                        for arm in data.settings["arms"]}}
    path.write_text(json.dumps(payload, indent=2, default=float) + "\n")
    return path


def tuning_figure(data: StudyData, arm: str):
    """Every controller's tuning runs on ``arm``: the RMS error (colour, log) over its two main
    gains (log axes), runs that break the torque constraint crossed, diverged runs grey, the
    chosen point starred; a last panel: Slotine-Li's score over Γ."""
    cfg, rows = data.settings, data.summary["tuning"]
    labels = _labels(cfg)
    tuned = {r["controller"] for r in rows}
    controllers = [c for c in cfg["controllers"] if c in tuned]
    across = max(1, -(-(len(controllers) + 1) // 2))  # a panel each and Γ's, on two rows
    fig, axes = plotting.new_figure(2, across, size=(4.4 * across, 8.5))
    axes = axes.ravel()
    finite = [r["rms"] for r in rows if r["arm"] == arm and np.isfinite(r["score"])]
    lo, hi = (np.log10(min(finite)), np.log10(max(finite))) if finite else (0.0, 1.0)
    mappable = None
    for ax, c in zip(axes, controllers):
        mine = [r for r in rows if r["arm"] == arm and r["controller"] == c]
        if not mine:
            continue
        names = list(mine[0]["gains"])[:2]
        x = np.array([r["gains"][names[0]] for r in mine])
        y = np.array([r["gains"][names[1]] for r in mine])
        score = np.array([r["score"] for r in mine])
        ok = np.array([bool(r["eligible"]) for r in mine]) & np.isfinite(score)
        bad = ~ok & np.isfinite(score)
        if ok.any():
            mappable = ax.scatter(x[ok], y[ok], c=np.log10(score[ok]), vmin=lo, vmax=hi,
                                  cmap="viridis", s=40, edgecolors="k", linewidths=0.3)
        if bad.any():
            ax.scatter(x[bad], y[bad], c=np.log10(score[bad]), vmin=lo, vmax=hi,
                       cmap="viridis", marker="X", s=50)
        gone = ~np.isfinite(score)
        if gone.any():
            ax.scatter(x[gone], y[gone], color="0.7", marker="s", s=20)
        chosen = data.summary["gains"][(arm, c)]
        ax.scatter([chosen[names[0]]], [chosen[names[1]]], marker="*", s=260, color="r",
                   edgecolors="k", zorder=5)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(names[0])
        ax.set_ylabel(names[1])
        ax.set_title(labels[c], fontsize=10)
        ax.grid(alpha=0.3, which="both")
    gamma = [r for r in rows if r["arm"] == arm and r["controller"] == "slotine_li"
             and len(r["exponents"]) == 3]
    ax = axes[len(controllers)] if len(controllers) < len(axes) else None
    if ax is not None and gamma:
        g = np.array([r["gains"]["Gamma"] for r in gamma])
        s = np.array([r["score"] for r in gamma])
        ok = np.array([bool(r["eligible"]) for r in gamma])
        ax.plot(g, s, "k-", lw=0.8)
        ax.plot(g[ok], s[ok], "o", color="C0", label="eligible")
        if (~ok).any():
            ax.plot(g[~ok], s[~ok], "X", color="C3", label="breaks the constraint")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("Γ (Slotine-Li, stage 3)")
        ax.set_ylabel("RMS ‖e‖ [rad]")
        ax.grid(alpha=0.3, which="both")
        plotting.legend(ax)
    for extra in axes[len(controllers) + (1 if gamma else 0):]:
        extra.set_visible(False)
    if mappable is not None:
        fig.colorbar(mappable, ax=list(axes), label="log10 RMS ‖e‖ [rad]", shrink=0.8)
    quick = "quick run (--quick), " if cfg.get("quick") else ""
    fig.suptitle(f"{quick}{arm}: tuning runs ({BUDGET} per controller, {TUNING_CONDITION} "
                 f"condition, {cfg['tune_durations'][arm]:g} s runs); × breaks the torque "
                 "constraint, grey square diverged, red star chosen")
    return fig


def write_tuning_figures(data: StudyData, out: Path) -> List[Path]:
    """benchmark_tuning_ARM.png per arm."""
    return [report.save_figure(tuning_figure(data, arm), out / f"benchmark_tuning_{arm}.png")
            for arm in data.settings["arms"]]
