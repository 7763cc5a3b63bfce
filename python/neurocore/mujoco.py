"""Robots simulated by MuJoCo: an optional part of neurocore.

``neurocore.mujoco.MujocoArm`` (with ``MujocoArmConfig`` and ``MujocoIntegrator``; its state is
``neurocore.ArmState``; also ``neurocore.MujocoArm``) lives in the extension module
``neurocore._mujoco``, built only when the build finds MuJoCo (every pip build does: PyPI's
``mujoco-core`` ships its C library and headers) and linked to that library; nothing here
imports it before first use, so ``import neurocore`` works without it.

A ``MujocoArm`` is a ``neurocore.Plant``: ``neurocore._core.simulate`` (and a Scenario)
drives it like a ``RobotArm``. It is built from an MJCF or URDF model
(``MujocoArm.from_file(path)``, ``from_string(xml)``, or :func:`load` for the named robots);
the controller's torque enters as generalized joint forces (``qfrc_applied``), the model's
actuators switched off, and MuJoCo
integrates at ``config.timestep`` (the simulation's dt, 1e-4 s by default) with its RK4 unless
``config.integrator`` says otherwise (a run's ``SimConfig.integrator`` must be the arm's
``integrator``: ``rk4``, or ``semi_implicit_euler`` for MuJoCo's euler, implicit and
implicitfast; ``simulate`` refuses another). The model's damping, armature, friction loss, joint
limits and contact act as MuJoCo computes them; mesh geoms are dropped (the dynamics need the
inertias only).

Install, from a clone: ``pip install ".[mujoco]"`` (every pip build compiles MujocoArm;
the extra installs the MuJoCo library it runs against, mujoco-core), or
``pip install ".[robots,mujoco]"`` for the UR5 and Panda (their URDFs come with the robots
extra).
"""

from __future__ import annotations

import importlib
import importlib.metadata
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # what type checkers see; at run time they load on first use (__getattr__)
    from neurocore._mujoco import MujocoArm as MujocoArm
    from neurocore._mujoco import MujocoArmConfig as MujocoArmConfig
    from neurocore._mujoco import MujocoIntegrator as MujocoIntegrator

__all__ = [
    "MujocoSupportUnavailable",
    "contact_scene",
    "load",
    "model_path",
]

_INSTALL = 'pip install ".[mujoco]" (from a clone of neurocore)'
_EXPORTED = ("MujocoArm", "MujocoArmConfig", "MujocoIntegrator")


class MujocoSupportUnavailable(ImportError):
    """neurocore's MujocoArm cannot be used here: neurocore was built without MuJoCo, or
    libmujoco is missing or is another version than the one it was built against."""


def _extension():
    """neurocore._mujoco, or MujocoSupportUnavailable saying what to install."""
    try:
        module = importlib.import_module("neurocore._mujoco")
    except ModuleNotFoundError as err:
        if err.name != "neurocore._mujoco":
            raise
        raise MujocoSupportUnavailable(
            "neurocore.mujoco.MujocoArm is not available: this neurocore was built without "
            f"MuJoCo (configured with NEUROCORE_WITH_MUJOCO=OFF). From a clone, {_INSTALL} "
            "builds it with MujocoArm."
        ) from err
    except ImportError as err:  # the module is there, libmujoco is not (or another version)
        raise MujocoSupportUnavailable(
            f"neurocore.mujoco.MujocoArm needs MuJoCo's library, which did not load ({err}): "
            f"{_INSTALL}, the version neurocore was built against, or rebuild neurocore."
        ) from err
    return module


def __getattr__(name: str):
    if name in _EXPORTED:
        return getattr(_extension(), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def model_path(name: str = "two_link") -> Path:
    """The MJCF of a model shipped with neurocore: ``"two_link"``, the paper's arm."""
    if name != "two_link":
        raise ValueError(f"unknown shipped model {name!r}; known: two_link")
    return Path(__file__).resolve().with_name("data") / "two_link_arm.xml"


def contact_scene(table_height: float = -1.2) -> str:
    """The paper's two-link arm (MJCF text) above a table whose top is at ``table_height`` [m]
    (the shoulder is at 0). The paper's reference q* = (sin t, cos t) takes the tip down to
    z = 2 sin(-1) = -1.68 m at t = 3π/2, so with the default height the tip sphere (radius
    0.05 m) lands on the table partway through every period."""
    xml = model_path().read_text()
    half = 0.25
    table = (
        f'<geom name="table" type="box" pos="0 0 {table_height - half!r}" size="4 1 {half}" '
        'contype="1" conaffinity="1"/>\n    '
    )
    at = xml.index('<body name="link1">')
    return xml[:at] + table + xml[at:]


def load(name: str, *, config=None, **fields) -> MujocoArm:
    """A ``MujocoArm`` of a named robot: ``"two_link"`` (the paper's arm, MJCF shipped with
    neurocore), or ``"ur5"`` / ``"panda"`` (example-robot-data's URDFs, as
    ``neurocore.robots.load`` uses them; the Panda's fingers locked). Keywords are
    ``MujocoArmConfig`` fields (``timestep=``, ``contact=``, ``locked_joints=``, ...)."""
    extension = _extension()
    if name == "two_link":
        path = model_path()
    else:
        from neurocore import robot_data  # the robots' data, not RobotArm's module

        path = robot_data.urdf_path(name)  # ValueError for an unknown name
        locked = list(robot_data.ROBOTS[name][1])
        unlocked = config is None or not config.locked_joints
        if locked and "locked_joints" not in fields and unlocked:
            fields["locked_joints"] = locked
    robot = extension.MujocoArm.from_file(path, config=config, **fields)
    robot._robot_name = name
    return robot


def installed_version() -> str | None:
    """The installed ``mujoco`` (or ``mujoco-core``) distribution's version, or None."""
    for dist in ("mujoco-core", "mujoco"):
        try:
            return importlib.metadata.distribution(dist).version
        except importlib.metadata.PackageNotFoundError:
            continue
    return None
