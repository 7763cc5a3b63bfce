"""The shipped robots' data: which robots neurocore names, where their URDFs are installed,
and what to install when they are not. A leaf module (it imports no other neurocore module),
which neurocore.robots (RobotArm, Pinocchio) and neurocore.mujoco (MujocoArm) both read, so
that neither needs the other to find a robot."""

from __future__ import annotations

import importlib.metadata
from pathlib import Path

__all__ = ["ROBOTS", "RobotDataUnavailable", "urdf_path"]

#: what to run, from a clone of neurocore, for RobotArm and the shipped robots
_INSTALL = 'pip install ".[robots]" (from a clone of neurocore)'


class RobotDataUnavailable(ImportError):
    """The URDF of a named robot is not installed (it comes with example-robot-data)."""


#: name -> (URDF path inside example-robot-data's robots folder, or None for neurocore's own,
#: joints locked by default)
ROBOTS = {
    "two_link": (None, ()),
    "ur5": ("ur_description/urdf/ur5_robot.urdf", ()),
    "panda": ("panda_description/urdf/panda.urdf", ("panda_finger_joint1", "panda_finger_joint2")),
}


def _distribution(name: str):
    return importlib.metadata.distribution(name)


def _robots_dir() -> Path:
    try:
        dist = _distribution("example-robot-data")
    except importlib.metadata.PackageNotFoundError as err:
        raise RobotDataUnavailable(
            "the UR5 and Panda URDFs come from example-robot-data, which is not installed: "
            f"{_INSTALL}"
        ) from err
    return Path(dist.locate_file("cmeel.prefix/share/example-robot-data/robots"))


def urdf_path(name: str) -> Path:
    """The URDF file of a robot of :data:`ROBOTS`."""
    if name not in ROBOTS:
        raise ValueError(f"unknown robot {name!r}; known: {', '.join(sorted(ROBOTS))}")
    relative = ROBOTS[name][0]
    if relative is None:
        return Path(__file__).resolve().with_name("data") / "two_link_arm.urdf"
    path = _robots_dir() / relative
    if not path.is_file():
        raise RobotDataUnavailable(
            f"{path} is missing from example-robot-data "
            f"{_distribution('example-robot-data').version}: reinstall it "
            "(pip install --force-reinstall example-robot-data)"
        )
    return path
