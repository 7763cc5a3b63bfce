"""A scenario's parameters as one flat row of scalars: the columns of a sweep's table
(:meth:`neurocore.SweepResult.to_pandas`), for every controller type and plant engine."""

from __future__ import annotations

import enum
from dataclasses import fields
from pathlib import Path
from typing import Dict

import numpy as np

from neurocore import _core, registry
from neurocore.config_data import is_value_type

__all__ = ["arm_parameters", "flatten", "scenario_parameters"]


def flatten(values: Dict[str, object], prefix: str = "") -> Dict[str, object]:
    """Nested dicts, sequences and arrays to one flat dict of scalars: vectors become
    ``name_1, name_2`` (joint numbering), matrices ``name_11 ... name_22``, dicts
    ``name.key``, enums their name.

    Hand-written rather than ``pandas.json_normalize``: that flattens only the dicts (arrays
    would still need this loop) and measured 11 times slower per sweep item on a typical
    metrics-and-scenario dict (7.6 ms against 0.66 ms, one run on the loaded 2-core machine)."""
    out: Dict[str, object] = {}
    for key, value in values.items():
        name = f"{prefix}{key.rstrip('_')}"  # lambda_ -> lambda
        if isinstance(value, dict):
            out.update(flatten(value, prefix=f"{name}."))
        elif isinstance(value, (list, tuple, np.ndarray)):
            arr = np.asarray(value)
            for index in np.ndindex(arr.shape):
                out[name + "_" + "".join(str(i + 1) for i in index)] = arr[index].item()
        elif _is_enum(value):
            out[name] = value.name
        else:
            out[name] = value
    return out


def _is_enum(value) -> bool:
    # pybind11 enums are not enum.Enum, but they too have __members__ and a name
    return isinstance(value, enum.Enum) or (
        hasattr(type(value), "__members__") and hasattr(value, "name"))


def _config_fields(obj) -> Dict[str, object]:
    """The fields of a bound value type (their pickle state), nested value types as dicts."""
    state = dict(obj.__getstate__())
    state.pop("n_joints", None)  # the arm says it
    return {k: _config_fields(v) if is_value_type(v) else v for k, v in state.items()}


def scenario_parameters(scenario) -> Dict[str, object]:
    """Every parameter of a scenario as a flat dict of scalars (for tables)."""
    values: Dict[str, object] = {}
    for f in fields(scenario):
        v = getattr(scenario, f.name)
        if f.name == "controller" and registry.type_of(v).holds_object:
            # a law of the user's: its class, and the safety it runs under
            values["controller"] = {"type": type(v).__qualname__,
                                    "safety": _config_fields(v.safety)}
        elif f.name == "controller":
            values["controller"] = {"type": type(v).__name__, **_config_fields(v)}
        elif f.name == "arm" and isinstance(v, _core.Plant):  # any plant but ArmParams' arm
            values["arm"] = arm_parameters(v)
        elif f.name in ("arm", "observer", "sim", "model_errors"):
            values[f.name] = _config_fields(v) if v is not None else None
        elif f.name == "reference":
            values["reference"] = repr(v)
        else:
            values[f.name] = v
    return flatten(values)


def arm_parameters(arm) -> Dict[str, object]:
    """The table columns of a plant given as a Scenario's arm, for every kind of plant: ``type``
    (RobotArm, MujocoArm, a Python Plant's class name), ``robot`` (its name: a RobotArm's
    ``name``, a named robot's, a model file's stem; else None) and the fields of its config
    when it has one (a RobotArm's RobotArmConfig, a MujocoArm's MujocoArmConfig); a Python
    Plant has only ``type``, ``robot`` None."""
    name = getattr(arm, "name", None)
    if not isinstance(name, str):
        name = getattr(arm, "_robot_name", None)
    if not isinstance(name, str):
        path = getattr(arm, "xml_path", None) or getattr(arm, "urdf_path", None)
        name = Path(str(path)).stem if path else None
    out: Dict[str, object] = {"type": type(arm).__name__, "robot": name}
    config = getattr(arm, "config", None)
    if is_value_type(config):
        out.update(_config_fields(config))
    return out
