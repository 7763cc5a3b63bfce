"""The optional parts are where users look for them: ``nc.robots``, ``nc.RobotArm``,
``nc.mujoco`` and ``nc.MujocoArm`` load on first use (PEP 562) and ``dir(nc)`` lists them, so
completion finds them; ``from neurocore import *`` binds ``robots`` but neither the classes (a
star import would load them) nor ``mujoco`` (it would shadow MuJoCo's own package). What they
cost at import is tests/python/test_import_cost.py's."""

import subprocess
import sys
import textwrap

import pytest

import neurocore as nc
from neurocore import mujoco as nc_mujoco
from neurocore import robots as nc_robots
from robot_support import HAVE_MUJOCO, HAVE_ROBOTS, WHY_NO_MUJOCO, WHY_NOT

LAZY = ("robots", "mujoco", "RobotArm", "RobotArmConfig", "MujocoArm", "MujocoArmConfig",
        "MujocoIntegrator")


def test_dir_lists_the_lazy_names_and_all_only_the_light_module():
    listed = dir(nc)
    assert set(LAZY) <= set(listed)
    assert listed == sorted(listed) and "simulate" in listed and "Scenario" in listed
    assert "robots" in nc.__all__
    assert not {"mujoco", "RobotArm", "MujocoArm"} & set(nc.__all__)
    assert all(hasattr(nc, name) for name in nc.__all__)  # every listed name resolves


def test_the_modules_are_the_submodules():
    assert nc.robots is nc_robots and nc.mujoco is nc_mujoco


@pytest.mark.skipif(not HAVE_ROBOTS, reason=f"no RobotArm here: {WHY_NOT}")
def test_robot_arm_is_the_extension_class():
    from neurocore import _robot

    assert nc.RobotArm is _robot.RobotArm and nc.RobotArmConfig is _robot.RobotArmConfig


@pytest.mark.skipif(not HAVE_MUJOCO, reason=f"no MujocoArm here: {WHY_NO_MUJOCO}")
def test_mujoco_arm_is_the_extension_class_and_runs():
    from neurocore import _mujoco

    assert nc.MujocoArm is _mujoco.MujocoArm and nc.MujocoArmConfig is _mujoco.MujocoArmConfig
    assert nc.MujocoIntegrator is _mujoco.MujocoIntegrator
    arm = nc.MujocoArm.from_file(nc.mujoco.model_path())
    assert arm.n_joints == 2
    result = nc.simulate(nc.Scenario.paper("pd", arm=arm, duration=0.05))
    assert result.q.shape == (len(result.t), 2) and not result.diverged


def test_an_unknown_name_is_still_an_attribute_error():
    with pytest.raises(AttributeError, match="has no attribute 'MujocoArms'"):
        nc.MujocoArms  # noqa: B018
    assert not hasattr(nc, "RobotArmConfigs")


def test_star_import_binds_robots_but_not_mujoco():
    namespace: dict = {}
    exec("from neurocore import *", namespace)
    assert namespace["robots"] is nc_robots
    assert "mujoco" not in namespace and "MujocoArm" not in namespace


def _python(code: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True,
                          text=True, timeout=120)


def test_a_missing_extra_still_names_the_exact_pip_install():
    # neurocore._mujoco's library missing (the mujoco extra not installed) and neurocore._robot's
    # (the robots extra): nc.MujocoArm and nc.RobotArm say what to install, as the modules do
    proc = _python("""
        import sys
        class Block:
            def find_spec(self, name, path=None, target=None):
                if name in ("neurocore._mujoco", "neurocore._robot"):
                    raise ImportError(f"{name}: cannot open shared object file")
        sys.meta_path.insert(0, Block())
        import neurocore as nc
        for name, extra in (("MujocoArm", "mujoco"), ("RobotArm", "robots")):
            try:
                getattr(nc, name)
            except ImportError as err:
                print(name, f'pip install ".[{extra}]" (from a clone of neurocore)' in str(err))
            else:
                print(name, "loaded")
    """)
    assert proc.stdout.split() == ["MujocoArm", "True", "RobotArm", "True"], proc.stderr
