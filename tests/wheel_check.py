"""What `make wheel-check` runs inside a fresh virtual environment that has only the wheel of
`make wheel` and its robots and mujoco extras installed: the compiled modules load from that
environment (not from a source tree) and give the results they give in the tests.

- the paper's experiment prints the README's number (quick start 1: 0.0054 rad);
- the paper's arm written as MJCF and run by MuJoCo (neurocore._mujoco, linking libmujoco from
  mujoco-core's wheel) has the mass matrix and forward dynamics of neurocore's own TwoLinkArm;
- the UR5 from its URDF through Pinocchio (neurocore._robot, linking libpinocchio from its
  wheel) and through MuJoCo has the same mass matrix in both engines, and the paper's hybrid
  runs it without diverging.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

import neurocore as nc
from neurocore import _core, _mujoco, _robot

prefix = Path(sys.prefix).resolve()
for module in (nc, _core, _robot, _mujoco):
    where = Path(module.__file__).resolve()
    assert prefix in where.parents, f"{module.__name__} loaded from {where}, not from {prefix}"

result = nc.simulate(nc.Scenario.paper("hybrid", duration=20.0))
rms = result.metrics()["rms_tracking_error"]
assert f"{rms:.2g}" == "0.0054", rms

paper = nc.TwoLinkArm(nc.ArmParams(kappa=[0.0, 0.0]))
two_link = nc.robots.load("two_link", engine="mujoco", friction_loss=False)
rng = np.random.default_rng(5)
for _ in range(20):
    q, qd, tau = rng.uniform(-3, 3, 2), rng.uniform(-5, 5, 2), rng.uniform(-30, 30, 2)
    np.testing.assert_allclose(two_link.mass_matrix(q), paper.mass_matrix(q), atol=1e-12)
    np.testing.assert_allclose(two_link.forward_dynamics(q, qd, tau),
                               paper.forward_dynamics(q, qd, tau), rtol=1e-10, atol=1e-10)

ur5 = nc.robots.load("ur5")
ur5_mujoco = nc.robots.load("ur5", engine="mujoco")
assert ur5.n_joints == ur5_mujoco.n_joints == 6
for _ in range(5):
    q = rng.uniform(-3, 3, 6)
    np.testing.assert_allclose(ur5.mass_matrix(q), ur5_mujoco.mass_matrix(q), rtol=1e-6, atol=1e-9)
run = nc.simulate(nc.Scenario.paper("hybrid", arm=ur5, duration=1.0, settle_time=0.5))
assert not run.diverged and np.all(np.isfinite(run.q)) and run.q.shape[1] == 6

print(f"wheel check: neurocore {nc.__version__} from {Path(nc.__file__).parent}: the paper's run "
      f"{rms:.2g} rad, MuJoCo's two-link arm and Pinocchio's UR5 agree, the UR5 runs")
