#!/usr/bin/env python3
"""Wall time of the robots and benchmark studies, this tree against an older commit (issue 27).

Issue 27 asks that the studies run at least TARGET (2.5) times faster in wall time than on
b59406b, the tree before the serial-chain ABA, on the same machine. This script times, on this
machine, each of these with this tree's venv and with OLD's, interleaved (old, new, old, new,
...) so that the shared machine's load falls on both alike, and reports medians:

- ``robots``: ``neurocore study robots --out DIR`` (the default run: 5 controllers x UR5 and
  Panda, 10 s at 10 kHz), the same study on both trees; the wall time of the command and the
  study's own time (what it prints: runs and figures, not the import); the two trees'
  robots.csv are compared to show that they ran the same runs;
- ``benchmark, like for like``: bench/study_workload.py with each tree's interpreter, the same
  105 runs of the benchmark (the 7 controllers and 5 conditions both trees have, on the three
  arms, at their starting gains; 20 s on the two-link arm, 10 s on the robots), built by each
  tree's own benchmark module and run by its sweep(); its sweep's wall time, and per arm the
  C++ loop's seconds per simulated second;
- ``benchmark, whole study``: ``neurocore study benchmark --out DIR``, each tree's own
  definition (today's runs about six times the simulated time of b59406b's: not like for like;
  reported, not judged). Minutes each: ``--benchmark-repeats 0`` leaves it out.

Each command's CPU time (its user + system time, from the kernel's accounting of the finished
child) over its wall time says how many cores it kept busy.

OLD is a checkout with its venv built (``OLD/.venv/bin/neurocore``: ``make .venv/.installed``
in it), or a commit, which the script checks out in a throwaway worktree under build/study_speed
and installs there (``make .venv/.installed``, about 5 min; kept for the next run: ``git
worktree remove --force build/study_speed/SHA`` drops it).

``make bench-studies`` runs it against b59406b and writes docs/performance/studies.md
(``--write``). Never part of ``make test``: it takes 20 to 40 minutes on 2 cores.
"""

from __future__ import annotations

import argparse
import csv
import datetime
import json
import os
import re
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
TRACKED = ROOT / "docs" / "performance" / "studies.md"
WORKLOAD = ROOT / "bench" / "study_workload.py"
#: the issue's target: old wall time / new wall time, at least
TARGET = 2.5
#: the commit the issue measures against
DEFAULT_OLD = "b59406b"

sys.path.insert(0, str(Path(__file__).resolve().parent))
from run_all import machine  # noqa: E402  (the same machine line as make bench)


def git(*args: str, cwd: Path = ROOT) -> str:
    return subprocess.run(["git", "-C", str(cwd), *args], check=True, text=True,
                          capture_output=True).stdout.strip()


def describe(tree: Path) -> str:
    """The tree's commit, and whether its working tree differs from it."""
    sha = git("rev-parse", "--short", "HEAD", cwd=tree)
    dirty = git("status", "--porcelain", "--untracked-files=no", cwd=tree)
    return sha + (" (with uncommitted changes)" if dirty else "")


def old_tree(old: str, jobs: int) -> Path:
    """OLD as a checkout with its venv: the path given, or the commit built in a worktree."""
    path = Path(old)
    if path.is_dir():
        if not (path / ".venv" / "bin" / "neurocore").exists():
            sys.exit(f"{path} has no venv: run `make .venv/.installed` in it first")
        return path.resolve()
    sha = git("rev-parse", "--verify", f"{old}^{{commit}}")
    where = ROOT / "build" / "study_speed" / sha[:12]
    if not where.exists():
        where.parent.mkdir(parents=True, exist_ok=True)
        git("worktree", "add", "--detach", str(where), sha)
    if not (where / ".venv" / ".installed").exists():
        print(f"installing {old} in {where} (make .venv/.installed)", flush=True)
        subprocess.run(["make", ".venv/.installed"], cwd=where, check=True,
                       env=dict(os.environ, CMAKE_BUILD_PARALLEL_LEVEL=str(jobs)))
    return where


def timed(cmd: list, cwd: Path) -> dict:
    """Run cmd; its wall time, its CPU time (user + system of it and its waited-for children)
    and the 1-min load average before it started."""
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    env["MPLBACKEND"] = "Agg"
    load = os.getloadavg()[0]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    p = subprocess.run([str(c) for c in cmd], cwd=cwd, env=env, text=True, capture_output=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode != 0:
        sys.exit(f"{' '.join(map(str, cmd))} failed ({p.returncode}):\n{p.stderr[-3000:]}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return {"wall": wall, "cpu": cpu, "load": load, "stdout": p.stdout}


def study(tree: Path, name: str, out: Path) -> dict:
    """`neurocore study NAME --out OUT` of the tree's venv, timed, with the study's own time
    (the `NAME: X s, wrote` line both trees print)."""
    r = timed([tree / ".venv" / "bin" / "neurocore", "study", name, "--out", out], cwd=out.parent)
    m = re.search(rf"^{name}: ([0-9.]+) s, wrote", r["stdout"], re.M)
    r["study"] = float(m.group(1)) if m else float("nan")
    return r


def workload(tree: Path, cwd: Path, *args) -> dict:
    """bench/study_workload.py (this tree's) under the tree's interpreter."""
    r = timed([tree / ".venv" / "bin" / "python", WORKLOAD, *args], cwd=cwd)
    r.update(json.loads(r["stdout"].strip().splitlines()[-1]))
    return r


def robots_rows(out: Path) -> dict:
    with open(out / "robots.csv", newline="") as f:
        return {(r["robot"], r["case"]): r for r in csv.DictReader(f)}


def agreement(old: dict, new: dict) -> str:
    """How closely the two trees' robots studies agree: the same runs, and their RMS errors."""
    if set(old) != set(new):
        return f"different runs: {sorted(set(old) ^ set(new))}"
    worst, where = 0.0, None
    for key in old:
        a, b = float(old[key]["rms_tracking_error"]), float(new[key]["rms_tracking_error"])
        rel = abs(a - b) / max(abs(a), abs(b), 1e-300)
        if rel > worst:
            worst, where = rel, key
    diverged = [k for k in old if old[k]["diverged"] != new[k]["diverged"]]
    return (f"the same {len(old)} runs (robot x case); their RMS tracking errors differ by at "
            f"most {worst:.2g} relative" + (f" ({where[0]}, {where[1]})" if where else "")
            + ("; diverged differs for " + ", ".join(f"{r}/{c}" for r, c in diverged)
               if diverged else "; none diverged differently"))


def stats(values: list) -> dict:
    v = sorted(values)
    return {"median": statistics.median(v), "min": v[0], "max": v[-1], "n": len(v)}


def fmt_s(s: dict) -> str:
    if s["n"] == 1:
        return f"{s['median']:.1f} s"
    return f"{s['median']:.1f} s ({s['min']:.1f} to {s['max']:.1f})"


def _median(results: dict, what: str, side: str, value) -> float:
    return statistics.median(value(r) for r in results[(what, side)])


def _ratio_row(label: str, o: float, n: float, unit: str = " s", digits: int = 1) -> str:
    return f"| {label} | {o:.{digits}f}{unit} | {n:.{digits}f}{unit} | {o / n:.2f} x |"


def split_table(results: dict) -> list:
    """The robots study in one process (bench/study_workload.py --robots-study), its time split,
    medians of each part."""
    lines = ["The robots study in one process (`python bench/study_workload.py --robots-study "
             "DIR`: robots_study() as the command runs it, with clocks around its parts), "
             "medians:", "",
             "| part of the robots study | old | new | old / new |", "|---|---:|---:|---:|"]
    parts = (("import neurocore.studies.robots", "import_seconds"),
             ("the designs and scenarios (Python, Pinocchio's model calls)", "design_seconds"),
             ("the sweep: 10 runs of 10 s at 10 kHz on the thread pool", "sweep_seconds"),
             ("the figures and files (matplotlib, CSV, markdown)", "write_seconds"))
    for label, key in parts:
        def get(r, key=key):
            return r[key]

        lines.append(_ratio_row(label, _median(results, "robots, split", "old", get),
                                _median(results, "robots, split", "new", get)))

    def total(r):
        return sum(r[k] for _, k in parts)

    lines.append(_ratio_row("all four", _median(results, "robots, split", "old", total),
                            _median(results, "robots, split", "new", total)))
    lines.append(_ratio_row("the 10 runs' C++ loops, summed over the threads",
                            _median(results, "robots, split", "old", lambda r: r["loop_seconds"]),
                            _median(results, "robots, split", "new", lambda r: r["loop_seconds"])))
    lines.append(_ratio_row("runs in flight during the sweep (loops summed / sweep wall)",
                            _median(results, "robots, split", "old", lambda r: r["in_flight"]),
                            _median(results, "robots, split", "new", lambda r: r["in_flight"]),
                            unit="", digits=2))
    return lines


def loop_table(results: dict) -> list:
    """The like-for-like benchmark set: C++ loop seconds per simulated second, per arm and
    controller (the loop's own clock: on a loaded machine it includes the time the thread
    waited for a core, alike on both sides)."""
    lines = ["The like-for-like benchmark set (bench/study_workload.py), the C++ loop's own wall "
             "seconds per simulated second (10,000 ticks), medians; the loop's clock counts the "
             "time its thread waited for a core too, so on a loaded machine these are above "
             "`make bench`'s ticks, alike on both sides:", "",
             "| arm, controller | old | new | old / new |", "|---|---:|---:|---:|"]
    first = results[("workload", "new")][0]["per_arm"]
    for arm, row in first.items():
        keys = [(f"{arm}, all {row['runs']} runs", lambda r, a=arm: r["per_arm"][a])]
        keys += [(f"{arm}, {c}", lambda r, a=arm, c=c: r["per_arm"][a]["controllers"][c])
                 for c in row["controllers"]]
        for label, get in keys:
            def per(r, get=get):
                x = get(r)
                return x["loop_seconds"] / x["simulated_seconds"]

            lines.append(_ratio_row(label, _median(results, "workload", "old", per),
                                    _median(results, "workload", "new", per), unit=" s",
                                    digits=3))
    return lines


def render(env: dict, trials: list, rows: list, notes: list, where: list) -> str:
    m = env["machine"]
    lines = [
        "# Study wall time against b59406b (issue 27)",
        "",
        f"Written by `{env['command']}` (bench/study_speed.py) on {env['date']}, in "
        f"{env['seconds'] / 60:.0f} min.",
        "",
        f"- machine: {m['cpu']}, {m['cores']} cores"
        + (f" ({m['hypervisor']} virtual machine)" if m.get("hypervisor") else "")
        + f", Linux {m['kernel']}, Python {m['python']}",
        f"- old: {env['old']} ({env['old_path']}); new: {env['new']}",
        f"- load average (1 min): {env['load_start']:.2f} at the start, "
        f"{env['load_end']:.2f} at the end, {env['load_min']:.2f} to {env['load_max']:.2f} "
        "before the timed commands (other work on the machine slows both sides alike: they "
        "alternate)",
        f"- {env['repeats']} repetitions of each, old and new interleaved; medians, the range "
        "in brackets; ratio = old median / new median; target: the ratio at least "
        f"{TARGET:g} (issue 27)",
        "",
        "| what | old | new | old / new | target | verdict |",
        "|---|---:|---:|---:|---|---|",
    ]
    for r in rows:
        lines.append(f"| {r['what']} | {r['old']} | {r['new']} | {r['ratio']:.2f} x | "
                     f"{r['target']} | {r['verdict']} |")
    lines += ["", "## Where the time goes", ""] + where
    lines += ["", "## Commands", "", "Each with the tree's own venv (`TREE/.venv/bin/...`), "
              "from a temporary folder:", "", "```text"]
    lines += env["commands"]
    lines += ["```", "", "## Notes", ""]
    lines += [f"- {n}" for n in notes]
    lines += ["", "## Every timed command", "",
              "| # | tree | what | wall | CPU | CPU / wall | load before |",
              "|---:|---|---|---:|---:|---:|---:|"]
    for i, t in enumerate(trials, 1):
        lines.append(f"| {i} | {t['side']} | {t['what']} | {t['wall']:.1f} s | {t['cpu']:.1f} s |"
                     f" {t['cpu'] / t['wall']:.2f} | {t['load']:.2f} |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("old", nargs="?", default=DEFAULT_OLD,
                   help="a checkout with its venv built, or a commit to build "
                        f"(default: {DEFAULT_OLD})")
    p.add_argument("--new", type=Path, default=ROOT,
                   help="the new checkout, with its venv (default: this tree)")
    p.add_argument("--repeats", type=int, default=3,
                   help="runs of the robots study and of the like-for-like set per tree")
    p.add_argument("--benchmark-repeats", type=int, default=1,
                   help="runs of the whole benchmark study per tree (minutes each; 0: none)")
    p.add_argument("--jobs", type=int, default=2, help="build jobs when OLD is a commit")
    p.add_argument("--write", action="store_true", help=f"write {TRACKED.relative_to(ROOT)}")
    args = p.parse_args(argv)
    if args.repeats < 1 or args.benchmark_repeats < 0:
        sys.exit("--repeats must be >= 1 and --benchmark-repeats >= 0")

    trees = {"old": old_tree(args.old, args.jobs), "new": args.new.resolve()}
    if not (trees["new"] / ".venv" / "bin" / "neurocore").exists():
        sys.exit(f"{trees['new']} has no venv: run `make .venv/.installed` first")
    start, load_start = time.perf_counter(), os.getloadavg()[0]
    trials, results = [], {}
    robots_csv = {}
    with tempfile.TemporaryDirectory(prefix="study_speed_") as tmp:
        tmp = Path(tmp)
        for i in range(max(args.repeats, args.benchmark_repeats)):
            plan = []
            if i < args.repeats:
                plan += ["robots", "robots, split", "workload"]
            if i < args.benchmark_repeats:
                plan += ["benchmark"]
            for what in plan:
                for side in ("old", "new"):
                    out = tmp / f"{side}-{what.replace(', ', '-')}-{i}"
                    print(f"[{i + 1}] {side}: {what} ...", end=" ", flush=True)
                    if what == "workload":
                        out.mkdir()
                        r = workload(trees[side], out)
                    elif what == "robots, split":
                        out.mkdir()
                        r = workload(trees[side], out, "--robots-study", out / "study")
                    else:
                        r = study(trees[side], what, out)
                    print(f"{r['wall']:.1f} s wall, {r['cpu']:.1f} s CPU, load {r['load']:.2f}",
                          flush=True)
                    r.update(side=side, what=what)
                    trials.append(r)
                    results.setdefault((what, side), []).append(r)
                    if what == "robots" and side not in robots_csv:
                        robots_csv[side] = robots_rows(out)
    load_end = os.getloadavg()[0]

    def series(what, side, key):
        return [r[key] for r in results.get((what, side), [])]

    rows, notes = [], []

    def add(what: str, key: str, label: str, judged: bool):
        old, new = stats(series(what, "old", key)), stats(series(what, "new", key))
        ratio = old["median"] / new["median"]
        verdict = ("met" if ratio >= TARGET else "**missed**") if judged else "not judged"
        rows.append(dict(what=label, old=fmt_s(old), new=fmt_s(new), ratio=ratio,
                         target=f"≥ {TARGET:g} x" if judged else "",
                         verdict=verdict))

    add("robots", "wall", "robots study: `neurocore study robots`, wall time of the command", True)
    add("robots", "study", "robots study: its own time (runs, figures; no import)", False)
    add("robots", "cpu", "robots study: CPU time of the command (the load moves it less)", False)
    add("workload", "wall_seconds", "benchmark, like for like: the same 105 runs "
        "(bench/study_workload.py), the sweep's wall time", True)
    add("workload", "cpu_seconds", "benchmark, like for like: the sweep's CPU time", False)
    w_old, w_new = results[("workload", "old")][0], results[("workload", "new")][0]
    where = split_table(results) + [""] + loop_table(results)
    if args.benchmark_repeats:
        add("benchmark", "wall", "benchmark, whole study: `neurocore study benchmark` (each "
            "tree's own definition, not the same runs)", False)

    ticks = {side: {r["ticks"] for r in results[("workload", side)]} for side in ("old", "new")}
    same = ticks["old"] == ticks["new"] and len(ticks["old"]) == 1
    notes.append(
        "Like for like, robots study: " + agreement(robots_csv["old"], robots_csv["new"]) + ".")
    notes.append(
        f"Like for like, benchmark set: {w_new['runs']} runs, "
        f"{w_new['simulated_seconds']:.0f} simulated seconds, "
        + (f"the same {next(iter(ticks['new'])):,} ticks on both trees (no run stopped early)"
           if same else f"ticks old {sorted(ticks['old'])} against new {sorted(ticks['new'])} "
                        "(a run stopped early on one side)")
        + f"; its set-up (designs, truths, scenarios) took {w_old['setup_seconds']:.1f} s old "
        f"and {w_new['setup_seconds']:.1f} s new, outside the timed sweep. The gains are each "
        "tree's starting rule (they differ only in Slotine-Li's Γ and computed torque's kd "
        "cap, which do not change the work per tick).")
    cores = os.cpu_count() or 1
    for what in ("robots", "robots, split", "workload", "benchmark"):
        if (what, "new") not in results:
            continue
        par = {side: _median(results, what, side, lambda r: r["cpu"] / r["wall"])
               for side in ("old", "new")}
        notes.append(
            f"Cores, {what}: CPU time / wall time {par['new']:.2f} new, {par['old']:.2f} old "
            f"(median; {cores} cores on this machine, shared with the other work of its load).")
    flight = {w: _median(results, w, "new", lambda r: r["in_flight"])
              for w in ("robots, split", "workload")}
    notes.append(
        f"Runs in flight at once (the runs' summed C++ loop seconds / the sweep's wall time, "
        f"which the machine's load does not lower): {flight['robots, split']:.2f} in the robots "
        f"study's sweep, {flight['workload']:.2f} in the benchmark set's, of {cores} threads.")
    notes.append(
        "Both studies run their runs through neurocore.sweeps.sweep() with its default "
        "executor, a ThreadPoolExecutor of os.cpu_count() threads, one scenario per task; "
        "simulate() releases the GIL for the whole C++ loop, so the runs of a sweep fill every "
        "core (their CPU / wall above, short of the core count by the single-threaded design, "
        "figures and interpreter start-up around the sweeps and by the other work on the "
        "machine).")
    if args.benchmark_repeats:
        b_old, b_new = results[("benchmark", "old")][0], results[("benchmark", "new")][0]
        notes.append(
            "The whole benchmark is not the same work on the two trees: b59406b runs 7 "
            "controllers x 5 conditions x 3 arms once after a 3 x 3 tuning grid; today's runs "
            "8 controllers x 8 conditions x 3 arms x 5 draws after 43 tuning runs per "
            f"controller and arm. Wall time: {b_old['wall']:.0f} s old, {b_new['wall']:.0f} s "
            "new (first repetition).")

    env = {
        "machine": machine(), "old": describe(trees["old"]),
        "old_path": "a worktree under build/study_speed" if not Path(args.old).is_dir()
        else "a checkout given on the command line",
        "new": describe(trees["new"]), "repeats": args.repeats,
        "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
        "seconds": time.perf_counter() - start, "load_start": load_start, "load_end": load_end,
        "load_min": min(t["load"] for t in trials), "load_max": max(t["load"] for t in trials),
        "command": ("make bench-studies" + (f" STUDY_OLD={args.old}" if args.old != DEFAULT_OLD
                                             else ""))
        if os.environ.get("NEUROCORE_BENCH_MAKE") else
        "python bench/study_speed.py " + " ".join(argv if argv is not None else sys.argv[1:]),
        "commands": ["neurocore study robots --out DIR",
                     "python bench/study_workload.py --robots-study DIR   # this tree's script",
                     "python bench/study_workload.py   # this tree's script, either interpreter"]
        + (["neurocore study benchmark --out DIR"] if args.benchmark_repeats else []),
    }
    text = render(env, trials, rows, notes, where)
    print(text)
    if args.write:
        TRACKED.write_text(text)
        print(f"wrote {TRACKED.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
