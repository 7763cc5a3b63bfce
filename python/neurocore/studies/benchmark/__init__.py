"""A benchmark with a fair reading (issue 19): seven controllers on three arms under five
conditions, every controller tuned with the same budget (issue 26), and a plain reading of where the
paper's hybrid controller wins and where it loses, generated from the numbers.

**Controllers** (:data:`CONTROLLERS`): PD (eq. 36, no gravity term), PD + gravity, computed
torque, Slotine-Li (the three model-based baselines of docs/baselines.md), the paper's hybrid
with the model-based gain rule, the hybrid with a model-free gain rule, and the sliding-mode term
alone. The model-based baselines are built on a nominal model (``Scenario.model_errors``).

**Arms**: the paper's two-link arm (its sinusoid q* = (sin t, cos t), 20 s runs, metrics after
5 s), the UR5 and the Panda (Pinocchio; the robots study's reference, friction rule and effort
limits, 10 s runs, metrics after 2 s). Without Pinocchio the robots are skipped with a note.
Every run is at dt = 1e-4 s (RK4) and starts on the reference.

**Torque limits**, the same for every controller of an arm: the URDF effort limits (the UR5's,
the Panda's; for the two-link arm those of its shipped URDF, 100 N m per joint).

**Conditions** (:data:`CONDITIONS`), each a truth and what the model-based controllers believe:

- ``exact``: the truth is the nominal arm and the model is exact;
- ``masses +20 %``: the truth's link masses and inertias are 1.2 times the nominal arm's, the
  model keeps the nominal ones (``ModelErrors(mass_scale=1/1.2)``);
- ``payload``: the truth carries a point mass at the tip, 0.5 kg (two-link) or 1 kg (UR5,
  Panda), the model does not (``ModelErrors(payload_known=False)``);
- ``noise``: measurement noise, σ_q = 1e-3 rad and σ_q' = 1e-2 rad/s per joint;
- ``disturbance``: a torque of 5 % of each joint's limit as a sine at 3 rad/s, plus a step of
  10 % of the limit from half-way through the run.

**Draws** (:data:`DRAWS`, :func:`draw_factors`, :func:`draw_truths`): every cell (arm,
condition, controller) runs on 5 draws of the arm: draw 0 the nominal arm, the others with its
link masses and inertias times U(0.9, 1.1), its friction times 2^U(-1, 1) and the payload
condition's mass times U(0.5, 1.5), each with its own noise seed SEED + draw; the drawn arm is
what the model-based controllers know, the conditions put their error on top of it. Every
controller of an arm sees the same draws. A row is the median over the draws with the RMS
error's quartiles (:func:`aggregate`); the reading (:func:`reading`) calls one controller
better than another only where their interquartile ranges separate (:func:`beats`), a tie
otherwise, and gives absolute errors.

**Fair tuning** (:mod:`neurocore.studies.benchmark.tuning`, :func:`run_tuning`): every
controller gets the same :data:`BUDGET` = 43 runs on the ``exact`` condition of the nominal
arm, each lasting at least one period of the reference (2π s) after its settle time
(:data:`TUNE_DURATION`, :data:`TUNE_SETTLE`): a 5 x 5 grid of log-spaced factors 10^-1 .. 10^1
(:data:`COARSE`, half a decade apart) on its two main gains around a starting rule, then two 3
x 3 stages around the best point so far (:func:`next_exponents`), each refining a gain (half
the spacing) where that point lies inside the explored range and extending the range by 1.5
decades where it lies on an edge; Slotine-Li's third stage is its adaptation gain Γ instead
(nine factors 10^-2 .. 10^2 on Γ = 10 I, :data:`GAMMA_EXPONENTS`). The score is the RMS
tracking error after the settle time among the runs that meet the torque-use constraint
(:func:`eligible`: torque clipped on at most 1 % of the ticks, a torque variation of at most 10
times the largest torque limit per second); diverged runs rank last. The best point
(:func:`tune`) is frozen for every condition and draw; a gain still on the edge of its explored
range is flagged (:func:`tuning_choices`). The starting rules, with ω = 10 rad/s the
closed-loop bandwidth and m = λmax(M(q_nom)) the heaviest inertia of the nominal model at the
reference's centre (ω lowered, as the robots study does, where kd would exceed 1 / (dt sup
λmax(M⁻¹))):

- PD and PD + gravity: (kp, kd) = (ω² m, 2 ω m), critically damped at ω on the heaviest inertia;
- computed torque: (kp, kd) = (ω², 2 ω), the exact-model error dynamics e'' + kd e' + kp e = 0;
- Slotine-Li: (Λ, K) = (ω, ω m), so that s = e' + Λ e decays at K / m = ω and e follows s at Λ
  = ω; the adaptation gain Γ = 10 I (:data:`SLOTINE_GAMMA`), tuned in stage 3;
- hybrid, model-based rule: (k, δ) of the robots study's rule
  (:func:`neurocore.studies.robots.design`): k = 2 λmax(Pc) sup ‖d‖ (Theorem 2, d the torque
  the sliding term must supply along the reference, from the exact inverse dynamics) and
  δ = max(0.1, 2 δ_dt);
- hybrid, model-free rule (:func:`model_free_gains`): the sliding term gets half of each
  joint's torque limit and nothing else is assumed: Qc = diag(τmax_max / τmax_i), so
  Pc = Qc / (2 a) with the identifier's A = −a I, and k = ½ τmax_max / (2 a), which makes u2's
  bound k (Pc⁻¹)_ii = ½ τmax_i on every joint; δ = 0.1 (the paper's). Theorem 2 needs
  k > λmax(Pc) sup ‖d‖, a bound no model-free rule knows; the largest k the actuators can
  deliver is the best any rule can do, and half of it leaves the other half of the limit to u1
  (the reference's feed-forward and the neural term), so that u1 + u2 is rarely clipped;
- sliding only: the model-free rule's (k, δ, Qc) (it has no model either).

A, Λ and Qc of the hybrid family are the paper's (A = −2 I, Λ = I, Qc = I), except the
model-free rule's Qc above.

**Metrics** per run (:func:`measure`, after the settle time unless said): RMS tracking error
per joint and its norm sqrt(mean ‖e‖²), peak abs(τ_i) (over the run) and its ratio to the limit,
the torque's total variation per second Σ_t Σ_i abs(τ_i,k − τ_i,k−1) / T over every tick, and
the switching frequency: sign changes of τ_i per second over every tick, the largest over the
joints, and the share of ticks whose torque the limits clipped (:func:`clipped_share`).
"""

from __future__ import annotations

from neurocore.studies import robots as robots_study
from neurocore.studies.benchmark.machine import machine
from neurocore.studies.benchmark.publishing import (
    README_END,
    README_START,
    TORQUE_USE,
    benchmark_study,
    publish,
    readme_headline,
    summary_block,
    update_readme,
    write_benchmark,
)
from neurocore.studies.benchmark.reading import beats, reading
from neurocore.studies.benchmark.running import (
    RUNS_LABEL,
    _row,  # noqa: F401 (the tests' numbers of a run)
    aggregate,
    clipped_share,
    measure,
    run_benchmark,
    run_tuning,
    scenario,
    tuning_choices,
    unavailable_arms,
)
from neurocore.studies.benchmark.setups import (
    ARM_NAMES,
    BANDWIDTH,
    CONDITIONS,
    CONTROLLERS,
    DISTURBANCE_FREQUENCY,
    DISTURBANCE_SINE,
    DISTURBANCE_STEP,
    DRAW_FRICTION,
    DRAW_MASS,
    DRAW_PAYLOAD,
    DRAWS,
    DT,
    DURATION,
    FREE_DELTA,
    LABELS,
    MASS_SCALE,
    MODEL_BASED,
    NOISE_STD_Q,
    NOISE_STD_QD,
    PAPER,
    PAYLOAD,
    QUICK,
    QUICK_MARK,
    REFERENCE_PERIOD,
    ROBOT_ARMS,
    SEED,
    SETTLE,
    SLOTINE_GAMMA,
    TORQUE_SHARE,
    TUNE_DURATION,
    TUNE_SETTLE,
    TUNING_CONDITION,
    ArmSetup,
    arm_setup,
    controller_config,
    draw_factors,
    draw_truths,
    heavier_urdf,
    model_errors,
    model_free_gains,
    start_gains,
    two_link_design,
    two_link_torque_limit,
)
from neurocore.studies.benchmark.tuning import (  # noqa: F401 (_score: the tests')
    BUDGET,
    COARSE,
    GAMMA_EXPONENTS,
    MAX_CLIPPED_SHARE,
    MAX_VARIATION_OVER_LIMIT,
    TUNING_LABEL,
    TUNING_LABELS,
    _score,
    best_rows,
    coarse_exponents,
    eligible,
    gains_at,
    grid,
    next_exponents,
    on_edge,
    tune,
)

__all__ = [
    "ARM_NAMES", "ArmSetup", "BANDWIDTH", "CONDITIONS", "CONTROLLERS", "DISTURBANCE_FREQUENCY",
    "DISTURBANCE_SINE", "DISTURBANCE_STEP", "DT", "DURATION", "FREE_DELTA", "LABELS",
    "MASS_SCALE", "MODEL_BASED", "NOISE_STD_Q", "NOISE_STD_QD", "PAPER", "PAYLOAD", "QUICK",
    "QUICK_MARK", "README_END", "README_START", "ROBOT_ARMS", "RUNS_LABEL", "SEED", "SETTLE",
    "SLOTINE_GAMMA", "TORQUE_SHARE", "TORQUE_USE", "TUNE_DURATION", "TUNE_SETTLE",
    "TUNING_CONDITION", "TUNING_LABEL", "arm_setup", "benchmark_study", "controller_config",
    "grid", "heavier_urdf", "machine", "measure", "model_errors", "model_free_gains", "publish",
    "reading", "readme_headline", "robots_study", "run_benchmark", "scenario", "start_gains",
    "summary_block", "tune", "two_link_design", "two_link_torque_limit", "unavailable_arms",
    "update_readme", "write_benchmark", "BUDGET", "COARSE", "GAMMA_EXPONENTS",
    "MAX_CLIPPED_SHARE", "MAX_VARIATION_OVER_LIMIT", "REFERENCE_PERIOD", "TUNING_LABELS",
    "best_rows", "clipped_share", "coarse_exponents", "eligible", "gains_at", "next_exponents",
    "on_edge", "run_tuning", "tuning_choices", "beats", "aggregate", "DRAW_FRICTION",
    "DRAW_MASS", "DRAW_PAYLOAD", "DRAWS", "draw_factors", "draw_truths",
]
