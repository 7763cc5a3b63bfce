"""Scenarios: everything one closed-loop run needs, as a replaceable, picklable dataclass."""

from __future__ import annotations

import copy
import dataclasses
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal, Optional, Sequence, Union

import numpy as np

from neurocore import _core, registry
from neurocore._core import njoint as _nj
from neurocore.registry import ControllerName

ControllerConfig = Union[_core.PDConfig, _core.HybridConfig, _nj.PDConfig, _nj.HybridConfig]

#: The controller kinds of :meth:`Scenario.paper` (neurocore.registry.KINDS); ControllerName is
#: their type.
PAPER_CONTROLLERS = registry.kind_names()
#: The identifier structures by name (the members of IdentifierStructure).
StructureName = Literal["parallel", "series_parallel"]

#: The fields of the C++ SimConfig (dt, duration, log_every, integrator, q0, qd0, noise_std_q,
#: noise_std_qd, disturbance, seed, max_log_bytes), read from the binding, not typed here again
#: (njoint's SimConfig has the same).
SIM_FIELDS = tuple(_core.SimConfig().__getstate__())

# the fields holding a bound config (mutable): a Scenario keeps copies of its own
_CONFIG_FIELDS = ("controller", "arm", "observer", "sim")


def family(arm):
    """The module whose classes a scenario of ``arm`` uses: ``neurocore._core`` for the two-link
    arm (ArmParams), ``neurocore._core.njoint`` for a RobotArm (any njoint.Plant)."""
    return _nj if isinstance(arm, _nj.Plant) else _core


@dataclass(repr=False)
class Scenario:
    """One closed-loop experiment (docs/theory.md section 5). Defaults are the paper's hybrid run.

    ``sim`` is the C++ :class:`SimConfig` of the run (``scenario.sim.duration``, ``.dt``,
    ``.log_every``, ``.q0``, ...; its defaults are the C++ ones). Every field can be swapped
    with :func:`dataclasses.replace`. A scenario holds its own copies of the configs it is
    given, and copies of a scenario (``dataclasses.replace``, ``copy.copy``, ``copy.deepcopy``)
    hold theirs: changing a copy's ``controller.k`` leaves the original as it was. The C++
    objects are built fresh for each :func:`neurocore.simulate` call, so a scenario can be run
    many times. Scenarios compare equal when every field does.

    ``arm`` is the paper's two-link arm (:class:`ArmParams`) or a :class:`neurocore.RobotArm`
    of n joints (URDF robots, optional). With a RobotArm the controller, reference, observer
    and sim are the :mod:`neurocore.njoint` classes of n joints (:meth:`paper` builds them),
    and the run goes through :func:`neurocore.njoint.simulate` on a copy of the robot.
    """

    name: str = "hybrid"
    controller: ControllerConfig = field(default_factory=_core.HybridConfig)
    arm: Union[_core.ArmParams, _nj.Plant] = field(default_factory=_core.ArmParams)
    reference: Union[_core.Reference, _nj.Reference] = field(
        default_factory=_core.SinusoidReference.paper)
    #: identifier run beside the controller on the applied torque (the paper's identification
    #: experiment under PD); a hybrid controller logs its own identifier instead
    observer: Optional[Union[_core.IdentifierConfig, _nj.IdentifierConfig]] = None
    sim: Union[_core.SimConfig, _nj.SimConfig] = field(default_factory=_core.SimConfig)
    settle_time: float = 5.0  # [s], metrics of tracking are taken after it

    def __post_init__(self) -> None:
        self._check()
        for name in _CONFIG_FIELDS:  # C++ copies: nested configs are never shared
            setattr(self, name, copy.copy(getattr(self, name)))

    @property
    def n_joints(self) -> int:
        """The joint count of the arm: 2 for ArmParams, the robot's for a RobotArm."""
        return self.arm.n_joints if isinstance(self.arm, _nj.Plant) else 2

    def _check(self) -> None:
        if not isinstance(self.arm, (_core.ArmParams, _nj.Plant)):
            raise TypeError("Scenario.arm must be an ArmParams or a RobotArm, got "
                            f"{type(self.arm).__name__}")
        m = family(self.arm)
        n = self.n_joints

        def check(value, types, what, article="a", or_none=""):
            names = " or ".join(t.__name__ for t in types)
            if m is _core and not isinstance(value, types):
                raise TypeError(f"Scenario.{what} must be {article} {names}{or_none}, got "
                                f"{type(value).__name__}")
            if m is _nj and not isinstance(value, types):
                raise TypeError(
                    f"Scenario.{what} must be a neurocore.njoint.{names} of {n} joints "
                    "for a RobotArm (Scenario.paper(arm=robot) builds one), got "
                    f"{type(value).__module__}.{type(value).__name__}")
            if m is _nj and value.n_joints != n:
                raise ValueError(f"Scenario.{what}: expected {n} joints (those of the arm), "
                                 f"got {value.n_joints}")

        check(self.controller,
              tuple(getattr(m, t.config) for t in registry.CONTROLLER_TYPES.values()),
              "controller")
        check(self.reference, (m.Reference,), "reference")
        if self.observer is not None:
            check(self.observer, (m.IdentifierConfig,), "observer", "an", " or None")
        check(self.sim, (m.SimConfig,), "sim")
        if not (np.isfinite(self.settle_time) and self.settle_time >= 0):
            raise ValueError(
                f"Scenario.settle_time must be finite and >= 0, got {self.settle_time}"
            )
        # fail now, not when the run starts
        self.sim.validate()
        if m is _core:
            self.arm.validate()
        self.controller.validate()
        if self.observer is not None:
            self.observer.validate()

    def __repr__(self) -> str:
        from neurocore.scenario_toml import compact_repr

        observer = "None" if self.observer is None else compact_repr(self.observer)
        arm = repr(self.arm) if isinstance(self.arm, _nj.Plant) else compact_repr(self.arm)
        return (f"Scenario(name={self.name!r}, controller={compact_repr(self.controller)}, "
                f"arm={arm}, reference={self.reference!r}, "
                f"observer={observer}, sim={compact_repr(self.sim)}, "
                f"settle_time={self.settle_time!r})")

    # copies never share a config, and never judge: a scenario changed after construction
    # copies as it is (simulate() and unpickling check it)
    def __copy__(self) -> "Scenario":
        clone = object.__new__(type(self))
        clone.__dict__.update(self.__dict__)
        for name in _CONFIG_FIELDS:
            setattr(clone, name, copy.copy(getattr(self, name)))
        return clone

    def __deepcopy__(self, memo) -> "Scenario":
        return self.__copy__()  # the configs are values, the reference immutable

    def __setstate__(self, state) -> None:
        self.__dict__.update(state)
        self._check()  # unpickling validates like construction does

    @classmethod
    def paper(
        cls,
        kind: ControllerName = "hybrid",
        /,
        *,
        duration: Optional[float] = None,
        log_every: int = 10,
        q0: Optional[Sequence[float]] = None,
        qd0: Optional[Sequence[float]] = None,
        k: Optional[float] = None,
        delta: Optional[float] = None,
        learning: bool = True,
        structure: Union[StructureName, _core.IdentifierStructure] = "parallel",
        **overrides,
    ) -> "Scenario":
        """The paper's setup (docs/theory.md section 5) for one controller kind (the kinds
        of :data:`neurocore.registry.KINDS`, given first, by position).

        ``"pd"``: the PD baseline of eq. (36) with the identifier observing on the side (the
        identification experiment, Figs. 2-5); ``"hybrid"``: u1 + u2 with the boundary layer
        (Figs. 6-8); ``"sliding"``: hybrid without the neural term; ``"sign"``: hybrid with the
        pure sign law of eq. (34). ``k``/``delta`` set the sliding-mode gain and boundary
        layer, ``learning=False`` freezes W at W(0), ``structure`` is ``"parallel"`` or
        ``"series_parallel"``, or the :class:`IdentifierStructure` member of that name.
        The kind may be given by keyword too (``controller="pd"``); ``controller=`` a config
        replaces the kind's config whole, like any other Scenario field given as a keyword
        (the kind then names the scenario and says whether an identifier observes).

        ``duration``, ``q0``, ``qd0`` and every other :class:`SimConfig` field given as a
        keyword (``seed=``, ``noise_std_q=``, ``dt=``, ...) set ``sim``; left out, they keep
        SimConfig's defaults, which are the paper's (20 s from q = (0, 0), q' = (3.14, 0.6)).
        ``log_every`` defaults to 10 here, not to SimConfig's 1: the paper's runs log every
        tenth tick (1 ms), which its figures need no more than. Other keywords replace
        Scenario fields.

        ``arm=`` a :class:`neurocore.RobotArm` of n joints gives the same setup for that robot,
        from the :mod:`neurocore.njoint` classes with the paper's defaults sized n, and:

        - the controller's ``safety.torque_limit`` is the robot's ``effort_limits`` (the URDF's
          ``<limit effort>``; joints without a finite positive one stay unlimited);
        - for n = 2 the start and the reference are the paper's (the shipped two-link URDF
          then runs the paper's experiment); for any other n the run starts at rest,
          q0 = qd0 = 0 unless given, and the reference, unless ``reference=`` is given, is a
          constant hold at q0 (njoint.ConstantReference(q0)): the paper's sinusoid has two
          joints, and a trajectory for a robot is the user's to choose.
        """
        if isinstance(overrides.get("controller"), str):  # the kind by keyword, as before
            kind = overrides.pop("controller")
        if kind not in registry.KINDS:
            raise ValueError(
                f"controller must be one of {', '.join(PAPER_CONTROLLERS)}, got {kind!r}"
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
        unknown = set(overrides) - {f.name for f in dataclasses.fields(cls)} - set(SIM_FIELDS)
        if unknown:
            raise TypeError(
                f"Scenario.paper() got unexpected keyword(s): {', '.join(sorted(unknown))}"
            )
        arm = overrides.get("arm")
        m = family(arm)
        n = arm.n_joints if m is _nj else 2
        size = (n,) if m is _nj else ()  # the joint count the njoint constructors take first
        identifier = m.IdentifierConfig(*size, structure=structure_value)
        safety = m.SafetyConfig(*size)
        if m is _nj:
            limits = np.asarray(arm.effort_limits, dtype=float)
            usable = np.isfinite(limits) & (limits > 0)
            safety.torque_limit = np.where(usable, limits, np.inf)
        entry = registry.KINDS[kind]
        ctype = registry.CONTROLLER_TYPES[entry.type]
        config_cls = getattr(m, ctype.config)
        fields_of = set(config_cls(*size).__getstate__())
        if (k is not None or delta is not None) and not {"k", "delta"} <= fields_of:
            raise ValueError(f"k and delta apply to the hybrid controllers, not to {kind!r}")
        given_config = dict(safety=safety)
        if "identifier" in fields_of:
            given_config.update(identifier=identifier, learning=learning)
        elif not learning:
            identifier.K_bar = np.zeros((n, n))
        config: ControllerConfig = config_cls(*size, **given_config)
        if k is not None:
            config.k = k
        if delta is not None:
            config.delta = delta
        if entry.preset is not None:
            entry.preset(config)
        config.validate()
        observer = identifier if ctype.observes else None
        given = dict(duration=duration, q0=q0, qd0=qd0)
        sim = {name: value for name, value in given.items() if value is not None}
        sim["log_every"] = log_every
        sim.update({name: overrides.pop(name) for name in SIM_FIELDS if name in overrides})
        if m is _nj and n == 2:  # the paper's start (SimConfig(2) of njoint starts at rest)
            paper_sim = _core.SimConfig()
            sim.setdefault("q0", paper_sim.q0)
            sim.setdefault("qd0", paper_sim.qd0)
        sim_config = m.SimConfig(*size, **sim)
        fields = dict(name=kind, controller=config, observer=observer, sim=sim_config)
        if m is _nj:
            fields["reference"] = (_nj.SinusoidReference.paper() if n == 2
                                   else _nj.ConstantReference(sim_config.q0))
        fields.update(overrides)
        return cls(**fields)

    @classmethod
    def from_toml(cls, path) -> "Scenario":
        """The scenario in a TOML file (format: :mod:`neurocore.scenario_toml`). Unknown keys are
        refused with their place (``unknown key 'controller.kk'``), enums go by name."""
        from neurocore import scenario_toml

        if isinstance(path, str) and "\n" in path:
            raise ValueError("Scenario.from_toml() takes a path; for TOML text use "
                             "Scenario.from_toml_string()")
        return scenario_toml.load(path)

    @classmethod
    def from_toml_string(cls, text: str) -> "Scenario":
        """The scenario in TOML text (see :meth:`from_toml`)."""
        from neurocore import scenario_toml

        return scenario_toml.loads(text)

    def to_toml(self, path=None) -> str:
        """Every field as TOML text, also written to ``path`` when given;
        ``Scenario.from_toml_string(s.to_toml()) == s``."""
        from neurocore import scenario_toml

        text = scenario_toml.dumps(self)
        if path is not None:
            Path(path).write_text(text, encoding="utf-8")
        return text

    def build(self):
        """Fresh C++ objects: (SimConfig, arm, controller, reference, observer or None), where
        arm is a TwoLinkArm, or for a RobotArm scenario a copy of the robot (each run steps a
        workspace of its own, so runs of one scenario may go at once)."""
        m = family(self.arm)
        controller = getattr(m, registry.type_of(self.controller).controller)(self.controller)
        observer = m.DnnIdentifier(self.observer) if self.observer is not None else None
        arm = _core.TwoLinkArm(self.arm) if m is _core else copy.copy(self.arm)
        return (copy.copy(self.sim), arm, controller, self.reference, observer)
