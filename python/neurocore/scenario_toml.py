"""Scenarios as plain dicts and TOML text: every field of every config, enums by name.

The format (one table per Scenario field; keys left out keep their defaults)::

    name = "hybrid"
    settle_time = 5.0

    [controller]
    type = "hybrid"            # or "pd"; the other keys are HybridConfig's / PDConfig's fields
    k = 20.0
    switching = "boundary_layer"
    [controller.identifier]    # IdentifierConfig; matrices are arrays of rows
    A = [[-2.0, 0.0], [0.0, -2.0]]
    [controller.safety]        # SafetyConfig; inf is written inf
    torque_limit = [50.0, 30.0]

    [arm]                      # ArmParams
    m_load = 0.5

    [reference]                # kind = "sinusoid" (amplitude, frequency, phase, offset),
    kind = "sampled"           # "constant" (q) or "sampled" (t, one time a row of q)
    t = [0.0, 1.0, 2.0]
    q = [[0.0, 0.0], [0.5, 0.1], [0.0, 0.0]]

    [observer]                 # IdentifierConfig; leave the table out for no observer

    [sim]                      # SimConfig: dt, duration, seed, noise_std_q, ...
    seed = 7
    [sim.disturbance]          # Disturbance: sine_frequency in rad/s, random_bandwidth in Hz
    constant = [1.0, 0.0]

A key that is no field is refused with its place (``unknown key 'controller.kk'``), an enum
name that is no member likewise; a value of the wrong type is refused by the config type,
which names the field. No code runs on loading: TOML holds only data.
"""

from __future__ import annotations

import dataclasses
import re
import sys
from pathlib import Path
from typing import Any, Dict, Union

import numpy as np

from neurocore import _core

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - Python 3.9/3.10
    import tomli as tomllib

#: controller ``type`` names and their config types
CONTROLLER_TYPES = {"pd": _core.PDConfig, "hybrid": _core.HybridConfig}
#: reference ``kind`` names: type, constructor arguments, the attribute each is read from
REFERENCE_KINDS = {
    "sinusoid": (_core.SinusoidReference, {"amplitude": "amplitude", "frequency": "frequency",
                                           "phase": "phase", "offset": "offset"}),
    "constant": (_core.ConstantReference, {"q": "value"}),
    "sampled": (_core.SampledReference, {"t": "times", "q": "values"}),
}
_CONFIG_TYPES = {"arm": _core.ArmParams, "observer": _core.IdentifierConfig,
                 "sim": _core.SimConfig}


def is_enum(value) -> bool:
    """A pybind11 enum value (they have ``__members__`` and a ``name``)."""
    return hasattr(type(value), "__members__") and hasattr(value, "name")


def is_value_type(value) -> bool:
    """A bound config type whose pickle state is a dict of its fields."""
    return type(value).__module__ == "neurocore._core" and isinstance(
        getattr(value, "__getstate__", lambda: None)(), dict)


def config_to_dict(config) -> Dict[str, Any]:
    """A bound config's fields as plain data: lists for vectors and matrices, enum names,
    nested configs as dicts."""
    out: Dict[str, Any] = {}
    for key, value in config.__getstate__().items():
        if is_value_type(value):
            out[key] = config_to_dict(value)
        elif is_enum(value):
            out[key] = value.name
        elif isinstance(value, np.ndarray):
            out[key] = value.tolist()
        else:
            out[key] = value
    return out


def compact_repr(config) -> str:
    """``Type(field=value, ...)`` with only the fields that differ from the type's defaults
    (nested configs likewise): ``HybridConfig(k=20.0, safety=SafetyConfig(max_hold_ticks=7))``."""
    defaults = type(config)().__getstate__()
    parts = []
    for key, value in config.__getstate__().items():
        if is_value_type(value):
            inner = compact_repr(value)
            if inner != f"{type(value).__name__}()":
                parts.append(f"{key}={inner}")
        elif isinstance(value, np.ndarray):
            if not np.array_equal(value, defaults[key]):
                parts.append(f"{key}={value.tolist()}")
        elif value != defaults[key]:
            parts.append(f"{key}={type(value).__name__}.{value.name}" if is_enum(value)
                         else f"{key}={value!r}")
    return f"{type(config).__name__}({', '.join(parts)})"


def config_from_dict(cls, data: Dict[str, Any], where: str):
    """A ``cls`` built from plain data (fields left out keep their defaults). ``where`` is the
    place of ``data`` in the file, for the error messages."""
    _require_table(data, where)
    defaults = cls().__getstate__()
    kwargs: Dict[str, Any] = {}
    for key, value in data.items():
        place = f"{where}.{key}"
        if key not in defaults:
            raise ValueError(f"unknown key {place!r}")
        default = defaults[key]
        if is_value_type(default):
            kwargs[key] = config_from_dict(type(default), value, place)
        elif is_enum(default):
            kwargs[key] = _enum(type(default), value, place)
        else:
            kwargs[key] = value
    return _build(cls, kwargs, where)


def reference_to_dict(reference) -> Dict[str, Any]:
    for kind, (cls, args) in REFERENCE_KINDS.items():
        if type(reference) is cls:
            return {"kind": kind,
                    **{arg: np.asarray(getattr(reference, attr)).tolist()
                       for arg, attr in args.items()}}
    raise TypeError(f"Scenario.reference: no file form for {type(reference).__name__}")


def reference_from_dict(data: Dict[str, Any], where: str = "reference"):
    _require_table(data, where)
    data = dict(data)
    kind = data.pop("kind", "sinusoid")
    if kind not in REFERENCE_KINDS:
        raise ValueError(f"{where}.kind must be one of {', '.join(REFERENCE_KINDS)}, "
                         f"got {kind!r}")
    cls, args = REFERENCE_KINDS[kind]
    for key in data:
        if key not in args:
            raise ValueError(f"unknown key '{where}.{key}' (a {kind} reference has "
                             f"{', '.join(args)})")
    if kind == "sinusoid":  # keys left out keep the paper's values
        paper = _core.SinusoidReference.paper()
        data = {arg: data.get(arg, getattr(paper, attr)) for arg, attr in args.items()}
    missing = [arg for arg in args if arg not in data]
    if missing:
        raise ValueError(f"{where}: a {kind} reference needs {', '.join(missing)}")
    return _build(cls, data, where)


def scenario_to_dict(scenario) -> Dict[str, Any]:
    """Every field of a Scenario as plain data (the TOML tables); no observer, no key."""
    out: Dict[str, Any] = {"name": scenario.name, "settle_time": float(scenario.settle_time)}
    controller = scenario.controller
    kind = next(k for k, cls in CONTROLLER_TYPES.items() if type(controller) is cls)
    out["controller"] = {"type": kind, **config_to_dict(controller)}
    out["arm"] = config_to_dict(scenario.arm)
    out["reference"] = reference_to_dict(scenario.reference)
    if scenario.observer is not None:
        out["observer"] = config_to_dict(scenario.observer)
    out["sim"] = config_to_dict(scenario.sim)
    return out


def scenario_from_dict(data: Dict[str, Any]):
    """The Scenario that :func:`scenario_to_dict` (or a TOML file) describes."""
    from neurocore.scenario import Scenario

    _require_table(data, "the scenario")
    known = {f.name for f in dataclasses.fields(Scenario)}
    for key in data:
        if key not in known:
            raise ValueError(f"unknown key {key!r} (a scenario has {', '.join(sorted(known))})")
    fields: Dict[str, Any] = {k: data[k] for k in ("name", "settle_time") if k in data}
    if "controller" in data:
        table = dict(data["controller"]) if isinstance(data["controller"], dict) \
            else data["controller"]
        _require_table(table, "controller")
        kind = table.pop("type", "hybrid")
        if kind not in CONTROLLER_TYPES:
            raise ValueError(f"controller.type must be one of {', '.join(CONTROLLER_TYPES)}, "
                             f"got {kind!r}")
        fields["controller"] = config_from_dict(CONTROLLER_TYPES[kind], table, "controller")
    for key, cls in _CONFIG_TYPES.items():
        if key in data:
            fields[key] = config_from_dict(cls, data[key], key)
    if "reference" in data:
        fields["reference"] = reference_from_dict(data["reference"])
    return Scenario(**fields)


# tomli-w puts every array element on a line of its own: vectors and matrix rows are joined
# onto one line, and a matrix too when it fits in 100 characters (the values hold no strings,
# so a bracket after a newline is always an array's)
_SCALARS = re.compile(r"\[\n(?:[ ]*[^\[\]\n\"]+,\n)+[ ]*\]")
_ROWS = re.compile(r"\[\n(?:[ ]*\[[^\[\]\n\"]*\],\n)+[ ]*\]")


def _join(match: "re.Match[str]", limit: int = 1 << 30) -> str:
    items = [line.strip().rstrip(",") for line in match.group(0).splitlines()[1:-1]]
    joined = "[" + ", ".join(items) + "]"
    return joined if len(joined) <= limit else match.group(0)


def dumps(scenario) -> str:
    """The scenario as TOML text."""
    import tomli_w

    text = _SCALARS.sub(_join, tomli_w.dumps(scenario_to_dict(scenario)))
    return _ROWS.sub(lambda m: _join(m, limit=90), text)


def loads(text: str):
    """The Scenario in TOML text (``tomllib.TOMLDecodeError``, a ValueError, if not TOML)."""
    return scenario_from_dict(tomllib.loads(text))


def load(path: Union[str, Path]):
    with open(path, "rb") as f:
        return scenario_from_dict(tomllib.load(f))


def save(scenario, path: Union[str, Path]) -> None:
    Path(path).write_text(dumps(scenario), encoding="utf-8")


def _require_table(data, where: str) -> None:
    if not isinstance(data, dict):
        raise TypeError(f"{where}: expected a table, got {data!r}")


def _enum(cls, value, where: str):
    if not isinstance(value, str):
        raise TypeError(f"{where}: expected the name of a {cls.__name__} "
                        f"({', '.join(cls.__members__)}), got {value!r}")
    try:
        return cls.__members__[value]
    except KeyError:
        raise ValueError(f"{where}: {value!r} is no {cls.__name__} "
                         f"({', '.join(cls.__members__)})") from None


def _build(cls, kwargs: Dict[str, Any], where: str):
    try:
        return cls(**kwargs)
    except (TypeError, ValueError) as err:  # the type names the field; add where it was
        raise type(err)(f"{where}: {err}") from None
