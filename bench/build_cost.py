#!/usr/bin/env python3
"""CPU time of a from-scratch build, per translation unit and per link.

Configures a fresh CMake tree the way `pip install .` does (Release, the Python bindings,
RobotArm and MujocoArm on, no tests) with a compiler and linker launcher that runs every
command under /usr/bin/time, builds it with `-j JOBS` and prints a table of user + sys CPU
seconds per command, sorted, with the totals and the wall time and load average. CPU time, not
wall time: the development machine is shared, and a loaded machine stretches wall time but
hardly the CPU time a command needs.

    python3 bench/build_cost.py --python .venv/bin/python [--build-dir build/cost] [-- -DOPT=...]

--reuse keeps an existing tree of this script and only reconfigures it with the given options:
ninja then reruns just the commands whose flags changed (the bindings' options leave the core's
objects alone), which compares the bindings' variants without recompiling the core each time.
"""
from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

LAUNCHER = """#!/bin/sh
# runs one compile or link command under /usr/bin/time, appending "user sys wall maxrss output"
log=$1; shift
out=""; prev=""
for a in "$@"; do [ "$prev" = "-o" ] && out=$a; prev=$a; done
exec /usr/bin/time -a -o "$log" -f "%U %S %e %M $out" "$@"
"""


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--python", default=sys.executable, help="the Python that builds (its venv "
                    "has pybind11, libpinocchio, cmeel-urdfdom-headers and mujoco-core)")
    ap.add_argument("--build-dir", default="build/cost")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--source", default=str(ROOT))
    ap.add_argument("--reuse", action="store_true", help="reconfigure an existing tree")
    ap.add_argument("defines", nargs="*", help="extra CMake arguments (after --)")
    args = ap.parse_args()

    build = Path(args.build_dir).resolve()
    launcher = build / "timed.sh"
    log = build / "times.log"
    if args.reuse:
        log.unlink(missing_ok=True)
    else:
        shutil.rmtree(build, ignore_errors=True)
        build.mkdir(parents=True)
        launcher.write_text(LAUNCHER)
        launcher.chmod(0o755)
    pybind11_dir = subprocess.check_output(
        [args.python, "-m", "pybind11", "--cmakedir"], text=True).strip()
    configure = [
        "cmake", "-S", args.source, "-B", str(build), "-G", "Ninja",
        "-DCMAKE_BUILD_TYPE=Release", "-DNEUROCORE_BUILD_PYTHON=ON", "-DNEUROCORE_BUILD_TESTS=OFF",
        "-DNEUROCORE_WITH_PINOCCHIO=ON", "-DNEUROCORE_WITH_MUJOCO=ON",
        f"-DPython_EXECUTABLE={args.python}", f"-Dpybind11_DIR={pybind11_dir}",
        f"-DCMAKE_CXX_COMPILER_LAUNCHER={launcher};{log}",
        f"-DCMAKE_CXX_LINKER_LAUNCHER={launcher};{log}",
        *args.defines,
    ]
    subprocess.run(configure, check=True, stdout=subprocess.DEVNULL)
    load_before = os.getloadavg()
    t0 = time.monotonic()
    subprocess.run(["cmake", "--build", str(build), "-j", str(args.jobs)], check=True,
                   stdout=subprocess.DEVNULL)
    wall = time.monotonic() - t0
    load_after = os.getloadavg()

    rows = []
    for line in (log.read_text() if log.exists() else "").splitlines():
        parts = line.split()
        if len(parts) < 5 or not parts[0][0].isdigit():
            continue  # a "Command exited with non-zero status" line
        user, sys_, _, rss, out = parts[:5]
        rows.append((float(user) + float(sys_), int(rss) // 1024, out))
    rows.sort(reverse=True)
    total = sum(r[0] for r in rows)
    links = sum(r[0] for r in rows if not r[2].endswith(".o"))
    print(f"{'CPU s':>7} {'MB':>6}  output")
    for cpu, mb, out in rows:
        print(f"{cpu:7.1f} {mb:6d}  {out}")
    print(f"total CPU {total:.0f} s (compiles {total - links:.0f} s, links and archives "
          f"{links:.0f} s), {len(rows)} commands; wall {wall:.0f} s at -j {args.jobs}, "
          f"load average {load_before[0]:.1f} before, {load_after[0]:.1f} after")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
