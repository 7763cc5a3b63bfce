"""Bound configs as plain data: their fields as dicts of lists, numbers, enum names and nested
dicts, and back, with errors that name the place of a bad value; the compact repr that shows
only what differs from a type's defaults. Below the Scenario and its file format
(:mod:`neurocore.scenario_toml`), which are built on it."""

from __future__ import annotations

from typing import Any, Dict, Optional

import numpy as np

__all__ = ["compact_repr", "config_from_dict", "config_to_dict", "is_enum", "is_sized",
           "is_value_type"]

#: the extension modules whose classes are configs (a pickle state that is a dict of fields)
_BOUND_MODULES = ("neurocore._core", "neurocore._robot", "neurocore._mujoco")


def is_enum(value) -> bool:
    """A pybind11 enum value (they have ``__members__`` and a ``name``)."""
    return hasattr(type(value), "__members__") and hasattr(value, "name")


def is_value_type(value) -> bool:
    """A bound config type whose pickle state is a dict of its fields."""
    return type(value).__module__ in _BOUND_MODULES and isinstance(
        getattr(value, "__getstate__", lambda: None)(), dict)


def is_sized(value) -> bool:
    """A value of neurocore._core built with its joint count (HybridConfig(n_joints=6), ...)."""
    return type(value).__module__ == "neurocore._core" and hasattr(type(value), "n_joints")


def _fields(config) -> Dict[str, Any]:
    """The fields of a bound config (its pickle state without the joint count)."""
    state = config.__getstate__()
    state.pop("n_joints", None)
    return state


def _blank(cls, n: Optional[int]):
    """A default ``cls``: sized n when given (the types built with a joint count)."""
    return cls(n) if n is not None else cls()


def config_to_dict(config) -> Dict[str, Any]:
    """A bound config's fields as plain data: lists for vectors and matrices, enum names,
    nested configs as dicts (the joint count is left out: the arm gives it)."""
    out: Dict[str, Any] = {}
    for key, value in _fields(config).items():
        if is_value_type(value):
            out[key] = config_to_dict(value)
        elif is_enum(value):
            out[key] = value.name
        elif isinstance(value, np.ndarray):
            out[key] = value.tolist()
        else:
            out[key] = value
    return out


def _differences(config) -> list:
    n = config.n_joints if is_sized(config) else None
    defaults = _fields(_blank(type(config), n))
    parts = []
    for key, value in _fields(config).items():
        if is_value_type(value):
            inner = _differences(value)
            if inner:
                parts.append(f"{key}={type(value).__name__}({', '.join(inner)})")
        elif isinstance(value, np.ndarray):
            if not np.array_equal(value, defaults[key]):
                parts.append(f"{key}={value.tolist()}")
        elif value != defaults[key]:
            parts.append(f"{key}={type(value).__name__}.{value.name}" if is_enum(value)
                         else f"{key}={value!r}")
    return parts


def compact_repr(config) -> str:
    """``Type(field=value, ...)`` with only the fields that differ from the type's defaults
    (nested configs likewise): ``HybridConfig(k=20.0, safety=SafetyConfig(max_hold_ticks=7))``;
    a config of other than the paper's two joints starts with its joint count,
    ``HybridConfig(n_joints=6, k=20.0)``."""
    parts = _differences(config)
    if is_sized(config) and config.n_joints != 2:
        parts.insert(0, f"n_joints={config.n_joints}")
    return f"{type(config).__name__}({', '.join(parts)})"


def config_from_dict(cls, data: Dict[str, Any], where: str, n: Optional[int] = None):
    """A ``cls`` built from plain data (fields left out keep their defaults); ``n``: the joint
    count of a type built with one. ``where`` is the place of ``data`` in the file, for the error
    messages."""
    _require_table(data, where)
    defaults = _fields(_blank(cls, n))
    kwargs: Dict[str, Any] = {}
    for key, value in data.items():
        place = f"{where}.{key}"
        if key not in defaults:
            raise ValueError(f"unknown key {place!r}")
        default = defaults[key]
        if is_value_type(default):
            kwargs[key] = config_from_dict(type(default), value, place,
                                           n if is_sized(default) else None)
        elif is_enum(default):
            kwargs[key] = _enum(type(default), value, place)
        else:
            kwargs[key] = value
    return _build(cls, kwargs, where, n)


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


def _build(cls, kwargs: Dict[str, Any], where: str, n: Optional[int] = None):
    try:
        return cls(n, **kwargs) if n is not None else cls(**kwargs)
    except (TypeError, ValueError) as err:  # the type names the field; add where it was
        raise type(err)(f"{where}: {err}") from None
