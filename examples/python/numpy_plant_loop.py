"""A neurocore controller driving a simulator that is not neurocore's, tick by tick from Python.

    python examples/python/numpy_plant_loop.py [--duration 10]

The plant is written here in NumPy: two decoupled joints I q'' + b q' + g0 = tau (inertia I,
viscous damping b, a constant load g0 such as gravity on a held link), integrated by
semi-implicit Euler. It stands for any outside simulator or a real robot's driver: each tick
the loop reads q, q', asks the controller for a torque (step_buffer: no object created per
tick) and applies it.

Two runs: the PD baseline holding a set point, whose steady-state error has a closed form
(at rest q' = 0 and tau = g0 = -kp e, so e = -g0 / kp), and the paper's hybrid controller on
the paper's sinusoid. The script prints both, and the measured cost of one controller call.
"""

import argparse
import time

import numpy as np

import neurocore as nc

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--duration", type=float, default=10.0, help="simulated seconds per run")
args = parser.parse_args()

INERTIA = np.array([0.8, 0.3])  # I [kg m^2]
DAMPING = np.array([0.5, 0.2])  # b [N m s/rad]
LOAD = np.array([2.0, -1.0])  # g0 [N m]
DT = 1e-4  # [s], the paper's 10 kHz


def numpy_plant_step(q, qd, tau):
    """The outside simulator: one semi-implicit Euler step, in place."""
    qd += DT * (tau - DAMPING * qd - LOAD) / INERTIA
    q += DT * qd


def run(controller, reference):
    """The tick loop a robot would run; returns the tracking error e = q - q* (ticks, 2) and
    the seconds spent in the controller calls."""
    ticks = round(args.duration / DT)
    q, qd = np.zeros(2), np.zeros(2)
    inputs, tau = np.empty(11), np.zeros(2)  # [q, q', q*, q*', q*'', dt] in, tau out
    error = np.empty((ticks, 2))
    in_controller = 0.0
    for k in range(ticks):
        r = reference.sample(k * DT)
        inputs[0:2], inputs[2:4] = q, qd
        inputs[4:6], inputs[6:8], inputs[8:10], inputs[10] = r.q, r.qd, r.qdd, DT
        start = time.perf_counter()
        status = controller.step_buffer(inputs, tau)
        in_controller += time.perf_counter() - start
        if nc.is_fault(status):
            raise SystemExit(f"tick {k}: {nc.Status(status)!r}")
        error[k] = q - r.q
        numpy_plant_step(q, qd, tau)
    return error, in_controller


pd_config = nc.PDConfig()
set_point = nc.ConstantReference([0.5, -0.25])
error, seconds = run(nc.PDController(pd_config), set_point)
print(f"PD steady-state error: {error[-1].tolist()} rad, "
      f"predicted -g0/kp: {(-LOAD / pd_config.kp).tolist()} rad")
print(f"controller call: {seconds / len(error) * 1e6:.2f} us a tick")

error, _ = run(nc.HybridController(nc.HybridConfig()), nc.SinusoidReference.paper())
after = error[len(error) // 2:]
print(f"hybrid rms tracking error over the second half: "
      f"{float(np.sqrt(np.mean(np.sum(after**2, axis=1)))):.6g} rad")
