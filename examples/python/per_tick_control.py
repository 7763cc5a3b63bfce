"""Per-tick control from Python: the loop a robot would run, with a simulated TwoLinkArm.

    python examples/python/per_tick_control.py [--duration 2]

Each tick samples the reference, calls the controller (step_into: no array created per tick,
or step_buffer: no object at all) and advances the arm. The same run in C++ (neurocore.simulate)
must give the same trajectory: the script prints the largest difference.
"""

import argparse
import time

import numpy as np

import neurocore as nc

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--duration", type=float, default=2.0, help="simulated seconds")
args = parser.parse_args()

scenario = nc.Scenario.paper("hybrid", duration=args.duration, log_every=1, settle_time=0.0)
dt, ticks = scenario.sim.dt, round(args.duration / scenario.sim.dt)
arm = nc.TwoLinkArm(scenario.arm)
reference = scenario.reference


def run(method: str) -> np.ndarray:
    controller = nc.HybridController(scenario.controller)
    state = nc.ArmState(q=scenario.sim.q0, qd=scenario.sim.qd0)
    out, inputs, tau = nc.ControlOutput(), np.empty(11), np.zeros(2)
    q = np.empty((ticks, 2))
    for k in range(ticks):
        q[k] = state.q
        r = reference.sample(k * dt)
        if method == "step_into":
            controller.step_into(state.q, state.qd, r, dt, out)
            tau = out.tau
        else:  # step_buffer: [q, qd, q*, q*', q*'', dt] in, the torque written into tau
            inputs[0:2], inputs[2:4] = state.q, state.qd
            inputs[4:6], inputs[6:8], inputs[8:10], inputs[10] = r.q, r.qd, r.qdd, dt
            controller.step_buffer(inputs, tau)
        arm.step(state, tau, dt)
    return q


cpp = nc.simulate(scenario).q[:ticks]
for method in ("step_into", "step_buffer"):
    start = time.perf_counter()
    q = run(method)
    per_tick = (time.perf_counter() - start) / ticks * 1e6
    print(f"{method}: {ticks} ticks, {per_tick:.2f} us a tick, "
          f"max abs difference from simulate(): {np.max(np.abs(q - cpp)):.3g} rad")
