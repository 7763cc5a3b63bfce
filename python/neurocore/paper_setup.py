"""The paper's setup of one controller kind on any arm (docs/theory.md section 5): the fields
of the Scenario that :meth:`neurocore.Scenario.paper` returns, built from the registry's entry of
the kind (:mod:`neurocore.registry`) and, for a robot, the gain design rule
(:mod:`neurocore.robot_design`). Scenario.paper's docstring says what each keyword does."""

from __future__ import annotations

from typing import Any, Dict, Optional, Sequence

import numpy as np

from neurocore import _core, registry, robot_design
from neurocore.robot_design import RobotDesign

__all__ = ["SIM_FIELDS", "paper_fields", "usable_limits"]

#: The fields of the C++ SimConfig (dt, duration, log_every, integrator, q0, qd0, the noise,
#: the disturbance, the actuator and sensor options, ...), read from the binding, not listed
#: here again.
SIM_FIELDS = tuple(k for k in _core.SimConfig().__getstate__() if k != "n_joints")


def _design_for(design, arm, n: int, overrides: dict, start_needed: bool):
    """The RobotDesign Scenario.paper uses: ``design`` itself when one is given, the rule's for a
    robot of n != 2 joints it can size when ``design`` is True, else None (the setup without
    it). Not computed when the given controller, reference and start leave nothing to it."""
    if isinstance(design, RobotDesign):
        if design.n_joints != n:
            raise ValueError(f"design: a RobotDesign of {design.n_joints} joints for an arm of "
                             f"{n}")
        return design
    if not isinstance(design, bool):
        raise TypeError(f"design must be True, False or a RobotDesign, got {design!r}")
    if not design or n == 2 or not robot_design.designable(arm):
        return None
    if "controller" in overrides and "reference" in overrides and not start_needed:
        return None
    return robot_design.scenario_design(arm, dt=overrides.get("dt", _core.SimConfig(n).dt))


def usable_limits(limits) -> np.ndarray:
    """A robot's effort limits as torque limits: the finite positive ones, inf elsewhere (a
    joint without a usable limit stays unlimited)."""
    limits = np.asarray(limits, dtype=float)
    return np.where(np.isfinite(limits) & (limits > 0), limits, np.inf)


class _PaperArm:
    """Scenario.paper's default ``arm``: the Scenario field's own default (the paper's arm,
    a fresh ``ArmParams()``); a sentinel, so that an explicit ``arm=None`` is refused by the
    Scenario as before rather than taken for the default."""

    def __repr__(self) -> str:
        return "ArmParams()"


#: the default of Scenario.paper's ``arm``
PAPER_ARM: Any = _PaperArm()


def paper_fields(kind: str, scenario_fields, *, arm: Any = PAPER_ARM,
                 duration: Optional[float] = None, log_every: int = 10,
                 q0: Optional[Sequence[float]] = None,
                 qd0: Optional[Sequence[float]] = None, k: Optional[float] = None,
                 delta: Optional[float] = None, learning: bool = True,
                 structure: Any = "parallel", design: Any = True,
                 overrides: Dict[str, Any]) -> Dict[str, Any]:
    """The Scenario fields of ``Scenario.paper(kind, ...)``; ``scenario_fields``: the names of
    the Scenario's fields (``overrides`` may replace any)."""
    if isinstance(overrides.get("controller"), str):  # the kind by keyword, as before
        kind = overrides.pop("controller")
    if kind not in registry.KINDS:
        raise ValueError(
            f"controller must be one of {', '.join(registry.KINDS)}, got {kind!r}"
        )
    if isinstance(structure, _core.IdentifierStructure):
        structure_value = structure
    else:
        try:
            structure_value = _core.IdentifierStructure.__members__[structure]
        except (KeyError, TypeError):  # TypeError: unhashable
            raise ValueError(
                "structure must be 'parallel', 'series_parallel' or an IdentifierStructure, "
                f"got {structure!r}"
            ) from None
    if "sim" in overrides:
        raise TypeError("Scenario.paper() sets sim from its keywords (duration=, seed=, "
                        "...); use dataclasses.replace(scenario, sim=...) to swap it whole")
    unknown = set(overrides) - set(scenario_fields) - set(SIM_FIELDS)
    if unknown:
        raise TypeError(
            f"Scenario.paper() got unexpected keyword(s): {', '.join(sorted(unknown))}"
        )
    if arm is not PAPER_ARM:  # given: a Scenario field like the other overrides
        overrides["arm"] = arm
    arm = overrides.get("arm")
    n = getattr(arm, "n_joints", 2)  # no arm, ArmParams: the paper's two joints
    rule = _design_for(design, arm, n, overrides, q0 is None or qd0 is None)
    identifier = _core.IdentifierConfig(n, structure=structure_value)
    safety = _core.SafetyConfig(n)
    if hasattr(arm, "effort_limits"):  # a robot's URDF limits
        safety.torque_limit = usable_limits(arm.effort_limits)
    entry = registry.KINDS[kind]
    ctype = registry.CONTROLLER_TYPES[entry.type]
    if (k is not None or delta is not None) and not {"k", "delta"} <= set(
            ctype.config_class()(n).__getstate__()):
        raise ValueError(f"k and delta apply to the hybrid controllers, not to {kind!r}")
    if not learning and not ctype.learns:  # no identifier to freeze
        raise ValueError(f"learning applies to the kinds with an identifier, not to {kind!r} "
                         "(a Slotine-Li run stops adapting with Gamma = 0)")
    if not learning and not ctype.own_identifier:  # the observer's, frozen
        identifier.K_bar = np.zeros((n, n))
    setup = registry.PaperSetup(
        n, safety, identifier, learning,
        parameter_count=lambda: ctype.model_for(
            arm if arm is not None else _core.ArmParams(), _core.ModelErrors()).parameter_count)
    config = registry.kind_config(kind, setup, design=rule)
    if k is not None:
        config.k = k
    if delta is not None:
        config.delta = delta
    if not ctype.model_based:  # a model-based one is checked against its model by cls()
        config.validate()
    observer = identifier if ctype.observes else None
    reference = overrides.get("reference")
    if rule is not None:
        if reference is None:
            reference = rule.sinusoid()
        if isinstance(reference, _core.Reference) and reference.n_joints == n:
            start = reference.sample(0.0)  # start on the reference the run follows
            q0 = start.q if q0 is None else q0
            qd0 = start.qd if qd0 is None else qd0
    given = dict(duration=duration, q0=q0, qd0=qd0)
    sim = {name: value for name, value in given.items() if value is not None}
    sim["log_every"] = log_every
    sim.update({name: overrides.pop(name) for name in SIM_FIELDS if name in overrides})
    sim_config = _core.SimConfig(n, **sim)  # SimConfig(2) starts where the paper does
    if reference is None:
        reference = (_core.SinusoidReference.paper() if n == 2
                     else _core.ConstantReference(sim_config.q0))
    fields = dict(name=kind, controller=config, observer=observer, sim=sim_config,
                  reference=reference)
    fields.update(overrides)
    return fields
