"""Does the paper's method carry over to a 6- and a 7-joint arm? PD, sliding-only and hybrid
control of the UR5 and the Panda (``neurocore.robots``, Pinocchio) tracking a joint-space
sinusoid around a nominal pose, every gain from the rule of :mod:`neurocore.robot_design`
(nominal pose, reference, sliding gain k, boundary layer δ, PD gains; its names stay importable
from here), none tuned per robot. What this study adds to the rule:

- **Friction** (the URDFs give none: zero on the UR5, damping 0.003 on the Panda): per joint
  ν_i = 0.01 s/rad · τmax_i viscous and κ_i = 0.02 τmax_i Coulomb, τmax_i the effort limit.
- **Torque limits**: the URDF effort limits, for every controller.
- The paper's δ = 0.1 is run beside the rule's, to show what happens below the layer's
  discrete-time limit.
"""

from __future__ import annotations

import time
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

from neurocore import _core, plotting, registry, report

# the rule is public API in neurocore.robot_design; its names stay importable from here
from neurocore.robot_design import (  # noqa: F401
    PAPER_A,
    PAPER_DELTA,
    PAPER_LAMBDA,
    RobotDesign,
    design,
    layer_limit,
    mismatch,
    nominal_pose,
    reference_amplitudes,
    reference_samples,
    sliding_u1,
)
from neurocore.scenario import Scenario
from neurocore.studies.common import StudyData, StudyResult
from neurocore.sweeps import sweep

#: the robots of the default run (names of :data:`neurocore.robots.ROBOTS`)
ROBOT_NAMES = ("ur5", "panda")

#: friction per unit of effort limit: viscous ν_i [N m s/rad] and Coulomb κ_i [N m] per N m
VISCOUS_PER_EFFORT = 0.01
COULOMB_PER_EFFORT = 0.02


class StudyUnavailable(RuntimeError):
    """The robots study needs a RobotArm (Pinocchio) and the robots' URDFs; the message says
    which is missing."""


def friction_rule(effort_limits) -> Dict[str, list]:
    """The study's friction for a robot with these effort limits, as ``robots.load`` takes it."""
    effort = np.asarray(effort_limits, dtype=float)
    return dict(nu=list(VISCOUS_PER_EFFORT * effort), kappa=list(COULOMB_PER_EFFORT * effort))


def load_robot(name: str):
    """The named robot of :mod:`neurocore.robots` with the study's friction."""
    from neurocore import robots

    return robots.load(name, friction=friction_rule(robots.load(name).effort_limits))


def design_notes(d: RobotDesign) -> Sequence[str]:
    """What :func:`design` chose for one robot, in words and numbers, for the summary."""
    return [
        f"**{d.robot}** ({d.n_joints} joints): nominal pose {_vec(d.nominal)} rad, amplitudes "
        f"{_vec(d.amplitude)} rad at {d.frequency[0]:g} rad/s; effort limits "
        f"{_vec(d.torque_limit)} N m; friction ν = {_vec(d.nu)} N m s/rad, "
        f"κ = {_vec(d.kappa)} N m.",
        f"Along the reference: sup ‖d‖ = {d.d_sup:.3g} N m (per joint {_vec(d.d_sup_per_joint)}),"
        f" of which gravity sup ‖G‖ = {d.gravity_sup:.3g} N m and friction sup ‖F‖ = "
        f"{d.friction_sup:.3g} N m; λmax(Pc) = {np.linalg.eigvalsh(d.Pc).max():.3g}, so "
        f"k = {d.margin:g} · λmax(Pc) · sup ‖d‖ = {d.k:.3g} (abs(u2_i) up to "
        f"{d.sliding_capacity().max():.3g} N m).",
        f"sup λmax(M⁻¹) = {d.m_inv_max:.3g} /(kg m²): the layer needs δ > δ_dt = "
        f"{d.delta_discrete:.3g} at dt = {d.dt:g} s, so δ = {d.delta:.3g} (the paper's "
        f"{d.delta_paper:g} is {'above' if d.delta_paper > d.delta_discrete else 'below'} "
        f"δ_dt). PD: kp = {d.kp:.3g}, "
        f"kd = {d.kd:.3g} (ω_pd = {d.pd_bandwidth:.3g} rad/s on λmax(M(q_nom)) = "
        f"{d.m_heavy:.3g} kg m²).",
    ]


def _vec(v) -> str:
    return "(" + ", ".join(f"{x:.3g}" for x in np.asarray(v).ravel()) + ")"


# --- the runs -----------------------------------------------------------------------------------

#: what runs on each robot: (label, controller kind, boundary layer: the rule's or the paper's)
CASES = (
    ("pd", "pd", None),
    ("sliding", "sliding", "rule"),
    ("hybrid", "hybrid", "rule"),
    ("sliding, δ 0.1", "sliding", "paper"),
    ("hybrid, δ 0.1", "hybrid", "paper"),
)


def unavailable_reason() -> Optional[str]:
    """Why this study cannot run here (no RobotArm, no robot data), or None when it can."""
    from neurocore import robots

    try:
        robots._extension()
        robots.urdf_path(ROBOT_NAMES[0])
    except (robots.RobotSupportUnavailable, robots.RobotDataUnavailable) as err:
        return str(err)
    return None


def controller_config(d: RobotDesign, kind: str, layer: Optional[str] = None):
    """The n-joint controller config of one case: ``kind`` "pd", "sliding" or "hybrid",
    ``layer`` "rule" (δ of the design) or "paper" (δ = 0.1) for the sliding-mode ones; torque
    limits from the effort limits for every kind."""
    n = d.n_joints
    if kind not in ("pd", "sliding", "hybrid") or (kind != "pd" and layer not in ("rule",
                                                                                   "paper")):
        raise ValueError(f"no such case: kind {kind!r}, layer {layer!r}")
    setup = registry.PaperSetup(n, _core.SafetyConfig(n, torque_limit=d.torque_limit),
                                _core.IdentifierConfig(n))
    config = registry.kind_config(kind, setup, design=d)
    if layer == "paper":
        config.delta = d.delta_paper
    config.validate()
    return config


def measure(result) -> Dict[str, object]:
    """This study's numbers of one run beside SimResult.metrics(): per joint the peak abs(τ_i)
    over the logged samples, the share of ticks the torque limits clipped, and ‖W‖_F and
    ‖e‖ over time (every 10th logged sample), for the figures, and ‖W‖_F half-way through."""
    ticks = max(int(result.ticks), 1)
    step = 10
    w_norm = np.linalg.norm(result.W.reshape(len(result.t), -1), axis=1)
    return {
        "half_weight_norm": float(w_norm[len(w_norm) // 2]),  # to tell a plateau from a drift
        "peak_torque_per_joint": [float(v) for v in np.max(np.abs(result.tau), axis=0)],
        "torque_limited_share": result.flag_ticks.get("torque_limited", 0) / ticks,
        "series_t": result.t[::step].copy(),
        "series_w_norm": w_norm[::step],
        "series_e_norm": np.linalg.norm(result.q - result.q_ref, axis=1)[::step],
    }


def _row(robot: str, label: str, kind: str, d: RobotDesign, delta, m: Dict[str, object],
         duration: float) -> Dict[str, object]:
    peak = np.asarray(m["peak_torque_per_joint"]) / d.torque_limit
    switching = np.asarray(m["switching_frequency"], dtype=float)
    return {
        "robot": robot, "case": label, "controller": kind,
        "k": None if kind == "pd" else d.k, "delta": delta,
        "kp": d.kp if kind == "pd" else None, "kd": d.kd if kind == "pd" else None,
        "rms_tracking_error": m["rms_tracking_error"],
        "rms_per_joint": [float(v) for v in m["rms_tracking_error_per_joint"]],
        "max_tracking_error": m["max_tracking_error"],
        "peak_torque_over_limit": [float(v) for v in peak],
        "peak_torque_over_limit_max": float(peak.max()),
        "torque_limited_share": float(m["torque_limited_share"]),
        "switching_frequency": [float(v) for v in switching],
        "switching_frequency_max": float(switching.max()),
        "chattering": m["torque_variation"] / duration,
        "max_weight_norm": None if kind == "pd" else m["max_weight_norm"],
        "half_weight_norm": None if kind == "pd" else m["half_weight_norm"],
        "final_weight_norm": None if kind == "pd" else m["final_weight_norm"],
        "diverged": bool(m["diverged"]),
    }


def findings(rows, designs: Dict[str, RobotDesign]) -> list:
    """The finding for each robot, as the numbers of ``rows`` say it, good or bad for the
    paper's method."""
    out = []
    for robot, d in designs.items():
        by = {r["case"]: r for r in rows if r["robot"] == robot}
        pd_, sl, hy = by["pd"], by["sliding"], by["hybrid"]
        ranked = sorted(by.values(), key=lambda r: (r["diverged"], r["rms_tracking_error"]))
        words = [f"**{robot}**: lowest RMS error {ranked[0]['rms_tracking_error']:.3g} rad "
                 f"({ranked[0]['case']})."]
        ratio = hy["rms_tracking_error"] / pd_["rms_tracking_error"]
        words.append(f"Hybrid {hy['rms_tracking_error']:.3g} rad against PD "
                     f"{pd_['rms_tracking_error']:.3g} rad: "
                     + (f"{1 / ratio:.3g} times better." if ratio < 1 else
                        f"{ratio:.3g} times worse: here the paper's method does worse than PD."))
        alone = sl["rms_tracking_error"] / pd_["rms_tracking_error"]
        words.append(f"The sliding term alone ({sl['rms_tracking_error']:.3g} rad) is "
                     + (f"{1 / alone:.3g} times better than PD." if alone < 1 else
                        f"{alone:.3g} times worse than PD."))
        gain = sl["rms_tracking_error"] / hy["rms_tracking_error"]
        words.append(f"The neural term {'lowers' if gain > 1 else 'raises'} the sliding-only "
                     f"error by a factor {max(gain, 1 / gain):.3g} "
                     f"({sl['rms_tracking_error']:.3g} → {hy['rms_tracking_error']:.3g} rad).")
        bound = d.delta / d.Lambda.min()
        worst = hy["max_tracking_error"]  # max ‖e‖ after settling, ≥ every abs(e_i)
        verdict = "holds" if worst <= bound else "is exceeded"
        words.append(f"The layer's ultimate bound abs(e_i) ≤ δ/λ = {bound:.3g} rad {verdict}: "
                     f"the hybrid's max ‖e‖ after settling is {worst:.3g} rad.")
        paper = by["hybrid, δ 0.1"]
        words.append(
            f"With the paper's δ = {d.delta_paper:g} (below δ_dt = {d.delta_discrete:.3g}) the "
            f"hybrid's torque switches up to {paper['switching_frequency_max']:.3g} Hz (rule's "
            f"δ: {hy['switching_frequency_max']:.3g} Hz), chattering "
            f"{paper['chattering']:.3g} against {hy['chattering']:.3g} N m/s, RMS "
            f"{paper['rms_tracking_error']:.3g} rad"
            + (", and the run diverged." if paper["diverged"] else "."))
        limited = [r["case"] for r in by.values() if r["torque_limited_share"] > 0.01]
        if limited:
            words.append("Torque limits clip more than 1 % of the ticks for: "
                         + ", ".join(limited) + ".")
        if hy["max_weight_norm"] is not None:
            half, end = hy["half_weight_norm"], hy["final_weight_norm"]
            trend = ("still rising: the weight drift of the printed law (theory §7)"
                     if end > 1.05 * half else "level over the second half")
            words.append(f"‖W‖_F of the hybrid: from {d.n_joints} (W(0) = ones) to at most "
                         f"{hy['max_weight_norm']:.3g}, {half:.3g} half-way and {end:.3g} at the "
                         f"end, {trend}.")
        diverged = [r["case"] for r in by.values() if r["diverged"]]
        if diverged:
            words.append("Diverged: " + ", ".join(diverged) + ".")
        out.append(" ".join(words))
    return out


def _bars(ax, rows, robot: str, key: str, cases) -> None:
    """Grouped bars of a per-joint quantity: joints on x, one bar per case."""
    by = {r["case"]: r for r in rows if r["robot"] == robot}
    n = len(next(iter(by.values()))[key])
    width = 0.8 / len(cases)
    for j, case in enumerate(cases):
        ax.bar(np.arange(n) + (j - (len(cases) - 1) / 2) * width, by[case][key], width,
               label=case, color=f"C{j}")
    ax.set_xticks(np.arange(n), [f"{i + 1}" for i in range(n)])
    ax.set_xlabel("joint")
    ax.grid(alpha=0.3, axis="y", which="both")


def _figure(data: StudyData):
    rows, cfg = data.rows, data.settings
    names, cases = cfg["robots"], [c[0] for c in cfg["cases"]]
    fig, ax = plotting.new_figure(3, len(names), size=(6.5 * len(names), 11))
    ax = ax.reshape(3, len(names))
    for col, robot in enumerate(names):
        d = data.summary["designs"][robot]
        _bars(ax[0, col], rows, robot, "rms_per_joint", cases)
        ax[0, col].set_yscale("log")
        ax[0, col].axhline(d.delta / d.Lambda.min(), color="k", ls=":", lw=1,
                           label="δ/λ (rule's layer)")
        ax[0, col].set_ylabel("RMS tracking error [rad]")
        ax[0, col].set_title(f"{robot} ({d.n_joints} joints)")
        _bars(ax[1, col], rows, robot, "peak_torque_over_limit", cases)
        ax[1, col].axhline(1.0, color="k", ls="--", lw=1, label="effort limit")
        ax[1, col].set_ylabel("peak abs(τ_i) / effort limit")
        _bars(ax[2, col], rows, robot, "switching_frequency", cases)
        ax[2, col].set_yscale("symlog", linthresh=1.0)
        ax[2, col].set_ylabel("sign changes of τ_i per second [Hz]")
    for r in range(3):
        plotting.legend(ax[r, -1])
    fig.suptitle(f"PD, sliding-only and hybrid on {', '.join(names)}: gains by rule, "
                 f"{cfg['duration']:g} s runs, errors over t >= {cfg['settle_time']:g} s")
    return fig


def _series_figure(data: StudyData):
    cfg, series = data.settings, data.summary["series"]
    names, cases = cfg["robots"], [c for c in cfg["cases"]]
    fig, ax = plotting.new_figure(2, len(names), size=(6.5 * len(names), 7.5))
    ax = ax.reshape(2, len(names))
    for col, robot in enumerate(names):
        for j, (case, kind, _) in enumerate(cases):
            s = series[robot][case]
            ax[0, col].semilogy(s["t"], np.maximum(s["e_norm"], 1e-9), color=f"C{j}", lw=1,
                                label=case)
            if kind != "pd":
                ax[1, col].plot(s["t"], s["w_norm"], color=f"C{j}", lw=1,
                                ls="-" if kind == "hybrid" else "--", label=case)
        # the runs start on the reference: show the errors after settling, not the first ticks'
        after = [s["e_norm"][s["t"] >= cfg["settle_time"]] for s in series[robot].values()]
        low = min((a.min() for a in after if a.size), default=None)
        if low is not None:
            ax[0, col].set_ylim(bottom=max(low, 1e-12) / 3)
        ax[0, col].set_title(robot)
        ax[0, col].set_ylabel("‖q - q*‖ [rad]")
        ax[1, col].set_ylabel("‖W‖_F [rad/s²] (sliding: its identifier, unused)")
        ax[1, col].set_xlabel("t [s]")
        for a in ax[:, col]:
            a.grid(alpha=0.3, which="both")
    plotting.legend(ax[0, -1])
    plotting.legend(ax[1, -1])
    fig.suptitle("Tracking error and network weights over time")
    return fig


def write_robots(data: StudyData, out) -> Tuple[List, List[str]]:
    """robots.png, robots_time.png, robots.csv and robots.md into ``out``; returns
    (files, notes)."""
    out = report.prepare(out)
    cfg, designs = data.settings, data.summary["designs"]
    files = [report.save_figure(_figure(data), out / "robots.png"),
             report.save_figure(_series_figure(data), out / "robots_time.png"),
             report.write_csv(out / "robots.csv", data.rows)]
    notes = [
        f"{cfg['duration']:g} s runs at dt = {cfg['dt']:g} s (RK4), starting on the reference; "
        f"errors over t >= {cfg['settle_time']:g} s. Every gain comes from the rules below "
        "(neurocore.studies.robots), none tuned per robot: the reference is the mid-range pose "
        "plus 0.5 rad (at most half the room to the limits and half the speed limit) at 1 rad/s "
        "with phases i π/2; friction ν_i = 0.01 s/rad · τmax_i, κ_i = 0.02 τmax_i; torque "
        "limits = URDF effort limits; A = −2 I, Λ = I, Qc = I as in the paper; "
        f"k = {cfg['margin']:g} · λmax(Pc) · sup ‖d‖ (Theorem 2) with d = τ_ID(q*, q*', q*'') "
        "− (φ − A x*) along the reference; δ = max(0.1, 2 δ_dt), δ_dt = k λmax(Pc⁻¹) "
        "sup λmax(M⁻¹) dt / 2 the narrowest layer the step can carry; PD critically damped at "
        "10 rad/s on λmax(M(q_nom)), kd capped at 1/(dt sup λmax(M⁻¹)).",
    ]
    for d in designs.values():
        notes += list(design_notes(d))
    notes += findings(data.rows, designs)
    header = ["robot", "case", "δ", "RMS ‖e‖ [rad]", "RMS per joint [rad]",
              "peak abs(τ)/limit", "limited ticks", "switching max [Hz]", "chattering [N m/s]",
              "max ‖W‖_F", "diverged"]
    table = [[r["robot"], r["case"], r["delta"], r["rms_tracking_error"], r["rms_per_joint"],
              r["peak_torque_over_limit_max"], f"{100 * r['torque_limited_share']:.3g} %",
              r["switching_frequency_max"], r["chattering"], r["max_weight_norm"],
              r["diverged"]] for r in data.rows]
    files.append(report.write_markdown(out / "robots.md",
                                       "Study: the method on a 6- and a 7-joint arm", notes,
                                       header, table, files[:2]))
    return files, notes


def run_robots(*, robots: Sequence[str] = ROBOT_NAMES, duration: float = 10.0,
               settle_time: float = 2.0, dt: float = 1e-4, margin: float = 2.0,
               executor=None, progress: Optional[bool] = None) -> StudyData:
    """Every case of :data:`CASES` on every robot, gains by :func:`design`. Runs start on the
    reference (q(0) = q*(0), q'(0) = q*'(0)). ``summary["designs"]`` holds each robot's
    :class:`RobotDesign`, ``summary["series"][robot][case]`` its ‖e‖ and ‖W‖_F over time."""
    if not 0 <= settle_time < duration:
        raise ValueError(f"settle_time must be in [0, duration), got {settle_time!r}")
    robots = list(robots)
    if not robots:
        raise ValueError("robots must name at least one robot")
    reason = unavailable_reason()
    if reason is not None:
        raise StudyUnavailable(f"the robots study cannot run here: {reason}")
    designs, scenarios, keys = {}, [], []
    for robot in robots:
        arm = load_robot(robot)
        d = designs[robot] = design(arm, robot, horizon=duration, dt=dt, margin=margin)
        reference = _core.SinusoidReference(d.amplitude, d.frequency, d.phase, d.nominal)
        q0, qd0, _ = d.reference([0.0])
        for label, kind, layer in CASES:
            sim = _core.SimConfig(d.n_joints, dt=dt, duration=duration, log_every=10,
                               q0=q0[0], qd0=qd0[0])
            scenarios.append(Scenario(name=f"{robot}/{label}",
                                      controller=controller_config(d, kind, layer), arm=arm,
                                      reference=reference, sim=sim, settle_time=settle_time))
            keys.append((robot, label, kind, layer))
    runs = sweep(scenarios, executor, progress=progress, measure=measure,
                 label="robots: controllers x robots")
    rows, series = [], {robot: {} for robot in robots}
    for (robot, label, kind, layer), it in zip(keys, runs):
        d = designs[robot]
        delta = None if kind == "pd" else (d.delta if layer == "rule" else d.delta_paper)
        rows.append(_row(robot, label, kind, d, delta, it.metrics, duration))
        series[robot][label] = {"t": it.metrics["series_t"], "e_norm": it.metrics["series_e_norm"],
                                "w_norm": it.metrics["series_w_norm"]}
    settings = dict(robots=robots, cases=CASES, duration=duration, settle_time=settle_time,
                    dt=dt, margin=margin)
    return StudyData(rows, {"designs": designs, "series": series}, settings)


def robots_study(out, *, robots: Sequence[str] = ROBOT_NAMES, duration: float = 10.0,
                 settle_time: float = 2.0, dt: float = 1e-4, margin: float = 2.0,
                 executor=None, progress: Optional[bool] = None) -> StudyResult:
    """:func:`run_robots`, then :func:`write_robots` into ``out``."""
    start = time.perf_counter()
    data = run_robots(robots=robots, duration=duration, settle_time=settle_time, dt=dt,
                      margin=margin, executor=executor, progress=progress)
    files, notes = write_robots(data, out)
    return StudyResult("robots", files, data.rows, data.summary, time.perf_counter() - start,
                       notes)
