"""The ``neurocore simulate`` command: one scenario (the paper's kinds, a --config file, a
robot by --robot, --urdf or --mjcf), run, summarised or printed as JSON, and written to --out.
The parser and the other commands are :mod:`neurocore.cli`'s."""

from __future__ import annotations

import sys
from pathlib import Path

from neurocore import _core, engines
from neurocore.report import atomic_output, check_output_folder, json_text, safe_file_name

_NOT_SCENARIO = ("help", "out", "config", "allow_code", "run", "parser", "json")


def _simulation_scenario(args):
    """The scenario of `simulate`: the --config file's, or Scenario.paper() with the options
    (on the --robot, --urdf or --mjcf arm when one is given)."""
    from neurocore.scenario import Scenario

    if args.config is not None:
        given = [f"--{a.dest.replace('_', '-')}" for a in args.parser._actions
                 if a.dest not in _NOT_SCENARIO and getattr(args, a.dest) != a.default]
        if given:
            raise ValueError(f"--config sets the whole scenario: drop {', '.join(given)}")
        return _scenario_file(args.config, allow_code=args.allow_code)
    if args.allow_code:
        raise ValueError("--allow-code applies to a --config file (whose controller may be "
                         "Python code): give --config, or drop --allow-code")
    # options left out keep Scenario.paper()'s defaults
    given = {name: getattr(args, name) for name in ("duration", "k", "delta", "settle_time")
             if getattr(args, name) is not None}
    errors = {name: getattr(args, name) for name in ("mass_scale", "friction_scale")
              if getattr(args, name) is not None}
    if args.payload_unknown:
        errors["payload_known"] = False
    if errors:  # left out: the exact model, ModelErrors()
        given["model_errors"] = _core.ModelErrors(**errors)
    arm = _simulation_arm(args)
    if arm is not None:
        # named after the arm too: runs of two robots into one --out keep each other's files
        given["arm"], given["name"] = arm[0], f"{arm[1]}_{args.controller}"
    return Scenario.paper(args.controller, log_every=args.log_every,
                          learning=not args.no_learning, structure=args.structure, **given)


#: model file suffixes, for the hint when one is given as --config
_MODEL_SUFFIXES = {".urdf": "--urdf", ".xml": "--mjcf", ".mjcf": "--mjcf"}


def _scenario_file(name: str, allow_code: bool = False):
    """The Scenario of the --config file ``name``; an error names the file and says that a
    scenario file is TOML (and for a robot model's file, which option takes it).
    ``allow_code``: --allow-code, a Python controller's factory may be imported and called."""
    from neurocore.scenario import Scenario
    from neurocore.scenario_toml import tomllib  # tomllib, or tomli before Python 3.11

    config = Path(name)
    if not config.exists():
        raise ValueError(f"--config: no such file: {name}")
    if not config.is_file():  # /dev/zero, a FIFO, a folder: never read
        raise ValueError(f"--config: {name} is not a regular file")
    try:
        return Scenario.from_toml(name, allow_code=allow_code)
    except RecursionError:
        raise ValueError(f"--config: {name} nests its tables too deeply") from None
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as err:
        option = _MODEL_SUFFIXES.get(config.suffix.lower())
        hint = "" if option is None else (
            f"; for a robot model, simulate it with {option} {name}")
        raise ValueError(f"--config: {name} is not TOML ({_one_line(err)}): a scenario file "
                         f"is TOML (format: neurocore.scenario_toml){hint}") from None


def _simulation_arm(args):
    """(arm, its short name) of --robot, --urdf or --mjcf (with --engine), or None."""
    given = [(option, value) for option, value in (("--robot", args.robot), ("--urdf", args.urdf),
                                                   ("--mjcf", args.mjcf)) if value is not None]
    engine = args.engine
    if not given:
        if engine is not None:
            raise ValueError("--engine needs the arm it simulates: --robot, --urdf or --mjcf")
        return None
    if len(given) > 1:
        raise ValueError(f"give one arm: {' or '.join(option for option, _ in given)}, "
                         "not both")
    option, value = given[0]
    if option == "--mjcf":
        if engine == "pinocchio":
            raise ValueError("--mjcf is MuJoCo's model file: --engine mujoco (or --urdf for "
                             "Pinocchio)")
        engine = "mujoco"
    plant_engine = engines.file_engine(engine or engines.DEFAULT_FILE_ENGINE, "--engine")
    label = value if option == "--robot" else Path(value).stem
    if plant_engine.key != engines.DEFAULT_FILE_ENGINE:
        label += f"_{plant_engine.key}"
    try:
        if option == "--robot":
            return plant_engine.load(value), label
        path = Path(value)
        if not path.exists():
            raise ValueError("no such file")
        if not path.is_file():  # a FIFO would block the reader, /dev/zero fill memory
            raise ValueError("not a regular file")
        return plant_engine.open(path), label
    except ImportError as err:  # no Pinocchio or MuJoCo here: the message says what to install
        raise ValueError(f"{option}: {_one_line(err)}") from None
    except (ValueError, TypeError, OSError) as err:
        raise ValueError(f"{option} {value}: {_one_line(err)}") from None


def _arm_text(arm) -> str:
    """The arm of a scenario in a few words, for the summary."""
    from neurocore.config_data import compact_repr

    if isinstance(arm, _core.ArmParams):
        if arm == _core.ArmParams():
            return "the paper's two-link arm"
        return f"a two-link arm, {compact_repr(arm)}"
    engine = engines.engine_of(arm)
    name = getattr(arm, "_robot_name", None)
    source = getattr(arm, engine.path_attribute, None) if engine and engine.path_attribute \
        else None
    what = name if name is not None else (str(source) if source is not None
                                          else type(arm).__name__)
    return f"{what} ({arm.n_joints} joints, {engine.title if engine else 'Python'})"


def _summary(scenario, result, metrics, seconds: float, files) -> str:
    """What `simulate` prints by default: a few lines for a human (--json: every metric), in
    ASCII, which any console's encoding can print."""
    ticks = result.ticks
    duration = ticks * scenario.sim.dt
    limited = metrics["fault_ticks"].get("torque_limited", 0)
    per_joint = ", ".join(f"{v:.3g}" for v in metrics["rms_tracking_error_per_joint"])
    lines = [
        f"scenario     {scenario.name} ({type(scenario.controller).__name__})",
        f"arm          {_arm_text(scenario.arm)}",
        f"duration     {duration:g} s simulated ({ticks} ticks of {scenario.sim.dt:g} s), "
        f"{seconds:.3g} s wall",
        f"RMS error    {metrics['rms_tracking_error']:.4g} rad (|q* - q| after "
        f"{metrics['settle_time']:g} s; per joint {per_joint})",
        f"peak torque  {metrics['peak_torque']:.4g} N m (the largest |tau_i| of the run"
        + (f"; clipped to the torque limit on {limited} ticks)" if limited else ")"),
        f"diverged     {'yes' if metrics['diverged'] else 'no'}",
        ("wrote        " + ", ".join(str(f) for f in files)) if files else
        "wrote        nothing (--out DIR writes a plot and every metric as JSON; --json prints "
        "them)",
    ]
    return "\n".join(lines)


def _simulate(args) -> int:
    import time

    from neurocore.results import simulate

    scenario = _simulation_scenario(args)
    if args.out is not None:
        check_output_folder(args.out)  # before the run, not after it
    # the files are named after the scenario, which a --config file names: a safe file name,
    # so that '../x' or an absolute path cannot write outside --out
    stem = safe_file_name(scenario.name) if args.out is not None else None
    start = time.perf_counter()
    try:
        result = simulate(scenario)
    except MemoryError:
        raise ValueError(f"not enough memory for the run's log ({scenario.sim.log_bytes} bytes "
                         "by sim.max_log_bytes): raise sim.log_every or shorten the run") from None
    seconds = time.perf_counter() - start
    metrics = result.metrics()
    text = json_text(metrics)
    files = []
    if args.out:
        from matplotlib.figure import Figure

        from neurocore.plotting import LAYOUTS

        # each scenario name is a writer of its own: a run replaces its own files (those of
        # an earlier run of that name), never those of another scenario in the same --out
        with atomic_output(args.out, f"simulate {stem}") as out:
            fig = Figure(figsize=LAYOUTS["overview"][2], layout="constrained")  # not pyplot's
            result.plot(fig=fig).savefig(out / f"{stem}.png", dpi=110)
            (out / f"{stem}.json").write_text(text + "\n")
        # as given (relative to the working directory when --out is)
        files = [Path(args.out) / f"{stem}.png", Path(args.out) / f"{stem}.json"]
    if args.json:  # stdout is the JSON alone; where the files went goes to stderr
        print(text)
        if files:
            print(f"wrote {files[0]} and {files[1]}", file=sys.stderr)
    else:
        print(_summary(scenario, result, metrics, seconds, files))
    return 0


def _one_line(err: BaseException) -> str:
    text = " ".join(str(err).split()) or type(err).__name__
    return text if len(text) <= 500 else text[:497] + "..."
