"""The arm following the reference, side by side for each controller, as a GIF (or MP4)."""

from __future__ import annotations

import time
from typing import List, Literal, Optional, Sequence

import numpy as np

from neurocore import _core, plotting, report
from neurocore.scenario import ControllerName, Scenario
from neurocore.studies.common import StudyData, StudyResult
from neurocore.sweeps import sweep


def arm_points(q: np.ndarray, arm: _core.ArmParams) -> np.ndarray:
    """Shoulder, elbow and tip (3, 2) [m] for joint angles q (2,), q1 from the horizontal."""
    elbow = arm.l1 * np.array([np.cos(q[0]), np.sin(q[0])])
    tip = elbow + arm.l2 * np.array([np.cos(q[0] + q[1]), np.sin(q[0] + q[1])])
    return np.array([[0.0, 0.0], elbow, tip])


def pick_format(fmt: Optional[Literal["gif", "mp4"]]) -> str:
    """"gif" (by pillow) or "mp4" (by ffmpeg): the one asked for, or whichever is installed."""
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


#: the GIF format stores each frame's duration in units of 10 ms
GIF_TICK_MS = 10


def frame_times(duration: float, frame_ms: int) -> np.ndarray:
    """The times [s] of the frames, one every frame_ms from 0 until before duration."""
    count = int(np.ceil(round(duration * 1000 / frame_ms, 9)))
    return np.arange(count) * (frame_ms / 1000)


def run_animate(*, controllers: Sequence[ControllerName] = ("pd", "hybrid"), duration: float = 8.0,
                frame_ms: int = 70, executor=None,
                progress: Optional[bool] = None) -> StudyData:
    """Each controller's run from the paper's initial state; ``summary["results"]`` holds the
    SimResults (one per controller, in order), ``summary["final_error"]`` ‖q - q*‖ at the end.
    ``frame_ms``: the time between frames [ms], a multiple of 10 ms, which is what a GIF can
    store (70 ms: 14.3 frames/s)."""
    if not duration > 0:
        raise ValueError(f"duration must be positive, got {duration!r}")
    if (isinstance(frame_ms, bool) or not isinstance(frame_ms, int) or frame_ms < GIF_TICK_MS
            or frame_ms % GIF_TICK_MS):
        raise ValueError(f"frame_ms must be a positive multiple of {GIF_TICK_MS} ms (a GIF "
                         f"stores frame durations in {GIF_TICK_MS} ms units), got {frame_ms!r}")
    controllers = list(controllers)
    scenarios = [Scenario.paper(c, duration=duration, log_every=100, settle_time=0.0)
                 for c in controllers]
    results = sweep(scenarios, executor, keep="results", progress=progress,
                    label="animate: one run per controller").results
    final = {c: float(np.linalg.norm(r.tracking_error[-1])) for c, r in zip(controllers, results)}
    rows = [{"controller": c, "final_error": e} for c, e in final.items()]
    frames = len(frame_times(duration, frame_ms))
    summary = {"frames": frames, "final_error": final, "results": results}
    return StudyData(rows, summary,
                     dict(controllers=controllers, duration=duration, frame_ms=frame_ms))


def animation_figure(data: StudyData):
    """The figure of the animation and ``update(t)``, which moves its arms to time t [s];
    returns (figure, update, the artists update() moves)."""
    controllers, frame_ms = data.settings["controllers"], data.settings["frame_ms"]
    results = data.summary["results"]
    fig, ax = plotting.new_figure(1, len(results), size=(4.6 * len(results), 5.0))
    panels = []
    for a, c, r in zip(ax, controllers, results):
        reach = r.scenario.arm.l1 + r.scenario.arm.l2
        a.set_xlim(-1.1 * reach, 1.1 * reach)
        a.set_ylim(-1.1 * reach, 1.1 * reach)
        a.set_aspect("equal")
        a.grid(alpha=0.3)
        a.set_title(c, fontsize=14)
        a.set_xlabel("x [m]", fontsize=12)
        a.set_ylabel("y [m]", fontsize=12)
        a.tick_params(labelsize=11)
        actual, = a.plot([], [], "-o", color="C0", lw=3, ms=6, label="arm q")
        ref, = a.plot([], [], "--o", color="0.3", lw=1.5, ms=4, label="reference q*", zorder=3)
        trace, = a.plot([], [], "-", color="C1", lw=0.8, alpha=0.7, label="tip, last 3 s")
        label = a.text(0.02, 0.97, "", transform=a.transAxes, fontsize=11, va="top")
        a.legend(loc="lower right", fontsize=10)
        panels.append((r, ref, actual, trace, label, []))
    moving = [art for p in panels for art in p[1:5]]
    trail = int(round(3000 / frame_ms))  # frames in the last 3 s

    def update(t: float) -> None:
        for r, ref, actual, trace, label, tips in panels:
            k = min(int(np.searchsorted(r.t, t)), len(r.t) - 1)
            p, p_ref = arm_points(r.q[k], r.scenario.arm), arm_points(r.q_ref[k], r.scenario.arm)
            ref.set_data(p_ref[:, 0], p_ref[:, 1])
            actual.set_data(p[:, 0], p[:, 1])
            tips.append(p[2])
            tail = np.array(tips[-trail:])
            trace.set_data(tail[:, 0], tail[:, 1])
            e = np.linalg.norm(r.q[k] - r.q_ref[k])
            label.set_text(f"t = {r.t[k]:4.1f} s   ‖q - q*‖ = {e:.3f} rad")

    return fig, update, moving


def write_animate(data: StudyData, out, ext: str = "gif") -> List:
    """animate.gif (or .mp4) into ``out``, one frame every ``frame_ms``; returns [path]."""
    out = report.prepare(out)
    duration, frame_ms = data.settings["duration"], data.settings["frame_ms"]
    times = frame_times(duration, frame_ms)
    fig, update, moving = animation_figure(data)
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
        for t in times:
            canvas.restore_region(background)
            update(t)
            for art in moving:
                fig.draw_artist(art)
            rgb = np.asarray(canvas.buffer_rgba())[..., :3]
            # a fast octree palette per frame: the adaptive one costs 10x more for no visible gain
            frames.append(Image.fromarray(rgb).quantize(128, method=Image.Quantize.FASTOCTREE))
        # frame_ms is a multiple of the GIF's 10 ms unit: stored as given, not rounded
        frames[0].save(path, save_all=True, append_images=frames[1:], duration=frame_ms,
                       loop=0)
    else:
        from matplotlib import animation

        writer = animation.FFMpegWriter(fps=1000 / frame_ms)
        with writer.saving(fig, str(path), dpi=80):
            for t in times:
                update(t)
                writer.grab_frame()
    return [path]


def animate_study(out, *, controllers: Sequence[ControllerName] = ("pd", "hybrid"),
                  duration: float = 8.0, frame_ms: int = 70,
                  fmt: Optional[Literal["gif", "mp4"]] = None, executor=None,
                  progress: Optional[bool] = None) -> StudyResult:
    """Side by side, each controller's arm (solid) against the reference arm (dashed), with
    the tip's trace, from the paper's initial state: :func:`run_animate`, then
    :func:`write_animate`. GIF when pillow is there, else MP4 by ffmpeg."""
    ext = pick_format(fmt)  # before the runs: a missing writer fails at once
    start = time.perf_counter()
    data = run_animate(controllers=controllers, duration=duration, frame_ms=frame_ms,
                       executor=executor, progress=progress)
    files = write_animate(data, out, ext)
    notes = [f"{', '.join(controllers)}; {duration:g} s, one frame every {frame_ms} ms "
             f"({1000 / frame_ms:.3g} frames/s, {data.summary['frames']} frames), from the "
             "paper's initial state."]
    summary = {"frames": data.summary["frames"], "frame_ms": frame_ms, "format": ext,
               "final_error": data.summary["final_error"]}
    return StudyResult("animate", files, data.rows, summary, time.perf_counter() - start, notes)
