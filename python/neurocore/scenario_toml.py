"""Scenarios as plain dicts and TOML text: every field of every config, enums by name.

The format (one table per Scenario field; keys left out keep their defaults)::

    name = "hybrid"
    settle_time = 5.0

    [controller]
    type = "hybrid"            # a key of registry.CONTROLLER_TYPES ("pd", "pd_gravity",
                               # "computed_torque", "slotine_li"); the other keys are the
                               # fields of its config (HybridConfig, PDConfig, ...); or
                               # "python" with a factory (below)
    k = 20.0
    switching = "boundary_layer"
    [controller.identifier]    # IdentifierConfig; matrices are arrays of rows
    A = [[-2.0, 0.0], [0.0, -2.0]]
    [controller.safety]        # SafetyConfig; inf is written inf
    torque_limit = [50.0, 30.0]

    [arm]                      # ArmParams
    m_load = 0.5

    [reference]                # kind = "sinusoid" (amplitude, frequency, phase, offset),
    kind = "sampled"           # "constant" (q), "sampled" (t, one time a row of q) or
                               # "point_to_point" (start, goal, move_time, hold_time)
    t = [0.0, 1.0, 2.0]
    q = [[0.0, 0.0], [0.5, 0.1], [0.0, 0.0]]

    [observer]                 # IdentifierConfig; leave the table out for no observer

    [sim]                      # SimConfig: dt, duration, seed, noise_std_q, ...
    seed = 7
    [sim.disturbance]          # Disturbance: sine_frequency in rad/s, random_bandwidth in Hz
    constant = [1.0, 0.0]

    [model_errors]             # ModelErrors: what a model-based controller's nominal model
    mass_scale = 1.2           # gets wrong (mass_scale, payload_known, friction_scale)
    payload_known = false

A key that is no field is refused with its place (``unknown key 'controller.kk'``), an enum
name that is no member likewise; a value of the wrong type is refused by the config type,
which names the field.

A controller written in Python is named by its factory, like an entry point
(:mod:`neurocore.controller_factory`)::

    [controller]
    type = "python"
    factory = "my_package.controllers:make"   # called as make(**args), returns a
    args = { kp = 100.0, kd = 20.0 }          # neurocore.PythonController

Such a file is no longer data only: loading it imports that module and calls the factory,
which runs their code. Loading therefore refuses it (ValueError naming the factory and the
option) unless asked with ``allow_code=True`` (``Scenario.from_toml``,
``Scenario.from_toml_string``; ``neurocore simulate --config FILE --allow-code``). Every other
table is data: without a factory, no code runs on loading.

A robot from a URDF (:class:`neurocore.RobotArm`, optional) is an ``[arm]`` table with
``robot`` (a name of :data:`neurocore.robots.ROBOTS`) or ``urdf`` (a path, relative to the
file's folder when it is read from a file, else to the working directory) and the fields of
its ``RobotArmConfig``. A scenario written to a file (``Scenario.to_toml(path)``) names its
model relative to that file's folder, so the folder can move with its model (absolute only
where no relative path leads, another drive); the text alone (``to_toml()``) names it
absolute::

    [arm]
    robot = "ur5"              # or: urdf = "robots/my_arm.urdf"
    nu = [0.5, 0.5, 0.5, 0.1, 0.1, 0.1]
    payload_mass = 1.0
    dynamics = "pinocchio"     # RobotDynamics: pinocchio.aba, not the serial-chain default

A robot simulated by MuJoCo (``neurocore.mujoco.MujocoArm``, optional) says
``engine = "mujoco"`` and gives ``robot`` or ``mjcf`` (an MJCF or URDF file) and the fields of
its ``MujocoArmConfig``::

    [arm]
    engine = "mujoco"
    mjcf = "models/my_arm.xml"  # or: robot = "ur5"
    contact = false

The other tables are then sized for the robot's n joints (vectors of n, matrices n x n; the
joint count comes from the robot, never from a table; a ``sinusoid`` table for n != 2 gives all
four of its keys). A ``[controller]``, ``[sim]`` or ``[reference]`` table left out is what
``Scenario.paper("hybrid", arm=robot)`` gives (given the file's ``[reference]`` and its
``sim.dt`` when it has them): for a robot of n != 2 joints the gain design rule's hybrid gains,
reference and a start on that reference (:mod:`neurocore.robot_design`), the URDF's effort
limits as torque limits, and a log every tenth tick; a key left out of a table that is given
keeps the default of that table's type.
A robot built from URDF text (``RobotArm.from_urdf_string``) has no file to name: such a
scenario cannot be written (ValueError naming ``arm``).
"""

from __future__ import annotations

import os
import re
import sys
from pathlib import Path
from typing import Any, Dict, Optional, Union

import numpy as np

from neurocore import _core, controller_factory, engines, registry
from neurocore.config_data import (  # noqa: F401  (re-exported: this module's API before)
    _build, _enum, _fields, _require_table, compact_repr, config_from_dict, config_to_dict,
    is_enum, is_sized, is_value_type)

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - Python 3.9/3.10
    import tomli as tomllib

#: controller ``type`` names and their config type names (in neurocore._core), from
#: neurocore.registry
CONTROLLER_TYPES = {key: t.config for key, t in registry.CONTROLLER_TYPES.items()}
#: reference ``kind`` names: type name, constructor arguments, the attribute each is read from
REFERENCE_KINDS = {
    "sinusoid": ("SinusoidReference", {"amplitude": "amplitude", "frequency": "frequency",
                                       "phase": "phase", "offset": "offset"}),
    "constant": ("ConstantReference", {"q": "value"}),
    "sampled": ("SampledReference", {"t": "times", "q": "values"}),
    "point_to_point": ("PointToPointReference", {"start": "start", "goal": "goal",
                                                 "move_time": "move_time",
                                                 "hold_time": "hold_time"}),
}
#: the scenario tables that hold one config, and its type name
_CONFIG_TYPES = {"observer": "IdentifierConfig", "sim": "SimConfig", "model_errors": "ModelErrors"}
#: the keys of an [arm] table that name a robot rather than a RobotArmConfig field
ROBOT_KEYS = ("robot", "urdf", "mjcf")


def reference_to_dict(reference) -> Dict[str, Any]:
    for kind, (name, args) in REFERENCE_KINDS.items():
        if type(reference) is getattr(_core, name):
            return {"kind": kind,
                    **{arg: np.asarray(getattr(reference, attr)).tolist()
                       for arg, attr in args.items()}}
    raise TypeError(f"Scenario.reference: no file form for {type(reference).__name__}")


def reference_from_dict(data: Dict[str, Any], where: str = "reference", n: int = 2):
    """The reference a [reference] table describes, for an arm of n joints."""
    _require_table(data, where)
    data = dict(data)
    kind = data.pop("kind", "sinusoid")
    if kind not in REFERENCE_KINDS:
        raise ValueError(f"{where}.kind must be one of {', '.join(REFERENCE_KINDS)}, "
                         f"got {kind!r}")
    name, args = REFERENCE_KINDS[kind]
    cls = getattr(_core, name)
    for key in data:
        if key not in args:
            raise ValueError(f"unknown key '{where}.{key}' (a {kind} reference has "
                             f"{', '.join(args)})")
    if kind == "sinusoid" and n == 2:  # keys left out keep the paper's values
        paper = _core.SinusoidReference.paper()
        data = {arg: data.get(arg, getattr(paper, attr)) for arg, attr in args.items()}
    missing = [arg for arg in args if arg not in data]
    if missing:
        raise ValueError(f"{where}: a {kind} reference needs {', '.join(missing)}"
                         + (f" (the paper's values are for 2 joints, the arm has {n})"
                            if kind == "sinusoid" else ""))
    return _build(cls, data, where)


def model_path_text(path, base: Optional[Path] = None) -> str:
    """A model file's path as a scenario file names it: relative to ``base`` (the folder of
    the scenario file it is written into, which is where :func:`load` reads it from), so that
    the folder can move with its model; absolute without a ``base``, or when no relative path
    leads there (another drive). Both are resolved first (symlinks, ``..``), as load resolves
    the file's folder; a relative path is written with ``/``, which every system reads."""
    path = Path(path).resolve()
    if base is None:
        return str(path)
    try:
        return Path(os.path.relpath(path, Path(base).resolve())).as_posix()
    except ValueError:  # Windows: another drive, no relative path
        return str(path)


def arm_to_dict(arm, base: Optional[Path] = None) -> Dict[str, Any]:
    """The [arm] table: ArmParams' fields; for a robot of an engine that has a file form
    (:data:`neurocore.engines.ENGINES`: RobotArm, MujocoArm) its ``engine`` (left out for
    Pinocchio, the default), the robot's name or its model file (``urdf``, ``mjcf``) and its
    config's fields. A model file is named relative to ``base`` when given
    (:func:`model_path_text`), else absolute."""
    if isinstance(arm, _core.ArmParams):
        return config_to_dict(arm)
    engine = engines.engine_of(arm)
    if engine is None or engine.toml is None:
        what = (f"a Python Plant ({type(arm).__qualname__}) is code" if engine is not None and
                engine.key == "python" else f"a {type(arm).__name__} has no file form")
        raise ValueError(f"arm: {what}, which a scenario file does not hold: such a scenario "
                         "(and a result of it) cannot be written; SimResult.to_pandas() and "
                         "to_xarray() keep its arrays")
    name = getattr(arm, "_robot_name", None)
    path = getattr(arm, engine.path_attribute, None)
    out: Dict[str, Any] = {} if engine.key == engines.DEFAULT_FILE_ENGINE else {
        "engine": engine.toml}
    if name is not None:
        out["robot"] = name
    elif path is not None:
        out[engine.file_key] = model_path_text(path, base)
    else:
        raise ValueError(f"arm: {engine.from_text} has no file that a scenario file could "
                         "name: build it from a file or with neurocore.robots.load(name)")
    out.update(config_to_dict(arm.config))
    return out


def arm_from_dict(data: Dict[str, Any], where: str = "arm", base: Optional[Path] = None):
    """ArmParams; a robot when the table has ``robot`` or a model file key: a RobotArm
    (``urdf``), or the arm of the engine it names (``engine = "mujoco"`` with ``robot``, or
    ``mjcf``: an MJCF or URDF file). A relative path is taken from ``base``, the scenario
    file's folder."""
    _require_table(data, where)
    if not any(key in data for key in ROBOT_KEYS + ("engine",)):
        return config_from_dict(_core.ArmParams, data, where)
    data = dict(data)
    engine = engines.file_engine(data.pop("engine", engines.DEFAULT_FILE_ENGINE),
                                 f"{where}.engine")
    file_key = engine.file_key
    for other in ROBOT_KEYS:
        if other not in ("robot", file_key) and other in data:
            raise ValueError(f"{where}.{other}: not a key of engine = {engine.toml!r} (use "
                             f"{file_key})")
    robot, path_text = data.pop("robot", None), data.pop(file_key, None)
    if robot is not None and path_text is not None:
        raise ValueError(f"{where}: give robot or {file_key}, not both")
    if robot is None and path_text is None:
        raise ValueError(f"{where}: give robot or {file_key}")
    for key, value in (("robot", robot), (file_key, path_text)):
        if value is not None and not isinstance(value, str):
            raise TypeError(f"{where}.{key}: expected a string, got {value!r}")
    config = config_from_dict(engine.config_class(), data, where)
    try:
        if robot is not None:
            return engine.load(robot, config=config)
        path = Path(path_text)
        if not path.is_absolute() and base is not None:
            path = base / path
        # a FIFO would block the reader forever, /dev/zero fill memory (a missing file is the
        # loader's to report)
        if path.exists() and not path.is_file():
            raise ValueError(f"{path} is not a regular file (a device, FIFO or folder is not "
                             "read)")
        return engine.open(path, config=config)
    except ValueError as err:  # unknown robot, a model that does not load: say where
        raise ValueError(f"{where}.{'robot' if robot is not None else file_key}: {err}") from None


def scenario_to_dict(scenario, base: Optional[Path] = None) -> Dict[str, Any]:
    """Every field of a Scenario as plain data (the TOML tables); no observer, no key. ``base``:
    the folder of the file it goes to, which a model file's path is written relative to."""
    out: Dict[str, Any] = {"name": scenario.name, "settle_time": float(scenario.settle_time)}
    controller = scenario.controller
    ctype = registry.type_of(controller)
    if ctype.holds_object:  # its factory's name, or refused: code built here has no file form
        out["controller"] = controller_factory.to_table(controller)
    else:
        out["controller"] = {"type": ctype.key, **config_to_dict(controller)}
    out["arm"] = arm_to_dict(scenario.arm, base)
    out["reference"] = reference_to_dict(scenario.reference)
    if scenario.observer is not None:
        out["observer"] = config_to_dict(scenario.observer)
    out["sim"] = config_to_dict(scenario.sim)
    out["model_errors"] = config_to_dict(scenario.model_errors)
    return out


def fields_from_dict(data: Dict[str, Any], known, base: Optional[Path] = None,
                     allow_code: bool = False) -> Dict[str, Any]:
    """The Scenario fields that :func:`scenario_to_dict` (or a TOML file) describes, the
    tables left out left out (``Scenario.from_toml`` fills them); ``known``: the names of the
    Scenario's fields; ``base``: the folder a relative model file is in; ``allow_code``: a
    ``type = "python"`` controller's factory may be imported and called (refused otherwise)."""
    _require_table(data, "the scenario")
    for key in data:
        if key not in known:
            raise ValueError(f"unknown key {key!r} (a scenario has {', '.join(sorted(known))})")
    fields: Dict[str, Any] = {k: data[k] for k in ("name", "settle_time") if k in data}
    if "arm" in data:
        fields["arm"] = arm_from_dict(data["arm"], base=base)
    n = getattr(fields.get("arm"), "n_joints", None)  # a robot's; ArmParams: the default 2
    if "controller" in data:
        table = dict(data["controller"]) if isinstance(data["controller"], dict) \
            else data["controller"]
        _require_table(table, "controller")
        kind = table.pop("type", "hybrid")
        if kind == registry.PYTHON_CONTROLLER.key:
            fields["controller"] = controller_factory.from_table(table, "controller",
                                                                 allow_code)
        elif kind not in CONTROLLER_TYPES:
            raise ValueError(f"controller.type must be one of {', '.join(CONTROLLER_TYPES)} "
                             f"or {registry.PYTHON_CONTROLLER.key}, got {kind!r}")
        else:
            fields["controller"] = config_from_dict(getattr(_core, CONTROLLER_TYPES[kind]),
                                                    table, "controller", n)
    for key, name in _CONFIG_TYPES.items():
        if key in data:
            fields[key] = config_from_dict(getattr(_core, name), data[key], key,
                                           n if key != "model_errors" else None)
    if "reference" in data:
        fields["reference"] = reference_from_dict(data["reference"], n=2 if n is None else n)
    return fields


# tomli-w puts every array element on a line of its own: vectors and matrix rows are joined
# onto one line, and a matrix too when it fits in 100 characters (the values hold no strings,
# so a bracket after a newline is always an array's)
_SCALARS = re.compile(r"\[\n(?:[ ]*[^\[\]\n\"]+,\n)+[ ]*\]")
_ROWS = re.compile(r"\[\n(?:[ ]*\[[^\[\]\n\"]*\],\n)+[ ]*\]")


def _join(match: "re.Match[str]", limit: int = 1 << 30) -> str:
    items = [line.strip().rstrip(",") for line in match.group(0).splitlines()[1:-1]]
    joined = "[" + ", ".join(items) + "]"
    return joined if len(joined) <= limit else match.group(0)


def dumps(scenario, base: Optional[Path] = None) -> str:
    """The scenario as TOML text; a model file (``arm.urdf``, ``arm.mjcf``) is named relative
    to ``base`` when given (the folder the text is written into), else by its absolute path."""
    import tomli_w

    text = _SCALARS.sub(_join, tomli_w.dumps(scenario_to_dict(scenario, base)))
    return _ROWS.sub(lambda m: _join(m, limit=90), text)


def parse(text: str) -> Dict[str, Any]:
    """The tables of TOML text (``tomllib.TOMLDecodeError``, a ValueError, if not TOML)."""
    return tomllib.loads(text)


def read(path: Union[str, Path]) -> Dict[str, Any]:
    """The tables of a TOML file."""
    with open(path, "rb") as f:
        return tomllib.load(f)


def save(scenario, path: Union[str, Path]) -> str:
    """Write the scenario to ``path``, a model file named relative to the file's folder (the
    folder can then move with its model); returns the text."""
    text = dumps(scenario, base=Path(path).resolve().parent)
    Path(path).write_text(text, encoding="utf-8")
    return text
