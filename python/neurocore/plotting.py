"""matplotlib figures of SimResult. Figures are built without pyplot, so they work headless
and from threads; call ``fig.savefig(path)`` or display them in a notebook."""

from __future__ import annotations

from typing import Optional, Sequence

import numpy as np
from matplotlib.figure import Figure

KINDS = ("overview", "tracking", "tracking_error", "torque", "weights", "identification")


def new_figure(rows: int = 1, cols: int = 1, size=(8.0, 4.5)):
    fig = Figure(figsize=size, layout="constrained")
    axes = fig.subplots(rows, cols, squeeze=False)
    return fig, axes.ravel()


def legend(ax, ncol: int = 1):
    """Outside the axes, to their right: a legend never covers data (constrained layout makes
    room for it)."""
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, ncol=ncol,
              frameon=False)


def joint_pair(ax, t, actual, target, joint: int, actual_label: str, target_label: str):
    """One joint: a signal against the one it should follow."""
    ax.plot(t, target[:, joint], "--", color="0.35", lw=1.2, label=target_label)
    ax.plot(t, actual[:, joint], lw=1.2, label=actual_label)
    ax.set_xlabel("t [s]")
    ax.grid(alpha=0.3)
    legend(ax)


def tracking(ax, r, joint: int):
    joint_pair(ax, r.t, r.q, r.q_ref, joint, f"q{joint + 1}", f"q*{joint + 1}")
    ax.set_ylabel(f"q{joint + 1} [rad]")


def identification(ax, r, joint: int):
    joint_pair(ax, r.t, r.xhat, r.qbar, joint, f"x̂{joint + 1}", f"q̄{joint + 1}")
    ax.set_ylabel(f"q̄{joint + 1} [rad/s]")


def torque(ax, r, joints: Sequence[int] = (0, 1)):
    for j in joints:
        ax.plot(r.t, r.tau[:, j], lw=0.8, label=f"τ{j + 1}")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("τ [N m]")
    ax.grid(alpha=0.3)
    legend(ax)


def weights(ax, r):
    for i in range(2):
        for j in range(2):
            ax.plot(r.t, r.W[:, i, j], lw=1.0, label=f"W{i + 1}{j + 1}")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("W (dimensionless)")
    ax.grid(alpha=0.3)
    legend(ax)


def tracking_error(ax, r, label: Optional[str] = None):
    e = np.linalg.norm(r.tracking_error, axis=1)
    ax.semilogy(r.t, np.maximum(e, 1e-12), lw=1.0, label=label or r.scenario.name)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("‖q - q*‖ [rad]")
    ax.grid(alpha=0.3, which="both")
    legend(ax)


def plot_result(r, kind: str = "overview", fig=None):
    if kind not in KINDS:
        raise ValueError(f"kind must be one of {', '.join(KINDS)}, got {kind!r}")
    if kind == "overview":
        fig, ax = new_figure(3, 2, size=(11, 9))
        tracking(ax[0], r, 0)
        tracking(ax[1], r, 1)
        torque(ax[2], r)
        weights(ax[3], r)
        identification(ax[4], r, 0)
        identification(ax[5], r, 1)
        fig.suptitle(f"neurocore: {r.scenario.name}")
        return fig
    if kind in ("tracking", "identification"):
        fig, ax = new_figure(2, 1, size=(8, 6))
        for j in range(2):
            (tracking if kind == "tracking" else identification)(ax[j], r, j)
        return fig
    fig, ax = new_figure()
    {"torque": torque, "weights": weights, "tracking_error": tracking_error}[kind](ax[0], r)
    return fig
