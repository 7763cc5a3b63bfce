"""The paper's experiments, run for real: one PNG per paper figure plus the long-horizon and
ablation figures, metrics.json, and report.md with the claims' verdicts (neurocore.claims) and
the findings. The runs, and which claim is judged on which, are :mod:`neurocore.reproduce_runs`
(its names are re-exported here)."""

from __future__ import annotations

import platform
import time
from pathlib import Path
from typing import Dict, List, Tuple

import numpy as np

from neurocore import _core, reproduce_figures
from neurocore.claims import Checked
from neurocore.report import fmt, json_text
from neurocore.reproduce_runs import (  # noqa: F401  (re-exported: their home before)
    ABLATION_LONG, ABLATION_LONGER, FROZEN, GAINS, K_VARIANTS, LEAKAGE, LONG, LONGER,
    OTHER_START, SCENARIOS, WARM_STARTS, verdicts, warm_start)
from neurocore.results import SimResult, simulate
from neurocore.robot_design import u2_bound  # the sliding term's bound, re-exported here

def saturation(r: SimResult) -> float:
    """Fraction of samples (t >= settle time) on which u2 sits at its bound k Pc⁻¹ on some
    joint, i.e. Δ* is outside the boundary layer."""
    c = r.scenario.controller
    bound = u2_bound(c.k, _core.HybridController(c).Pc)
    after = r.t >= r.scenario.settle_time
    return float(np.mean(np.any(np.abs(r.u2[after]) >= bound * (1 - 1e-12), axis=1)))


def regressor_gap(r: SimResult) -> Tuple[np.ndarray, float]:
    """W (σ(q̄) - σ(x̂)) over t >= settle time: how far apart the two readings of u1's neural term
    are along the run (the identifier's own σ of the hybrid config). Returns its RMS per joint
    [N m] and the fraction of samples on which it exceeds u2's bound k Pc⁻¹ on some joint."""
    c = r.scenario.controller
    bound = u2_bound(c.k, _core.HybridController(c).Pc)
    sigma = _core.DnnIdentifier(c.identifier).sigma
    after = np.flatnonzero(r.t >= r.scenario.settle_time)
    gap = np.array([r.W[i] @ (sigma(r.qbar[i]) - sigma(r.xhat[i])) for i in after])
    return (np.sqrt(np.mean(gap**2, axis=0)),
            float(np.mean(np.any(np.abs(gap) > bound, axis=1))))


def structures_over_k(results: Dict[str, SimResult]) -> List[Dict[str, object]]:
    """One row per k of GAINS: {"k", "rms": {variant: RMS tracking error [rad]},
    "saturated": {variant: saturation()}} over the K_VARIANTS, and for the series-parallel run
    with σ(x̂) in u1 the regressor_gap(): "gap_rms" per joint [N m], "gap_above_bound"."""
    rows = []
    for k in GAINS:
        runs = {v: results[f"hybrid_{v}_k{k:g}"] for v, *_ in K_VARIANTS}
        gap_rms, above = regressor_gap(runs["series_parallel_u1_xhat"])
        rows.append({"k": k,
                     "rms": {v: float(r.metrics()["rms_tracking_error"]) for v, r in runs.items()},
                     "saturated": {v: saturation(r) for v, r in runs.items()},
                     "gap_rms": [float(g) for g in gap_rms], "gap_above_bound": above})
    return rows


def identification_bias(r: SimResult) -> np.ndarray:
    """Mean of Δ = x̂ - q̄ per joint over t >= settle time [rad/s]: a systematic offset."""
    after = r.t >= r.scenario.settle_time
    return r.identification_error[after].mean(axis=0)


def unit_gain_bias(duration: float = 20.0, settle: float = 5.0, nu: float = 0.4) -> np.ndarray:
    """The identification experiment (paper PD loop, the parallel DNN observing with u = τ) on
    a plant whose torque enters with unit gain, q'' = τ - ν q', instead of the arm's M(q)⁻¹.
    The plant is two lines of Python on purpose: it is the check, not the product. Returns the
    mean Δ per joint over t >= settle [rad/s]."""
    dt = 1e-4
    pd, ident = _core.PDController(), _core.DnnIdentifier()
    reference = _core.SinusoidReference.paper()
    q, qd = [0.0, 0.0], [3.14, 0.6]
    inputs, tau = np.zeros(11), np.zeros(2)
    inputs[10] = dt
    total, count = np.zeros(2), 0
    for k in range(int(round(duration / dt))):
        s = reference.sample(k * dt)
        inputs[:4] = q + qd
        inputs[4:6], inputs[6:8], inputs[8:10] = s.q, s.qd, s.qdd
        pd.step_buffer(inputs, tau)
        ident.step(q, qd, tau, dt)
        if k * dt >= settle:
            total += ident.error
            count += 1
        qd = [qd[i] + dt * (tau[i] - nu * qd[i]) for i in range(2)]  # semi-implicit Euler
        q = [q[i] + dt * qd[i] for i in range(2)]
    return total / count


METRIC_COLUMNS = ("rms_tracking_error", "rms_tracking_error_per_joint", "max_tracking_error",
                  "rms_identification_error", "rms_identification_error_per_joint",
                  "peak_torque", "torque_variation", "switching_frequency", "max_weight_norm",
                  "max_weight_element", "diverged")

DEFINITIONS = """\
Over the logged samples t_k >= t_s (settle time, 5 s), with e = q - q* and Δ = x̂ - q̄
(full definitions: docs/theory.md, section 8):

- `rms_tracking_error` = sqrt(mean_k ‖e_k‖²), the Euclidean norm over both joints [rad];
  `rms_tracking_error_per_joint` = (sqrt(mean_k e_k1²), sqrt(mean_k e_k2²)). The norm is
  sqrt(rms_1² + rms_2²), √2 times the pooled per-joint RMS most papers quote.
- `max_tracking_error` = max_k ‖e_k‖ [rad]; identification errors likewise with Δ [rad/s].
- `peak_torque` = max |τ_i| over the logged samples [N m]; `torque_variation` =
  Σ_k Σ_i |τ_i(t_k) - τ_i(t_k-1)| over every tick [N m]; `switching_frequency` = sign changes
  of τ_i per second over every tick, per joint [Hz].
- `max_weight_norm` = max_k ‖W_k‖_F (Frobenius), `max_weight_element` = max_k max_ij |W_ij|
  [rad/s²] (σ is dimensionless)."""


Claims = List[Checked]


def claims_table(found: Claims) -> List[str]:
    """The claims as report.md prints them: one row per claim with its verdict and the same
    claim on its ablation (or control)."""
    lines = ["| claim | measured as | value | needs | holds | on its ablation | note |",
             "|---|---|---|---|---|---|---|"]
    for c in found:
        v, ablated = c.verdict, c.ablation
        cell = {"yes": "yes", "no": "**no**", "not shown": "**not shown**"}[v.outcome]
        shown = ablated.outcome if c.flips else f"**{ablated.outcome}** (must be {c.expected})"
        lines.append(f"| {v.claim} | {v.measured} | {v.value_text} | {v.needs} | {cell} | "
                     f"{c.run}: {ablated.text}, {shown} | {v.note} |")
    return lines


def claim_summary(c: Checked) -> Dict[str, object]:
    """One claim in metrics.json: the verdict's fields, and its ablation's under "ablation"
    (with "run", what it is, and "expected", the outcome it must have)."""
    d = c.verdict.as_dict()
    d["ablation"] = {**c.ablation.as_dict(), "run": c.run, "expected": c.expected,
                     "flips": c.flips}
    return d


def report(metrics: Dict[str, dict], found: Claims, findings: Dict[str, object],
           written: List[Path], seconds: float) -> str:
    lines = [
        "# neurocore: the paper reproduced",
        "",
        f"neurocore {_core.__version__}, {platform.machine()}, Python {platform.python_version()}; "
        f"all scenarios dt = 1e-4 s (10 kHz), RK4 plant. Wall time {seconds:.1f} s.",
        "",
        "## Claims",
        "",
        "Each verdict can fail: \"no\" means the measurement does not show the claim, \"not "
        "shown\" that its two horizons disagree. Each claim is measured again on its "
        "ablation, a different run without the ingredient the claim is about, where it must "
        "come out \"no\"; the printed law's weights, which already come out \"no\", are "
        "measured on a control, a run with W frozen, where they must come out \"yes\". The "
        "two horizons of a boundedness claim are two runs from two starts.",
        "",
    ]
    lines += claims_table(found)
    verdicts_ = [c.verdict for c in found]
    for outcome, text in (("no", "Not supported by the measurement"),
                          ("not shown", "Not shown (the horizons disagree)")):
        listed = [v.claim for v in verdicts_ if v.outcome == outcome]
        if listed:
            lines += ["", f"{text}: " + "; ".join(listed) + "."]
    stuck = [c.verdict.claim for c in found if not c.flips]
    if stuck:
        lines += ["", "Not shown to be able to fail (the ablation came out as the claim did): "
                  + "; ".join(stuck) + "."]
    b, u = findings["bias_arm"], findings["bias_unit_gain"]
    lines += [
        "", "## Findings", "",
        "### Identification bias under PD (Figs. 2-3)", "",
        f"Mean Δ = x̂ - q̄ over t >= 5 s: ({b[0]:.3g}, {b[1]:.3g}) rad/s on the arm. The "
        "network's input u = τ enters x̂' with unit gain while the arm's torque enters q̄' "
        "through M(q)⁻¹. Check: the same loop on a plant whose torque enters with unit gain "
        f"(q'' = τ - ν q') gives ({u[0]:.3g}, {u[1]:.3g}) rad/s.", "",
        "### Parallel against series-parallel structure over the sliding gain k", "",
        "RMS tracking error [rad] and the fraction of samples where u2 sits at its bound "
        "k Pc⁻¹ (Δ* outside the boundary layer). The series-parallel structure runs with both "
        "readings of u1's neural term (`HybridConfig.u1_regressor`): W σ(q̄), the identifier's "
        "own regressor (the default), and W σ(x̂), the control law as printed. The last two "
        "columns are the difference of the two, W (σ(q̄) - σ(x̂)), along the σ(x̂) run: its RMS "
        "per joint and the fraction of samples on which it exceeds u2's bound on some joint.",
        "",
        "| k | parallel RMS | series-parallel RMS, σ(q̄) in u1 | series-parallel RMS, σ(x̂) in "
        "u1 | σ(q̄) / parallel | σ(x̂) / σ(q̄) | saturated: parallel, σ(q̄), σ(x̂) | "
        "W (σ(q̄) - σ(x̂)) RMS [N m] | above u2's bound |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for row in findings["structures"]:
        rms, sat = row["rms"], row["saturated"]
        p, s, x = rms["parallel"], rms["series_parallel"], rms["series_parallel_u1_xhat"]
        g = row["gap_rms"]
        lines.append(
            f"| {row['k']:g} | {p:.3g} | {s:.3g} | {x:.3g} | {s / p:.3g} | {x / s:.3g} | "
            f"{sat['parallel']:.2f}, {sat['series_parallel']:.2f}, "
            f"{sat['series_parallel_u1_xhat']:.2f} | {g[0]:.3g}, {g[1]:.3g} | "
            f"{row['gap_above_bound']:.2f} |")
    ident = {v: [metrics[f"hybrid_{v}_k{k:g}"]["rms_identification_error"] for k in GAINS]
             for v in ("parallel", "series_parallel")}
    lines += [
        "", "W σ(q̄) is what enters the series-parallel identifier's model and learning law, "
        "W σ(x̂) enters neither, and the series-parallel x̂ stays far from q̄ (RMS ‖Δ‖ "
        f"{min(ident['series_parallel']):.3g}-{max(ident['series_parallel']):.3g} rad/s over "
        f"these runs, against {min(ident['parallel']):.3g}-{max(ident['parallel']):.3g} for the "
        "parallel structure). With σ(x̂) in u1, Δ*' = A Δ* + u2 + d keeps W (σ(q̄) - σ(x̂)) in "
        "the mismatch d. u2 covers it only where its bound k Pc⁻¹ exceeds it (compare the "
        "saturated fraction of the σ(x̂) run with the last column); inside the boundary layer the "
        "larger d still leaves a larger Δ*.",
    ]
    lines += ["", "## Metrics", "", DEFINITIONS, "",
              "| scenario | duration [s] | " + " | ".join(METRIC_COLUMNS) + " |",
              "|---|---|" + "---|" * len(METRIC_COLUMNS)]
    for name, m in metrics.items():
        cells = " | ".join(fmt(m[c]) for c in METRIC_COLUMNS)
        lines.append(f"| {name} | {m['duration']:g} | {cells} |")
    lines += ["", "## Figures", ""] + [f"- [{p.name}]({p.name})" for p in written]
    return "\n".join(lines) + "\n"


def reproduce(out: Path, verbose: bool = True) -> Dict[str, object]:
    """Run every scenario, write figures, metrics.json and report.md into ``out``, and each
    scenario that ran as ``out/scenarios/NAME.toml`` (:meth:`Scenario.from_toml` reads it)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    results = {}
    makers = [(name, make) for name, make in SCENARIOS.items()]
    makers += [(name, lambda n=name: warm_start(n, results[WARM_STARTS[n]]))
               for name in WARM_STARTS]
    for name, make in makers:
        results[name] = simulate(make())
        if verbose:
            print(f"  ran {name:<32} {results[name].wall_seconds * 1e3:7.1f} ms in C++")
    metrics = {}
    for name, r in results.items():
        metrics[name] = r.metrics()
        metrics[name]["duration"] = r.scenario.sim.duration
    found = verdicts(results)
    findings = {
        "bias_arm": [float(v) for v in identification_bias(results["pd"])],
        "bias_unit_gain": [float(v) for v in unit_gain_bias()],
        "structures": structures_over_k(results),
    }
    written = reproduce_figures.figures(results, out, GAINS, K_VARIANTS, LONGER)
    seconds = time.perf_counter() - start
    summary = {
        "version": _core.__version__,
        "scenarios": metrics,
        "claims": [claim_summary(c) for c in found],
        "all_claims_hold": all(c.verdict.holds for c in found),
        "findings": findings,
    }
    (out / "metrics.json").write_text(json_text(summary) + "\n")  # NaN, inf: null
    # what ran, rerunnable: neurocore simulate --config out/scenarios/NAME.toml
    (out / "scenarios").mkdir(exist_ok=True)
    for name, r in results.items():
        r.scenario.to_toml(out / "scenarios" / f"{name}.toml")
    (out / "report.md").write_text(report(metrics, found, findings, written, seconds))
    if verbose:
        for c in found:
            v = c.verdict
            print(f"  [{v.outcome}] {v.claim}: {v.text} (needs {v.needs}); on its ablation "
                  f"{c.ablation.text}, {c.ablation.outcome} (must be {c.expected})")
        # not out's path: the command line gives a staging folder that is gone once it returns
        print(f"wrote {len(written)} figures, metrics.json and report.md")
    return summary
