#!/usr/bin/env python3
"""Run every neurocore benchmark and print one summary table.

`make bench` runs this from the repository root after building build/bench. It runs
  1. the Google Benchmark programs (bench/bench_core.cpp), repeated, JSON into bench/results/;
     with Pinocchio (and MuJoCo), the UR5 plant steps of bench/bench_robot.cpp too
  2. the per-call latency harness (bench/latency.cpp) over 10^6 closed-loop ticks
  3. the real-time example (examples/rt_hybrid.cpp) for a few seconds at 10 kHz
  4. bench/compare.py (C++ against NumPy and pure Python loops), if it exists
and writes bench/results/summary.{md,json} beside the raw outputs. Speed is never a test:
a missed target is reported, not failed; only a program that cannot run makes this exit 1.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

# name in bench_core.cpp -> (label, target median [ns] or None)
CORE = {
    "BM_PlantRk4Step": ("plant RK4 step", None),
    "BM_IdentifierStep": ("identifier step", None),
    "BM_HybridStep": ("hybrid controller step (incl. identifier)", None),
    "BM_PDStep": ("PD controller step", None),
    "BM_ReferenceSample": ("reference sample (paper sinusoid)", None),
    "BM_ControlTick": ("control tick: reference + hybrid (virtual calls)", 100.0),
    "BM_ControlTickN/2": ("control tick n = 2 (step_into, sample_into)", None),
    "BM_ControlTickN/6": ("control tick n = 6 (fixed size)", 250.0),
    "BM_ControlTickN/7": ("control tick n = 7 (fixed size)", 250.0),
    "BM_ControlTickN/Dynamic/6": ("control tick n = 6 (Dynamic)", None),
    "BM_ControlTickN/Dynamic/7": ("control tick n = 7 (Dynamic)", None),
    "BM_Riccati/2": ("Riccati solve n = 2", None),
    "BM_Riccati/6": ("Riccati solve n = 6", None),
    "BM_Riccati/50": ("Riccati solve n = 50", None),
    "BM_Riccati/100": ("Riccati solve n = 100", None),
    "BM_Lyapunov/2": ("Lyapunov solve n = 2", None),
    "BM_Lyapunov/6": ("Lyapunov solve n = 6", None),
    "BM_Lyapunov/50": ("Lyapunov solve n = 50", None),
    "BM_Lyapunov/100": ("Lyapunov solve n = 100", None),
}

# closed-loop benchmarks of simulate<N> -> label (their ns_per_tick counter is reported)
CLOSED_LOOP_N = {
    "BM_ClosedLoopPlantT": "closed loop step, paper's arm through PlantT<2> (virtual step)",
    "BM_ClosedLoopN/6": "closed loop step n = 6 (fixed size, decoupled joints)",
    "BM_ClosedLoopN/7": "closed loop step n = 7 (fixed size, decoupled joints)",
    "BM_ClosedLoopN/Dynamic/6": "closed loop step n = 6 (Dynamic, decoupled joints)",
}

# name in bench_robot.cpp -> label: one 1e-4 s step of the UR5 (example-robot-data's URDF)
ROBOT = {
    "BM_RobotUR5Rk4": "UR5 step: RobotArm (Pinocchio ABA), RK4",
    "BM_RobotUR5Euler": "UR5 step: RobotArm (Pinocchio ABA), semi-implicit Euler",
    "BM_MujocoUR5Rk4": "UR5 step: MujocoArm (MuJoCo mj_step), its RK4",
    "BM_MujocoUR5Euler": "UR5 step: MujocoArm (MuJoCo mj_step), its Euler",
}


def run(cmd: list[str], **kw) -> subprocess.CompletedProcess:
    print("+", " ".join(str(c) for c in cmd), flush=True)
    return subprocess.run(cmd, text=True, capture_output=True, **kw)


def machine() -> dict:
    info = {"python": platform.python_version(), "kernel": platform.release()}
    try:
        lscpu = subprocess.run(["lscpu"], text=True, capture_output=True).stdout
        for key in ("Model name", "CPU(s)", "Hypervisor vendor"):
            m = re.search(rf"^{re.escape(key)}:\s*(.+)$", lscpu, re.M)
            if m:
                info[key] = m.group(1).strip()
    except OSError:
        pass
    info["load average"] = " ".join(f"{x:.2f}" for x in os.getloadavg())
    return info


def build_info(build: Path) -> dict:
    cache = (build / "CMakeCache.txt").read_text(errors="replace")

    def get(name: str) -> str:
        m = re.search(rf"^{name}:\w+=(.*)$", cache, re.M)
        return m.group(1) if m else ""

    cxx = get("CMAKE_CXX_COMPILER")
    version = subprocess.run([cxx, "--version"], text=True, capture_output=True).stdout
    btype = get("CMAKE_BUILD_TYPE")
    flags = " ".join(
        f for f in (get("CMAKE_CXX_FLAGS"), get(f"CMAKE_CXX_FLAGS_{btype.upper()}")) if f
    )
    return {
        "compiler": version.splitlines()[0] if version else cxx,
        "build type": btype,
        "flags": flags + " (library adds -fno-math-errno)",
    }


SCALE = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


def google_benchmark(exe: Path, out: Path, reps: int, *extra: str) -> dict[str, list[dict]] | None:
    """The repetitions of each benchmark of a Google Benchmark program, by name (None: failed)."""
    proc = run([str(exe), f"--benchmark_repetitions={reps}",
                "--benchmark_enable_random_interleaving=true",
                f"--benchmark_out={out}", "--benchmark_out_format=json", *extra])
    if proc.returncode != 0:
        print(proc.stdout, proc.stderr, sep="\n")
        return None
    per_run: dict[str, list[dict]] = {}
    for b in json.loads(out.read_text())["benchmarks"]:
        if b.get("run_type") == "iteration" and not b.get("error_occurred"):
            per_run.setdefault(b["run_name"], []).append(b)
    return per_run


def robot_benchmarks(build: Path, results: Path, reps: int) -> tuple[list, bool]:
    """The UR5 rows of bench_robot.cpp, when it was built (Pinocchio and example-robot-data)."""
    # bench/robot.cmake is included from the top level: the program is in the build root
    exe = build / "neurocore_bench_robot"
    if not exe.exists():
        return [], True
    per_run = google_benchmark(exe, results / "robot.json", reps,
                               "--benchmark_filter=BM_(Robot|Mujoco)UR5")
    if per_run is None:
        return [], False
    rows = []
    for name, label in ROBOT.items():
        if runs := per_run.get(name):
            times = sorted(r["real_time"] * SCALE[r["time_unit"]] for r in runs)
            rows.append(dict(label=label, unit="ns", min=times[0], median=times[len(times) // 2],
                             max=times[-1], target=None, source=f"{name} x{len(times)}"))
    return rows, True


def core_benchmarks(build: Path, results: Path, reps: int) -> tuple[list, bool]:
    per_run = google_benchmark(build / "bench" / "neurocore_bench", results / "core.json", reps)
    if per_run is None:
        return [], False
    rows = []
    scale = SCALE
    for name, (label, target) in CORE.items():
        runs = per_run.get(name)
        if not runs:
            continue
        times = sorted(r["real_time"] * scale[r["time_unit"]] for r in runs)
        rows.append(dict(label=label, unit="ns", min=times[0], median=times[len(times) // 2],
                         max=times[-1], target=target, source=f"{name} x{len(times)}"))
    # Dynamic against fixed size: the target is at most twice the fixed-size median
    medians = {r["source"].split(" x")[0]: r["median"] for r in rows}
    for n in (6, 7):
        fixed = medians.get(f"BM_ControlTickN/{n}")
        dyn = medians.get(f"BM_ControlTickN/Dynamic/{n}")
        if fixed and dyn:
            rows.append(dict(label=f"control tick n = {n}: Dynamic / fixed", unit="x",
                             min=dyn / fixed, median=dyn / fixed, max=dyn / fixed, target=2.0,
                             source="ratio of the medians"))
    loop = per_run.get("BM_ClosedLoop")
    if loop:
        ticks = sorted(r["ns_per_tick"] for r in loop)
        rows.append(dict(label="closed loop step: simulate(), plant+identifier+hybrid+reference"
                         "+log every 10th", unit="ns", min=ticks[0],
                         median=ticks[len(ticks) // 2], max=ticks[-1], target=200.0,
                         source=f"BM_ClosedLoop ns_per_tick x{len(ticks)}"))
        ms = sorted(r["real_time"] * scale[r["time_unit"]] / 1e6 for r in loop)
        rows.append(dict(label="10 s simulated at 10 kHz (whole simulate() call)", unit="ms",
                         min=ms[0], median=ms[len(ms) // 2], max=ms[-1], target=20.0,
                         source="BM_ClosedLoop real_time"))
    # the loop's own time per tick for the generic simulate<N> (decoupled joints for n > 2)
    for name, label in CLOSED_LOOP_N.items():
        runs = per_run.get(name)
        if runs:
            ticks = sorted(r["ns_per_tick"] for r in runs)
            rows.append(dict(label=label, unit="ns", min=ticks[0],
                             median=ticks[len(ticks) // 2], max=ticks[-1], target=None,
                             source=f"{name} ns_per_tick x{len(ticks)}"))
    return rows, True


def latency(build: Path, results: Path, ticks: int) -> tuple[list, bool, str]:
    out = results / "latency.json"
    proc = run([str(build / "bench" / "neurocore_latency"), "--ticks", str(ticks),
                "--json", str(out)])
    if proc.returncode != 0:
        print(proc.stdout, proc.stderr, sep="\n")
        return [], False, ""
    data = json.loads(out.read_text())
    rows = []
    targets = {"control": (100.0, 1000.0)}
    for name, s in data["series"].items():
        t50, t999 = targets.get(name, (None, None))
        rows.append(dict(name=name, **s, target_p50=t50, target_p999=t999))
    return rows, True, proc.stdout


def rt_example(build: Path, results: Path, seconds: float) -> tuple[str, bool]:
    exe = build / "examples" / "neurocore_rt_hybrid"
    if not exe.exists():
        return "(examples not built)", True
    proc = run([str(exe), str(seconds)])
    (results / "rt_hybrid.txt").write_text(proc.stdout + proc.stderr)
    return proc.stdout + proc.stderr, proc.returncode == 0


def fmt(x: float) -> str:
    return f"{x:,.0f}" if x >= 100 else f"{x:.1f}"


def verdict(value: float, target: float | None) -> str:
    if target is None:
        return ""
    return f"<= {fmt(target)}: " + ("met" if value <= target else "MISSED")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build-dir", default=str(ROOT / "build" / "bench"))
    ap.add_argument("--repetitions", type=int, default=10)
    ap.add_argument("--ticks", type=int, default=1_000_000)
    ap.add_argument("--rt-seconds", type=float, default=3.0)
    args = ap.parse_args()
    build = Path(args.build_dir)
    results = ROOT / "bench" / "results"
    results.mkdir(parents=True, exist_ok=True)
    ok = True

    core, good = core_benchmarks(build, results, args.repetitions)
    ok &= good
    robot, good = robot_benchmarks(build, results, args.repetitions)
    core += robot
    ok &= good
    lat, good, _ = latency(build, results, args.ticks)
    ok &= good
    rt_text, good = rt_example(build, results, args.rt_seconds)
    ok &= good
    compare_text = ""
    compare = ROOT / "bench" / "compare.py"
    if compare.exists():
        proc = run([sys.executable, str(compare)], cwd=ROOT)
        compare_text = proc.stdout + proc.stderr
        ok &= proc.returncode == 0

    env = {**machine(), **build_info(build)}
    lines = ["# neurocore benchmarks", ""]
    lines += [f"- {k}: {v}" for k, v in env.items()]
    lines += ["", f"## Google Benchmark (real time over {args.repetitions} repetitions)", "",
              "| what | min | median | max | unit | target (median) |",
              "|---|---:|---:|---:|---|---|"]
    for r in core:
        lines.append(f"| {r['label']} | {fmt(r['min'])} | {fmt(r['median'])} | "
                     f"{fmt(r['max'])} | {r['unit']} | {verdict(r['median'], r['target'])} |")
    if lat:
        timer = next((r for r in lat if r["name"] == "timer"), None)
        lines += ["", f"## Per-call latency over {args.ticks:,} closed-loop ticks [ns]", "",
                  "| call | min | p50 | p99 | p99.9 | max | target |",
                  "|---|---:|---:|---:|---:|---:|---|"]
        for r in lat:
            target = ""
            if r["target_p50"]:
                net = r["p50"] - (timer["p50"] if timer else 0)
                target = (f"p50 net of timer {net} {verdict(net, r['target_p50'])}; "
                          f"p99.9 {verdict(r['p99.9'], r['target_p999'])}")
            lines.append(f"| {r['name']} | {r['min']} | {r['p50']} | {r['p99']} | "
                         f"{r['p99.9']} | {r['max']} | {target} |")
        lines.append("")
        lines.append("timer: two back-to-back steady_clock reads; each timed call includes one.")
    if rt_text:
        lines += ["", f"## Real-time loop: examples/rt_hybrid.cpp, {args.rt_seconds:g} s at 10 kHz",
                  "", "```", rt_text.strip(), "```"]
    if compare_text:
        lines += ["", "## bench/compare.py", "", "```", compare_text.strip(), "```"]
    summary = "\n".join(lines) + "\n"
    (results / "summary.md").write_text(summary)
    (results / "summary.json").write_text(json.dumps(
        {"environment": env, "core": core, "latency": lat}, indent=2))
    print()
    print(summary)
    print(f"raw results in {results.relative_to(ROOT)}/")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
