"""What controllers neurocore has, in one place: Scenario, TOML files, sweeps, the command line,
the docs and the tests read these tables instead of keeping lists of their own.

Two levels:

- :data:`CONTROLLER_TYPES`: each bound controller, by the ``type`` key a scenario file gives it
  (``[controller] type = "pd"``): its config class and its controller class (names of
  ``neurocore._core``), whether the paper's setup runs an identifier beside it (``observes``: a
  controller without an identifier of its own), and whether it is built from a nominal model of
  the arm (``model_based``: ``controller(config, model)``, the model the scenario's arm with its
  ``model_errors``, :func:`neurocore.scenario.nominal_model_of`).
- :data:`KINDS`: the named setups of :meth:`neurocore.Scenario.paper` (``"pd"``, ``"hybrid"``,
  ``"sliding"``, ``"sign"``, and the model-based baselines ``"pd_gravity"``,
  ``"pid_gravity"``, ``"computed_torque"``, ``"slotine_li"`` of docs/baselines.md): a
  controller type and what the kind changes from that type's defaults.

A kind also carries its columns of ``neurocore study benchmark`` (``ControllerKind.benchmark``,
:mod:`neurocore.benchmark_entries`: a label, the gains the tuning spans with their starting rules
and ranges); the benchmark's table is :func:`benchmark_columns`.

Each type owns what the rest of the package would otherwise ask of its name: how its config
is built for the paper's setup (:meth:`ControllerType.paper_config`), how the gain design rule
sets its gains (``design_gains``: :meth:`neurocore.robot_design.RobotDesign.apply`), whether it
carries an identifier of its own, and whether it needs a nominal model. Scenario.paper,
RobotDesign.apply, the studies, the TOML codec and the command line read these tables instead
of naming types; adding a controller is one entry in each (docs/adding.md).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Dict, Literal, Optional, Tuple

import numpy as np

from neurocore import _core
from neurocore import benchmark_entries as columns
from neurocore.benchmark_entries import BenchmarkColumn, BenchmarkGain
from neurocore.engines import copy_of_user_object, nominal_model_of

__all__ = ["BenchmarkColumn", "BenchmarkGain", "CONTROLLER_TYPES", "ControllerKind",
           "ControllerName", "ControllerType", "KINDS", "MODEL_BASED", "PYTHON_CONTROLLER",
           "PaperSetup", "benchmark_columns", "check_picklable_controller", "controller_classes",
           "copy_of_controller", "is_python_controller", "kind_config", "kind_names",
           "set_gains", "type_of"]


@dataclass(frozen=True)
class PaperSetup:
    """What a controller type's config is built from in the paper's setup (Scenario.paper):
    n joints, the torque limits (``safety``), the identifier of the run (its own for a type that
    carries one, else the observer's), whether it learns, and, for a type that needs it, the
    parameter count p of the arm's nominal model (a function: the model is built only when a
    type asks)."""

    n: int
    safety: Any
    identifier: Any
    learning: bool = True
    parameter_count: Callable[[], int] = lambda: 0


def _design_pd(design, config) -> None:
    config.kp, config.kd = design.kp, design.kd


def _design_hybrid(design, config) -> None:
    config.k, config.delta, config.Qc = design.k, design.delta, design.Qc
    config.identifier.A = design.A
    config.identifier.Lambda = design.Lambda


def _design_pd_gravity(design, config) -> None:
    set_gains(config, kp=design.kp, kd=design.kd)


def _design_pid_gravity(design, config) -> None:
    # PID by pole placement on the heaviest inertia m: m s³ + kd s² + kp s + ki = m (s + ω)³,
    # a triple pole at ω = ω_pd (m e'' = -kp e - kd e' - ki ∫e, in x = ∫e)
    w, m = design.pd_bandwidth, design.m_heavy
    set_gains(config, kp=3 * w**2 * m, kd=3 * w * m, ki=w**3 * m)


def _design_computed_torque(design, config) -> None:
    set_gains(config, kp=design.computed_torque_kp, kd=design.computed_torque_kd)


def _design_slotine_li(design, config) -> None:
    set_gains(config, Lambda=design.slotine_li_Lambda, k=design.slotine_li_k)


def _own_identifier(setup: PaperSetup) -> dict:
    return dict(identifier=setup.identifier, learning=setup.learning)


def _gamma_identity(setup: PaperSetup) -> dict:
    p = setup.parameter_count()  # Γ is p x p, p the nominal model's parameter count
    return dict(Gamma=np.eye(p))


@dataclass(frozen=True)
class ControllerType:
    """One bound controller: ``config`` and ``controller`` are class names in the module that
    holds the arm's classes; ``observes``: the paper's setup runs the identifier beside it;
    ``model_based``: the controller is built from (config, nominal model)."""

    key: str
    config: str
    controller: str
    observes: bool = False
    summary: str = ""
    #: built as ``controller(config, model)`` from a nominal model of the arm
    model_based: bool = False
    #: the config holds an identifier of its own (``identifier``, ``learning``)
    own_identifier: bool = False
    #: sets the gain design's gains on a config of this type: ``design_gains(design, config)``
    design_gains: Optional[Callable[[Any, Any], None]] = None
    #: the fields beside ``safety`` its config takes in the paper's setup (PaperSetup -> dict)
    paper_fields: Optional[Callable[[PaperSetup], dict]] = None
    #: a scenario holds the controller itself, not a config (a PythonController: a law in
    #: this process, which no scenario file holds and no other process can be sent)
    holds_object: bool = False

    def config_class(self, module=_core):
        """The config class in ``module`` (the one holding the arm's classes)."""
        return getattr(module, self.config)

    def controller_class(self, module=_core):
        """The controller class in ``module``."""
        return getattr(module, self.controller)

    @property
    def learns(self) -> bool:
        """An identifier learns in the paper's setup of this type (its own or an observer)."""
        return self.own_identifier or self.observes

    def model_for(self, arm, errors):
        """The nominal model of ``arm`` this type is built on
        (:func:`neurocore.engines.nominal_model_of`), its error naming the type."""
        try:
            return nominal_model_of(arm, errors)
        except ValueError as err:
            raise ValueError(f"Scenario.controller: {self.key!r} is a model-based controller "
                             f"and {err}") from None

    def build(self, config, model: Callable[[], Any]):
        """The fresh controller a run ticks: ``controller(config)``, or ``controller(config,
        model())`` for a model-based type (``model`` builds the nominal model when asked); a
        held object is copied (:func:`copy_of_controller`)."""
        if self.holds_object:
            return copy_of_controller(config)
        cls = self.controller_class()
        return cls(config, model()) if self.model_based else cls(config)

    def paper_config(self, setup: PaperSetup):
        """This type's config for the paper's setup: the C++ defaults sized n, the setup's
        safety and the fields ``paper_fields`` adds."""
        extra = self.paper_fields(setup) if self.paper_fields is not None else {}
        return self.config_class()(setup.n, safety=setup.safety, **extra)


@dataclass(frozen=True)
class ControllerKind:
    """A named setup of Scenario.paper: the controller type ``type`` (a key of
    CONTROLLER_TYPES) with ``preset`` applied to its default config (None: the defaults), and
    the columns it gives ``neurocore study benchmark`` (``benchmark``, none: not in it)."""

    name: str
    type: str
    summary: str
    preset: Optional[Callable[[object], None]] = None
    benchmark: Tuple[BenchmarkColumn, ...] = ()


CONTROLLER_TYPES: Dict[str, ControllerType] = {
    t.key: t for t in (
        ControllerType("pd", "PDConfig", "PDController", observes=True,
                       summary="tau = -kp (q - q*) - kd (q' - q*'), eq. (36)",
                       design_gains=_design_pd),
        ControllerType("hybrid", "HybridConfig", "HybridController",
                       summary="u1 + u2: direct linearization on the DNN identifier plus "
                               "sliding mode, eqs. (26)-(35)",
                       own_identifier=True, design_gains=_design_hybrid,
                       paper_fields=_own_identifier),
        # the model-based baselines: controller(config, model), the model a NominalModel (a URDF
        # robot's RobotNominalModel) or TwoLinkNominalModel
        ControllerType("pd_gravity", "PDGravityConfig", "PDGravityController", model_based=True,
                       summary="tau = -kp e - kd e' + g_hat(q)",
                       design_gains=_design_pd_gravity),
        ControllerType("pid_gravity", "PIDGravityConfig", "PIDGravityController",
                       model_based=True,
                       summary="tau = -kp e - ki int(e) - kd e' + g_hat(q), anti-windup",
                       design_gains=_design_pid_gravity),
        ControllerType("computed_torque", "ComputedTorqueConfig", "ComputedTorqueController",
                       model_based=True,
                       summary="tau = M_hat (q*'' - kd e' - kp e) + C_hat q' + g_hat + F_hat",
                       design_gains=_design_computed_torque),
        ControllerType("slotine_li", "SlotineLiConfig", "SlotineLiController", model_based=True,
                       summary="tau = Y theta_hat - k s, theta_hat' = -Gamma Y^T s",
                       design_gains=_design_slotine_li, paper_fields=_gamma_identity),
    )
}

#: The model-based entries of CONTROLLER_TYPES (a view, kept for the code that asks for them).
MODEL_BASED: Dict[str, ControllerType] = {
    key: t for key, t in CONTROLLER_TYPES.items() if t.model_based
}


def _sliding(config) -> None:
    config.neural_term = False


def _sign(config) -> None:
    config.switching = _core.SwitchingLaw.sign


#: The names of :data:`KINDS`, as a type: mypy and editors catch a misspelt one before the run
#: does (a test keeps it equal to the table).
ControllerName = Literal["pd", "hybrid", "sliding", "sign", "pd_gravity", "pid_gravity",
                         "computed_torque", "slotine_li"]

KINDS: Dict[str, ControllerKind] = {
    k.name: k for k in (
        ControllerKind("pd", "pd", "the PD baseline, the identifier observing on the side (the "
                       "identification experiment, Figs. 2-5)", benchmark=columns.PD),
        ControllerKind("hybrid", "hybrid", "u1 + u2 with the boundary layer (Figs. 6-8)",
                       benchmark=columns.HYBRID),
        ControllerKind("sliding", "hybrid", "the hybrid without the neural term (sliding mode "
                       "alone)", _sliding, benchmark=columns.SLIDING),
        ControllerKind("sign", "hybrid", "the hybrid with the pure sign law of eq. (34)", _sign),
        ControllerKind("pd_gravity", "pd_gravity", "PD + gravity compensation from the nominal "
                       "model (docs/baselines.md)", benchmark=columns.PD_GRAVITY),
        ControllerKind("pid_gravity", "pid_gravity", "PID + gravity compensation from the "
                       "nominal model, the integral with anti-windup (docs/baselines.md)",
                       benchmark=columns.PID_GRAVITY),
        ControllerKind("computed_torque", "computed_torque", "computed torque on the nominal "
                       "model (docs/baselines.md)", benchmark=columns.COMPUTED_TORQUE),
        ControllerKind("slotine_li", "slotine_li", "Slotine-Li adaptive control from the "
                       "nominal model, Gamma = I (docs/baselines.md)",
                       benchmark=columns.SLOTINE_LI),
    )
}


def benchmark_columns() -> Dict[str, Tuple[str, BenchmarkColumn]]:
    """Every column of ``neurocore study benchmark``: its name -> (the kind that carries it,
    its entry), in table order (the kinds', then each kind's columns)."""
    out: Dict[str, Tuple[str, BenchmarkColumn]] = {}
    for kind in KINDS.values():
        for column in kind.benchmark:
            if column.name in out:
                raise ValueError(f"two benchmark columns are named {column.name!r}")
            out[column.name] = (kind.name, column)
    return out


def kind_names() -> tuple:
    """The kinds of Scenario.paper, in table order."""
    return tuple(KINDS)


#: A controller written in Python (:class:`neurocore.PythonController`, or a subclass): the
#: scenario holds the object. Not in CONTROLLER_TYPES (its law is code, no config): a scenario
#: file names one by its factory (``type = "python"``, :mod:`neurocore.controller_factory`).
PYTHON_CONTROLLER = ControllerType(
    "python", "PythonController", "PythonController", holds_object=True,
    summary="a law written in Python: a function or a subclass's law(t, q, qd, ref)")


def type_of(config) -> ControllerType:
    """The controller type whose config class ``config`` is an instance of (by class name, which
    the fixed and the n-joint classes share), or :data:`PYTHON_CONTROLLER` for a
    PythonController; TypeError naming the known ones otherwise."""
    if isinstance(config, _core.PythonController):
        return PYTHON_CONTROLLER
    name = type(config).__name__
    for entry in CONTROLLER_TYPES.values():
        if entry.config == name:
            return entry
    known = ", ".join(t.config for t in CONTROLLER_TYPES.values())
    raise TypeError(f"a controller config must be one of {known}, got {name}")


def controller_classes() -> tuple:
    """What a Scenario's ``controller`` may be: every type's config class, and
    PythonController."""
    return tuple(t.config_class() for t in CONTROLLER_TYPES.values()) + (
        _core.PythonController,)


def is_python_controller(controller) -> bool:
    """``controller`` is a :class:`neurocore.PythonController` (a law of the user's): a
    scenario holds the object itself, where it holds a config of every built-in controller."""
    return isinstance(controller, _core.PythonController)


def copy_of_controller(controller):
    """The fresh controller a run of a scenario ticks: a PythonController as the user built it
    (its law, its safety, its attributes: :func:`neurocore.engines.copy_of_user_object`), with
    the guard's state of a new one. One object is ticked by one run at a time."""
    return copy_of_user_object(controller, lambda clone: _core.PythonController.__init__(
        clone, controller.n_joints, safety=controller.safety, law=controller.function))


def check_picklable_controller(controller, where: str = "Scenario.controller") -> None:
    """TypeError naming the controller and what to do, when it is a PythonController: its law
    is code in this process, which a process pool or Dask cannot be sent."""
    if is_python_controller(controller):
        raise TypeError(
            f"{where}: a PythonController ({type(controller).__qualname__}) runs a law in this "
            "process, which cannot be sent to another (a ProcessPoolExecutor, Dask): run it "
            "here (neurocore.simulate, or a sweep on a thread pool: the default, or a "
            "ThreadPoolExecutor)")



def set_gains(config, **gains) -> None:
    """Set gains on ``config`` by field name, a number broadcast to a field that is a vector
    (PD + gravity's per-joint kp from one kp): ``set_gains(cfg, kp=100, kd=20)``. AttributeError
    naming a field the config does not have."""
    for name, value in gains.items():
        if not hasattr(config, name):
            raise AttributeError(f"{type(config).__name__} has no gain {name!r}")
        current = getattr(config, name)
        if np.ndim(current) > 0 and np.ndim(value) == 0:
            value = np.full(np.shape(current), float(value))
        setattr(config, name, value)


def kind_config(kind: str, setup: PaperSetup, design=None):
    """The config of ``kind`` (a key of KINDS) in the paper's setup: its type's
    :meth:`ControllerType.paper_config`, the gain design's gains when ``design`` (a
    RobotDesign) is given, then the kind's preset."""
    entry = KINDS[kind]
    config = CONTROLLER_TYPES[entry.type].paper_config(setup)
    if design is not None:
        design.apply(config)
    if entry.preset is not None:
        entry.preset(config)
    return config
