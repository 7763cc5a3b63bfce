"""URDF robots through Pinocchio (neurocore.RobotArm, neurocore.robots): the shipped two-link
URDF is TwoLinkArm, the UR5 and Panda of example-robot-data load with the right joints and
limits, and their dynamics are consistent. Without Pinocchio these skip, and the tests at the
end check that neurocore imports and works without it."""

import copy
import importlib.util
import math
import os
import shutil
import subprocess
import sys
import textwrap
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

import neurocore as nc
from neurocore import robots

from robot_support import needs_data, needs_robots

ROOT = Path(__file__).resolve().parents[2]

PAPER_FRICTION = dict(nu=[0.4, 0.4], kappa=[0.8, 0.8])


def urdf_joints(path):
    """name -> <joint> element of a URDF, read independently of Pinocchio (children of <robot>
    only: a <transmission> names joints too)."""
    return {j.get("name"): j for j in ET.parse(path).getroot().findall("joint")}


def random_q(robot, rng):
    limits = robot.position_limits
    lo, hi = np.maximum(limits[:, 0], -math.pi), np.minimum(limits[:, 1], math.pi)
    return rng.uniform(lo, hi)


# --- the shipped two-link URDF is TwoLinkArm --------------------------------------------------


def test_two_link_urdf_ships_with_the_package():
    path = robots.urdf_path("two_link")
    assert path.is_file()
    assert path.parent == Path(nc.__file__).resolve().parent / "data"
    assert set(urdf_joints(path)) == {"joint1", "joint2", "tip_joint"}


@needs_robots
@pytest.mark.parametrize("m_load", [0.0, 0.6])
def test_two_link_urdf_is_two_link_arm(m_load):
    robot = robots.load("two_link", friction=PAPER_FRICTION, payload=dict(mass=m_load, frame="tip"))
    arm = nc.TwoLinkArm(nc.ArmParams(m_load=m_load))
    assert robot.n_joints == 2 and robot.joint_names == ["joint1", "joint2"]
    rng = np.random.default_rng(11)
    for _ in range(50):
        q, qd = rng.uniform(-math.pi, math.pi, 2), rng.uniform(-4, 4, 2)
        tau, qdd = rng.uniform(-20, 20, 2), rng.uniform(-4, 4, 2)
        np.testing.assert_allclose(robot.mass_matrix(q), arm.mass_matrix(q), rtol=0, atol=1e-9)
        np.testing.assert_allclose(
            robot.coriolis_times_qd(q, qd), arm.coriolis_matrix(q, qd) @ qd, rtol=0, atol=1e-9
        )
        np.testing.assert_allclose(robot.gravity(q), arm.gravity(q), rtol=0, atol=1e-9)
        np.testing.assert_allclose(
            robot.forward_dynamics(q, qd, tau), arm.forward_dynamics(q, qd, tau), rtol=0, atol=1e-9
        )
        np.testing.assert_allclose(
            robot.inverse_dynamics(q, qd, qdd), arm.inverse_dynamics(q, qd, qdd), rtol=0, atol=1e-9
        )


@needs_robots
def test_two_link_urdf_steps_like_two_link_arm():
    # 2 s of the paper's PD loop at 10 kHz with RK4 (the 20 s run is in the C++ tests)
    robot = robots.load("two_link", friction=PAPER_FRICTION)
    arm = nc.TwoLinkArm()
    x = nc.ArmState(q=[0.0, 0.0], qd=[3.14, 0.6])
    y = nc.ArmState(q=[0.0, 0.0], qd=[3.14, 0.6])
    dt = 1e-4
    for k in range(20000):
        t = k * dt
        ref, ref_d = np.array([math.sin(t), math.cos(t)]), np.array([math.cos(t), -math.sin(t)])
        assert arm.step(x, -10 * (x.q - ref) - 5 * (x.qd - ref_d), dt) == nc.Status.ok
        assert robot.step(y, -10 * (y.q - ref) - 5 * (y.qd - ref_d), dt) == nc.Status.ok
    np.testing.assert_allclose(y.q, x.q, rtol=0, atol=1e-9)
    np.testing.assert_allclose(y.qd, x.qd, rtol=0, atol=1e-9)


@needs_robots
def test_from_urdf_takes_a_path_a_string_or_a_config():
    path = robots.urdf_path("two_link")
    a = nc.RobotArm.from_urdf(path, friction=PAPER_FRICTION)
    b = nc.RobotArm.from_urdf(str(path), config=nc.RobotArmConfig(nu=[0.4, 0.4], kappa=[0.8, 0.8]))
    c = nc.RobotArm.from_urdf_string(path.read_text(), friction=PAPER_FRICTION)
    q, qd, tau = np.array([0.3, -0.2]), np.array([1.0, 0.5]), np.array([2.0, -1.0])
    for other in (b, c):
        np.testing.assert_array_equal(
            a.forward_dynamics(q, qd, tau), other.forward_dynamics(q, qd, tau)
        )
    np.testing.assert_array_equal(a.config.kappa, [0.8, 0.8])
    assert repr(a) == "RobotArm('two_link_arm', n_joints=2)"
    # friction defaults to zero, payload=mass puts it at the last joint's child link
    plain = nc.RobotArm.from_urdf(path)
    np.testing.assert_array_equal(plain.friction(qd), [0.0, 0.0])
    loaded = nc.RobotArm.from_urdf(path, payload=0.5)
    assert loaded.config.payload_mass == 0.5
    assert not np.allclose(loaded.gravity(q), plain.gravity(q))


@needs_robots
def test_bad_configs_raise_config_errors_that_name_the_field():
    path = robots.urdf_path("two_link")
    with pytest.raises(nc.ConfigError, match=r"RobotArmConfig\.nu: expected 2 values .* got 3"):
        nc.RobotArm.from_urdf(path, friction=dict(nu=[0.1, 0.1, 0.1]))
    with pytest.raises(ValueError, match=r"RobotArmConfig\.kappa must be non-negative"):
        nc.RobotArm.from_urdf(path, friction=dict(kappa=[0.1, -1.0]))
    with pytest.raises(ValueError, match=r"RobotArmConfig\.payload_frame .*'hand'"):
        nc.RobotArm.from_urdf(path, payload=dict(mass=1.0, frame="hand"))
    with pytest.raises(ValueError, match=r"RobotArmConfig\.locked_joints .*'elbow'"):
        nc.RobotArm.from_urdf(path, locked_joints=["elbow"])
    with pytest.raises(ValueError, match="cannot open the URDF file"):
        nc.RobotArm.from_urdf(path.with_name("missing.urdf"))
    with pytest.raises(TypeError, match="unknown key 'viscous'"):
        nc.RobotArm.from_urdf(path, friction=dict(viscous=[0.1, 0.1]))
    with pytest.raises(ValueError, match="RobotArmConfig.friction_epsilon"):
        nc.RobotArmConfig(friction_epsilon=0.0)
    with pytest.raises(ValueError, match="unknown robot 'kuka'"):
        robots.load("kuka")


@needs_robots
def test_step_refuses_wrong_sizes_and_keeps_the_state():
    robot = robots.load("two_link", friction=PAPER_FRICTION)
    x = nc.ArmState(q=[0.1, 0.2], qd=[0.0, 0.0])
    # wrong sizes from Python are the caller's mistake: ValueError naming the argument (the C++
    # per-tick step reports them as plant_fault, tests/cpp/test_robot_arm.cpp)
    with pytest.raises(ValueError, match="RobotArm.step.tau: expected 2 values, got 3"):
        robot.step(x, np.zeros(3), 1e-3)
    assert robot.step(x, [np.nan, 0.0], 1e-3) == nc.Status.plant_fault
    assert robot.step(x, [0.0, 0.0], 0.0) == nc.Status.plant_fault
    np.testing.assert_array_equal(x.q, [0.1, 0.2])
    bad = nc.ArmState(q=[0.0] * 3, qd=[0.0] * 3)
    with pytest.raises(ValueError, match="RobotArm.step.state.q: expected 2 values, got 3"):
        robot.step(bad, [0.0, 0.0], 1e-3)
    assert robot.step(x, [0.0, 0.0], 1e-3, nc.Integrator.semi_implicit_euler) == nc.Status.ok
    with pytest.raises(ValueError, match="RobotArm.mass_matrix.q: expected 2 values, got 3"):
        robot.mass_matrix(np.zeros(3))


@needs_robots
def test_copies_are_independent_and_configs_pickle():
    import pickle

    robot = robots.load("two_link", friction=PAPER_FRICTION)
    clone = copy.deepcopy(robot)
    x, y = nc.ArmState(q=[0.1, 0.2], qd=[1.0, 0.0]), nc.ArmState(q=[0.1, 0.2], qd=[1.0, 0.0])
    for _ in range(10):
        robot.step(x, [1.0, 0.0], 1e-3)
        clone.step(y, [1.0, 0.0], 1e-3)
    np.testing.assert_array_equal(x.q, y.q)
    cfg = nc.RobotArmConfig(nu=[1.0, 2.0], payload_frame="tip", locked_joints=["joint1"])
    back = pickle.loads(pickle.dumps(cfg))
    assert repr(back) == repr(cfg)


# --- UR5 and Panda from example-robot-data ---------------------------------------------------


@needs_data
@pytest.mark.parametrize("name, n, arm_joints", [
    ("ur5", 6, ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint",
                "wrist_2_joint", "wrist_3_joint"]),
    ("panda", 7, [f"panda_joint{i}" for i in range(1, 8)]),
])
def test_named_robots_have_their_joints_and_urdf_limits(name, n, arm_joints):
    robot = robots.load(name)
    assert robot.n_joints == n
    assert robot.joint_names == arm_joints
    joints = urdf_joints(robots.urdf_path(name))
    limits = [joints[j].find("limit") for j in arm_joints]
    def values(key):
        return [float(lim.get(key)) for lim in limits]

    np.testing.assert_allclose(robot.position_limits, np.column_stack([values("lower"),
                                                                       values("upper")]))
    np.testing.assert_allclose(robot.velocity_limits, values("velocity"))
    np.testing.assert_allclose(robot.effort_limits, values("effort"))
    assert robot.position_limits.shape == (n, 2)


@needs_data
@pytest.mark.parametrize("name", ["ur5", "panda"])
def test_named_robot_dynamics_are_consistent(name):
    probe = robots.load(name)
    n = probe.n_joints
    robot = robots.load(
        name, friction=dict(nu=np.linspace(0.1, 0.6, n), kappa=np.full(n, 0.3)), payload=1.5
    )
    rng = np.random.default_rng(5)
    for _ in range(20):
        q, qd, tau = random_q(robot, rng), rng.uniform(-1, 1, n), rng.uniform(-20, 20, n)
        M = robot.mass_matrix(q)
        np.testing.assert_array_equal(M, M.T)
        assert np.linalg.eigvalsh(M).min() > 0
        qdd = robot.forward_dynamics(q, qd, tau)
        np.testing.assert_allclose(robot.inverse_dynamics(q, qd, qdd), tau, rtol=0, atol=1e-9)
        # at rest friction is zero (sign(0) = 0), so RNEA at rest is gravity alone
        zero = np.zeros(n)
        np.testing.assert_allclose(
            robot.gravity(q), robot.inverse_dynamics(q, zero, zero) - robot.friction(zero),
            rtol=0, atol=1e-12,
        )
        # M q'' + C q' + G + F = tau
        np.testing.assert_allclose(
            M @ qdd + robot.coriolis_times_qd(q, qd) + robot.gravity(q) + robot.friction(qd), tau,
            rtol=0, atol=1e-9,
        )
    # gravity compensated, without friction (Coulomb's sign(q') would kick at q' ~ 1e-18)
    x = nc.ArmState(q=random_q(probe, rng), qd=np.zeros(n))
    for _ in range(100):
        assert probe.step(x, probe.gravity(x.q), 1e-3) == nc.Status.ok
    np.testing.assert_allclose(x.qd, 0, atol=1e-9)


@needs_data
@pytest.mark.parametrize("name", ["ur5", "panda"])
def test_the_pinocchio_path_agrees_with_the_default(name):
    """dynamics="pinocchio" (pinocchio.aba, the reference) against the default, which on these
    serial arms is neurocore's serial-chain ABA: forward dynamics and a stepped trajectory."""
    n = robots.load(name).n_joints
    friction = dict(nu=np.full(n, 0.3), kappa=np.full(n, 0.5), model=nc.FrictionModel.smooth)
    keywords = dict(friction=friction, payload=dict(mass=2.0, offset=[0.01, 0.02, 0.05]))
    fast = robots.load(name, **keywords)
    reference = robots.load(name, dynamics="pinocchio", **keywords)
    assert (fast.dynamics, reference.dynamics) == ("serial_aba", "pinocchio")
    assert fast.config.dynamics == nc.RobotDynamics.automatic
    assert reference.config.dynamics == nc.RobotDynamics.pinocchio
    assert reference.dynamics_reason == "RobotArmConfig.dynamics is pinocchio"
    assert fast.dynamics_reason == f"a serial chain of {n} revolute and prismatic joints"
    rng = np.random.default_rng(3)
    worst = 0.0
    for _ in range(100):
        q, qd, tau = rng.uniform(-4, 4, n), rng.uniform(-3, 3, n), rng.uniform(-60, 60, n)
        a, b = fast.forward_dynamics(q, qd, tau), reference.forward_dynamics(q, qd, tau)
        worst = max(worst, np.max(np.abs(a - b)) / max(1.0, np.max(np.abs(b))))
    assert worst <= 1e-9
    # 0.1 s of RK4 at 10 kHz under a smooth torque (gravity held, plus a wave)
    x, y = (nc.ArmState(q=np.full(n, 0.2), qd=np.zeros(n)) for _ in range(2))
    for k in range(1000):
        tau = fast.gravity(x.q) + 2.0 * np.sin(1e-3 * k + np.arange(n))
        assert fast.step(x, tau, 1e-4) == nc.Status.ok
        assert reference.step(y, tau, 1e-4) == nc.Status.ok
    assert np.max(np.abs(x.q - 0.2)) > 1e-3  # it moved
    np.testing.assert_allclose(x.q, y.q, rtol=0, atol=1e-11)
    np.testing.assert_allclose(x.qd, y.qd, rtol=0, atol=1e-10)


@needs_data
def test_dynamics_keyword_takes_the_enum_or_its_name_and_refuses_others():
    path = robots.urdf_path("ur5")
    by_enum = nc.RobotArm.from_urdf(path, dynamics=nc.RobotDynamics.pinocchio)
    assert by_enum.dynamics == "pinocchio"
    config = nc.RobotArmConfig(dynamics=nc.RobotDynamics.pinocchio)
    assert nc.RobotArm.from_urdf(path, config=config).dynamics == "pinocchio"
    # the keyword overrides the config, as the other keywords do
    assert nc.RobotArm.from_urdf(path, config=config, dynamics="automatic").dynamics == \
        "serial_aba"
    with pytest.raises(ValueError, match=r"RobotArm.from_urdf: dynamics: expected 'automatic' "
                                         r"or 'pinocchio'.*'fast'"):
        nc.RobotArm.from_urdf(path, dynamics="fast")
    with pytest.raises(TypeError, match=r"dynamics: expected RobotDynamics, got 1"):
        nc.RobotArm.from_urdf(path, dynamics=1)
    with pytest.raises(TypeError, match="dynamics="):
        robots.load("ur5", engine="mujoco", dynamics="pinocchio")
    # a pinocchio robot and a default one differ in config, so they are not equal; each
    # pickles and copies with its path
    default = robots.load("ur5")
    assert by_enum != default
    import pickle

    assert pickle.loads(pickle.dumps(by_enum)).dynamics == "pinocchio"
    assert copy.copy(by_enum).dynamics == "pinocchio"


@needs_robots
def test_a_tree_falls_back_to_pinocchio_and_says_why():
    urdf = textwrap.dedent("""\
        <robot name="fork"><link name="base"/>
        <link name="a"><inertial><mass value="1"/>
          <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
        <link name="b"><inertial><mass value="1"/>
          <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
        <joint name="ja" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
          <limit effort="1" velocity="1" lower="-1" upper="1"/></joint>
        <joint name="jb" type="revolute"><parent link="base"/><child link="b"/><axis xyz="0 1 0"/>
          <limit effort="1" velocity="1" lower="-1" upper="1"/></joint></robot>""")
    tree = nc.RobotArm.from_urdf_string(urdf)
    assert tree.dynamics == "pinocchio"
    assert tree.dynamics_reason == ("joint 'jb' hangs from the base, not from the joint before it "
                                    "('ja'): the model is a tree, not a serial chain")


@needs_data
def test_loading_needs_no_meshes(tmp_path):
    # the URDF alone, away from example-robot-data's mesh folders
    alone = tmp_path / "ur5.urdf"
    shutil.copy(robots.urdf_path("ur5"), alone)
    robot = nc.RobotArm.from_urdf(alone)
    assert robot.n_joints == 6


@needs_data
def test_matches_pinocchios_own_python_bindings():
    pin = pytest.importorskip("pinocchio", reason="pin (Pinocchio's Python bindings) not installed")
    path = robots.urdf_path("ur5")
    model = pin.buildModelFromUrdf(str(path))
    data = model.createData()
    robot = robots.load("ur5")
    rng = np.random.default_rng(9)
    for _ in range(5):
        q, qd, tau = random_q(robot, rng), rng.uniform(-1, 1, 6), rng.uniform(-10, 10, 6)
        np.testing.assert_allclose(
            robot.forward_dynamics(q, qd, tau), pin.aba(model, data, q, qd, tau), atol=1e-9
        )
        np.testing.assert_allclose(robot.gravity(q), pin.computeGeneralizedGravity(model, data, q),
                                   atol=1e-9)


def test_named_robots_say_what_to_install_without_robot_data(monkeypatch):
    import importlib.metadata

    def missing(name):
        raise importlib.metadata.PackageNotFoundError(name)

    from neurocore import robot_data

    monkeypatch.setattr(robot_data, "_distribution", missing)
    with pytest.raises(robots.RobotDataUnavailable, match=r"pip install \"\.\[robots\]\""):
        robots.load("ur5")


# --- without Pinocchio ---------------------------------------------------------------------


def _python(code):
    env = {k: v for k, v in os.environ.items() if k != "LD_PRELOAD" or "asan" in v}
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], env=env,
                          capture_output=True, text=True, timeout=300)


def test_import_neither_imports_nor_loads_pinocchio():
    proc = _python("""
        import sys
        import neurocore
        from neurocore import robots
        loaded = [m for m in sys.modules if m.split(".")[0] in ("pinocchio", "eigenpy")]
        assert not loaded, loaded
        assert "neurocore._robot" not in sys.modules
        maps = open("/proc/self/maps").read()
        assert "libpinocchio" not in maps
        print("ok")
    """)
    assert proc.returncode == 0 and proc.stdout.strip() == "ok", proc.stderr


def test_without_libpinocchio_robotarm_says_to_install_the_robots_extra():
    # every build has neurocore._robot; without the robots extra its libraries do not load
    proc = _python("""
        import sys
        class Block:
            def find_spec(self, name, path=None, target=None):
                if name == "neurocore._robot":
                    raise ImportError("libpinocchio_default.so.4.1: cannot open shared object")
        sys.meta_path.insert(0, Block())
        import neurocore as nc
        try:
            nc.RobotArm
        except ImportError as err:
            assert "shared libraries" in str(err), err
            assert 'pip install ".[robots]" (from a clone of neurocore)' in str(err), err
        else:
            raise AssertionError("RobotArm without libpinocchio")
        print("ok")
    """)
    assert proc.returncode == 0 and proc.stdout.strip() == "ok", proc.stderr


def test_the_package_works_without_pinocchio():
    # neurocore._robot and Pinocchio made unimportable, as on a machine without them
    proc = _python("""
        import sys
        class Block:
            def find_spec(self, name, path=None, target=None):
                if name == "neurocore._robot" or name.split(".")[0] == "pinocchio":
                    raise ModuleNotFoundError(f"No module named {name!r}", name=name)
        sys.meta_path.insert(0, Block())
        import neurocore as nc
        r = nc.simulate(nc.Scenario.paper("pd", duration=0.2))
        assert r.q.shape[1] == 2
        try:
            nc.RobotArm
        except ImportError as err:
            assert "built without Pinocchio" in str(err) and "pip install" in str(err), err
        else:
            raise AssertionError("RobotArm without Pinocchio")
        try:
            nc.robots.load("two_link")
        except ImportError as err:
            assert "pip install" in str(err)
        print("ok")
    """)
    assert proc.returncode == 0 and proc.stdout.strip() == "ok", proc.stderr


@needs_robots
def test_type_stubs_cover_the_robot_extension():
    import ast

    from neurocore import _robot

    stub = Path(_robot.__file__).with_name("_robot.pyi")
    if not stub.exists():
        stub = ROOT / "python" / "neurocore" / "_robot.pyi"
    tree = ast.parse(stub.read_text())
    declared = {n.name for n in tree.body if isinstance(n, (ast.ClassDef, ast.FunctionDef))}
    public = {n for n in dir(_robot) if not n.startswith("_") and n != "pinocchio_version"}
    assert public <= declared, sorted(public - declared)


def test_robot_module_is_optional_in_the_source_tree():
    # nothing of the package imports neurocore._robot or Pinocchio by an import statement,
    # anywhere (they load through robots._extension), except for type checkers under
    # `if TYPE_CHECKING:`, which never runs
    import ast

    def imported(node):
        if isinstance(node, ast.If) and getattr(node.test, "id", None) == "TYPE_CHECKING":
            return
        if isinstance(node, ast.Import):
            yield from (alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0:
            yield node.module or ""
        for child in ast.iter_child_nodes(node):
            yield from imported(child)

    for path in (ROOT / "python" / "neurocore").glob("*.py"):
        names = set(imported(ast.parse(path.read_text())))
        assert "neurocore._robot" not in names, path
        assert not [n for n in names if n.split(".")[0] == "pinocchio"], path
    assert importlib.util.find_spec("neurocore.robots") is not None


@needs_data
def test_docs_robot_example_runs(capsys):
    import re

    readme = (ROOT / "docs" / "robots.md").read_text()
    block = next(b for b in re.findall(r"```python\n(.*?)```", readme, flags=re.S)
                 if "nc.robots.load" in b)
    namespace = {}
    exec(compile(block, "docs/robots.md", "exec"), namespace)  # noqa: S102
    assert capsys.readouterr().out.split() == ["6", "7"]
    assert namespace["status"] == nc.Status.ok
    assert namespace["two_link"].n_joints == 2


@needs_data
def test_docs_dynamics_example_runs(capsys):
    import re

    page = (ROOT / "docs" / "robots.md").read_text()
    block = next(b for b in re.findall(r"```python\n(.*?)```", page, flags=re.S)
                 if 'dynamics="pinocchio"' in b)
    namespace = {}
    exec(compile(block, "docs/robots.md", "exec"), namespace)  # noqa: S102
    assert capsys.readouterr().out.splitlines() == ["serial_aba pinocchio", "pinocchio"]
    assert namespace["tree"].dynamics_reason.startswith(
        "joint 'panda_finger_joint2' hangs from joint 'panda_joint7'")
