"""Command line: ``neurocore reproduce --out DIR``, ``neurocore simulate ...`` and
``neurocore study NAME``.

Its contract: a run succeeds (exit code 0; ``reproduce --strict`` 1 when a paper claim fails),
or it prints one line ``neurocore: error: ...`` to stderr and exits with 2 (no traceback), or
Ctrl-C stops it with one line and exit code 130, and SIGTERM (``kill``, ``timeout``) likewise
with exit code 143: either way its temporary files are removed and ``--out`` is left as it
was. Heavy modules (matplotlib, the studies) load only when a command needs them, so
``neurocore --help`` starts fast.
"""

from __future__ import annotations

import argparse
import contextlib
import inspect
import signal
import sys
import threading
from pathlib import Path
from typing import List, Optional

from neurocore import _core
from neurocore import scenario as _scenario
from neurocore.report import atomic_output, check_output_folder, json_text, safe_file_name

#: the names of the studies (neurocore.studies.STUDIES), for --help without importing them
_STUDY_NAMES = ("noise", "payload", "gains", "animate", "robots", "benchmark")


def _reproduce(args) -> int:
    from neurocore.reproduce import reproduce

    with atomic_output(args.out, "reproduce") as out:
        summary = reproduce(out, verbose=not args.quiet)
    if not args.quiet:
        print(f"into {Path(args.out).resolve()}")
    return 0 if summary["all_claims_hold"] or not args.strict else 1


def _simulation_scenario(args):
    """The scenario of `simulate`: the --config file's, or Scenario.paper() with the options."""
    from neurocore.scenario import Scenario

    if args.config is not None:
        given = [f"--{a.dest.replace('_', '-')}" for a in args.parser._actions
                 if a.dest not in ("help", "out", "config", "run", "parser")
                 and getattr(args, a.dest) != a.default]
        if given:
            raise ValueError(f"--config sets the whole scenario: drop {', '.join(given)}")
        config = Path(args.config)
        if not config.exists():
            raise ValueError(f"--config: no such file: {args.config}")
        if not config.is_file():  # /dev/zero, a FIFO, a folder: never read
            raise ValueError(f"--config: {args.config} is not a regular file")
        try:
            return Scenario.from_toml(args.config)
        except RecursionError:
            raise ValueError(f"--config: {args.config} nests its tables too deeply") from None
    # options left out keep Scenario.paper()'s defaults
    given = {name: getattr(args, name) for name in ("duration", "k", "delta", "settle_time")
             if getattr(args, name) is not None}
    errors = {name: getattr(args, name) for name in ("mass_scale", "friction_scale")
              if getattr(args, name) is not None}
    if args.payload_unknown:
        errors["payload_known"] = False
    if errors:  # left out: the exact model, ModelErrors()
        given["model_errors"] = _core.ModelErrors(**errors)
    return Scenario.paper(args.controller, log_every=args.log_every,
                          learning=not args.no_learning, structure=args.structure, **given)


def _simulate(args) -> int:
    from neurocore.results import simulate

    scenario = _simulation_scenario(args)
    if args.out is not None:
        check_output_folder(args.out)  # before the run, not after it
    # the files are named after the scenario, which a --config file names: a safe file name,
    # so that '../x' or an absolute path cannot write outside --out
    stem = safe_file_name(scenario.name) if args.out is not None else None
    try:
        result = simulate(scenario)
    except MemoryError:
        raise ValueError(f"not enough memory for the run's log ({scenario.sim.log_bytes} bytes "
                         "by sim.max_log_bytes): raise sim.log_every or shorten the run") from None
    metrics = result.metrics()
    text = json_text(metrics)
    print(text)
    if args.out:
        from matplotlib.figure import Figure

        from neurocore.plotting import LAYOUTS

        # each scenario name is a writer of its own: a run replaces its own files (those of
        # an earlier run of that name), never those of another scenario in the same --out
        with atomic_output(args.out, f"simulate {stem}") as out:
            fig = Figure(figsize=LAYOUTS["overview"][2], layout="constrained")  # not pyplot's
            result.plot(fig=fig).savefig(out / f"{stem}.png", dpi=110)
            (out / f"{stem}.json").write_text(text + "\n")
        out = Path(args.out)
        print(f"wrote {out / (stem + '.png')} and {stem}.json", file=sys.stderr)
    return 0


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
                                   progress=False if args.quiet else None)
            if not args.quiet:
                for note in result.notes:
                    print(f"  {note}")
                print(f"{name}: {result.seconds:.1f} s, wrote "
                      + ", ".join(p.name for p in result.files))
        if not args.quiet:
            print(f"into {Path(args.out).resolve()}")
    finally:
        if client is not None:
            client.close()
        elif executor is not None:
            executor.shutdown()
    return 0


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

    p = sub.add_parser("simulate", help="run one paper scenario and print its metrics")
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
    p.add_argument("--out", help="folder for a plot and the metrics as JSON")
    p.add_argument("--config", metavar="SCENARIO.toml",
                   help="run this scenario file instead (every field: controller, arm, "
                        "reference, observer, sim with noise, disturbance and seed; format in "
                        "neurocore.scenario_toml); the scenario options above are then refused")

    p.set_defaults(run=_simulate, parser=p)

    p = sub.add_parser("study", help="noise, payload, gains, animate, robots or benchmark study: "
                       "figures and tables")
    p.add_argument("name", choices=(*study_names, "all"))
    p.add_argument("--out", default="out/studies", help="output folder (default: out/studies)")
    p.add_argument("--large", action="store_true", help="the bigger configuration (minutes)")
    p.add_argument("--workers", type=int, help="threads (default: one per core; 1 = serial)")
    p.add_argument("--dask", metavar="ADDRESS",
                   help="run on a Dask cluster: a scheduler address, or 'local' for a "
                        "LocalCluster on this machine")
    p.add_argument("--quiet", action="store_true", help="print only errors")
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
            return args.run(args)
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


def _one_line(err: BaseException) -> str:
    text = " ".join(str(err).split()) or type(err).__name__
    return text if len(text) <= 500 else text[:497] + "..."


if __name__ == "__main__":
    sys.exit(main())
