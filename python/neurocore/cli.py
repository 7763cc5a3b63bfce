"""Command line: ``neurocore reproduce --out DIR``, ``neurocore simulate ...`` and
``neurocore study NAME``.

Its contract: a run succeeds (exit code 0; ``reproduce --strict`` 1 when a paper claim fails),
or it prints one line ``neurocore: error: ...`` to stderr and exits with 2 (no traceback), or
Ctrl-C stops it with one line and exit code 130, and SIGTERM (``kill``, ``timeout``) likewise
with exit code 143; a closed pipe (``neurocore ... | head``) ends it quietly with exit code 141,
the shell's for SIGPIPE: either way its temporary files are removed and ``--out`` is left as it
was. Heavy modules (matplotlib, the studies) load only when a command needs them, so
``neurocore --help`` starts fast.
"""

from __future__ import annotations

import argparse
import contextlib
import inspect
import os
import signal
import sys
import threading
from pathlib import Path
from typing import List, Optional

from neurocore import _core, robots
from neurocore import scenario as _scenario
from neurocore.cli_simulate import _one_line, _simulate
from neurocore.report import atomic_output

#: each study of neurocore.studies.STUDIES, for --help without importing them (seconds): a
#: line for the list, what it runs, its default size and run time, what --large runs (None: no
#: --large) and --quick (None: none). Times measured on a 2-core machine (the payload's --large
#: scaled from its default by the simulated time; the benchmark's from its summary's CPU time)
_STUDY_HELP = {
    "noise": (
        "parallel vs series-parallel identifier under measurement noise",
        "Measurement noise: the parallel against the series-parallel identifier, in the PD "
        "loop (the identifier observing: the paper's identification experiment) and inside "
        "the hybrid controller, under Gaussian noise on q (and 10 times that on q'). Writes "
        "each structure's identification bias per noise level (noise.md, noise.csv, "
        "noise.png).",
        "6 noise levels (0 to 0.1 rad) x 2 loops x 2 structures x 3 seeds, 20 s runs: about "
        "5 s on 2 cores",
        "8 levels (0 to 0.3 rad) x 10 seeds, about 20 s", None),
    "payload": (
        "PD, sliding only and hybrid on 1000 random payloads and frictions",
        "Uncertainty: PD, the sliding-mode term alone and the hybrid controller on the same "
        "random arms (payload 0 to 2 kg, friction x 0.5 to 2, masses x 0.9 to 1.1), runs "
        "starting on the reference. Writes each controller's median and 5-95 % range of the "
        "RMS tracking error and whether the hybrid beats PD on every arm (payload.md, "
        "payload.csv, payload.png).",
        "1000 arms x 3 controllers, 4 s runs: about 11 s on 2 cores",
        "5000 arms, 10 s runs measured after 5 s: 12.5 times the simulated time, about "
        "2.5 minutes", None),
    "gains": (
        "k x delta heat maps: where the hybrid loop is lost, where it chatters",
        "The sliding gain k and the boundary layer δ of the hybrid controller: over a log grid "
        "of k (0.3 to 1000) and δ (1e-4 to 3), where the loop loses the reference (diverged, "
        "or RMS error above 0.1 rad) and where the layer is too thin for the control rate and "
        "chatters (gains.md, gains.csv, heat maps).",
        "a 16 x 16 grid of 20 s runs: about 5 s on 2 cores",
        "a 32 x 32 grid, about 35 s", None),
    "animate": (
        "a GIF of the arm following the reference, PD and hybrid",
        "The arm following the reference under PD and under the hybrid controller, side by "
        "side, from the paper's initial state: a GIF (with pillow) or an MP4 (with ffmpeg).",
        "8 s, a frame every 70 ms: about 3 s on 2 cores",
        "20 s, a frame every 40 ms, about 14 s", None),
    "robots": (
        "PD, sliding only and hybrid on the UR5 and the Panda (needs Pinocchio)",
        "PD, the sliding-mode term alone and the hybrid controller on the UR5 (6 joints) and "
        "the Panda (7), gains by the documented design rule (no tuning per robot), effort "
        "limits as torque limits (robots.md, robots.csv, figures). Needs neurocore built with "
        "Pinocchio and example-robot-data: pip install \".[robots]\".",
        "10 s runs at 10 kHz: about 6 s on 2 cores",
        "30 s runs measured after 5 s, about 25 s", None),
    "benchmark": (
        "every controller, three arms, nine conditions, the same tuning budget",
        "Every controller the registry gives a benchmark column (PD, PD + gravity, PID + "
        "gravity, computed torque, Slotine-Li, the hybrid with its model-based and with a "
        "model-free gain rule, sliding only), and yours with --controller, on the two-link "
        "arm, the UR5 and the Panda under nine conditions (exact model, masses +20 %, an "
        "unknown payload, friction x2, noise, a disturbance, all the model errors and the "
        "noise combined, a real actuator: 1 kHz control, a 200 Hz torque lag, a 17-bit "
        "encoder, and point-to-point moves with holds as a second reference), each tuned "
        "with the same 43 runs on the exact model under measurement noise (a 5 x 5 log grid "
        "on two gains, then two 3 x 3 stages that refine or extend the range; Slotine-Li's "
        "third stage is its Γ) under a torque-use constraint and then frozen, every cell run on "
        "20 draws of the arm (median and quartiles; a run whose RMS "
        "error passes 1 rad counts as diverged), with a reading generated from the numbers "
        "(benchmark.md, benchmark_summary.md, benchmark_gains.json, CSVs, a figure per arm "
        "and a tuning figure per arm). Its four progress bars are the three tuning stages "
        "(1/4 to 3/4) and the benchmark's runs (4/4). Without Pinocchio the robots are "
        "skipped with a note.",
        "1032 tuning runs (11.5 s on the two-link arm, 7.5 s on the robots) and 4320 runs "
        "(216 runs x 20 draws; 20 s, 8.5 s); its summary states the wall and CPU time it took "
        "(the published run's: docs/benchmark/summary.md); this is the benchmark the README "
        "publishes (make benchmark)",
        None,
        "a quick run: every arm, controller and condition, but runs of 4 s (tuning runs of "
        "1 s) on 3 draws, 127 s of CPU (505 s wall on 2 cores at a load average of 12); "
        "labelled a quick run in everything it writes, and never published to the README"),
    "all": (
        "every study this installation can run",
        "Every study this installation can run (those it cannot are skipped, saying why), "
        "each into --out side by side.",
        "the benchmark's time (645 s of CPU) and about two minutes more on 2 cores",
        "every study's --large (the benchmark's full size: it has no --large), about 18 "
        "minutes", None),
}
#: the names of the studies (neurocore.studies.STUDIES), for --help without importing them
_STUDY_NAMES = tuple(name for name in _STUDY_HELP if name != "all")


def _study_help(name: str, studies) -> tuple:
    """(a line, what it runs, default size and time, --large or None, --quick or None) of a
    study; a study added to neurocore.studies.STUDIES says what its function's docstring
    says."""
    if name in _STUDY_HELP:
        return _STUDY_HELP[name]
    function = studies.STUDIES[name][0]
    doc = " ".join((inspect.getdoc(function) or f"the study {name}").split())
    return doc.split(". ")[0], doc, "not stated", "its bigger configuration", None


def _reproduce(args) -> int:
    from neurocore.reproduce import reproduce

    with atomic_output(args.out, "reproduce") as out:
        summary = reproduce(out, verbose=not args.quiet)
    if not args.quiet:
        print(f"into {Path(args.out).resolve()}")
    return 0 if summary["all_claims_hold"] or not args.strict else 1


#: the options of `simulate` that are no part of the scenario (allowed with --config)
def _study(args) -> int:
    from concurrent.futures import ThreadPoolExecutor

    from neurocore.studies import STUDIES, run_study, unavailable

    if args.workers is not None and args.workers < 1:
        raise ValueError(f"--workers must be >= 1, got {args.workers}")
    names = list(STUDIES) if args.name == "all" else [args.name]
    missing = {name: unavailable(name) for name in names}
    if args.name != "all" and missing[args.name] is not None:
        raise ValueError(f"study {args.name} cannot run here: {missing[args.name]}")
    names = [name for name in names if missing[name] is None]
    if not args.quiet:  # `all` runs what this installation can run, and says what it left out
        for name, why in missing.items():
            if why is not None:
                print(f"{name}: skipped, {why}", file=sys.stderr)
    client = None
    if args.dask:
        try:
            import distributed
        except ImportError:
            raise ValueError(
                '--dask needs dask.distributed: pip install ".[studies]" from a clone of '
                "neurocore"
            ) from None
        client = _dask_client(distributed, args.dask)
        executor = client.get_executor()
    else:  # None: sweep() makes a thread pool over every core
        executor = ThreadPoolExecutor(max_workers=args.workers) if args.workers else None
    try:
        for name in names:  # each study is a writer of its own: they write side by side
            with atomic_output(args.out, f"study {name}") as out:
                result = run_study(name, out, large=args.large, executor=executor,
                                   progress=False if args.quiet else None,
                                   **({"quick": True} if args.quick else {}),
                                   **({"factories": args.controller}
                                      if getattr(args, "controller", None) else {}))
            if not args.quiet:
                for note in result.notes:
                    print(f"  {note}")
                print(f"{name}: {result.seconds:.1f} s, wrote "
                      + ", ".join(str(_as_given(p, out, args.out)) for p in result.files))
        if not args.quiet:
            print(f"into {Path(args.out).resolve()}")
    finally:
        if client is not None:
            client.close()
        elif executor is not None:
            executor.shutdown()
    return 0


def _as_given(path: Path, staging: Path, out: str) -> Path:
    """A file written into the staging folder, as its path under --out as the user gave it
    (relative to the working directory when --out is)."""
    try:
        return Path(out) / Path(path).relative_to(staging)
    except ValueError:  # written elsewhere: as the study gave it
        return Path(path)


#: [s] how long --dask waits for the scheduler at its address before saying it cannot connect
DASK_CONNECT_TIMEOUT = 10.0


def _dask_client(distributed, address: str):
    """A Client of the cluster at ``address`` ("local": a LocalCluster here). Whatever the
    address's failure, the error says that it cannot connect, naming the address: distributed
    raises OSError for no scheduler there (after the timeout), ValueError for a malformed
    address, OverflowError for a port beyond C's long, and MemoryError for a server there that
    is no Dask scheduler (it reads a frame length from that server's bytes: an SSH or HTTP
    server's greeting claims gigabytes)."""
    if address == "local":
        return distributed.Client(distributed.LocalCluster(dashboard_address=None))
    try:
        return distributed.Client(address, timeout=DASK_CONNECT_TIMEOUT)
    except Exception as err:  # MemoryError and OverflowError included: see above
        detail = " ".join(str(err).split()) or type(err).__name__
        raise ValueError(f"--dask: cannot connect to a Dask scheduler at {address!r} "
                         f"({detail[:200]})") from None


def build_parser() -> argparse.ArgumentParser:
    # choices and defaults come from where they are defined, not typed here again; the
    # studies' names too, once their package is loaded (importing it for --help costs seconds)
    studies = sys.modules.get("neurocore.studies")
    study_names = tuple(studies.STUDIES) if studies is not None else _STUDY_NAMES
    paper = inspect.signature(_scenario.Scenario.paper).parameters

    parser = argparse.ArgumentParser(
        prog="neurocore",
        description="Neural adaptive control of robot manipulators: the paper's two-link arm "
                    "and URDF robots, simulated in C++.",
    )
    parser.add_argument("--version", action="version", version=f"neurocore {_core.__version__}")
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("reproduce", help="run the paper's experiments: figures, metrics, report")
    p.add_argument("--out", default="out", help="output folder (default: out)")
    p.add_argument("--quiet", action="store_true", help="print only errors")
    p.add_argument("--strict", action="store_true", help="exit 1 if a paper claim fails")
    p.set_defaults(run=_reproduce)

    p = sub.add_parser(
        "simulate", help="run one paper scenario and print a summary of it",
        description="Run one scenario: the paper's setup for --controller (on the paper's "
                    "two-link arm, or on --robot, --urdf or --mjcf), or a --config file. "
                    "Prints a summary (--json: every metric at full precision); --out DIR "
                    "writes a plot and the metrics as JSON.")
    p.add_argument("--controller", default=paper["kind"].default,
                   choices=_scenario.PAPER_CONTROLLERS)
    p.add_argument("--duration", type=float,
                   help=f"simulated seconds (default {_core.SimConfig().duration:g})")
    p.add_argument("--log-every", type=int, default=paper["log_every"].default,
                   help="log every n-th tick (default %(default)s)")
    p.add_argument("--k", type=float, help="sliding-mode gain k (hybrid kinds)")
    p.add_argument("--delta", type=float, help="boundary-layer width delta (hybrid kinds)")
    p.add_argument("--no-learning", action="store_true", help="freeze W at W(0)")
    errors = _core.ModelErrors()
    p.add_argument("--mass-scale", type=float,
                   help="the nominal model's link masses and inertias x this (model-based kinds; "
                        f"default {errors.mass_scale:g})")
    p.add_argument("--payload-unknown", action="store_true",
                   help="the nominal model leaves out the tip payload (model-based kinds)")
    p.add_argument("--friction-scale", type=float,
                   help="the nominal model's friction x this, 0: unknown (model-based kinds; "
                        f"default {errors.friction_scale:g})")
    p.add_argument("--structure", default=paper["structure"].default,
                   choices=tuple(_core.IdentifierStructure.__members__))
    p.add_argument("--settle-time", type=float,
                   help="tracking metrics are taken after this time [s] (default: "
                        f"{_scenario.SETTLE_FRACTION:g} of the run, at most "
                        f"{_scenario.SETTLE_TIME:g} s)")
    p.add_argument("--robot", choices=tuple(robots.ROBOTS),
                   help="run on this robot of neurocore.robots (two_link: the paper's arm "
                        "from its URDF; ur5, panda need example-robot-data)")
    p.add_argument("--urdf", metavar="PATH", help="run on the robot of this URDF file")
    p.add_argument("--mjcf", metavar="PATH",
                   help="run on the robot of this MJCF (or URDF) file, simulated by MuJoCo")
    p.add_argument("--engine", choices=("pinocchio", "mujoco"),
                   help="what simulates --robot or --urdf (default pinocchio; --mjcf: mujoco)")
    p.add_argument("--out", help="folder for a plot and the metrics as JSON")
    p.add_argument("--json", action="store_true",
                   help="print every metric as JSON (full precision) instead of the summary")
    p.add_argument("--config", metavar="SCENARIO.toml",
                   help="run this scenario file instead (every field: controller, arm, "
                        "reference, observer, sim with noise, disturbance and seed; format in "
                        "neurocore.scenario_toml); the scenario options above are then refused")
    p.add_argument("--allow-code", action="store_true",
                   help="let the --config file's controller be Python code: type = \"python\" "
                        "names a factory (package.module:function) that loading imports and "
                        "calls, which runs its code (refused without this option)")

    p.set_defaults(run=_simulate, parser=p)

    p = sub.add_parser(
        "study", help="a study (noise, payload, gains, animate, robots, benchmark or all): "
                      "figures and tables",
        description="Run a study: a sweep of runs that writes figures, a CSV of every run and "
                    "a markdown summary. `neurocore study NAME --help` says what NAME runs, "
                    "how long it takes and its options.")
    names = p.add_subparsers(dest="name", required=True, metavar="NAME")
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--out", default="out/studies",
                        help="output folder (default: out/studies)")
    common.add_argument("--workers", type=int,
                        help="threads (default: one per core; 1 = serial)")
    common.add_argument("--dask", metavar="ADDRESS",
                        help="run on a Dask cluster: a scheduler address, or 'local' for a "
                             "LocalCluster on this machine")
    common.add_argument("--quiet", action="store_true", help="print only errors")
    for name in (*study_names, "all"):
        short, what, default, large, quick = _study_help(name, studies)
        q = names.add_parser(name, parents=[common], help=short.replace("%", "%%"),
                             description=what, epilog=f"Run time: {default}.")
        q.set_defaults(large=False, quick=False)
        if large is not None:
            q.add_argument("--large", action="store_true",
                           help=f"the bigger configuration: {large}".replace("%", "%%"))
        if quick is not None:
            q.add_argument("--quick", action="store_true", help=quick.replace("%", "%%"))
        if name == "benchmark":
            q.add_argument(
                "--controller", action="append", default=None, metavar="MODULE:FACTORY",
                help="your controller as a column of the table: package.module:make, a "
                     "function make(arm, gains by keyword) returning a "
                     "neurocore.PythonController or a controller config; tuned like the "
                     "others when make.gains declares two gains as {name: (start, lo, "
                     "hi)}, untuned otherwise (docs/benchmark.md). Repeat for more")
    p.set_defaults(run=_study)
    return parser


class Terminated(KeyboardInterrupt):
    """SIGTERM arrived (``kill``, ``timeout``, a batch system's stop). A KeyboardInterrupt, so
    that everything Ctrl-C stops and cleans up (a sweep's runs, the staging folder of
    ``--out``) stops and cleans up the same way."""


def _raise_terminated(signum, frame):
    raise Terminated()


@contextlib.contextmanager
def _sigterm_as_interrupt():
    """SIGTERM raises :class:`Terminated` for the block (the main thread only: Python's
    handlers run there), the previous handler restored afterwards. A process that ignores
    SIGTERM (SIG_IGN, as its parent asked) keeps ignoring it."""
    if threading.current_thread() is not threading.main_thread() or \
            signal.getsignal(signal.SIGTERM) is signal.SIG_IGN:
        yield
        return
    previous = signal.signal(signal.SIGTERM, _raise_terminated)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def main(argv: Optional[List[str]] = None) -> int:
    try:
        with _sigterm_as_interrupt():
            args = build_parser().parse_args(argv)
            code = args.run(args)
            sys.stdout.flush()  # here, not at exit: a closed pipe is then ours to handle
            return code
    except BrokenPipeError:  # `neurocore ... | head`: the reader left, as it may
        return _closed_pipe()
    except Terminated:  # SIGTERM: one line and the shell's code for it (128 + 15)
        print("neurocore: terminated", file=sys.stderr)
        return 128 + signal.SIGTERM
    except KeyboardInterrupt:  # Ctrl-C: one line and the shell's code for SIGINT
        print("neurocore: interrupted", file=sys.stderr)
        return 130
    except (ValueError, TypeError, OSError) as err:  # one line, no traceback
        print(f"neurocore: error: {_one_line(err)}", file=sys.stderr)
        return 2
    except RecursionError:
        print("neurocore: error: the input nests too deeply", file=sys.stderr)
        return 2
    except MemoryError:
        print("neurocore: error: not enough memory for the run", file=sys.stderr)
        return 2


#: the exit code on a closed pipe: the shell's for a process SIGPIPE ended (128 + 13)
CLOSED_PIPE = 141


def _closed_pipe() -> int:
    """The reader of stdout (``| head``) is gone: no error line (stderr may be that pipe too)
    and no traceback at exit, where Python would flush the stdout buffer into the closed pipe
    again: stdout and stderr are pointed at os.devnull."""
    devnull = os.open(os.devnull, os.O_WRONLY)
    for stream in (sys.stdout, sys.stderr):
        with contextlib.suppress(OSError, ValueError, AttributeError):
            os.dup2(devnull, stream.fileno())
    os.close(devnull)
    return CLOSED_PIPE


if __name__ == "__main__":
    sys.exit(main())
