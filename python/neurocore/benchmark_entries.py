"""What each controller kind brings to ``neurocore study benchmark``: its columns (a label, the
two gains the tuning spans with their starting rules and log ranges, a third gain tuned alone,
how the config's fields follow from the gains). :data:`neurocore.registry.KINDS` carries them
(``ControllerKind.benchmark``), and the benchmark's table reads them from there: a kind
registered with an entry is a column (the method: :mod:`neurocore.studies.benchmark`).

The starting rules read the benchmark's :class:`~neurocore.studies.benchmark.ArmSetup` by
attribute (this module sits below it): ``design`` (the robots study's RobotDesign:
``m_heavy`` the heaviest inertia at the reference's centre, ``k``, ``delta``), ``bandwidth`` (ω
of the PD rules, after their kd cap), ``acceleration_bandwidth`` (computed torque's ω, no cap),
``free_gains`` (the model-free rule's k, δ and Qc) and ``parameter_count``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Dict, Optional, Tuple

import numpy as np


@dataclass(frozen=True)
class BenchmarkGain:
    """A gain the benchmark tunes: the config field ``name``, its starting rule
    ``start(arm) -> value`` (``arm`` the benchmark's ArmSetup) and the log10 factors on that
    value its first stage spans, ``lo`` .. ``hi`` (five points each: a 5 x 5 grid over the two
    main gains; nine for a third gain tuned alone)."""

    name: str
    start: Callable[[Any], float]
    lo: float = -1.0
    hi: float = 1.0


@dataclass(frozen=True)
class BenchmarkColumn:
    """A column of ``neurocore study benchmark``: the kind that carries it runs with the gains
    ``gains`` (two: the ones the tuning's grid spans) tuned, ``third`` tuned alone in the last
    stage at the best pair (None: a third stage on the pair), and ``fields(arm, gains)`` the
    config fields set from the tuned gains (None: the gains themselves). ``paper`` marks the
    paper's controller, the one the benchmark's reading is about."""

    name: str
    label: str
    gains: Tuple[BenchmarkGain, BenchmarkGain]
    third: Optional[BenchmarkGain] = None
    fields: Optional[Callable[[Any, Dict[str, float]], Dict[str, Any]]] = None
    paper: bool = False


# --- the starting rules: ω = arm.bandwidth, m = arm.design.m_heavy ----------------------------

def _pd_kp(arm) -> float:  # critically damped at ω on the heaviest inertia
    return arm.bandwidth**2 * arm.design.m_heavy


def _pd_kd(arm) -> float:
    return 2 * arm.bandwidth * arm.design.m_heavy


def _pid_kp(arm) -> float:  # the triple pole at ω of the registry's PID design rule
    return 3 * arm.bandwidth**2 * arm.design.m_heavy


def _pid_kd(arm) -> float:
    return 3 * arm.bandwidth * arm.design.m_heavy


def _pid_fields(arm, gains) -> dict:
    # ki follows the tuned (kp, kd) as the triple pole's does: ki = kp kd / (9 m), which keeps
    # m s³ + kd s² + kp s + ki Hurwitz (kp kd > m ki) for every tuned pair
    return dict(gains, ki=gains["kp"] * gains["kd"] / (9 * arm.design.m_heavy))


#: Slotine-Li's adaptation gain Γ = 10 I at the start, tuned over 10^-2 .. 10^2 of it
SLOTINE_GAMMA = BenchmarkGain("Gamma", lambda arm: 10.0, -2.0, 2.0)


def _slotine_fields(arm, gains) -> dict:
    # Γ = Gamma I (p x p); stages 1 and 2 run at its starting value
    gamma = gains.get("Gamma", SLOTINE_GAMMA.start(arm))
    return dict(gains, Gamma=gamma * np.eye(arm.parameter_count))


def _free_fields(arm, gains) -> dict:
    return dict(gains, Qc=arm.free_gains["Qc"])


_PD_GAINS = (BenchmarkGain("kp", _pd_kp), BenchmarkGain("kd", _pd_kd))
_FREE_GAINS = (BenchmarkGain("k", lambda arm: arm.free_gains["k"]),
               BenchmarkGain("delta", lambda arm: arm.free_gains["delta"]))

# --- the columns of each kind -----------------------------------------------------------------

PD = (BenchmarkColumn("pd", "PD", _PD_GAINS),)
#: the hybrid: the paper's, with the model-based gain rule, and with the model-free one
HYBRID = (BenchmarkColumn("hybrid_model", "hybrid (model rule)", (
              BenchmarkGain("k", lambda arm: arm.design.k),
              BenchmarkGain("delta", lambda arm: arm.design.delta)), paper=True),
          BenchmarkColumn("hybrid_free", "hybrid (model-free rule)", _FREE_GAINS,
                          fields=_free_fields))
SLIDING = (BenchmarkColumn("sliding", "sliding only", _FREE_GAINS, fields=_free_fields),)
PD_GRAVITY = (BenchmarkColumn("pd_gravity", "PD + gravity", _PD_GAINS),)
PID_GRAVITY = (BenchmarkColumn("pid_gravity", "PID + gravity",
                               (BenchmarkGain("kp", _pid_kp), BenchmarkGain("kd", _pid_kd)),
                               fields=_pid_fields),)
#: computed torque's own rule: e'' + kd e' + kp e = 0 at ω = arm.acceleration_bandwidth (no kd
#: cap: M_hat scales it), kp = ω² over four decades (ω over two), kd = 2 ω over two
COMPUTED_TORQUE = (BenchmarkColumn("computed_torque", "computed torque", (
    BenchmarkGain("kp", lambda arm: arm.acceleration_bandwidth**2, -2.0, 2.0),
    BenchmarkGain("kd", lambda arm: 2 * arm.acceleration_bandwidth))),)
#: Slotine-Li: (Λ, K) = (ω, ω m), s = e' + Λ e decays at K / m = ω; Γ tuned in stage 3
SLOTINE_LI = (BenchmarkColumn("slotine_li", "Slotine-Li", (
    BenchmarkGain("Lambda", lambda arm: arm.bandwidth),
    BenchmarkGain("k", lambda arm: arm.bandwidth * arm.design.m_heavy)),
    third=SLOTINE_GAMMA, fields=_slotine_fields),)
