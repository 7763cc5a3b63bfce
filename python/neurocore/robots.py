"""Robots from URDF files, simulated by Pinocchio: an optional part of neurocore.

``neurocore.RobotArm`` (with ``RobotArmConfig`` and ``RobotDynamics``; its state is
``neurocore.ArmState``) lives in
the extension module ``neurocore._robot``, which is built only when the build finds Pinocchio
and which links PyPI's ``libpinocchio``; nothing here imports it, or Pinocchio, before first
use, so ``import neurocore`` works without either. :func:`load` builds the named robots:
``"ur5"`` and ``"panda"`` from the URDFs of PyPI's ``example-robot-data`` (the Panda's two
finger joints locked, leaving its 7 arm joints), and ``"two_link"``, the paper's arm shipped
with neurocore (``data/two_link_arm.urdf``, equal to ``TwoLinkArm()``). Meshes are never loaded:
dynamics needs only the URDF's inertias.

Install: ``pip install ".[robots]"`` from a clone of neurocore (libpinocchio's shared libraries
and example-robot-data's URDFs; every build of neurocore compiles RobotArm, since libpinocchio
is a build requirement).
"""

from __future__ import annotations

import importlib
import importlib.metadata
from pathlib import Path
from typing import TYPE_CHECKING, Literal, overload

from neurocore import engines
from neurocore.robot_data import _INSTALL, ROBOTS, RobotDataUnavailable, _distribution, urdf_path

if TYPE_CHECKING:  # what type checkers see; at run time they load on first use (__getattr__)
    from neurocore._mujoco import MujocoArm
    from neurocore._robot import RobotArm as RobotArm
    from neurocore._robot import RobotArmConfig as RobotArmConfig

__all__ = [
    "ROBOTS",
    "RobotDataUnavailable",
    "RobotSupportUnavailable",
    "load",
    "urdf_path",
]

class RobotSupportUnavailable(ImportError):
    """neurocore's RobotArm cannot be used here: neurocore was built without Pinocchio, or
    libpinocchio is missing or is another version than the one it was built against."""


_EXPORTED = ("RobotArm", "RobotArmConfig", "RobotDynamics")



def _extension():
    """neurocore._robot, or RobotSupportUnavailable saying what to install."""
    try:
        module = importlib.import_module("neurocore._robot")
    except ModuleNotFoundError as err:
        if err.name != "neurocore._robot":
            raise
        raise RobotSupportUnavailable(
            "neurocore.RobotArm is not available: this neurocore was built without Pinocchio "
            f"(NEUROCORE_WITH_PINOCCHIO=OFF). Reinstall it with RobotArm: {_INSTALL}."
        ) from err
    except ImportError as err:  # the module is there, libpinocchio's shared libraries are not
        raise RobotSupportUnavailable(
            "neurocore.RobotArm needs libpinocchio's shared libraries, which did not load "
            f"({err}): {_INSTALL} in this environment."
        ) from err
    try:
        installed = _distribution("libpinocchio").version
    except importlib.metadata.PackageNotFoundError:
        installed = None  # Pinocchio from elsewhere (a system install): the loader found it
    built = module.pinocchio_version
    if installed is not None and installed.split(".")[:2] != built.split(".")[:2]:
        raise RobotSupportUnavailable(
            f"neurocore's RobotArm was built against Pinocchio {built} but libpinocchio "
            f"{installed} is installed: pip install 'libpinocchio=={built}', or reinstall "
            f"neurocore against it: {_INSTALL}"
        )
    return module


def __getattr__(name: str):
    if name in _EXPORTED:
        return getattr(_extension(), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


@overload
def load(name: str, *, friction=None, payload=None, locked_joints=None, config=None,
         engine: Literal["pinocchio"] = "pinocchio", **engine_options) -> RobotArm: ...


@overload
def load(name: str, *, friction=None, payload=None, locked_joints=None, config=None,
         engine: Literal["mujoco"], **engine_options) -> MujocoArm: ...


def load(name: str, *, friction=None, payload=None, locked_joints=None, config=None,
         engine: str = "pinocchio", dynamics=None, **engine_options):
    """A ``RobotArm`` of a robot of :data:`ROBOTS`: ``"two_link"``, ``"ur5"`` (6 joints),
    ``"panda"`` (7 joints: fingers locked unless ``locked_joints`` or ``config`` lock others).
    The keywords are those of ``RobotArm.from_urdf``: ``friction=dict(nu=[...], kappa=[...])``
    per joint, ``payload=mass`` or ``dict(mass=, frame=, offset=)``, ``dynamics="pinocchio"``
    for ``pinocchio.aba`` instead of neurocore's serial-chain algorithm (the default on these
    serial arms; ``robot.dynamics`` says which one runs).

    ``engine="mujoco"`` gives the same robot simulated by MuJoCo instead, a
    ``neurocore.mujoco.MujocoArm`` (see :func:`neurocore.mujoco.load`): ``config`` is then a
    ``MujocoArmConfig`` and further keywords are its fields (``contact=``, ``timestep=``...);
    friction and payload are the model's own there."""
    if engine != "pinocchio":  # another engine of neurocore.engines loads it its way
        if engine not in engines.file_engines():
            raise ValueError(f"unknown engine {engine!r}; known: "
                             f"{', '.join(engines.file_engines())}")
        other = engines.file_engines()[engine]
        if friction is not None or payload is not None:
            raise TypeError(f"robots.load(engine={engine!r}): friction and payload are the "
                            f"model's own in {engine} (joint damping, frictionloss, bodies)")
        if dynamics is not None:
            raise TypeError(f"robots.load(engine={engine!r}): dynamics= chooses RobotArm's "
                            f"forward dynamics; {engine} has its own")
        if locked_joints is not None:
            engine_options["locked_joints"] = list(locked_joints)
        return other.load(name, config=config, **engine_options)
    if engine_options:
        raise TypeError(f"robots.load: unexpected keywords {sorted(engine_options)}")
    path = urdf_path(name)
    # getattr: a config that is no RobotArmConfig is from_urdf's to refuse, naming it
    if locked_joints is None and not getattr(config, "locked_joints", None):
        locked_joints = list(ROBOTS[name][1])
    robot = _extension().RobotArm.from_urdf(
        path, friction=friction, payload=payload, locked_joints=locked_joints, dynamics=dynamics,
        config=config
    )
    robot._robot_name = name  # a scenario file names it so: robot = "ur5" (scenario_toml)
    return robot


def _text(path: Path) -> str:
    # as the binding reads a URDF: bytes as UTF-8, newlines untranslated
    return path.read_bytes().decode("utf-8", errors="replace")


def _checked_attributes(urdf: str, attributes) -> dict:
    """The attributes of an unpickled RobotArm, checked against the URDF text it is rebuilt from
    (``RobotArm.__setstate__`` calls this): a pickle is data anyone can edit, and what it claims
    about the robot must hold. ``_urdf`` must be that text; ``_urdf_path``, when the file is
    there, must hold that text (a file that is not there is no claim this machine can check:
    it is dropped, and the robot then has no file, as one built from_urdf_string); a
    ``_robot_name`` must name a robot of :data:`ROBOTS` whose installed URDF is that text
    (dropped when its data is not installed here). Anything else: ValueError saying what."""
    if not isinstance(attributes, dict):
        raise ValueError(f"RobotArm pickle state: attributes must be a dict, got "
                         f"{type(attributes).__name__}")
    out = dict(attributes)
    if out.get("_urdf", urdf) != urdf:
        raise ValueError("RobotArm pickle state: its _urdf is not the URDF it is built from")
    out["_urdf"] = urdf
    path = out.get("_urdf_path")
    if path is not None:
        if not isinstance(path, str) or not Path(path).is_absolute():
            raise ValueError(f"RobotArm pickle state: _urdf_path must be an absolute path, "
                             f"got {path!r}")
        if Path(path).is_file():
            if _text(Path(path)) != urdf:
                raise ValueError(f"RobotArm pickle state: {path} holds another URDF than the "
                                 "one the robot is built from")
        else:
            out["_urdf_path"] = None
    else:
        out["_urdf_path"] = None
    name = out.get("_robot_name")
    if name is not None:
        if not isinstance(name, str) or name not in ROBOTS:
            raise ValueError(f"RobotArm pickle state: unknown robot name {name!r}")
        try:
            shipped = _text(urdf_path(name))
        except RobotDataUnavailable:
            del out["_robot_name"]
        else:
            if shipped != urdf:
                raise ValueError(f"RobotArm pickle state: it claims to be {name!r}, whose URDF "
                                 "is another")
    return out
