"""A benchmark with a fair reading (issues 19, 26, 28, 31): every controller on three arms under
nine conditions, every controller tuned with the same budget, and a plain reading of where the
paper's hybrid controller wins and where it loses, generated from the numbers. The method in
full: docs/benchmark.md.

**Columns** (:func:`columns`): the registry's (each kind's ``benchmark`` entries,
:mod:`neurocore.benchmark_entries`: PD, the paper's hybrid with the model-based gain rule
(:data:`PAPER`), the hybrid with a model-free rule, the sliding term alone, PD + gravity, PID +
gravity, computed torque, Slotine-Li), then the users' (``factories``, ``neurocore study
benchmark --controller package.module:make``: :mod:`neurocore.studies.benchmark.factories`).
The model-based ones are built on a nominal model (``Scenario.model_errors``).

**Arms** (:mod:`neurocore.studies.benchmark.arms`): the paper's two-link arm (its sinusoid, 20 s
runs, metrics after 5 s), the UR5 and the Panda (Pinocchio; the robots study's reference,
friction rule and effort limits, 8.5 s runs, metrics after 2 s), at dt = 1e-4 s (RK4) from on
the reference, with the URDF effort limits as every controller's torque limits.

**Conditions** (:data:`CONDITIONS`, :func:`truth_factors`, :func:`model_errors`): ``exact``,
``masses +20 %``, ``payload``, ``friction x2``, ``noise``, ``disturbance`` (sized from each
joint's peak reference torque, :attr:`ArmSetup.reference_torque`), ``combined`` (the three
model errors and the noise at once), ``actuator`` (1 kHz control over the 10 kHz plant, a
200 Hz torque lag, a 17-bit encoder with finite-difference velocities) and ``point-to-point``
(the exact arm on a second reference, :meth:`ArmSetup.reference_for`: minimum-jerk moves
between the ends of each joint's swing, with holds).

**Draws** (:data:`DRAWS`, :func:`draw_factors`, :func:`draw_truths`): every cell runs on draws
of the arm (masses, friction, payload and noise seed drawn); a row is the median over them with
the RMS error's quartiles (:func:`aggregate`), and the reading (:func:`reading`) calls one
controller better than another only where their interquartile ranges separate (:func:`beats`).

**Fair tuning** (:mod:`neurocore.studies.benchmark.tuning`, :func:`run_tuning`): :data:`BUDGET`
= 43 runs per controller on :data:`TUNING_CONDITION` (the exact model under the measurement
noise), each at least one period of the reference after its settle time: a 5 x 5 log grid over
each main gain's range (its registry entry's: 10^-1 .. 10^1, computed torque's kp 10^-2 ..
10^2), then two 3 x 3 stages that refine or extend it (:func:`next_exponents`), Slotine-Li's
third on Γ. The score is the RMS error among the runs that meet the torque-use constraint
(:func:`eligible`); diverged runs and runs lost above :data:`LOST_RMS` rank last, and the table
shows a lost run "diverged" (:func:`lost`). The best point is frozen for every condition and
draw; a gain on the edge of its explored range is flagged (:func:`tuning_choices`).

**Metrics** per run (:func:`measure`): RMS tracking error per joint and its norm, peak abs(τ_i)
and its ratio to the limit, the torque's total variation per second, the switching frequency and
the share of ticks clipped (:func:`clipped_share`).
"""

from __future__ import annotations

from neurocore.studies import robots as robots_study
from neurocore.studies.benchmark import factories
from neurocore.studies.benchmark.arms import (
    arm_setup,
    draw_factors,
    draw_truths,
    heavier_urdf,
    reference_torque,
    sliding_reach,
    truth_factors,
    two_link_design,
    two_link_torque_limit,
)
from neurocore.studies.benchmark.machine import machine
from neurocore.studies.benchmark.publishing import (
    README_END,
    README_START,
    TORQUE_USE,
    benchmark_study,
    publish,
    readme_headline,
    sliding_check_lines,
    summary_block,
    update_readme,
    write_benchmark,
)
from neurocore.studies.benchmark.reading import aggregate, beats, reading
from neurocore.studies.benchmark.running import (
    RUNS_LABEL,
    _row,  # noqa: F401 (the tests' numbers of a run)
    clipped_share,
    lost,
    measure,
    run_benchmark,
    run_tuning,
    scenario,
    sliding_checks,
    unavailable_arms,
)
from neurocore.studies.benchmark.setups import (
    ACTUATOR_BANDWIDTH,
    ARM_NAMES,
    BANDWIDTH,
    CONDITIONS,
    CONTROL_EVERY,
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
    ENCODER_COUNTS,
    EXACT,
    FREE_DELTA,
    FRICTION_SCALE,
    LABELS,
    LOST_RMS,
    MASS_SCALE,
    MODEL_BASED,
    MODEL_ERROR_CONDITIONS,
    NOISE_STD_Q,
    NOISE_STD_QD,
    PAPER,
    PAYLOAD,
    POINT_TO_POINT,
    POINT_TO_POINT_HOLD,
    POINT_TO_POINT_MOVE,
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
    Column,
    columns,
    condition_lines,
    controller_config,
    model_errors,
    model_free_gains,
    start_gains,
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
    STAGE_POINTS,
    axis,
    on_edge,
    third_exponents,
    tune,
    tuning_choices,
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
    "DRAW_MASS", "DRAW_PAYLOAD", "DRAWS", "draw_factors", "draw_truths", "ACTUATOR_BANDWIDTH",
    "CONTROL_EVERY", "ENCODER_COUNTS", "EXACT", "FRICTION_SCALE", "LOST_RMS",
    "MODEL_ERROR_CONDITIONS", "Column", "columns", "condition_lines", "factories", "lost",
    "truth_factors", "reference_torque", "STAGE_POINTS", "axis", "third_exponents",
    "POINT_TO_POINT", "POINT_TO_POINT_HOLD", "POINT_TO_POINT_MOVE", "sliding_checks",
    "sliding_check_lines", "sliding_reach",
]
