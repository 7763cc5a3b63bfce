"""Every controller kind on every plant engine at every joint count the core accepts (issue 30:
a model-based baseline on a two-joint robot was a SIGSEGV, because no test ran that cell).

Each cell builds the paper's setup of the kind for the arm (``Scenario.paper(kind, arm=...)``)
and runs it briefly: it must finish with finite torques within the controller's limits, or be
refused with a ValueError that says why (a model-based controller needs a nominal model, which
only the paper's arm and a RobotArm have). Never a crash, never a NaN torque."""

import numpy as np
import pytest

import neurocore as nc
from neurocore import _core, registry
from robot_support import HAVE_MUJOCO, HAVE_ROBOTS

KINDS = registry.kind_names()
COUNTS = (1, 2, 3, 6, 7)  # the Dynamic path, the fixed-size 2, 6 and 7, and between
FIXED = (2, 6, 7)  # the fixed joint counts of NEUROCORE_FOR_EACH_JOINT_COUNT


def chain_urdf(n: int) -> str:
    """n revolute joints about y, 0.3 m links of 1 kg, effort limits 50 N m."""
    links = ['<link name="base"/>']
    joints = []
    for i in range(n):
        links.append(
            f'<link name="l{i}"><inertial><origin xyz="0 0 -0.15"/><mass value="1"/>'
            '<inertia ixx="0.01" iyy="0.01" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>'
            '</link>')
        parent = "base" if i == 0 else f"l{i - 1}"
        z = 0 if i == 0 else -0.3
        joints.append(
            f'<joint name="j{i}" type="revolute"><parent link="{parent}"/><child link="l{i}"/>'
            f'<origin xyz="0 0 {z}"/><axis xyz="0 1 0"/>'
            '<limit lower="-3" upper="3" effort="50" velocity="10"/></joint>')
    return '<robot name="chain">' + "".join(links + joints) + "</robot>"


def chain_mjcf(n: int) -> str:
    body = ""
    for i in reversed(range(n)):
        z = 0 if i == 0 else -0.3
        body = (f'<body name="l{i}" pos="0 0 {z}"><joint name="j{i}" axis="0 1 0"/>'
                '<geom type="capsule" fromto="0 0 0 0 0 -0.3" size="0.02" mass="1"/>'
                f"{body}</body>")
    return f"<mujoco><worldbody>{body}</worldbody></mujoco>"


class Damped(_core.Plant):
    """A Python plant: n decoupled unit inertias with unit damping, semi-implicit Euler."""

    def __init__(self, n):
        super().__init__(n)

    def step(self, q, qd, tau, dt):
        qd = qd + dt * (tau - qd)
        return q + dt * qd, qd


def arms():
    yield "paper", 2, lambda: _core.ArmParams()
    for n in COUNTS:
        yield "python", n, lambda n=n: Damped(n)
    if HAVE_ROBOTS:
        for n in COUNTS:
            yield "pinocchio", n, lambda n=n: nc.RobotArm.from_urdf_string(chain_urdf(n))
    if HAVE_MUJOCO:
        from neurocore import mujoco
        for n in COUNTS:
            yield "mujoco", n, lambda n=n: mujoco.MujocoArm.from_string(chain_mjcf(n))


CELLS = [(kind, engine, n, make) for kind in KINDS for engine, n, make in arms()]


@pytest.mark.parametrize("kind, engine, n, make", CELLS,
                         ids=[f"{k}-{e}-{n}" for k, e, n, _ in CELLS])
def test_every_kind_runs_on_every_plant_or_is_refused_saying_why(kind, engine, n, make):
    arm = make()
    model_based = registry.CONTROLLER_TYPES[registry.KINDS[kind].type].model_based
    if model_based and engine in ("python", "mujoco"):
        with pytest.raises(ValueError, match="has no nominal model"):
            nc.simulate(nc.Scenario.paper(kind, arm=arm, duration=0.02))
        return
    scenario = nc.Scenario.paper(kind, arm=arm, duration=0.02)
    result = nc.simulate(scenario)
    # issue 27: 2, 6 and 7 joints run the fixed-size loop with every kind's fixed-size form
    assert _core.simulate(*scenario.build()).fixed_size == (n in FIXED)
    assert result.n_joints == n
    assert result.ticks == scenario.sim.steps and not result.diverged
    assert np.all(np.isfinite(result.tau)) and np.all(np.isfinite(result.q))
    limit = np.asarray(scenario.controller.safety.torque_limit)
    assert np.all(np.abs(result.tau) <= limit + 1e-12)
