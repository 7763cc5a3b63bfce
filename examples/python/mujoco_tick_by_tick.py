"""Your own MuJoCo loop, neurocore's controller: mujoco.MjModel / MjData stepped from Python,
the paper's hybrid controller called each tick.

    python examples/python/mujoco_tick_by_tick.py [--duration 2] [--model path.xml]

The loop is the one a MuJoCo user already has: read qpos and qvel, compute a torque, write it
into qfrc_applied, mj_step. neurocore contributes only ``controller.step_into(...)`` (no array
created per tick). The model is the paper's two-link arm shipped with neurocore, or any MJCF
or URDF of hinge and slide joints (--model; the reference is then a small sinusoid about the
model's home pose). For comparison the same run goes through the in-C++ loop
(``neurocore._core.simulate`` over ``neurocore.mujoco.MujocoArm``), when this neurocore was
built with MuJoCo: the script prints both costs per tick and the largest difference between
the trajectories.
"""

import argparse
import time

import mujoco
import numpy as np

from neurocore import mujoco as nc_mujoco
from neurocore import _core

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--duration", type=float, default=2.0, help="simulated seconds")
parser.add_argument("--model", help="an MJCF or URDF file (default: the paper's two-link arm)")
args = parser.parse_args()

dt = 1e-4  # the paper's 10 kHz: MuJoCo's timestep and the control period
path = args.model or str(nc_mujoco.model_path())
model = mujoco.MjModel.from_xml_path(path)
# What MujocoArm sets too: MuJoCo's RK4 at the control period, the controller's torque as the
# only drive (the model's actuators off), contact and limits as the model says.
model.opt.timestep = dt
model.opt.integrator = mujoco.mjtIntegrator.mjINT_RK4
model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_ACTUATION
n = model.nv
ticks = round(args.duration / dt)

config = _core.HybridConfig(n)
if args.model is None:
    reference = _core.SinusoidReference([1.0, 1.0], [1.0, 1.0], [0.0, np.pi / 2], [0.0, 0.0])
    q0, qd0 = np.zeros(2), np.array([3.14, 0.6])  # the paper's initial state
else:
    home = model.qpos0.copy()
    reference = _core.SinusoidReference(np.full(n, 0.3), np.linspace(0.5, 1.5, n),
                                         np.zeros(n), home)
    q0, qd0 = home, np.zeros(n)


def python_loop() -> np.ndarray:
    """The user's loop: MjData stepped here, the controller called each tick."""
    data = mujoco.MjData(model)
    data.qpos[:], data.qvel[:] = q0, qd0
    controller = _core.HybridController(config)
    out = _core.ControlOutput(n)
    q = np.empty((ticks, n))
    for k in range(ticks):
        q[k] = data.qpos
        controller.step_into(data.qpos, data.qvel, reference.sample(k * dt), dt, out)
        data.qfrc_applied[:] = out.tau
        mujoco.mj_step(model, data)
    return q


start = time.perf_counter()
q_python = python_loop()
python_us = (time.perf_counter() - start) / ticks * 1e6
print(f"python loop: {ticks} ticks, {python_us:.2f} us a tick (controller.step_into + mj_step)")

try:
    arm = nc_mujoco.MujocoArm.from_file(path, timestep=dt)
except nc_mujoco.MujocoSupportUnavailable as err:
    print(f"no in-C++ comparison: {err}")
else:
    sim = _core.SimConfig(n, duration=args.duration, dt=dt, q0=q0, qd0=qd0)
    start = time.perf_counter()
    log = _core.simulate(sim, arm, _core.HybridController(config), reference)
    cpp_us = (time.perf_counter() - start) / ticks * 1e6
    q_cpp = np.asarray(log.q).reshape(-1, n)[:ticks]
    print(f"c++ loop: {ticks} ticks, {cpp_us:.2f} us a tick (_core.simulate over MujocoArm)")
    print(f"max abs difference python - c++: {np.max(np.abs(q_python - q_cpp)):.3g} rad")
