#!/usr/bin/env python3
"""Instructions per control tick and per closed-loop tick, this tree against an older commit.

Issue 18 asks that the one-family change leave the C++ control tick and closed loop as fast
as the commit before it. Seconds on a shared machine vary with the load; the instruction
count of a deterministic program does not, so this counts them with valgrind's callgrind:

  1. builds bench/tick_instructions.cpp (Release, the flags of `make bench`) here and, in a
     throwaway git worktree, at --old (the file and its CMake target copied in: it uses only
     API both trees have), each library compiled by its own tree's CMake;
  2. runs each binary under callgrind at two counts of each loop, so that start-up (loading,
     the recorded inputs, the log's allocation) cancels in the difference:
     per tick = (I(n2) - I(n1)) / ((n2 - n1) * ticks per count);
  3. prints a Markdown table, old against new and their ratio, and with --write puts it, with
     the commit, compiler and command, into docs/performance/instructions.md.

`make instructions` runs it (a few minutes: callgrind runs ~50x slower than native). Counts
are not a test: a ratio above --limit (5 % more) is reported, and only makes the exit status 1.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
TRACKED = ROOT / "docs" / "performance" / "instructions.md"
TARGET = "neurocore_tick_instructions"
#: the two loops: name -> (the benchmark it mirrors, counts (n1, n2), ticks per count)
LOOPS = {
    "control_tick": ("BM_ControlTick", (20_000, 40_000), 1),
    "closed_loop": ("BM_ClosedLoop", (1, 2), 100_000),  # 10 s of simulated time at dt = 1e-4
}
CMAKE_ARGS = [
    "-G",
    "Ninja",
    "-DCMAKE_BUILD_TYPE=Release",
    "-DNEUROCORE_BUILD_TESTS=OFF",
    "-DNEUROCORE_BUILD_BENCH=ON",
    "-DNEUROCORE_BUILD_EXAMPLES=OFF",
    "-DNEUROCORE_BUILD_PYTHON=OFF",
    "-DNEUROCORE_WITH_PINOCCHIO=OFF",
    "-DNEUROCORE_WITH_MUJOCO=OFF",
]


def run(cmd: list[str], **kw) -> subprocess.CompletedProcess:
    return subprocess.run(cmd, check=True, text=True, **kw)


def build(source: Path, build_dir: Path, jobs: int) -> Path:
    """The driver built from the tree at source, in build_dir."""
    env = dict(os.environ)
    env.setdefault("CMAKE_CXX_COMPILER_LAUNCHER", "ccache" if shutil.which("ccache") else "")
    if not (build_dir / "build.ninja").exists():
        run(["cmake", "-S", str(source), "-B", str(build_dir), *CMAKE_ARGS],
            env=env, stdout=subprocess.DEVNULL)
    run(["cmake", "--build", str(build_dir), "-j", str(jobs), "--target", TARGET],
        env=env, stdout=subprocess.DEVNULL)
    return build_dir / "bench" / TARGET


def old_tree(rev: str, where: Path) -> Path:
    """A detached worktree of rev with the driver and its target added."""
    if where.exists():
        run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(where)])
    run(["git", "-C", str(ROOT), "worktree", "add", "--detach", str(where), rev],
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    shutil.copy(ROOT / "bench" / "tick_instructions.cpp", where / "bench")
    cmake = where / "bench" / "CMakeLists.txt"
    text = cmake.read_text()
    if TARGET not in text:
        ours = (ROOT / "bench" / "CMakeLists.txt").read_text()
        block = ours[ours.index(f"add_executable({TARGET}"):]
        cmake.write_text(text + "\n" + block)
    return where


def instructions(binary: Path, loop: str, count: int) -> int:
    """Instructions the program executed (callgrind's total Ir)."""
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "callgrind.out"
        run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}",
             str(binary), loop, str(count)],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        match = re.search(r"^(?:summary|totals): (\d+)", out.read_text(), re.MULTILINE)
        if not match:
            raise RuntimeError(f"no instruction total in callgrind's output for {binary}")
        return int(match.group(1))


def per_tick(binary: Path, loop: str) -> float:
    _, (n1, n2), ticks = LOOPS[loop]
    return (instructions(binary, loop, n2) - instructions(binary, loop, n1)) / ((n2 - n1) * ticks)


def compiler() -> str:
    cxx = os.environ.get("CXX", "c++")
    try:
        return run([cxx, "--version"], capture_output=True).stdout.splitlines()[0]
    except (OSError, subprocess.CalledProcessError):
        return cxx


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--old", default="8377d5f",
                        help="the commit to compare with (default: before the one-family change)")
    parser.add_argument("--build", type=Path, default=ROOT / "build" / "instructions")
    parser.add_argument("--jobs", type=int, default=1)
    parser.add_argument("--limit", type=float, default=1.05,
                        help="the new/old ratio above which the target is missed")
    parser.add_argument("--write", action="store_true", help=f"write {TRACKED.relative_to(ROOT)}")
    args = parser.parse_args(argv)
    if not shutil.which("valgrind"):
        print("instructions.py needs valgrind (apt-get install valgrind)", file=sys.stderr)
        return 2

    head = run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"],
               capture_output=True).stdout.strip()
    # uncommitted changes to what the loops are built from (docs do not count)
    dirty = run(["git", "-C", str(ROOT), "status", "--porcelain", "--untracked-files=no", "--",
                 "cpp", "bench", "CMakeLists.txt", "cmake"], capture_output=True).stdout.strip()
    old = run(["git", "-C", str(ROOT), "rev-parse", "--short", args.old],
              capture_output=True).stdout.strip()
    new_bin = build(ROOT, args.build / "new", args.jobs)
    source = old_tree(args.old, args.build / "old-src")
    try:
        old_bin = build(source, args.build / "old", args.jobs)
    finally:
        run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(source)])

    rows, worst = [], 0.0
    for loop, (bench, _, _) in LOOPS.items():
        before, after = per_tick(old_bin, loop), per_tick(new_bin, loop)
        ratio = after / before
        worst = max(worst, ratio)
        rows.append(f"| {loop.replace('_', ' ')} (`{bench}`) | {before:,.0f} | {after:,.0f} "
                    f"| {ratio:.3f} |")
    table = "\n".join([
        f"| instructions per tick | {old} (before) | {head}{'+' if dirty else ''} (this tree) "
        "| ratio |",
        "|---|---:|---:|---:|",
        *rows,
    ])
    verdict = "met" if worst <= args.limit else "missed"
    print(table)
    print(f"\nat most {args.limit:.2f} x the old count: {verdict}")
    if args.write:
        TRACKED.write_text(
            "Instructions per tick, counted by valgrind's callgrind (exact and repeatable under "
            "load, unlike seconds), against the commit before the one-family change (issue 18); "
            "'+' marks uncommitted changes. Each count is the difference of two runs of "
            "`bench/tick_instructions.cpp` (the loops of `BM_ControlTick` and `BM_ClosedLoop`), "
            f"divided by the ticks between them. Compiler: {compiler()}. Written by "
            "`make instructions` (`bench/instructions.py --write`).\n\n"
            f"{table}\n\nTarget, at most {args.limit:.2f} x the old count: {verdict}.\n"
        )
    return 0 if verdict == "met" else 1


if __name__ == "__main__":
    sys.exit(main())
