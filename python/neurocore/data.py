"""A SimResult out to pandas, xarray or a file, and back from the file.

The file is a NumPy ``.npz`` archive without pickles (loading runs no code): every array of the
result, the scalars its metrics need (``ticks``, ``diverged``, ``torque_variation``,
``sign_changes``, ``flag_ticks`` as JSON text, ``wall_seconds``), the scenario that produced it
as TOML text (:mod:`neurocore.scenario_toml`) and a format version.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Union

import numpy as np

from neurocore import scenario_toml

#: the per-sample arrays of a SimResult, in its field order
ARRAYS = ("t", "q", "qd", "q_ref", "qd_ref", "tau", "u1", "u2", "xhat", "qbar", "W", "s",
          "status")
FORMAT = "neurocore.SimResult/1"


def to_pandas(result):
    """A DataFrame indexed by time ``t`` [s]: ``q_1 ... q_n, qd_1, ..., tau_n`` for n joints
    (numbered from 1), ``W_1_1 ... W_n_n`` (row, column), ``s`` and ``status``."""
    import pandas as pd  # a dependency of neurocore, loaded on first use
    columns = {}
    for name in ARRAYS[1:]:
        values = getattr(result, name)
        if values.ndim == 1:
            columns[name] = values
        elif values.ndim == 2:
            for j in range(values.shape[1]):
                columns[f"{name}_{j + 1}"] = values[:, j]
        else:
            for r in range(values.shape[1]):
                for c in range(values.shape[2]):
                    columns[f"{name}_{r + 1}_{c + 1}"] = values[:, r, c]
    return pd.DataFrame(columns, index=pd.Index(np.asarray(result.t), name="t"))


def to_xarray(result):
    """An ``xarray.Dataset`` over dims ``time`` [s], ``joint`` (1 ... n) and for ``W`` ``row``
    and ``col`` (1 ... n); the run's scalars and its scenario (TOML text) are attributes."""
    try:
        import xarray as xr
    except ImportError:
        raise ImportError('SimResult.to_xarray() needs xarray: pip install ".[data]" from a clone '
                          "of neurocore (or pip install xarray)") from None
    variables = {}
    for name in ARRAYS[1:]:
        values = getattr(result, name)
        dims = ("time", "joint", "col")[:values.ndim] if name != "W" else ("time", "row", "col")
        variables[name] = (dims, np.asarray(values))
    joints = np.arange(1, result.q.shape[1] + 1)
    attrs = _scalars(result)
    attrs["sign_changes"] = list(attrs["sign_changes"])
    attrs["diverged"] = int(attrs["diverged"])  # netCDF has no bool
    return xr.Dataset(variables, coords={"time": np.asarray(result.t), "joint": joints,
                                         "row": joints, "col": joints}, attrs=attrs)


def save(result, path: Union[str, Path]) -> Path:
    """Write ``result`` to ``path`` (``.npz`` is added when missing, as NumPy does); returns
    the path written."""
    path = Path(path)
    if path.suffix != ".npz":
        path = path.with_name(path.name + ".npz")
    arrays = {name: np.asarray(getattr(result, name)) for name in ARRAYS}
    np.savez(path, format=np.array(FORMAT), scenario=np.array(result.scenario.to_toml()),
             **{k: np.asarray(v) for k, v in _scalars(result).items()}, **arrays)
    return path


def load_result(path: Union[str, Path]):
    """The SimResult that :meth:`SimResult.save` wrote: equal arrays, an equal scenario, equal
    ``metrics()``. Refuses (ValueError) a file that is no such archive; never unpickles."""
    from neurocore.results import SimResult

    with np.load(path, allow_pickle=False) as f:
        if "format" not in f.files or str(f["format"]) != FORMAT:
            raise ValueError(f"{path}: not a neurocore result file (no format {FORMAT!r})")
        missing = [n for n in (*ARRAYS, "scenario", "flag_ticks") if n not in f.files]
        if missing:
            raise ValueError(f"{path}: missing {', '.join(missing)}")
        scenario = scenario_toml.loads(str(f["scenario"]))
        return SimResult(
            scenario=scenario,
            **{name: f[name] for name in ARRAYS},
            flag_ticks={str(k): int(v) for k, v in json.loads(str(f["flag_ticks"])).items()},
            ticks=int(f["ticks"]),
            diverged=bool(f["diverged"]),
            torque_variation=float(f["torque_variation"]),
            sign_changes=tuple(int(c) for c in f["sign_changes"]),
            wall_seconds=float(f["wall_seconds"]),
        )


def _scalars(result) -> dict:
    return {
        "ticks": int(result.ticks),
        "diverged": bool(result.diverged),
        "torque_variation": float(result.torque_variation),
        "sign_changes": tuple(int(c) for c in result.sign_changes),
        "flag_ticks": json.dumps({str(k): int(v) for k, v in result.flag_ticks.items()}),
        "wall_seconds": float(result.wall_seconds),
    }
