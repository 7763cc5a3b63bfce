"""The paper's experiments, run for real: one PNG per paper figure, metrics.json, report.md."""

from __future__ import annotations

import json
import platform
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Dict, List

import numpy as np

from neurocore import _core, plotting
from neurocore.report import markdown_table, save_figure
from neurocore.results import SimResult, simulate
from neurocore.scenario import Scenario


def _with_leakage(scenario: Scenario, leakage: float) -> Scenario:
    scenario.controller.identifier.leakage = leakage  # σ_w of the σ-modification
    return scenario


#: Every scenario of the reproduction, by name (SPEC section 4 plus the ablations).
SCENARIOS: Dict[str, Callable[[], Scenario]] = {
    "pd": lambda: Scenario.paper("pd"),
    "hybrid": lambda: Scenario.paper("hybrid"),
    "hybrid_no_learning": lambda: Scenario.paper(
        "hybrid", learning=False, name="hybrid_no_learning"
    ),
    "sliding": lambda: Scenario.paper("sliding"),
    "sign": lambda: Scenario.paper("sign"),
    "hybrid_series_parallel": lambda: Scenario.paper(
        "hybrid", structure="series_parallel", name="hybrid_series_parallel"
    ),
    "pd_60s": lambda: Scenario.paper("pd", duration=60.0, log_every=100, name="pd_60s"),
    "hybrid_60s": lambda: Scenario.paper("hybrid", duration=60.0, log_every=100, name="hybrid_60s"),
    "hybrid_leakage_60s": lambda: _with_leakage(
        Scenario.paper("hybrid", duration=60.0, log_every=100, name="hybrid_leakage_60s"), 0.01
    ),
}


@dataclass
class Claim:
    text: str  # what the paper says
    measure: str  # how neurocore checks it
    value: float
    threshold: str
    holds: bool


def _second_half(r: SimResult) -> np.ndarray:
    return r.t >= r.t[-1] / 2


def error_growth(r: SimResult) -> float:
    """max ‖Δ‖ over the second half / over the first: <= 1 when the identification error
    stays bounded (the first half holds the start-up transient)."""
    delta = np.linalg.norm(r.identification_error, axis=1)
    half = _second_half(r)
    return float(delta[half].max() / delta[~half].max())


def weight_growth(r: SimResult) -> float:
    """How much max ‖W‖_F rose over the second half, relative to how much it rose over the
    first: 0 when W has stopped, near 1 when it grows steadily, > 1 when it accelerates."""
    w = np.linalg.norm(r.W.reshape(len(r.t), 4), axis=1)
    half = _second_half(r)
    first = w[~half].max() - w[0]
    second = max(w[half].max() - w[~half].max(), 0.0)
    return float(second / first) if first > 0 else 0.0


def settling_time(r: SimResult, level: float) -> float:
    """First time after which ‖q - q*‖ stays below level."""
    above = np.nonzero(np.linalg.norm(r.tracking_error, axis=1) >= level)[0]
    return float(r.t[above[-1] + 1]) if len(above) else 0.0


def check_claims(results: Dict[str, SimResult], metrics: Dict[str, dict]) -> List[Claim]:
    m = metrics
    rms = {name: v["rms_tracking_error"] for name, v in m.items()}
    claims = []

    def claim(text, measure, value, threshold, holds):
        claims.append(Claim(text, measure, float(value), threshold, bool(holds)))

    ratio = rms["pd"] / rms["hybrid"]
    claim("the hybrid controller tracks far better than PD",
          "PD RMS tracking error / hybrid RMS tracking error (t >= 5 s)", ratio, ">= 100",
          ratio >= 100)
    ratio = rms["hybrid_no_learning"] / rms["hybrid"]
    claim("the neural network (on-line learning) improves tracking",
          "RMS tracking error with learning off / with learning on", ratio, "> 1", ratio > 1)
    ratio = m["sign"]["torque_variation"] / m["hybrid"]["torque_variation"]
    claim("the boundary layer removes the chattering of the sign law",
          "torque total variation over every tick, sign law / boundary layer", ratio, ">= 100",
          ratio >= 100)
    ratio = rms["hybrid"] / rms["sign"]
    claim("... while tracking stays close to the sign law's",
          "RMS tracking error, boundary layer / sign law", ratio, "<= 5", ratio <= 5)
    for name, label in (("pd_60s", "PD loop"), ("hybrid_60s", "hybrid loop")):
        g = error_growth(results[name])
        claim(f"the identification error stays bounded ({label}, 60 s)",
              "max ‖Δ‖ over 30-60 s / over 0-30 s", g, "<= 1", g <= 1)
    for name, label in (("pd_60s", "PD loop"), ("hybrid_60s", "hybrid loop")):
        g = weight_growth(results[name])
        claim(f"the weights stay bounded ({label}, 60 s, printed law): they drift, slowing",
              "rise of max ‖W‖_F over 30-60 s / rise over 0-30 s", g, "<= 0.25", g <= 0.25)
    g = weight_growth(results["hybrid_leakage_60s"])
    claim("beyond the paper: with σ-modification (σ_w = 0.01) the weights stop drifting",
          "rise of max ‖W‖_F over 30-60 s / rise over 0-30 s", g, "<= 0.01", g <= 0.01)
    ts = settling_time(results["hybrid"], 0.1 * rms["pd"])
    claim("no training phase is needed",
          "time until the hybrid error, from W(0) = ones, stays below 10% of PD's RMS error [s]",
          ts, "<= 5", ts <= 5)
    return claims


def figures(results: Dict[str, SimResult], out: Path) -> List[Path]:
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

    # torque over a short window: the sign law switches at the control rate, the layer does not
    fig, ax = plotting.new_figure(2, 1, size=(8, 6))
    panels = ((ax[0], hybrid, "boundary layer, eq. (35)"), (ax[1], sign, "sign law, eq. (34)"))
    for a, r, label in panels:
        w = (r.t >= 10.0) & (r.t < 10.2)
        a.plot(r.t[w], r.tau[w, 0], lw=0.8, label="τ1")
        a.plot(r.t[w], r.tau[w, 1], lw=0.8, label="τ2")
        a.set_title(f"{label}: torque variation {r.torque_variation:.3g} N m over 20 s")
        a.set_xlabel("t [s]")
        a.set_ylabel("τ [N m]")
        a.grid(alpha=0.3)
        a.legend(loc="upper right", fontsize=8)
    save(fig, "compare_boundary_vs_sign.png")
    return written


def report(
    metrics: Dict[str, dict], claims: List[Claim], written: List[Path], seconds: float
) -> str:
    cols = ("rms_tracking_error", "max_tracking_error", "rms_identification_error",
            "peak_torque", "torque_variation", "max_weight_norm", "diverged")
    lines = [
        "# neurocore: the paper reproduced",
        "",
        f"neurocore {_core.__version__}, {platform.machine()}, Python {platform.python_version()}; "
        f"all scenarios dt = 1e-4 s (10 kHz), RK4 plant. Wall time {seconds:.1f} s.",
        "",
        "## Claims",
        "",
    ]
    lines += markdown_table(
        ("paper's claim", "measured as", "value", "needs", "holds"),
        [(c.text, c.measure, c.value, c.threshold, "yes" if c.holds else "**no**")
         for c in claims])
    lines += ["", "## Metrics", "",
              "Tracking and identification errors over t >= 5 s (Euclidean over the joints, rad "
              "and rad/s); peak torque [N m]; torque variation Σ|τ_k - τ_(k-1)| over every tick.",
              ""]
    lines += markdown_table(("scenario", "duration [s]") + cols,
                                   [(name, m["duration"]) + tuple(m[c] for c in cols)
                                    for name, m in metrics.items()])
    lines += ["", "## Figures", ""] + [f"- [{p.name}]({p.name})" for p in written]
    return "\n".join(lines) + "\n"


def reproduce(out: Path, verbose: bool = True) -> Dict[str, object]:
    """Run every scenario, write figures, metrics.json and report.md into ``out``."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    results = {}
    for name, make in SCENARIOS.items():
        results[name] = simulate(make())
        if verbose:
            print(f"  ran {name:<24} {results[name].wall_seconds * 1e3:7.1f} ms in C++")
    metrics = {}
    for name, r in results.items():
        metrics[name] = r.metrics()
        metrics[name]["duration"] = r.scenario.sim.duration
    claims = check_claims(results, metrics)
    written = figures(results, out)
    seconds = time.perf_counter() - start
    summary = {
        "version": _core.__version__,
        "scenarios": metrics,
        "claims": [c.__dict__ for c in claims],
        "all_claims_hold": all(c.holds for c in claims),
    }
    (out / "metrics.json").write_text(json.dumps(summary, indent=2) + "\n")
    (out / "report.md").write_text(report(metrics, claims, written, seconds))
    if verbose:
        for c in claims:
            verdict = "ok" if c.holds else "FAILS"
            print(f"  [{verdict}] {c.text}: {c.value:.3g} (needs {c.threshold})")
        print(f"wrote {len(written)} figures, metrics.json and report.md to {out.resolve()}")
    return summary
