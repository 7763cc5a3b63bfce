"""matplotlib figures of SimResult.

:func:`plot_result` (``SimResult.plot``) draws into the figure (``fig=``) or, for the
single-panel kinds, the axes (``ax=``) it is given; given neither, it makes a pyplot figure, so
that ``plt.show()`` shows it. :func:`new_figure` builds figures without pyplot, which work
headless and from threads (the reproduction and the studies use it); to plot from a thread,
pass ``fig=matplotlib.figure.Figure()``."""

from __future__ import annotations

from typing import Optional, Sequence

import numpy as np
from matplotlib.figure import Figure

KINDS = ("overview", "tracking", "tracking_error", "torque", "weights", "identification")
#: kind -> (rows, columns, figure size in inches) of the figure plot_result makes for the
#: paper's two joints (:func:`layout` gives them for n)
LAYOUTS = {"overview": (4, 2, (11, 11)), "tracking": (2, 1, (8, 6)),
           "identification": (2, 1, (8, 6)), "tracking_error": (1, 1, (8.0, 4.5)),
           "torque": (1, 1, (8.0, 4.5)), "weights": (1, 1, (8.0, 4.5))}


def layout(kind: str, n: int = 2):
    """(rows, columns, figure size) of a kind for n joints: "tracking" and "identification"
    have a panel per joint; the overview of n != 2 joints has five panels (tracking, tracking
    error e = q - q*, torque, weights, identification), each with a line per joint."""
    if n == 2:
        return LAYOUTS[kind]
    if kind in ("tracking", "identification"):
        return (n, 1, (8.0, 1.2 + 1.6 * n))
    if kind == "overview":
        return (3, 2, (13, 11))
    return LAYOUTS[kind]
#: the kinds drawn on one pair of axes, which ``ax=`` can take
SINGLE_PANEL = ("tracking_error", "torque", "weights")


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


def joint_error(ax, r, joint: int):
    """e = q - q* of one joint: what the tracking panel above it cannot show once q and q*
    overlap."""
    ax.plot(r.t, r.tracking_error[:, joint], lw=1.0, color="C3", label=f"e{joint + 1}")
    ax.axhline(0.0, color="0.35", lw=0.8)
    ax.set_xlabel("t [s]")
    ax.set_ylabel(f"e{joint + 1} = q{joint + 1} - q*{joint + 1} [rad]")
    ax.grid(alpha=0.3)
    legend(ax)


def all_errors(ax, r):
    """e = q - q* of every joint on one axes, a line per joint."""
    for j in range(r.tracking_error.shape[1]):
        ax.plot(r.t, r.tracking_error[:, j], lw=1.0, label=f"e{j + 1}")
    ax.axhline(0.0, color="0.35", lw=0.8)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("e = q - q* [rad]")
    ax.grid(alpha=0.3)
    legend(ax)


def identification(ax, r, joint: int):
    joint_pair(ax, r.t, r.xhat, r.qbar, joint, f"x̂{joint + 1}", f"q̄{joint + 1}")
    ax.set_ylabel(f"q̄{joint + 1} [rad/s]")


def torque(ax, r, joints: Optional[Sequence[int]] = None):
    for j in range(r.tau.shape[1]) if joints is None else joints:
        ax.plot(r.t, r.tau[:, j], lw=0.8, label=f"τ{j + 1}")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("τ [N m]")
    ax.grid(alpha=0.3)
    legend(ax)


def weights(ax, r):
    n = r.W.shape[1]
    for i in range(n):
        for j in range(n):
            ax.plot(r.t, r.W[:, i, j], lw=1.0, label=f"W{i + 1}{j + 1}" if n < 10
                    else f"W{i + 1},{j + 1}")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("W [rad/s²]")  # x̂' = A x̂ + W σ + u: σ is dimensionless, x̂' in rad/s²
    ax.grid(alpha=0.3)
    legend(ax, ncol=max(1, n // 3))


def all_joints(ax, t, actual, target, name: str, target_name: str, unit: str):
    """Every joint on one axes: the signal solid, what it should follow dashed, one colour
    per joint."""
    for j in range(actual.shape[1]):
        line, = ax.plot(t, actual[:, j], lw=1.0, label=f"{name}{j + 1}")
        ax.plot(t, target[:, j], "--", lw=0.9, color=line.get_color(),
                label=f"{target_name}{j + 1}")
    ax.set_xlabel("t [s]")
    ax.set_ylabel(f"{name}, {target_name} [{unit}]")
    ax.grid(alpha=0.3)
    legend(ax, ncol=2)


def tracking_error(ax, r, label: Optional[str] = None):
    e = np.linalg.norm(r.tracking_error, axis=1)
    ax.semilogy(r.t, np.maximum(e, 1e-12), lw=1.0, label=label or r.scenario_name)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("‖q - q*‖ [rad]")
    ax.grid(alpha=0.3, which="both")
    legend(ax)


def _draw(r, kind: str, axes) -> None:
    n = r.q.shape[1]
    if kind == "overview" and n == 2:
        for j in range(2):  # each joint's column: q against q*, then e = q - q*
            tracking(axes[j], r, j)
            joint_error(axes[2 + j], r, j)
        torque(axes[4], r)
        weights(axes[5], r)
        identification(axes[6], r, 0)
        identification(axes[7], r, 1)
        axes[0].figure.suptitle(f"neurocore: {r.scenario_name}")
    elif kind == "overview":
        all_joints(axes[0], r.t, r.q, r.q_ref, "q", "q*", "rad")
        all_errors(axes[1], r)
        torque(axes[2], r)
        weights(axes[3], r)
        all_joints(axes[4], r.t, r.xhat, r.qbar, "x̂", "q̄", "rad/s")
        axes[5].remove()  # five panels on a 3 x 2 grid
        axes[0].figure.suptitle(f"neurocore: {r.scenario_name} ({n} joints)")
    elif kind in ("tracking", "identification"):
        for j in range(n):
            (tracking if kind == "tracking" else identification)(axes[j], r, j)
    else:
        {"torque": torque, "weights": weights, "tracking_error": tracking_error}[kind](axes[0], r)


def plot_result(r, kind: str = "overview", fig=None, ax=None):
    """Draws one kind of plot of a SimResult and returns its figure: a line per joint, for the
    n joints of the run (:func:`layout` says which panels).

    ``ax``: axes to draw a single-panel kind into (``"tracking_error"``, ``"torque"``,
    ``"weights"``); ``fig``: a figure to add the kind's panels to (every kind); neither: a
    new pyplot figure."""
    if kind not in KINDS:
        raise ValueError(f"kind must be one of {', '.join(KINDS)}, got {kind!r}")
    if ax is not None:
        if fig is not None:
            raise ValueError("give fig or ax, not both")
        if kind not in SINGLE_PANEL:
            rows, cols, _ = layout(kind, r.q.shape[1])
            raise ValueError(f"ax takes the single-panel kinds ({', '.join(SINGLE_PANEL)}); "
                             f"{kind!r} has {rows * cols} panels: pass fig instead")
        _draw(r, kind, [ax])
        return ax.figure
    rows, cols, size = layout(kind, r.q.shape[1])
    if fig is None:
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=size, layout="constrained")
    _draw(r, kind, fig.subplots(rows, cols, squeeze=False).ravel())
    return fig
