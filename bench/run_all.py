#!/usr/bin/env python3
"""Run every neurocore benchmark and write one summary table.

`make bench` runs this from the repository root after building build/bench. It runs
  1. the Google Benchmark programs, repeated: bench/bench_core.cpp (the two-link arm, n = 6 and
     7 at fixed size and Dynamic) and bench/bench_robot.cpp (the UR5 and the Panda, on
     RobotArm's serial-chain ABA and on pinocchio::aba in the same run), JSON into
     bench/results/
  2. the per-call latency harness (bench/latency.cpp) over 10^6 closed-loop ticks
  3. the real-time example (examples/rt_hybrid.cpp) for a few seconds at 10 kHz
  4. bench/compare.py: the Python per-tick calls beside a bare pybind11 call of the same arity,
     and the paper's scenario run five ways
  5. `import neurocore` in a fresh interpreter
  6. bench/gym_steps.py: steps per second of neurocore.gym's environment, single and
     vectorized (N = 1, 16, 64 copies in one C++ call), beside Gymnasium's MuJoCo Reacher-v5
and writes the summary, with the machine, its load, the compiler and the command, to
bench/results/summary.md and docs/performance/summary.md (the tracked copy the docs include),
and its headline table into the README. Every target is stated once, in TARGETS; "met" or
"missed" is computed here. Speed is never a test: a missed target is reported, not failed;
only a program that cannot run makes this exit 1.
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import platform
import re
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
TRACKED = ROOT / "docs" / "performance" / "summary.md"
README = ROOT / "README.md"
#: the README's copy of the headline table sits between these two lines
README_START, README_END = "<!-- performance:", "<!-- end performance -->"

#: row key -> the target its median must not exceed, in the row's unit. The only place a target
#: is written: the summary's "target" and "verdict" columns come from here.
TARGETS = {
    "BM_ControlTick": 100.0,  # ns: reference + hybrid controller, the paper's arm
    "BM_ClosedLoop ns_per_tick": 200.0,  # ns: one tick of simulate()
    "BM_ClosedLoop real_time": 20.0,  # ms: 10 s simulated at 10 kHz
    "BM_ControlTickN/6": 250.0,  # ns
    "BM_ControlTickN/7": 250.0,  # ns
    "Dynamic/fixed 6": 2.0,  # x: Dynamic at most twice the fixed size
    "Dynamic/fixed 7": 2.0,  # x
    # ns: issue 27's targets for the serial-chain ABA (10 kHz with 70 % of the period to spare)
    "BM_ClosedLoopUR5Rk4 ns_per_tick": 3000.0,
    "BM_ClosedLoopPandaRk4 ns_per_tick": 3500.0,
    "latency control p99.9": 1000.0,  # ns
    "step_buffer / floor": 1.5,  # x: within 1.5 times a bare pybind11 call of its arity
    "import neurocore": 0.3,  # s
}

#: Google Benchmark name -> (section, label, counter): counter None reads the real time per
#: iteration, "ns_per_tick" the closed loop's own time per tick (bench/closed_loop.hpp)
BENCHMARKS = {
    "BM_PlantRk4Step": ("two-link", "plant RK4 step", None),
    "BM_IdentifierStep": ("two-link", "identifier step", None),
    "BM_HybridStep": ("two-link", "hybrid controller step (identifier + law)", None),
    "BM_PDStep": ("two-link", "PD controller step", None),
    "BM_ReferenceSample": ("two-link", "reference sample (paper sinusoid)", None),
    "BM_ControlTick": ("two-link", "control tick: reference + hybrid controller", None),
    "BM_ClosedLoop": ("two-link", "closed-loop tick in simulate() (plant, identifier, "
                      "controller, reference, log every 10th)", "ns_per_tick"),
    "BM_ClosedLoopPlantT": ("two-link", "closed-loop tick, the arm through PlantT<2>",
                            "ns_per_tick"),
    "BM_ControlTickN/2": ("n joints", "control tick n = 2 (step_into, sample_into)", None),
    "BM_ControlTickN/6": ("n joints", "control tick n = 6, fixed size", None),
    "BM_ControlTickN/7": ("n joints", "control tick n = 7, fixed size", None),
    "BM_ControlTickN/Dynamic/6": ("n joints", "control tick n = 6, Dynamic", None),
    "BM_ControlTickN/Dynamic/7": ("n joints", "control tick n = 7, Dynamic", None),
    "BM_ClosedLoopN/6": ("n joints", "closed-loop tick n = 6, fixed size (decoupled joints)",
                         "ns_per_tick"),
    "BM_ClosedLoopN/7": ("n joints", "closed-loop tick n = 7, fixed size (decoupled joints)",
                         "ns_per_tick"),
    "BM_ClosedLoopN/Dynamic/6": ("n joints", "closed-loop tick n = 6, Dynamic (decoupled "
                                 "joints)", "ns_per_tick"),
    "BM_ClosedLoopN/Dynamic/7": ("n joints", "closed-loop tick n = 7, Dynamic (decoupled "
                                 "joints)", "ns_per_tick"),
    "BM_Riccati/2": ("solvers", "Riccati solve n = 2", None),
    "BM_Riccati/6": ("solvers", "Riccati solve n = 6", None),
    "BM_Riccati/50": ("solvers", "Riccati solve n = 50", None),
    "BM_Riccati/100": ("solvers", "Riccati solve n = 100", None),
    "BM_Lyapunov/2": ("solvers", "Lyapunov solve n = 2", None),
    "BM_Lyapunov/6": ("solvers", "Lyapunov solve n = 6", None),
    "BM_Lyapunov/50": ("solvers", "Lyapunov solve n = 50", None),
    "BM_Lyapunov/100": ("solvers", "Lyapunov solve n = 100", None),
    "BM_RobotUR5Rk4": ("robots", "UR5 step, RK4 (4 ABA evaluations, serial ABA)", None),
    "BM_RobotUR5Rk4Pinocchio": ("robots", "UR5 step, RK4, pinocchio::aba", None),
    "BM_RobotUR5Euler": ("robots", "UR5 step, semi-implicit Euler (1 ABA evaluation)", None),
    "BM_RobotPandaRk4": ("robots", "Panda step, RK4, serial ABA", None),
    "BM_RobotPandaRk4Pinocchio": ("robots", "Panda step, RK4, pinocchio::aba", None),
    "BM_RobotTwoLinkUrdfRk4": ("robots", "the paper's arm from its URDF, RK4 step", None),
    "BM_TwoLinkArmRk4": ("robots", "TwoLinkArm RK4 step, for scale", None),
    "BM_MujocoUR5Rk4": ("robots", "UR5 step through MuJoCo (MujocoArm, mj_step), its RK4", None),
    "BM_MujocoUR5Euler": ("robots", "UR5 step through MuJoCo (MujocoArm, mj_step), its Euler",
                          None),
    "BM_ClosedLoopUR5Rk4": ("robots", "closed-loop tick on the UR5 (hybrid, 6 joints at fixed "
                            "size, RK4, serial ABA)", "ns_per_tick"),
    "BM_ClosedLoopUR5Rk4Dynamic": ("robots", "closed-loop tick on the UR5, the same loop at "
                                   "Dynamic size", "ns_per_tick"),
    "BM_ClosedLoopUR5Rk4Pinocchio": ("robots", "closed-loop tick on the UR5, pinocchio::aba",
                                     "ns_per_tick"),
    "BM_ClosedLoopPandaRk4": ("robots", "closed-loop tick on the Panda (hybrid, 7 joints at "
                              "fixed size, RK4, serial ABA)", "ns_per_tick"),
    "BM_ClosedLoopPandaRk4Dynamic": ("robots", "closed-loop tick on the Panda, the same loop at "
                                     "Dynamic size", "ns_per_tick"),
    "BM_ClosedLoopPandaRk4Pinocchio": ("robots", "closed-loop tick on the Panda, "
                                       "pinocchio::aba", "ns_per_tick"),
}

SECTIONS = {
    "two-link": "The paper's two-link arm",
    "n joints": "n joints (the same templates at n = 2, 6, 7 and Dynamic)",
    "robots": "URDF robots through Pinocchio (RobotArm) and MuJoCo (MujocoArm)",
    "solvers": "Riccati and Lyapunov solvers (configuration time)",
    "python": "From Python",
    "gym": "Gymnasium environments: steps per second (bench/gym_steps.py; higher is faster)",
}

#: the rows of the headline table, the one the README shows
HEADLINE = [
    "BM_ControlTick", "BM_ClosedLoop ns_per_tick", "BM_ControlTickN/6", "BM_ControlTickN/7",
    "BM_ClosedLoopUR5Rk4 ns_per_tick", "BM_ClosedLoopPandaRk4 ns_per_tick",
    "pinocchio/serial UR5", "pinocchio/serial Panda",
    "step_buffer", "step_buffer / floor", "import neurocore",
]

#: a load average above this fraction of the cores means other work shared the machine
SHARED_LOAD = 0.5


def run(cmd: list, **kw) -> subprocess.CompletedProcess:
    print("+", " ".join(str(c) for c in cmd), flush=True)
    return subprocess.run([str(c) for c in cmd], text=True, capture_output=True, **kw)


def machine() -> dict:
    info = {"cpu": platform.processor() or platform.machine(), "cores": os.cpu_count()}
    try:
        lscpu = subprocess.run(["lscpu"], text=True, capture_output=True).stdout
    except OSError:
        lscpu = ""
    for key, name in (("Model name", "cpu"), ("Hypervisor vendor", "hypervisor")):
        m = re.search(rf"^{re.escape(key)}:\s*(.+)$", lscpu, re.M)
        if m:
            info[name] = m.group(1).strip()
    info["kernel"] = platform.release()
    info["python"] = platform.python_version()
    return info


def build_info(build: Path) -> dict:
    cache = (build / "CMakeCache.txt").read_text(errors="replace")

    def get(name: str) -> str:
        m = re.search(rf"^{name}:\w+=(.*)$", cache, re.M)
        return m.group(1) if m else ""

    cxx = get("CMAKE_CXX_COMPILER")
    version = subprocess.run([cxx, "--version"], text=True, capture_output=True).stdout
    btype = get("CMAKE_BUILD_TYPE")
    flags = " ".join(f for f in (get("CMAKE_CXX_FLAGS"), get(f"CMAKE_CXX_FLAGS_{btype.upper()}"))
                     if f)
    return {"compiler": version.splitlines()[0] if version else cxx,
            "flags": f"{btype}: {flags} (the library adds -fno-math-errno)"}


def row(key: str, section: str, label: str, values: list, unit: str, source: str) -> dict:
    values = sorted(values)
    return dict(key=key, section=section, label=label, unit=unit, min=values[0],
                median=statistics.median(values), max=values[-1], target=TARGETS.get(key),
                source=source)


def google_benchmark(exe: Path, out: Path, reps: int) -> tuple:
    """The rows of one Google Benchmark program (none when it was not built)."""
    if not exe.exists():
        print(f"(not built: {exe})")
        return [], True
    proc = run([exe, f"--benchmark_repetitions={reps}",
                "--benchmark_enable_random_interleaving=true",
                f"--benchmark_out={out}", "--benchmark_out_format=json"])
    if proc.returncode != 0:
        print(proc.stdout, proc.stderr, sep="\n")
        return [], False
    per_run: dict = {}
    for b in json.loads(out.read_text())["benchmarks"]:
        if b.get("run_type") == "iteration" and not b.get("error_occurred"):
            per_run.setdefault(b["run_name"], []).append(b)
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}
    rows = []
    for name, (section, label, counter) in BENCHMARKS.items():
        runs = per_run.get(name)
        if not runs:
            continue
        if counter:
            rows.append(row(f"{name} {counter}", section, label, [r[counter] for r in runs],
                            "ns", f"{name} {counter} x{len(runs)}"))
        else:
            rows.append(row(name, section, label,
                            [r["real_time"] * scale[r["time_unit"]] for r in runs], "ns",
                            f"{name} x{len(runs)}"))
        if name == "BM_ClosedLoop":
            rows.append(row("BM_ClosedLoop real_time", section,
                            "10 s simulated at 10 kHz, the whole simulate() call",
                            [r["real_time"] * scale[r["time_unit"]] / 1e6 for r in runs], "ms",
                            f"{name} x{len(runs)}"))
    return rows, True


def ratio_rows(rows: list) -> list:
    """Dynamic against fixed size at n = 6 and 7 and on the robots' closed-loop tick, and
    pinocchio::aba against the serial ABA on the robots' closed-loop tick (the medians'
    ratios)."""
    medians = {r["key"]: r["median"] for r in rows}
    out = []
    for n in (6, 7):
        fixed = medians.get(f"BM_ControlTickN/{n}")
        dyn = medians.get(f"BM_ControlTickN/Dynamic/{n}")
        if fixed and dyn:
            out.append(row(f"Dynamic/fixed {n}", "n joints",
                           f"control tick n = {n}: Dynamic / fixed size", [dyn / fixed], "x",
                           "ratio of the medians"))
    for robot, name in (("UR5", "UR5"), ("Panda", "Panda")):
        serial = medians.get(f"BM_ClosedLoop{robot}Rk4 ns_per_tick")
        pin = medians.get(f"BM_ClosedLoop{robot}Rk4Pinocchio ns_per_tick")
        dyn = medians.get(f"BM_ClosedLoop{robot}Rk4Dynamic ns_per_tick")
        if serial and pin:
            out.append(row(f"pinocchio/serial {robot}", "robots",
                           f"closed-loop tick on the {name}: pinocchio::aba / serial ABA",
                           [pin / serial], "x", "ratio of the medians"))
        if serial and dyn:
            out.append(row(f"Dynamic/fixed {robot}", "robots",
                           f"closed-loop tick on the {name}: Dynamic / fixed size",
                           [dyn / serial], "x", "ratio of the medians"))
    return out


def latency(build: Path, results: Path, ticks: int) -> tuple:
    out = results / "latency.json"
    proc = run([build / "bench" / "neurocore_latency", "--ticks", ticks, "--json", out])
    if proc.returncode != 0:
        print(proc.stdout, proc.stderr, sep="\n")
        return [], False
    return [dict(name=name, **s) for name, s in json.loads(out.read_text())["series"].items()], True


def rt_example(build: Path, results: Path, seconds: float) -> tuple:
    exe = build / "examples" / "neurocore_rt_hybrid"
    if not exe.exists():
        return "", True
    proc = run([exe, seconds])
    (results / "rt_hybrid.txt").write_text(proc.stdout + proc.stderr)
    return (proc.stdout + proc.stderr).strip(), proc.returncode == 0


def python_rows(build: Path, results: Path) -> tuple:
    """bench/compare.py's per-tick calls and its five-way comparison."""
    out = results / "compare.json"
    proc = run([sys.executable, ROOT / "bench" / "compare.py", "--json", out,
                "--floor-dir", build / "bench"], cwd=ROOT)
    print(proc.stdout, proc.stderr, sep="\n")
    if proc.returncode != 0 or not out.exists():
        return [], None, False
    data = json.loads(out.read_text())
    rows = []
    for name, ns in data["per_call_ns"].items():
        rows.append(row(name.split("(")[0], "python", f"`{name}`, one controller tick",
                        [ns], "ns", "bench/compare.py, best of 5"))
    for name, ns in data.get("python_controller_ns", {}).items():
        rows.append(row(name, "python", f"{name}, per tick of a 1 s run at 10 kHz", [ns], "ns",
                        "bench/compare.py, best of 3"))
    floor = data.get("floor_ns", {})
    for name, ns in floor.items():
        rows.append(row(f"floor {name}", "python", f"bare pybind11 method, {name}", [ns], "ns",
                        "bench/compare.py, best of 5"))
    if "step_buffer" in {r["key"] for r in rows} and "two arrays" in floor:
        buffer = next(r["median"] for r in rows if r["key"] == "step_buffer")
        rows.append(row("step_buffer / floor", "python",
                        "`step_buffer` / the bare call of its arity",
                        [buffer / floor["two arrays"]], "x", "ratio of the two rows above"))
    return rows, data, True


def gym_rows(results: Path) -> tuple:
    """bench/gym_steps.py's steps per second (none without Gymnasium), and the note on
    Reacher-v5 when Gymnasium's MuJoCo environments are missing."""
    out = results / "gym.json"
    proc = run([sys.executable, ROOT / "bench" / "gym_steps.py", "--json", out], cwd=ROOT)
    print(proc.stdout, proc.stderr, sep="\n")
    if proc.returncode != 0 or not out.exists():
        return [], "", False
    data = json.loads(out.read_text())
    rows = [row(f"gym {key}", "gym", r["label"], r["steps_per_s"], "steps/s",
                f"bench/gym_steps.py, {len(r['steps_per_s'])} x {data['seconds']:g} s")
            for key, r in data["rows"].items()]
    note = (f"Reacher-v5 not measured: {data['reacher_missing']}" if data["reacher_missing"]
            else "")
    return rows, note, True


def import_time(repeats: int = 7) -> dict:
    """`import neurocore` in a fresh interpreter, less the interpreter's own start-up [s]."""

    def wall(code: str) -> float:
        start = time.perf_counter()
        subprocess.run([sys.executable, "-c", code], check=True)
        return time.perf_counter() - start

    wall("import neurocore")  # warm the file cache
    bare = [wall("pass") for _ in range(repeats)]
    full = [wall("import neurocore") for _ in range(repeats)]
    net = [f - statistics.median(bare) for f in full]
    return row("import neurocore", "python",
               "`import neurocore` in a fresh interpreter, less its start-up", net, "s",
               f"median of {repeats}")


def fmt(x: float) -> str:
    if x == 0 or not (abs(x) < 1e15):
        return f"{x:g}"
    return f"{x:.3g}" if abs(x) < 1000 else f"{x:,.0f}"


def target_cell(r: dict) -> str:
    return "" if r["target"] is None else f"≤ {fmt(r['target'])} {r['unit']}"


def verdict(r: dict) -> str:
    if r["target"] is None:
        return ""
    return "met" if r["median"] <= r["target"] else "**missed**"


def table(rows: list, full: bool) -> list:
    if full:
        lines = ["| what | min | median | max | unit | target | verdict |",
                 "|---|---:|---:|---:|---|---|---|"]
        lines += [f"| {r['label']} | {fmt(r['min'])} | {fmt(r['median'])} | {fmt(r['max'])} | "
                  f"{r['unit']} | {target_cell(r)} | {verdict(r)} |" for r in rows]
    else:
        lines = ["| what | median | target | verdict |", "|---|---:|---|---|"]
        lines += [f"| {r['label']} | {fmt(r['median'])} {r['unit']} | {target_cell(r)} | "
                  f"{verdict(r)} |" for r in rows]
    return lines


def compare_table(data: dict) -> list:
    lines = ["| run | µs per step | C++ is faster by | max deviation from the C++ loop |",
             "|---|---:|---:|---:|"]
    for r in data["runs"]:
        scaled = f" (over {r['simulated_s']:g} s, scaled)" if r["scaled"] else ""
        lines.append(f"| {r['implementation']}{scaled} | {fmt(r['us_per_step'])} | "
                     f"{fmt(r['slowdown_vs_cpp'])} | {r['max_abs_deviation_from_cpp']:.1g} |")
    return lines


def summary(env: dict, rows: list, lat: list, rt_text: str, compare: dict, args,
            notes: dict | None = None) -> str:
    by_key = {r["key"]: r for r in rows}
    shared = max(env["load_start"], env["load_end"]) > SHARED_LOAD * env["machine"]["cores"]
    m = env["machine"]
    lines = [
        "# neurocore benchmarks",
        "",
        f"Written by `{env['command']}` (bench/run_all.py) on {env['date']}, in "
        f"{env['seconds']:.0f} s.",
        "",
        f"- machine: {m['cpu']}, {m['cores']} cores"
        + (f" ({m['hypervisor']} virtual machine)" if m.get("hypervisor") else "")
        + f", Linux {m['kernel']}, Python {m['python']}",
        f"- load average (1 min): {env['load_start']:.2f} at the start, {env['load_end']:.2f} at "
        "the end" + ("; other work shared the machine, so the times scatter more than on an "
                     "idle one" if shared else "; nothing else ran"),
        f"- compiler: {env['compiler']}, {env['flags']}",
        f"- medians of {args.repetitions} repetitions (Google Benchmark, real time), random "
        "interleaving; targets are stated once in bench/run_all.py, the verdicts computed there",
        "",
        "## Headline",
        "",
    ]
    lines += table([by_key[k] for k in HEADLINE if k in by_key], full=False)
    for section, title in SECTIONS.items():
        part = [r for r in rows if r["section"] == section]
        if part:
            lines += ["", f"## {title}", ""] + table(part, full=True)
        if (notes or {}).get(section):
            lines += ["", notes[section]]
    if lat:
        timer = next((r for r in lat if r["name"] == "timer"), None)
        lines += ["", f"## Per-call latency over {args.ticks:,} closed-loop ticks [ns]", "",
                  "| call | min | p50 | p99 | p99.9 | max | target | verdict |",
                  "|---|---:|---:|---:|---:|---:|---|---|"]
        for s in lat:
            r = dict(median=s["p99.9"], unit="ns", target=TARGETS.get(f"latency {s['name']} p99.9"))
            target = f"p99.9 {target_cell(r)}" if r["target"] else ""
            lines.append(f"| {s['name']} | {s['min']} | {s['p50']} | {s['p99']} | {s['p99.9']} | "
                         f"{s['max']} | {target} | {verdict(r)} |")
        if timer:
            lines += ["", "timer: two back-to-back steady_clock reads; each timed call "
                      "includes one."]
    if rt_text:
        lines += ["", f"## Real-time loop: examples/rt_hybrid.cpp, {args.rt_seconds:g} s at "
                  "10 kHz", "", "```text", rt_text, "```"]
    if compare:
        lines += ["", f"## The paper's hybrid scenario, {compare['duration']:g} s at 10 kHz, run "
                  "five ways (bench/compare.py)", ""] + compare_table(compare)
    return "\n".join(lines) + "\n"


def headline(text: str) -> str:
    """What the README shows of a summary: its machine and load lines, then its headline
    table."""
    where = [line for line in text.splitlines()
             if line.startswith(("- machine:", "- load average"))]
    part = text.split("## Headline\n\n", 1)[1]
    rows = [line for line in part.split("\n\n", 1)[0].splitlines() if line.startswith("|")]
    return "\n".join(where + [""] + rows) + "\n"


def update_readme(text: str) -> None:
    """Puts the summary's headline table into the README, between its markers."""
    readme = README.read_text()
    if README_START not in readme:
        return
    before, rest = readme.split(README_START, 1)
    comment, rest = rest.split("\n", 1)
    after = rest.split(README_END, 1)[1]
    README.write_text(f"{before}{README_START}{comment}\n{headline(text)}{README_END}{after}")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build-dir", default=str(ROOT / "build" / "bench"))
    ap.add_argument("--repetitions", type=int, default=10)
    ap.add_argument("--ticks", type=int, default=1_000_000)
    ap.add_argument("--rt-seconds", type=float, default=3.0)
    ap.add_argument("--command", default="make bench",
                    help="how this run was started, for the summary (default: make bench)")
    ap.add_argument("--no-tracked", action="store_true",
                    help=f"do not write {TRACKED.relative_to(ROOT)} and the README's table")
    args = ap.parse_args()
    build = Path(args.build_dir)
    results = ROOT / "bench" / "results"
    results.mkdir(parents=True, exist_ok=True)
    start, load_start = time.perf_counter(), os.getloadavg()[0]
    ok = True

    rows = []
    for exe, out in ((build / "bench" / "neurocore_bench", results / "core.json"),
                     (build / "neurocore_bench_robot", results / "robot.json")):
        part, good = google_benchmark(exe, out, args.repetitions)
        rows += part
        ok &= good
    rows += ratio_rows(rows)
    lat, good = latency(build, results, args.ticks)
    ok &= good
    rt_text, good = rt_example(build, results, args.rt_seconds)
    ok &= good
    py, compare, good = python_rows(build, results)
    rows += py
    ok &= good
    rows.append(import_time())
    gym, gym_note, good = gym_rows(results)
    rows += gym
    ok &= good

    env = {"machine": machine(), **build_info(build), "command": args.command,
           "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
           "load_start": load_start, "load_end": os.getloadavg()[0],
           "seconds": time.perf_counter() - start}
    text = summary(env, rows, lat, rt_text, compare, args, notes={"gym": gym_note})
    (results / "summary.md").write_text(text)
    (results / "summary.json").write_text(json.dumps(
        {"environment": env, "rows": rows, "latency": lat}, indent=2))
    if not args.no_tracked:
        TRACKED.parent.mkdir(parents=True, exist_ok=True)
        TRACKED.write_text(text)
        update_readme(text)
    print()
    print(text)
    print(f"raw results in {results.relative_to(ROOT)}/"
          + ("" if args.no_tracked else f"; summary also in {TRACKED.relative_to(ROOT)}"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
