"""What the C++ core buys: the paper's hybrid scenario (boundary layer, 10 kHz) run five ways,
and what one controller tick costs from Python beside a bare pybind11 call of the same arity.

    python bench/compare.py [--duration 10] [--slow-duration 1] [--json bench/results/compare.json]

1. cpp        neurocore._core.simulate: the whole loop in C++
2. simulate   neurocore.simulate(Scenario): the Python layer around the same C++ loop
3. api        neurocore's per-step Python API in a Python loop (SinusoidReference.sample,
              HybridController.step, TwoLinkArm.step), logging into preallocated NumPy arrays
4. numpy      the test oracle's numpy_loop (tests/python/oracle.py): NumPy arrays, a Python
              loop over ticks
5. python     the test oracle's python_loop: Python floats and `math`

cpp, simulate and api run --duration; numpy and python run only --slow-duration (they are
100x to 1000x slower), and their full-horizon time in the table is that measurement scaled by
the step count (marked "scaled"). Every run is checked against the C++ trajectory over the part
it ran (max |difference| of q, qd, tau, xhat, W below 1e-8), so all of them compute the same
thing.
Speed-ups are per step, against cpp, measured in the same process.
"""

from __future__ import annotations

import argparse
import json
import os
import pathlib
import platform
import sys
import time

import numpy as np

# the independent loops are the tests' oracle: one copy, in the tests' folder
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "tests" / "python"))
import oracle  # noqa: E402

import neurocore  # noqa: E402
from neurocore import _core  # noqa: E402

DT = 1e-4
TOL = 1e-8
FIELDS = ("q", "qd", "tau", "xhat", "W")


def run_cpp(duration: float, repeats: int = 3):
    """Best of a few runs (the call is short enough for scheduling noise to matter)."""
    best, log = float("inf"), None
    for _ in range(repeats):
        config = _core.SimConfig(dt=DT, duration=duration)
        controller = _core.HybridController()
        start = time.perf_counter()
        log = _core.simulate(config, _core.TwoLinkArm(), controller,
                             _core.SinusoidReference.paper())
        best = min(best, time.perf_counter() - start)
    data = {name: np.array(getattr(log, name)) for name in FIELDS}
    return best, data, log.wall_seconds


def run_simulate(duration: float, repeats: int = 3):
    """neurocore.simulate(Scenario): the Python layer's cost on top of the same C++ loop."""
    best, result = float("inf"), None
    scenario = neurocore.Scenario.paper("hybrid", duration=duration, log_every=1)
    for _ in range(repeats):
        start = time.perf_counter()
        result = neurocore.simulate(scenario)
        best = min(best, time.perf_counter() - start)
    return best, {name: np.array(getattr(result, name)) for name in FIELDS}, result.wall_seconds


def per_call_ns(number: int = 200_000, floor_dir: pathlib.Path | None = None) -> tuple:
    """One controller tick from Python, by each per-step entry point, and the floor: bare
    pybind11 methods of bench/python_floor.cpp (none, or step_buffer's two arrays), timed in the
    same process (best of 5 each). Returns ({call: ns}, {floor: ns}); the floor is empty when
    build/bench has no _bench_floor module."""
    import timeit

    controller, out, tau = _core.HybridController(), _core.ControlOutput(), np.empty(2)
    ref = _core.SinusoidReference.paper().sample(0.3)
    q, qd = np.array([0.1, 0.2]), np.array([0.3, -0.4])
    inputs = np.concatenate([q, qd, ref.q, ref.qd, ref.qdd, [DT]])
    calls = {
        "step_buffer(inputs, tau)": lambda: controller.step_buffer(inputs, tau),
        "step_into(q, qd, ref, dt, out)": lambda: controller.step_into(q, qd, ref, DT, out),
        "step(q, qd, ref, dt)": lambda: controller.step(q, qd, ref, DT),
    }
    floors = {}
    if floor_dir is not None and any(floor_dir.glob("_bench_floor*.so")):
        sys.path.insert(0, str(floor_dir))
        import _bench_floor

        floor = _bench_floor.Floor()
        floors = {"no arguments": floor.nothing,
                  "two arrays": lambda: floor.two_arrays(inputs, tau)}

    def best(call) -> float:
        return min(timeit.repeat(call, number=number, repeat=5)) / number * 1e9

    return ({name: best(call) for name, call in calls.items()},
            {name: best(call) for name, call in floors.items()})


class _PythonPD(neurocore.PythonController):
    """PD of eq. (36), the built-in PDController's defaults, written in Python: what a user's
    own law costs a tick inside the C++ loop (the GIL, the call, four vectors converted)."""

    def __init__(self) -> None:
        super().__init__(2)
        defaults = _core.PDConfig()
        self.kp, self.kd = defaults.kp, defaults.kd

    def law(self, q, qd, ref, dt):
        return -self.kp * (q - ref.q) - self.kd * (qd - ref.qd)


def controller_tick_ns(duration: float = 1.0, repeats: int = 3) -> dict:
    """One PD controller tick inside neurocore.simulate's C++ loop, built-in (PDController) and
    written in Python (a PythonController subclass, the same law), by the difference of two
    closed-loop runs: {name: ns per tick} (best of ``repeats``), the run with the built-in PD's
    whole closed-loop tick beside them."""
    steps = round(duration / DT)

    def wall(controller) -> float:
        scenario = neurocore.Scenario(name="pd", controller=controller,
                                      sim=_core.SimConfig(duration=duration, log_every=10))
        best = float("inf")
        for _ in range(repeats):
            start = time.perf_counter()
            neurocore.simulate(scenario)
            best = min(best, time.perf_counter() - start)
        return best

    builtin, python = wall(_core.PDConfig()), wall(_PythonPD())
    return {"closed-loop tick, built-in PD": builtin / steps * 1e9,
            "closed-loop tick, Python PD (PythonController)": python / steps * 1e9,
            "Python PD tick less the built-in's": (python - builtin) / steps * 1e9}


def run_api(duration: float):
    """The per-step API as a Python user would drive it; rows hold the state before the tick."""
    steps = round(duration / DT)
    arm, controller = _core.TwoLinkArm(), _core.HybridController()
    reference = _core.SinusoidReference.paper()
    config = _core.SimConfig()  # the paper's initial state
    state = _core.ArmState(q=config.q0, qd=config.qd0)
    identifier = controller.identifier
    data = {"q": np.empty((steps, 2)), "qd": np.empty((steps, 2)), "tau": np.empty((steps, 2)),
            "xhat": np.empty((steps, 2)), "W": np.empty((steps, 2, 2))}
    q, qd, tau, xhat, W = (data[n] for n in FIELDS)
    start = time.perf_counter()
    for k in range(steps):
        q[k], qd[k], xhat[k], W[k] = state.q, state.qd, identifier.xhat, identifier.W
        out = controller.step(state.q, state.qd, reference.sample(k * DT), DT)
        tau[k] = out.tau
        arm.step(state, out.tau, DT)
    return time.perf_counter() - start, data


def run_loop(loop, duration: float):
    start = time.perf_counter()
    data = loop(controller="hybrid", switching="boundary_layer", duration=duration, dt=DT)
    return time.perf_counter() - start, data


def deviation(data: dict, reference: dict) -> float:
    """max |data - reference| over the samples data holds, every compared field."""
    n = len(data["q"])
    return max(float(np.max(np.abs(data[f] - reference[f][:n]))) for f in FIELDS)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--duration", type=float, default=10.0,
                        help="simulated seconds for cpp and api (default 10)")
    parser.add_argument("--slow-duration", type=float, default=1.0,
                        help="simulated seconds for the numpy and python loops (default 1)")
    parser.add_argument("--json", type=pathlib.Path,
                        default=pathlib.Path(__file__).resolve().parent / "results"
                        / "compare.json",
                        help="where to write the results (default bench/results/compare.json)")
    parser.add_argument("--floor-dir", type=pathlib.Path,
                        default=pathlib.Path(__file__).resolve().parents[1] / "build" / "bench"
                        / "bench",
                        help="where make bench built _bench_floor (default build/bench/bench)")
    args = parser.parse_args(argv)
    if not (args.duration > 0 and 0 < args.slow_duration <= args.duration):
        parser.error("need 0 < --slow-duration <= --duration")
    full_steps = round(args.duration / DT)
    slow_steps = round(args.slow_duration / DT)

    cpp_wall, cpp, cpp_loop_wall = run_cpp(args.duration)
    runs = [("cpp", "neurocore._core.simulate (C++ loop)", args.duration, full_steps, cpp_wall,
             0.0)]
    sim_wall, sim, sim_loop_wall = run_simulate(args.duration)
    runs.append(("simulate", "neurocore.simulate(Scenario) (Python layer + C++ loop)",
                 args.duration, full_steps, sim_wall, deviation(sim, cpp)))
    api_wall, api = run_api(args.duration)
    runs.append(("api", "per-step Python API in a Python loop", args.duration, full_steps,
                 api_wall, deviation(api, cpp)))
    for name, label, loop in (("numpy", "oracle numpy_loop", oracle.numpy_loop),
                              ("python", "oracle python_loop", oracle.python_loop)):
        wall, data = run_loop(loop, args.slow_duration)
        runs.append((name, label, args.slow_duration, slow_steps, wall, deviation(data, cpp)))

    cpp_us = cpp_wall / full_steps * 1e6
    rows = []
    for name, label, horizon, steps, wall, dev in runs:
        us = wall / steps * 1e6
        rows.append({
            "name": name, "implementation": label, "simulated_s": horizon, "steps": steps,
            "wall_s": wall, "us_per_step": us, "slowdown_vs_cpp": us / cpp_us,
            "full_horizon_wall_s": us * full_steps * 1e-6, "scaled": steps != full_steps,
            "max_abs_deviation_from_cpp": dev,
        })

    print(f"Paper hybrid scenario (boundary layer), dt = {DT:g} s, horizon {args.duration:g} s "
          f"({full_steps} steps); deviation = max |x - x_cpp| over q, qd, tau, xhat, W")
    header = (f"{'run':<7} {'simulated':>9} {'wall [s]':>9} {'us/step':>9} {'speed-up':>8} "
              f"{'full horizon [s]':>17} {'deviation':>10}")
    print(header)
    print("-" * len(header))
    for r in rows:
        full = f"{r['full_horizon_wall_s']:.3f}" + (" scaled" if r["scaled"] else "")
        print(f"{r['name']:<7} {r['simulated_s']:>8g}s {r['wall_s']:>9.3f} "
              f"{r['us_per_step']:>9.2f} {r['slowdown_vs_cpp']:>8.1f} {full:>17} "
              f"{r['max_abs_deviation_from_cpp']:>10.1e}")
    print(f"(cpp: best of 3 calls, {cpp_loop_wall:.3f} s of it inside the C++ loop; speed-up: "
          "how many times faster per step cpp is than the row)")
    overhead = sim_wall / sim_loop_wall - 1
    print(f"neurocore.simulate: {sim_wall:.4f} s, {100 * (sim_wall / cpp_wall - 1):+.1f} % against "
          f"the bare _core.simulate call and {100 * overhead:+.1f} % against the "
          f"{sim_loop_wall:.4f} "
          "s spent inside its C++ loop (the rest: sizing the log buffers, building the objects)")
    calls, floors = per_call_ns(floor_dir=args.floor_dir)
    print("one controller tick called from Python (best of 5 x 200000 calls):")
    for name, ns in calls.items():
        print(f"  {name:<32} {ns:7.0f} ns")
    python_controller = controller_tick_ns()
    print("a PD controller inside neurocore.simulate's loop, 1 s at 10 kHz (best of 3):")
    for name, ns in python_controller.items():
        print(f"  {name:<48} {ns:8.0f} ns")
    for name, ns in floors.items():
        print(f"  bare pybind11 method, {name:<11} {ns:7.0f} ns")

    bad = [r["name"] for r in rows if not r["max_abs_deviation_from_cpp"] < TOL]
    result = {
        "scenario": "paper hybrid, boundary layer", "dt": DT, "duration": args.duration,
        "slow_duration": args.slow_duration, "tolerance": TOL, "runs": rows,
        "cpp_loop_wall_s": cpp_loop_wall, "agree": not bad,
        "simulate_overhead_vs_cpp_loop": overhead, "per_call_ns": calls, "floor_ns": floors,
        "python_controller_ns": python_controller,
        "environment": {"neurocore": neurocore.__version__, "python": platform.python_version(),
                        "numpy": np.__version__, "machine": platform.machine(),
                        "cpus": os.cpu_count()},
    }
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps(result, indent=2) + "\n")
    print(f"wrote {args.json}")
    if bad:
        print(f"ERROR: {', '.join(bad)} disagree with the C++ trajectory beyond {TOL:g}",
              file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
