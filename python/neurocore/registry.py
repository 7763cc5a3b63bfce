"""What controllers neurocore has, in one place: Scenario, TOML files, sweeps, the command line,
the docs and the tests read these tables instead of keeping lists of their own.

Two levels:

- :data:`CONTROLLER_TYPES`: each bound controller, by the ``type`` key a scenario file gives it
  (``[controller] type = "pd"``): its config class and its controller class (names of
  ``neurocore._core``), and whether the paper's setup runs an identifier beside it
  (``observes``: a controller without an identifier of its own).
- :data:`KINDS`: the named setups of :meth:`neurocore.Scenario.paper` (``"pd"``, ``"hybrid"``,
  ``"sliding"``, ``"sign"``): a controller type and what the kind changes from that type's
  defaults.

Adding a controller is one entry in each (docs/adding.md).

The model-based baselines (:data:`MODEL_BASED`: PD + gravity, computed torque, Slotine-Li,
docs/baselines.md) are bound controllers too, but built from a config *and* a nominal model, which
a Scenario does not describe yet: they are listed here, outside CONTROLLER_TYPES and the TOML and
command-line choices, until it does.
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
    holds the arm's classes; ``observes``: the paper's setup runs the identifier beside it."""

    key: str
    config: str
    controller: str
    observes: bool = False
    summary: str = ""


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
    )
}


#: The bound controllers built from (config, nominal model): ``controller(config, model)``, the
#: model a ``NominalModel`` (a URDF robot's ``RobotNominalModel``) or ``TwoLinkNominalModel``.
MODEL_BASED: Dict[str, ControllerType] = {
    t.key: t for t in (
        ControllerType("pd_gravity", "PDGravityConfig", "PDGravityController",
                       summary="tau = -kp e - kd e' + g_hat(q)"),
        ControllerType("computed_torque", "ComputedTorqueConfig", "ComputedTorqueController",
                       summary="tau = M_hat (q*'' - kd e' - kp e) + C_hat q' + g_hat + F_hat"),
        ControllerType("slotine_li", "SlotineLiConfig", "SlotineLiController",
                       summary="tau = Y theta_hat - k s, theta_hat' = -Gamma Y^T s"),
    )
}

def _sliding(config) -> None:
    config.neural_term = False


def _sign(config) -> None:
    config.switching = _core.SwitchingLaw.sign


#: The names of :data:`KINDS`, as a type: mypy and editors catch a misspelt one before the run
#: does (a test keeps it equal to the table).
ControllerName = Literal["pd", "hybrid", "sliding", "sign"]

KINDS: Dict[str, ControllerKind] = {
    k.name: k for k in (
        ControllerKind("pd", "pd", "the PD baseline, the identifier observing on the side (the "
                       "identification experiment, Figs. 2-5)"),
        ControllerKind("hybrid", "hybrid", "u1 + u2 with the boundary layer (Figs. 6-8)"),
        ControllerKind("sliding", "hybrid", "the hybrid without the neural term (sliding mode "
                       "alone)", _sliding),
        ControllerKind("sign", "hybrid", "the hybrid with the pure sign law of eq. (34)", _sign),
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

