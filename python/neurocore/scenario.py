"""Scenarios: everything one closed-loop run needs, as a replaceable, picklable dataclass."""

from __future__ import annotations

import copy
import dataclasses
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal, Optional, Sequence, Union

import numpy as np

from neurocore import _core, paper_setup, registry, scenario_toml
from neurocore.paper_setup import SIM_FIELDS  # noqa: F401  (its home before)
from neurocore.config_data import compact_repr
from neurocore.engines import (  # noqa: F401  (re-exported: their documented home)
    check_picklable_arm, copy_of_arm, copy_of_user_object, engine_of, is_python_plant,
    nominal_model_of, plant_of)
from neurocore.registry import (  # noqa: F401  (re-exported: their home before)
    ControllerName, check_picklable_controller, copy_of_controller, is_python_controller)
from neurocore.robot_design import RobotDesign

#: a built-in controller's config, or a controller written in Python (held as it is)
ControllerConfig = Union[_core.PDConfig, _core.HybridConfig, _core.PDGravityConfig,
                         _core.PIDGravityConfig, _core.ComputedTorqueConfig,
                         _core.SlotineLiConfig, _core.PythonController]

#: The controller kinds of :meth:`Scenario.paper` (neurocore.registry.KINDS); ControllerName is
#: their type.
PAPER_CONTROLLERS = registry.kind_names()
#: The identifier structures by name (the members of IdentifierStructure).
StructureName = Literal["parallel", "series_parallel"]


# the fields holding a bound config (mutable): a Scenario keeps copies of its own
_CONFIG_FIELDS = ("controller", "arm", "observer", "sim", "model_errors")


#: the paper's settle time [s]: its tracking metrics are taken over t >= 5 s of a 20 s run
SETTLE_TIME = 5.0
#: the share of a run shorter than 2 SETTLE_TIME that its default settle time leaves out
SETTLE_FRACTION = 0.5


def default_settle_time(duration: float) -> float:
    """A Scenario's settle time when none is given: min(5 s, duration / 2) (the paper's 5 s for
    every run of 10 s or more; half of a shorter run, so that its metrics have samples)."""
    return min(SETTLE_TIME, SETTLE_FRACTION * float(duration))


_PAPER_ARM: Any = paper_setup.PAPER_ARM


@dataclass(repr=False)
class Scenario:
    """One closed-loop experiment (docs/theory.md section 5). Defaults are the paper's hybrid run.

    ``sim`` is the C++ :class:`SimConfig` of the run (``scenario.sim.duration``, ``.dt``,
    ``.log_every``, ``.q0``, ...; its defaults are the C++ ones). ``settle_time`` left out is
    min(5 s, sim.duration / 2): the paper's 5 s, or half of a shorter run. Every field
    can be swapped with :func:`dataclasses.replace`. A scenario holds its own copies of the
    configs it is given, and copies of a scenario (``dataclasses.replace``, ``copy.copy``,
    ``copy.deepcopy``) hold theirs: changing a copy's ``controller.k`` leaves the original as
    it was. The C++ objects are built fresh for each :func:`neurocore.simulate` call, so a
    scenario can be run many times. Scenarios compare equal when every field does.

    ``arm`` is the paper's two-link arm (:class:`ArmParams`) or a :class:`neurocore.RobotArm`
    of n joints (URDF robots, optional). The controller, reference, observer and sim are then
    built for n joints (:meth:`paper` builds them), and the run steps a copy of the robot.
    """

    name: str = "hybrid"
    controller: ControllerConfig = field(default_factory=_core.HybridConfig)
    arm: Union[_core.ArmParams, _core.Plant] = field(default_factory=_core.ArmParams)
    reference: _core.Reference = field(
        default_factory=_core.SinusoidReference.paper)
    #: identifier run beside the controller on the applied torque (the paper's identification
    #: experiment under PD); a hybrid controller logs its own identifier instead
    observer: Optional[_core.IdentifierConfig] = None
    sim: _core.SimConfig = field(default_factory=_core.SimConfig)
    #: [s], metrics of tracking are taken after it. Left out (None): the paper's 5 s
    #: (SETTLE_TIME), or half of a run shorter than 10 s (SETTLE_FRACTION of sim.duration),
    #: so that a short run has samples to measure; the number is fixed at construction
    settle_time: Optional[float] = None
    #: what the controller's nominal model gets wrong about the arm (the model-based kinds,
    #: docs/baselines.md); the default is the exact model. The other kinds have no nominal
    #: model: it changes nothing in their runs (so one value can be given to every kind)
    model_errors: _core.ModelErrors = field(default_factory=_core.ModelErrors)

    def __post_init__(self) -> None:
        if self.settle_time is None and isinstance(self.sim, _core.SimConfig):
            self.settle_time = default_settle_time(self.sim.duration)
        self._check()
        for name in _CONFIG_FIELDS:  # C++ copies: nested configs are never shared
            setattr(self, name, _copy_field(name, getattr(self, name)))
        self._keep_the_robots_limits()

    def _keep_the_robots_limits(self) -> None:
        """A robot's torque limits belong to the robot: a controller config given without any
        (every ``safety.torque_limit`` infinite, the configs' default) gets the arm's
        ``effort_limits`` where they are finite and positive, so that replacing the
        controller of a robot's scenario (``dataclasses.replace(s, controller=cfg)``) does not
        drop them. A config with a finite limit of its own keeps its own; a PythonController
        runs under the SafetyConfig it was built with."""
        limits = getattr(self.arm, "effort_limits", None)
        safety = getattr(self.controller, "safety", None)
        if limits is None or safety is None or registry.type_of(self.controller).holds_object:
            return
        usable = paper_setup.usable_limits(limits)
        if np.isfinite(usable).any() and np.all(np.isinf(safety.torque_limit)):
            safety.torque_limit = usable

    @property
    def n_joints(self) -> int:
        """The joint count of the arm: 2 for ArmParams, the robot's for a RobotArm."""
        return getattr(self.arm, "n_joints", 2)  # ArmParams: the paper's two joints

    def _check(self) -> None:
        # a TwoLinkArm is a built plant: a scenario holds its parameters, ArmParams
        if not isinstance(self.arm, (_core.ArmParams, _core.Plant)) or \
                isinstance(self.arm, _core.TwoLinkArm):
            raise TypeError("Scenario.arm must be an ArmParams or a RobotArm, got "
                            f"{type(self.arm).__name__}")
        n = self.n_joints

        def check(value, types, what, article="a", or_none=""):
            names = " or ".join(t.__name__ for t in types)
            if not isinstance(value, types):
                raise TypeError(f"Scenario.{what} must be {article} {names}{or_none}, got "
                                f"{type(value).__name__}")
            if value.n_joints != n:
                raise ValueError(f"Scenario.{what}: expected {n} joints (those of the arm), "
                                 f"got {value.n_joints}")

        check(self.controller, registry.controller_classes(), "controller")
        ctype = registry.type_of(self.controller)
        check(self.reference, (_core.Reference,), "reference")
        if self.observer is not None:
            check(self.observer, (_core.IdentifierConfig,), "observer", "an", " or None")
        check(self.sim, (_core.SimConfig,), "sim")
        if not isinstance(self.model_errors, _core.ModelErrors):
            raise TypeError("Scenario.model_errors must be a ModelErrors, got "
                            f"{type(self.model_errors).__name__}")
        if isinstance(self.settle_time, bool) or not isinstance(
                self.settle_time, (int, float, np.integer, np.floating)):
            raise TypeError(f"Scenario.settle_time must be a number of seconds, got "
                            f"{self.settle_time!r}")
        if not (np.isfinite(self.settle_time) and self.settle_time >= 0):
            raise ValueError(
                f"Scenario.settle_time must be finite and >= 0, got {self.settle_time}"
            )
        # fail now, not when the run starts
        self.sim.validate()
        getattr(self.arm, "validate", lambda: None)()  # ArmParams; a RobotArm was on loading
        self.model_errors.validate()
        if ctype.holds_object:  # checked when it was built
            pass
        elif ctype.model_based:
            # built here once: checks the arm and the config against the model
            self._controller(ctype)
        else:
            self.controller.validate()
        if self.observer is not None:
            self.observer.validate()

    def __repr__(self) -> str:
        observer = "None" if self.observer is None else compact_repr(self.observer)
        arm = compact_repr(self.arm) if hasattr(self.arm, "validate") else repr(self.arm)
        controller = (f"{type(self.controller).__qualname__}(n_joints="
                      f"{self.controller.n_joints})" if registry.type_of(
                          self.controller).holds_object
                      else compact_repr(self.controller))
        return (f"Scenario(name={self.name!r}, controller={controller}, "
                f"arm={arm}, reference={self.reference!r}, "
                f"observer={observer}, sim={compact_repr(self.sim)}, "
                f"settle_time={self.settle_time!r}, "
                f"model_errors={compact_repr(self.model_errors)})")

    # copies never share a config, and never judge: a scenario changed after construction
    # copies as it is (simulate() and unpickling check it)
    def __copy__(self) -> "Scenario":
        clone = object.__new__(type(self))
        clone.__dict__.update(self.__dict__)
        for name in _CONFIG_FIELDS:
            setattr(clone, name, _copy_field(name, getattr(self, name)))
        return clone

    def __deepcopy__(self, memo) -> "Scenario":
        return self.__copy__()  # the configs are values, the reference immutable

    def __getstate__(self):
        # a Python Plant does not pickle unless its class says how: say so, naming it, rather
        # than pickle's "cannot pickle 'X' object" from inside a process pool or Dask
        check_picklable_arm(self.arm)
        check_picklable_controller(self.controller)
        return dict(self.__dict__)

    def __setstate__(self, state) -> None:
        self.__dict__.update(state)
        # a pickle from before the field: its controller had no model, the exact one is right
        self.__dict__.setdefault("model_errors", _core.ModelErrors())
        self._check()  # unpickling validates like construction does

    @classmethod
    def paper(
        cls,
        kind: ControllerName = "hybrid",
        /,
        *,
        arm: Union[_core.ArmParams, _core.Plant] = _PAPER_ARM,
        duration: Optional[float] = None,
        log_every: int = 10,
        q0: Optional[Sequence[float]] = None,
        qd0: Optional[Sequence[float]] = None,
        k: Optional[float] = None,
        delta: Optional[float] = None,
        learning: bool = True,
        structure: Union[StructureName, _core.IdentifierStructure] = "parallel",
        design: Union[bool, RobotDesign] = True,
        **overrides,
    ) -> "Scenario":
        """The paper's setup (docs/theory.md section 5) for one controller kind (the kinds
        of :data:`neurocore.registry.KINDS`, given first, by position).

        ``"pd"``: the PD baseline of eq. (36) with the identifier observing on the side (the
        identification experiment, Figs. 2-5); ``"hybrid"``: u1 + u2 with the boundary layer
        (Figs. 6-8); ``"sliding"``: hybrid without the neural term; ``"sign"``: hybrid with the
        pure sign law of eq. (34); ``"pd_gravity"``, ``"pid_gravity"``, ``"computed_torque"``,
        ``"slotine_li"``: the
        model-based baselines of docs/baselines.md with their configs' defaults (a robot's gains
        by the rule below; Slotine-Li's Gamma the identity of the model's p x p: p = 9 for the
        two-link arm, 12 n for a robot),
        on the nominal model ``model_errors=`` describes (a :class:`ModelErrors`; default the
        exact model). ``k``/``delta`` set the sliding-mode gain and boundary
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

        ``arm`` is the plant: the paper's two-link arm by default (``ArmParams()``; an
        ``ArmParams`` of other values runs the paper's setup on that arm). ``arm=`` a
        :class:`neurocore.RobotArm` or :class:`neurocore.MujocoArm` (or any
        :class:`neurocore.Plant`) of n joints gives the same setup for that robot, with the
        paper's defaults sized n, and:

        - the controller's ``safety.torque_limit`` is the robot's ``effort_limits`` (the URDF's
          ``<limit effort>``; joints without a finite positive one stay unlimited);
        - for n = 2 the start and the reference are the paper's (the shipped two-link URDF
          then runs the paper's experiment), and so are the gains;
        - for any other n the gain design rule of :mod:`neurocore.robot_design` sizes the run
          (``design=True``, the default): :func:`neurocore.robot_design.scenario_design` of the
          arm at the run's ``dt``, whose reference (a sinusoid of 0.5 rad at most around the
          middle of the joint ranges, ``reference=`` replaces it) the run follows, starting on it
          (q0 = q*(0), qd0 = q*'(0) of the reference run, unless ``q0=``/``qd0=`` are given),
          with the kind's gains from the rule (``controller=`` a config replaces them whole;
          ``k=`` and ``delta=`` each replace that one number). The design examines one period
          of the reference every 0.02 s, so it does not depend on ``duration`` (and costs a
          fraction of a second per call: pass one ``design=`` to many scenarios);
        - ``design=False`` gives the setup without the rule: the paper's gains sized n, a start
          at rest (q0 = qd0 = 0 unless given) and, unless ``reference=`` is given, a constant
          hold at q0 (ConstantReference(q0)). A robot the rule cannot size (a MujocoArm: no
          inverse dynamics here, :func:`neurocore.robot_design.designable`) gets that setup
          with ``design=True`` too;
        - ``design=`` a :class:`neurocore.robot_design.RobotDesign` of n joints (one
          :func:`neurocore.design` call reused over many scenarios) uses that design, for any
          arm of its joint count.
        """
        return cls(**paper_setup.paper_fields(
            kind, {f.name for f in dataclasses.fields(cls)},
            arm=arm, duration=duration,
            log_every=log_every, q0=q0, qd0=qd0, k=k, delta=delta, learning=learning,
            structure=structure, design=design, overrides=overrides))

    @classmethod
    def from_toml(cls, path, allow_code: bool = False) -> "Scenario":
        """The scenario in a TOML file (format: :mod:`neurocore.scenario_toml`). Unknown keys are
        refused with the file and their place (``scenario.toml: unknown key
        'controller.kk'``), enums go by name. A file whose controller is ``type = "python"``
        names a factory that loading imports and calls, which runs its code: refused unless
        ``allow_code=True`` (:mod:`neurocore.controller_factory`)."""
        if isinstance(path, str) and "\n" in path:
            raise ValueError("Scenario.from_toml() takes a path; for TOML text use "
                             "Scenario.from_toml_string()")
        data = scenario_toml.read(path)  # not TOML: tomllib's error, which names the line
        try:
            return cls._from_tables(data, base=Path(path).resolve().parent,
                                    allow_code=allow_code)
        except (TypeError, ValueError) as err:  # a bad table or value: name the file too
            # the cause kept: a factory's own traceback
            raise type(err)(f"{path}: {err}") from err.__cause__

    @classmethod
    def from_toml_string(cls, text: str, allow_code: bool = False) -> "Scenario":
        """The scenario in TOML text (see :meth:`from_toml`)."""
        return cls._from_tables(scenario_toml.parse(text), allow_code=allow_code)

    @classmethod
    def _from_tables(cls, data, base=None, allow_code: bool = False) -> "Scenario":
        """The scenario that the tables of a scenario file describe (``base``: the folder a
        relative model file is in; ``allow_code``: a factory may be called). For a robot, the
        ``[controller]``, ``[sim]`` and ``[reference]`` tables left out are :meth:`paper`'s
        (given the file's reference and ``sim.dt`` when it has them), which designs them for
        the robot."""
        fields = scenario_toml.fields_from_dict(
            data, {f.name for f in dataclasses.fields(cls)}, base, allow_code)
        missing = {"controller", "sim", "reference"} - set(fields)
        if getattr(fields.get("arm"), "n_joints", None) is not None and missing:
            given = {"reference": fields["reference"]} if "reference" in fields else {}
            if "sim" in fields:
                given["dt"] = fields["sim"].dt
            paper = cls.paper("hybrid", arm=fields["arm"], **given)
            fields.update({key: getattr(paper, key) for key in missing})
        return cls(**fields)

    def to_toml(self, path=None) -> str:
        """Every field as TOML text, also written to ``path`` when given;
        ``Scenario.from_toml_string(s.to_toml()) == s``. Written to ``path``, a robot's model
        file (``[arm] urdf`` or ``mjcf``) is named relative to that file's folder, which is
        where :meth:`from_toml` reads it from: the folder can move with its model (the text
        alone names it by its absolute path)."""
        if path is None:
            return scenario_toml.dumps(self)
        return scenario_toml.save(self, path)

    def build(self):
        """Fresh C++ objects: (SimConfig, arm, controller, reference, observer or None), where
        arm is a TwoLinkArm, or for a RobotArm scenario a copy of the robot (each run steps a
        workspace of its own, so runs of one scenario may go at once)."""
        controller = self._controller(registry.type_of(self.controller))
        observer = _core.DnnIdentifier(self.observer) if self.observer is not None else None
        return (copy.copy(self.sim), plant_of(self.arm), controller, self.reference, observer)

    def _controller(self, ctype: registry.ControllerType):
        """The controller of the config, model-based ones on the arm's nominal model."""
        return ctype.build(self.controller, lambda: ctype.model_for(self.arm,
                                                                     self.model_errors))


def _copy_field(name: str, value):
    # a Python Plant is the user's object, held as it is (its copies are made per run, by
    # plant_of): copies of a scenario of it then compare equal, as every other scenario's do
    if (name == "arm" and is_python_plant(value)) or (
            name == "controller" and registry.type_of(value).holds_object):
        return value
    return copy.copy(value)
