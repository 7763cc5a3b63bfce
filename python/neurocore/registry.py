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
  ``"computed_torque"``, ``"slotine_li"`` of docs/baselines.md): a controller type and what the
  kind changes from that type's defaults.

Adding a controller is one entry in each (docs/adding.md).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Dict, Literal, Optional

from neurocore import _core

__all__ = ["CONTROLLER_TYPES", "ControllerKind", "ControllerName", "ControllerType", "KINDS",
           "MODEL_BASED", "kind_names", "type_of"]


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


@dataclass(frozen=True)
class ControllerKind:
    """A named setup of Scenario.paper: the controller type ``type`` (a key of
    CONTROLLER_TYPES) with ``preset`` applied to its default config (None: the defaults)."""

    name: str
    type: str
    summary: str
    preset: Optional[Callable[[object], None]] = None


CONTROLLER_TYPES: Dict[str, ControllerType] = {
    t.key: t for t in (
        ControllerType("pd", "PDConfig", "PDController", observes=True,
                       summary="tau = -kp (q - q*) - kd (q' - q*'), eq. (36)"),
        ControllerType("hybrid", "HybridConfig", "HybridController",
                       summary="u1 + u2: direct linearization on the DNN identifier plus "
                               "sliding mode, eqs. (26)-(35)"),
        # the model-based baselines: controller(config, model), the model a NominalModel (a URDF
        # robot's RobotNominalModel) or TwoLinkNominalModel
        ControllerType("pd_gravity", "PDGravityConfig", "PDGravityController", model_based=True,
                       summary="tau = -kp e - kd e' + g_hat(q)"),
        ControllerType("computed_torque", "ComputedTorqueConfig", "ComputedTorqueController",
                       model_based=True,
                       summary="tau = M_hat (q*'' - kd e' - kp e) + C_hat q' + g_hat + F_hat"),
        ControllerType("slotine_li", "SlotineLiConfig", "SlotineLiController", model_based=True,
                       summary="tau = Y theta_hat - k s, theta_hat' = -Gamma Y^T s"),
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
ControllerName = Literal["pd", "hybrid", "sliding", "sign", "pd_gravity", "computed_torque",
                         "slotine_li"]

KINDS: Dict[str, ControllerKind] = {
    k.name: k for k in (
        ControllerKind("pd", "pd", "the PD baseline, the identifier observing on the side (the "
                       "identification experiment, Figs. 2-5)"),
        ControllerKind("hybrid", "hybrid", "u1 + u2 with the boundary layer (Figs. 6-8)"),
        ControllerKind("sliding", "hybrid", "the hybrid without the neural term (sliding mode "
                       "alone)", _sliding),
        ControllerKind("sign", "hybrid", "the hybrid with the pure sign law of eq. (34)", _sign),
        ControllerKind("pd_gravity", "pd_gravity", "PD + gravity compensation from the nominal "
                       "model (docs/baselines.md)"),
        ControllerKind("computed_torque", "computed_torque", "computed torque on the nominal "
                       "model (docs/baselines.md)"),
        ControllerKind("slotine_li", "slotine_li", "Slotine-Li adaptive control from the "
                       "nominal model, Gamma = I (docs/baselines.md)"),
    )
}


def kind_names() -> tuple:
    """The kinds of Scenario.paper, in table order."""
    return tuple(KINDS)


def type_of(config) -> ControllerType:
    """The controller type whose config class ``config`` is an instance of (by class name, which
    the fixed and the n-joint classes share); TypeError naming the known ones otherwise."""
    name = type(config).__name__
    for entry in CONTROLLER_TYPES.values():
        if entry.config == name:
            return entry
    known = ", ".join(t.config for t in CONTROLLER_TYPES.values())
    raise TypeError(f"a controller config must be one of {known}, got {name}")

