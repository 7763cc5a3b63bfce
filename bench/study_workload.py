#!/usr/bin/env python3
"""One fixed set of the benchmark study's runs, timed: the like-for-like half of
bench/study_speed.py.

The benchmark study grew between the commits bench/study_speed.py compares (more conditions,
more controllers, five draws of every cell), so the two whole studies are not the same work.
This script runs the same runs on
whichever neurocore the interpreter imports: every arm x controller x condition that both
trees' benchmark has (:data:`CONTROLLERS`, :data:`CONDITIONS`), each controller at its starting
gains (``start_gains``: no tuning) and at the study's durations (20 s on the two-link arm, 10 s
on the robots: b59406b's benchmark after its tuning, at other gains), built by that tree's own
``neurocore.studies.benchmark`` (``arm_setup``, ``scenario``), run through
``neurocore.sweeps.sweep`` with its default executor (a thread pool, one thread per core), as
the study runs them. It uses only API both trees have, so it runs unchanged in an old checkout's
venv.

It prints one JSON object: the sweep's wall time, the process's CPU time meanwhile, the runs,
ticks and simulated seconds (equal on both trees unless a run stopped early: a diverged run
ends there), and per arm and controller the C++ loop's own seconds (``SimResult.wall_seconds``)
per simulated second, which leaves out Python's set-up and the metrics.

``--robots-study OUT`` runs the robots study instead, as ``neurocore study robots --out OUT``
does (robots_study()), with clocks around its parts: the import, the designs, the sweep and the
figures and files, and the runs in flight during the sweep (:func:`robots_study`).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time

#: the controllers of the benchmark at b59406b, all still columns today
CONTROLLERS = ("pd", "pd_gravity", "computed_torque", "slotine_li", "hybrid_model",
               "hybrid_free", "sliding")
#: the conditions of the benchmark at b59406b, all still conditions today
CONDITIONS = ("exact", "masses +20 %", "payload", "noise", "disturbance")
#: simulated seconds per run and arm, and metrics after SETTLE: the study's (both trees')
SECONDS = {"two_link": 20.0, "ur5": 10.0, "panda": 10.0}
SETTLE = {"two_link": 5.0, "ur5": 2.0, "panda": 2.0}


def _measure(result) -> dict:
    # what the run cost where it ran: ticks simulated and the C++ loop's own wall time
    return {"ticks": int(result.ticks), "loop_seconds": float(result.wall_seconds),
            "dt": float(result.scenario.sim.dt)}


def robots_study(out) -> dict:
    """The robots study as ``neurocore study robots --out OUT`` runs it (robots_study(out) with
    the default executor), its time split: the import, the designs and scenarios (Python and
    Pinocchio), the sweep (the C++ loops, on the pool's threads) and the figures and files;
    ``in_flight`` = the runs' summed loop seconds / the sweep's wall time, the runs that ran at
    once on average."""
    start = time.perf_counter()
    from neurocore.studies import robots as study

    imported = time.perf_counter() - start
    loops, sweeps = [], []
    inner_measure, inner_sweep = study.measure, study.sweep

    def measure(result):  # run_robots passes the module's measure: it finds this one
        loops.append(float(result.wall_seconds))
        return inner_measure(result)

    def sweep(*args, **kwargs):
        t = time.perf_counter()
        try:
            return inner_sweep(*args, **kwargs)
        finally:
            sweeps.append(time.perf_counter() - t)

    study.measure, study.sweep = measure, sweep
    t = time.perf_counter()
    data = study.run_robots(progress=False)
    ran = time.perf_counter() - t
    t = time.perf_counter()
    study.write_robots(data, out)
    written = time.perf_counter() - t
    return {"import_seconds": imported, "design_seconds": ran - sum(sweeps),
            "sweep_seconds": sum(sweeps), "write_seconds": written, "runs": len(loops),
            "loop_seconds": sum(loops), "in_flight": sum(loops) / sum(sweeps)}


def run(arms, controllers=CONTROLLERS, conditions=CONDITIONS, seconds=None) -> dict:
    import neurocore
    from neurocore.studies import benchmark
    from neurocore.sweeps import sweep

    seconds = dict(SECONDS, **(seconds or {}))
    start = time.perf_counter()
    setups = {a: benchmark.arm_setup(a, duration=seconds[a]) for a in arms}
    scenarios, arm_of = [], []
    for a, setup in setups.items():
        for c in controllers:
            name1, name2, v1, v2 = benchmark.start_gains(setup, c)
            for condition in conditions:
                scenarios.append(benchmark.scenario(setup, c, condition, {name1: v1, name2: v2},
                                                    duration=seconds[a], settle_time=SETTLE[a]))
                arm_of.append((a, c))
    setup_seconds = time.perf_counter() - start
    cpu, start = time.process_time(), time.perf_counter()
    runs = sweep(scenarios, progress=False, measure=_measure)
    wall, cpu = time.perf_counter() - start, time.process_time() - cpu
    per_arm = {a: {"runs": 0, "ticks": 0, "simulated_seconds": 0.0, "loop_seconds": 0.0,
                   "controllers": {c: {"simulated_seconds": 0.0, "loop_seconds": 0.0}
                                   for c in controllers}}
               for a in arms}
    for (a, c), it in zip(arm_of, runs):
        m = it.metrics
        row = per_arm[a]
        row["runs"] += 1
        row["ticks"] += m["ticks"]
        for r in (row, row["controllers"][c]):
            r["simulated_seconds"] += m["ticks"] * m["dt"]
            r["loop_seconds"] += m["loop_seconds"]
    return {
        "neurocore": getattr(neurocore, "__version__", "?"),
        "module": os.path.dirname(neurocore.__file__),
        "executor": getattr(runs, "executor", "?"),
        "runs": len(scenarios),
        "ticks": sum(r["ticks"] for r in per_arm.values()),
        "simulated_seconds": sum(r["simulated_seconds"] for r in per_arm.values()),
        "setup_seconds": setup_seconds,
        "wall_seconds": wall,
        "cpu_seconds": cpu,
        "in_flight": sum(r["loop_seconds"] for r in per_arm.values()) / wall,
        "per_arm": per_arm,
    }


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--arms", default="two_link,ur5,panda",
                   help="comma-separated arms of the benchmark (default: all three)")
    p.add_argument("--robots-study", metavar="OUT",
                   help="instead: the robots study into OUT, its time split (robots_study())")
    args = p.parse_args(argv)
    if args.robots_study:
        result = robots_study(args.robots_study)
    else:
        result = run([a for a in args.arms.split(",") if a])
    json.dump(result, sys.stdout)
    print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
