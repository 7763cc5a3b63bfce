"""What the paper's reproduction runs, and what it judges on those runs: every scenario of
`neurocore reproduce` by name (the paper's Section IV, the long runs of the boundedness
claims, each claim's ablation), the runs that start from another run's weights, and
:func:`verdicts`, each claim of :mod:`neurocore.claims` on its runs and on its ablation.
:mod:`neurocore.reproduce` runs them and writes the report."""

from __future__ import annotations

import dataclasses
from typing import Callable, Dict, List, Tuple

import numpy as np

from neurocore import _core, claims
from neurocore.claims import Checked
from neurocore.results import SimResult
from neurocore.scenario import Scenario

#: the horizons of the boundedness claims [s]: LONG, and LONG × 5 to confirm its trend (at
#: log_every = 1000; the longer one is most of the reproduction's time)
LONG = 600.0
LONGER = 5 * LONG
#: the horizons of the boundedness claims' ablations [s]: what the ablation should show (a
#: level out of range, a growth) needs no 600 s run to show it
ABLATION_LONG = 120.0
ABLATION_LONGER = 5 * ABLATION_LONG
#: where the shorter run of every pair of horizons starts: at rest at q = (1, -1) rad, away
#: from the reference's start and from the paper's (q(0) = (0, 0), q'(0) = (3.14, 0.6) rad/s),
#: where the longer run starts. Two horizons of one start would be one trajectory, the shorter
#: a prefix of the longer; two starts make them two runs that confirm each other.
OTHER_START = {"q0": (1.0, -1.0), "qd0": (0.0, 0.0)}
#: the sliding-mode gains over which the identifier structures are compared
GAINS = (5.0, 10.0, 20.0, 40.0, 80.0)
#: the hybrid loops compared over GAINS: name (scenario hybrid_NAME_kK), identifier structure,
#: HybridConfig.u1_regressor and a label. The series-parallel structure runs with both u1
#: regressors: σ(q̄), its own (the default), and σ(x̂), the control law as printed.
K_VARIANTS = (
    ("parallel", "parallel", "identifier", "parallel"),
    ("series_parallel", "series_parallel", "identifier", "series-parallel, u1 with σ(q̄)"),
    ("series_parallel_u1_xhat", "series_parallel", "xhat", "series-parallel, u1 with σ(x̂)"),
)
#: the σ-modification's leakage σ_w of the claim "beyond the paper"
LEAKAGE = 0.01


def _with_leakage(scenario: Scenario, leakage: float) -> Scenario:
    scenario.controller.identifier.leakage = leakage  # σ_w of the σ-modification
    return scenario


def _with_u1_regressor(scenario: Scenario, regressor: str) -> Scenario:
    scenario.controller.u1_regressor = _core.U1Regressor.__members__[regressor]
    return scenario


def _with_learning_gain(scenario: Scenario, gain: float) -> Scenario:
    scenario.controller.identifier.K_bar = gain * np.eye(2)  # K̄, the learning gain
    return scenario


def _long(kind: str, name: str, duration: float, **kw) -> Scenario:
    return Scenario.paper(kind, duration=duration, log_every=1000, name=name, **kw)


def _horizons(prefix: str, make: Callable[..., Scenario],
              horizons: Tuple[float, float] = (LONG, LONGER)) -> Dict[str, Callable[[], Scenario]]:
    """PREFIX_600s and PREFIX_3000s (or the horizons given): the loop ``make(name, duration,
    **start)`` on both horizons, the shorter from OTHER_START, the longer from the paper's
    start."""
    short, long = (f"{prefix}_{h:g}s" for h in horizons)
    return {short: lambda: make(short, horizons[0], **OTHER_START),
            long: lambda: make(long, horizons[1])}


_ABLATION = (ABLATION_LONG, ABLATION_LONGER)

#: Every scenario of the reproduction, by name (the paper's Section IV, the long runs of the
#: boundedness claims, and each claim's ablation). hybrid and sign log every tick: their torque
#: is plotted tick by tick.
SCENARIOS: Dict[str, Callable[[], Scenario]] = {
    "pd": lambda: Scenario.paper("pd"),
    "hybrid": lambda: Scenario.paper("hybrid", log_every=1),
    "hybrid_no_learning": lambda: Scenario.paper(
        "hybrid", learning=False, name="hybrid_no_learning"
    ),
    "sign": lambda: Scenario.paper("sign", log_every=1),
    "hybrid_series_parallel": lambda: Scenario.paper(
        "hybrid", structure="series_parallel", name="hybrid_series_parallel"
    ),
    # the ablations of the 20 s claims
    "feedforward_only": lambda: Scenario.paper(
        "sliding", learning=False, k=0.0, name="feedforward_only"
    ),
    "hybrid_slow_learning": lambda: _with_learning_gain(
        Scenario.paper("hybrid", name="hybrid_slow_learning"), 0.1
    ),
    "hybrid_thin_layer": lambda: Scenario.paper("hybrid", delta=1e-3, name="hybrid_thin_layer"),
    "hybrid_wide_layer": lambda: Scenario.paper("hybrid", delta=10.0, name="hybrid_wide_layer"),
    **_horizons("pd", lambda n, h, **s: _long("pd", n, h, **s)),
    **_horizons("hybrid", lambda n, h, **s: _long("hybrid", n, h, **s)),
    **_horizons("hybrid_leakage",
                lambda n, h, **s: _with_leakage(_long("hybrid", n, h, **s), LEAKAGE)),
    # the ablations of the boundedness claims, one change each: learning off (W frozen at W(0);
    # the controls of the printed law's weights too), the printed law's σ_w = 0
    **_horizons("pd_no_learning", lambda n, h, **s: _long("pd", n, h, learning=False, **s),
                _ABLATION),
    **_horizons("hybrid_no_learning",
                lambda n, h, **s: _long("hybrid", n, h, learning=False, **s), _ABLATION),
    **_horizons("hybrid_no_leakage",
                lambda n, h, **s: _with_leakage(_long("hybrid", n, h, **s), 0.0), _ABLATION),
}
for _k in GAINS:
    for _variant, _structure, _regressor, _ in K_VARIANTS:
        _name = f"hybrid_{_variant}_k{_k:g}"
        SCENARIOS[_name] = (lambda k=_k, st=_structure, u1=_regressor, n=_name: _with_u1_regressor(
            Scenario.paper("hybrid", k=k, structure=st, name=n), u1))

#: Scenarios that start from the weights another one ended with: name -> that run's name. The
#: "no training phase" claim compares a loop learning from W(0) = ones with the same loop
#: started from what it learned; the learning claim's ablation runs that loop from what it
#: learned with learning on and off (FROZEN).
WARM_STARTS: Dict[str, str] = {
    "hybrid_trained": "hybrid",
    "hybrid_trained_no_learning": "hybrid",
    "hybrid_slow_learning_trained": "hybrid_slow_learning",
}
#: the warm starts that run with learning off: W stays at the weights they start from
FROZEN = ("hybrid_trained_no_learning",)


def warm_start(name: str, learned: SimResult) -> Scenario:
    """Scenario ``name`` of WARM_STARTS: its source scenario, started from W at the end of
    ``learned`` (the source's run), with learning off for those of FROZEN."""
    scenario = SCENARIOS[WARM_STARTS[name]]()
    scenario.name = name
    scenario.controller.identifier.W0 = np.array(learned.W[-1])
    if name in FROZEN:
        scenario.controller.learning = False
    return scenario


def _two(r: Dict[str, SimResult], prefix: str, horizons=(LONG, LONGER)) -> List[SimResult]:
    return [r[f"{prefix}_{h:g}s"] for h in horizons]


def verdicts(results: Dict[str, SimResult]) -> List[Checked]:
    """Each claim's verdict with the same claim on its ablation (or, for the printed law's
    weights, which come out "no", on its control), ``results``: every run by name."""
    r = results
    found = [
        Checked(claims.hybrid_beats_pd(r["pd"], r["hybrid"]),
                claims.hybrid_beats_pd(r["pd"], r["feedforward_only"]),
                "no neural term, no learning, k = 0: the feedforward φ - A x* alone"),
        Checked(claims.learning_improves_tracking(r["hybrid"], r["hybrid_no_learning"]),
                claims.learning_improves_tracking(r["hybrid_trained"],
                                                  r["hybrid_trained_no_learning"]),
                "learning on against off from the weights the run learned, W(0) = W(20 s), "
                "where little is left to learn"),
        Checked(claims.no_training_phase(r["hybrid"], r["hybrid_trained"], r["pd"]),
                claims.no_training_phase(r["hybrid_slow_learning"],
                                         r["hybrid_slow_learning_trained"], r["pd"]),
                "a slow learning gain, K̄ = 0.1 I instead of 10 I"),
        Checked(claims.boundary_layer_removes_chattering(r["hybrid"], r["sign"]),
                claims.boundary_layer_removes_chattering(r["hybrid_thin_layer"], r["sign"]),
                "a boundary layer 100 times thinner, δ = 0.001"),
        Checked(claims.layer_tracks_like_sign(r["hybrid"], r["sign"]),
                claims.layer_tracks_like_sign(r["hybrid_wide_layer"], r["sign"]),
                "a boundary layer 100 times wider, δ = 10"),
    ]
    span = f"{ABLATION_LONG:g} s and {ABLATION_LONGER:g} s"
    for prefix, label in (("pd", "PD loop"), ("hybrid", "hybrid loop")):
        found.append(Checked(
            claims.identification_error_bounded(_two(r, prefix), label),
            claims.identification_error_bounded(_two(r, f"{prefix}_no_learning", _ABLATION),
                                                label),
            f"learning off, W frozen at W(0), on the paper's reference ({span})"))
    for prefix, label in (("pd", "PD loop"), ("hybrid", "hybrid loop")):
        label = f"{label}, printed law"
        found.append(Checked(
            claims.weights_bounded(_two(r, prefix), label),
            claims.weights_bounded(_two(r, f"{prefix}_no_learning", _ABLATION), label),
            f"a control: learning off, W frozen at W(0) ({span})", expected="yes"))
    label = f"hybrid loop, σ-modification σ_w = {LEAKAGE:g}"
    leak = claims.weights_bounded(_two(r, "hybrid_leakage"), label)
    printed = claims.weights_bounded(_two(r, "hybrid_no_leakage", _ABLATION), label)
    found.append(Checked(
        dataclasses.replace(leak, claim="beyond the paper: " + leak.claim),
        dataclasses.replace(printed, claim="beyond the paper: " + printed.claim),
        f"the printed law, σ_w = 0 ({span})"))
    for c in found:
        if c.ablation.claim != c.verdict.claim:
            raise AssertionError(f"{c.ablation.claim} is not the ablation of {c.verdict.claim}")
    return found
