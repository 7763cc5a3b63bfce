"""A SimResult out to pandas, xarray or a file, and back from the file.

The file is a NumPy ``.npz`` archive without pickles (loading runs no code): every array of the
result, the scalars its metrics need (``ticks``, ``diverged``, ``torque_variation``,
``sign_changes``, ``flag_ticks`` and ``plant_warnings`` as JSON text, ``wall_seconds``), the
scenario that produced it
as TOML text (:mod:`neurocore.scenario_toml`) and a format version.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import zipfile
import zlib
from dataclasses import dataclass
from pathlib import Path
from typing import Union

import numpy as np

from neurocore import _core, controller_factory, registry, scenario_toml
from neurocore.scenario import Scenario, default_settle_time

#: the per-sample arrays of a SimResult, in its field order
ARRAYS = ("t", "q", "qd", "q_ref", "qd_ref", "tau", "u1", "u2", "xhat", "qbar", "W", "s",
          "status")
FORMAT = "neurocore.SimResult/1"
#: the arrays a run never logs NaN or inf in (the torque is never non-finite; t is the clock)
FINITE = ("t", "tau")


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
    the path written. Atomic: the file is written beside ``path`` under a temporary name and
    renamed over it when complete, so a full disk or a crash leaves the previous file (or
    none), never a truncated one. ``path`` must name a regular file: a device, a FIFO or a
    folder is refused (ValueError), before anything is written."""
    path = Path(path)
    for target in (path, path.with_name(path.name + ".npz")):
        if target.exists() and not target.is_file():
            raise ValueError(f"{target}: exists and is not a regular file")
    if path.suffix != ".npz":
        path = path.with_name(path.name + ".npz")
    arrays = {name: np.asarray(getattr(result, name)) for name in ARRAYS}
    members = dict(format=np.array(FORMAT), scenario=np.array(result.scenario_toml),
                   **{k: np.asarray(v) for k, v in _scalars(result).items()}, **arrays)
    _write_atomically(path, lambda f: np.savez(f, **members))
    return path


def _write_atomically(path: Path, write) -> None:
    """``write(file)`` into a temporary file in ``path``'s folder, then ``os.replace`` onto
    ``path`` (atomic on POSIX: readers see the old file or the new one); the temporary file is
    removed when anything fails."""
    import tempfile  # on first use: it costs a tenth of a second at import (random, hashlib)

    fd, temporary = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            write(f)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(temporary, 0o666 & ~_UMASK)  # mkstemp's 0600 is not what a user file gets
        os.replace(temporary, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(temporary)
        raise


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


_UMASK = _umask()  # read once, at import: os.umask can only be read by setting it

#: a member of a result file whose declared (uncompressed) size exceeds its stored size this
#: many times is refused before it is read: neurocore writes stored (uncompressed) archives,
#: and a 6 MB archive must not expand into gigabytes (a zip bomb)
MAX_EXPANSION = 64
#: the scenario's TOML text and the JSON of flag_ticks are small: at most this many bytes
MAX_TEXT_BYTES = 1 << 20


def read_result(path: Union[str, Path]) -> dict:
    """The fields of the SimResult in the file :meth:`SimResult.save` wrote, checked as
    :func:`neurocore.load_result` says (which builds the SimResult of them)."""
    with open(path, "rb") as file:  # ours to close: np.load leaks a path it fails to read
        if not zipfile.is_zipfile(file):
            raise ValueError(f"{path}: not a neurocore result file (not a zip archive)")
        size = os.fstat(file.fileno()).st_size
        file.seek(0)
        try:
            with np.load(file, allow_pickle=False) as f:
                f.archive_size = size  # what the members' claims are checked against
                return _read(f, path)
        except (zipfile.BadZipFile, EOFError, KeyError, zlib.error, OSError, RecursionError,
                TypeError, json.JSONDecodeError) as err:  # truncated, tampered
            raise ValueError(f"{path}: not a readable neurocore result file "
                             f"({type(err).__name__}: {err})") from None


def _member(f, name: str, path, kinds: str, shape=None, max_rows=None, max_bytes=None):
    """The array ``name`` of the archive, after checking its header: its dtype kind is one of
    ``kinds``, its shape equals ``shape`` (a tuple, None entries free), its first dimension is
    at most ``max_rows`` and its data at most ``max_bytes`` when given, and its declared size
    (shape x itemsize) is what the member really holds: nothing is allocated for a claim."""
    if name not in f.files:
        raise ValueError(f"{path}: missing {name}")
    info = f.zip.getinfo(f"{name}.npy")
    _check_member_size(f, info, name, path)
    with f.zip.open(info) as member:
        got_shape, dtype = _read_header(member, name, path)
        header = member.tell()
    if dtype.kind not in kinds or dtype.hasobject:
        raise ValueError(f"{path}: {name} has dtype {dtype}, expected kind {kinds!r}")
    if shape is not None and (len(got_shape) != len(shape) or any(
            want is not None and got != want for got, want in zip(got_shape, shape))):
        raise ValueError(f"{path}: {name} has shape {got_shape}, expected "
                         f"{tuple('N' if w is None else w for w in shape)}")
    if max_rows is not None and got_shape and got_shape[0] > max_rows:
        raise ValueError(f"{path}: {name} has {got_shape[0]} rows, more than the scenario logs "
                         f"({max_rows})")
    nbytes = math.prod(got_shape) * dtype.itemsize  # Python ints: no overflow to wrap around
    if max_bytes is not None and nbytes > max_bytes:
        raise ValueError(f"{path}: {name} declares {nbytes} bytes of data, more than "
                         f"{max_bytes}")
    if header + nbytes != info.file_size:
        raise ValueError(f"{path}: {name} declares {nbytes} bytes of data, its member holds "
                         f"{info.file_size - header}")
    return f[name]


def _check_member_size(f, info: zipfile.ZipInfo, name: str, path) -> None:
    """The member's declared (uncompressed) size is what it holds, before anything reads it:
    its stored bytes lie inside the archive; a stored (uncompressed) member, as neurocore
    writes them, declares as many bytes as it stores; a compressed one expands at most
    MAX_EXPANSION times and, decompressed chunk by chunk (nothing kept), gives exactly its
    declared size. A zip's sizes are claims anyone can edit, and NumPy allocates what the
    array's header claims before it reads a byte."""
    archive = getattr(f, "archive_size", None)
    if archive is not None and info.header_offset + info.compress_size > archive:
        raise ValueError(f"{path}: {name} claims {info.compress_size} stored bytes at offset "
                         f"{info.header_offset}, past the end of the {archive}-byte file")
    if info.compress_type == zipfile.ZIP_STORED:
        if info.file_size != info.compress_size:
            raise ValueError(f"{path}: {name} is stored uncompressed but declares "
                             f"{info.file_size} bytes in {info.compress_size}")
        return
    if info.file_size > MAX_EXPANSION * max(info.compress_size, 1):
        raise ValueError(f"{path}: {name} declares {info.file_size} bytes in "
                         f"{info.compress_size} (more than a result file holds)")
    real = 0
    with f.zip.open(info) as member:
        while real <= info.file_size:
            chunk = member.read1(1 << 20) if hasattr(member, "read1") else member.read(1 << 20)
            if not chunk:
                break
            real += len(chunk)
    if real != info.file_size:
        raise ValueError(f"{path}: {name} declares {info.file_size} bytes, it holds {real}")


def _text(f, name: str, path) -> str:
    try:
        value = _member(f, name, path, "U", (), max_bytes=4 * MAX_TEXT_BYTES)
    except ValueError as err:
        if "more than" in str(err) and "bytes of data" in str(err):
            raise ValueError(f"{path}: {name} is longer than {MAX_TEXT_BYTES} characters") \
                from None
        raise
    return str(value)


def _json(f, name: str, path):
    """A member holding JSON text, parsed; ValueError naming it for anything else (deep nesting
    included, which the parser meets as RecursionError)."""
    text = _text(f, name, path)
    try:
        return json.loads(text)
    except (ValueError, RecursionError) as err:
        raise ValueError(f"{path}: {name} is unreadable JSON ({type(err).__name__})") from None


def _scalar(f, name: str, path, kinds: str):
    return _member(f, name, path, kinds, ())[()]


def _read(f, path) -> dict:
    if "format" not in f.files or _text(f, "format", path) != FORMAT:
        raise ValueError(f"{path}: not a neurocore result file (no format {FORMAT!r})")
    missing = [n for n in (*ARRAYS, "scenario", "flag_ticks", "ticks", "diverged",
                           "torque_variation", "sign_changes", "wall_seconds")
               if n not in f.files]
    if missing:
        raise ValueError(f"{path}: missing {', '.join(missing)}")
    scenario = _scenario(f, path)
    n, sim = scenario.n_joints, scenario.sim
    ticks = int(_scalar(f, "ticks", path, "iu"))
    if not 0 <= ticks <= sim.steps:
        raise ValueError(f"{path}: ticks = {ticks}, expected 0 ... {sim.steps} (the scenario's "
                         "steps)")
    # the rows are checked against the scenario's log from the header, before t is read
    t = _member(f, "t", path, "f", (None,), max_rows=sim.log_samples)
    samples = len(t)
    shapes = {"t": (samples,), "s": (samples,), "status": (samples,),
              "W": (samples, n, n)}
    kinds = {"status": "u"}
    arrays = {name: _member(f, name, path, kinds.get(name, "f"),
                            shapes.get(name, (samples, n))) for name in ARRAYS}
    for name in FINITE:
        if not np.all(np.isfinite(arrays[name])):
            raise ValueError(f"{path}: {name} holds NaN or inf (a run never logs them there)")
    if np.any(np.diff(arrays["t"]) <= 0):
        raise ValueError(f"{path}: t is not increasing")
    flags = _json(f, "flag_ticks", path)
    if not isinstance(flags, dict) or not all(
            isinstance(v, int) and not isinstance(v, bool) and 0 <= v <= ticks
            for v in flags.values()):
        raise ValueError(f"{path}: flag_ticks must map flag names to tick counts in "
                         f"0 ... {ticks}")
    sign_changes = _member(f, "sign_changes", path, "iu", (n,))
    torque_variation = float(_scalar(f, "torque_variation", path, "f"))
    wall_seconds = float(_scalar(f, "wall_seconds", path, "f"))
    for name, value in (("torque_variation", torque_variation), ("wall_seconds", wall_seconds)):
        if not (math.isfinite(value) and value >= 0):
            raise ValueError(f"{path}: {name} = {value}, expected finite and >= 0")
    if np.any(sign_changes < 0) or np.any(sign_changes > ticks):
        raise ValueError(f"{path}: sign_changes must be counts in 0 ... {ticks}")
    plant_warnings = ()  # a file written before results kept them has none
    if "plant_warnings" in f.files:
        warned = _json(f, "plant_warnings", path)
        if not isinstance(warned, list) or not all(isinstance(w, str) for w in warned):
            raise ValueError(f"{path}: plant_warnings must be a list of strings")
        plant_warnings = tuple(warned)
    return dict(
        scenario=scenario,
        **arrays,
        flag_ticks={str(k): int(v) for k, v in flags.items()},
        ticks=ticks,
        diverged=bool(_scalar(f, "diverged", path, "b")),
        torque_variation=torque_variation,
        sign_changes=tuple(int(c) for c in sign_changes),
        wall_seconds=wall_seconds,
        plant_warnings=plant_warnings,
    )


def _scenario(f, path):
    """The result's scenario: a Scenario when its arm is the paper's (ArmParams: data only),
    else an UnbuiltScenario (a robot's arm names a URDF or MJCF file, or a named robot: loading
    a result never opens a file it names). Its sim, controller and reference tables are checked
    here all the same, sized by the joint count of the file's arrays."""
    text = _text(f, "scenario", path)
    data = scenario_toml.tomllib.loads(text)
    arm = data.get("arm") if isinstance(data, dict) else None
    table = data.get("controller") if isinstance(data, dict) else None
    # a controller of type = "python" names code: building it would import and run it
    code = isinstance(table, dict) and table.get("type") == registry.PYTHON_CONTROLLER.key
    if not code and not (isinstance(arm, dict) and any(
            k in arm for k in (*scenario_toml.ROBOT_KEYS, "engine"))):
        return Scenario._from_tables(data)
    # n is the robot's, which only its model says: take it from q's header (each array is then
    # checked against it), and check what the tables say against it
    q_shape = _header_shape(f, "q", path)
    if len(q_shape) != 2 or not 1 <= q_shape[1] <= 64:
        raise ValueError(f"{path}: q has shape {q_shape}, expected (N, n) for n joints")
    n = q_shape[1]
    known = {"name", "settle_time", "controller", "arm", "reference", "observer", "sim",
             "model_errors"}
    unknown = sorted(set(data) - known)
    if unknown:
        raise ValueError(f"{path}: scenario: unknown key {unknown[0]!r}")
    try:
        sim = scenario_toml.config_from_dict(_core.SimConfig, data.get("sim", {}), "sim", n)
        sim.validate()
        controller = data.get("controller", {"type": "hybrid"})
        scenario_toml._require_table(controller, "controller")
        controller = dict(controller)
        kind = controller.pop("type", "hybrid")
        if kind == registry.PYTHON_CONTROLLER.key:  # checked as data, not imported
            config_name = registry.PYTHON_CONTROLLER.config
            controller_factory.check_table(controller, "controller")
        elif kind in scenario_toml.CONTROLLER_TYPES:
            config_name = scenario_toml.CONTROLLER_TYPES[kind]
            scenario_toml.config_from_dict(getattr(_core, config_name), controller,
                                           "controller", n)
        else:
            raise ValueError(f"controller.type must be one of "
                             f"{', '.join([*scenario_toml.CONTROLLER_TYPES, 'python'])}, got "
                             f"{kind!r}")
        if "reference" in data:
            scenario_toml.reference_from_dict(data["reference"], n=n)
        name = data.get("name", "hybrid")
        settle = data.get("settle_time", default_settle_time(sim.duration))
        if not isinstance(name, str):
            raise TypeError(f"name: expected a string, got {name!r}")
        if isinstance(settle, bool) or not isinstance(settle, (int, float)) or \
                not (math.isfinite(settle) and settle >= 0):
            raise ValueError(f"settle_time must be finite and >= 0, got {settle!r}")
    except (TypeError, ValueError) as err:
        raise ValueError(f"{path}: scenario: {err}") from None
    return UnbuiltScenario(text=text, name=name, controller_type=config_name,
                           settle_time=float(settle), sim=sim, n_joints=n)


@dataclass(frozen=True, eq=False)
class UnbuiltScenario:
    """The scenario of a result file whose arm is a robot, or whose controller is Python code
    (``type = "python"``), not yet built: its TOML ``text`` (as the file holds it) and what the
    result's metrics, repr and plots need, read from the file's tables without the arm
    (``name``, ``controller_type``, ``settle_time``, ``sim``, ``n_joints``). ``build()`` builds
    the Scenario, opening the robot's model file (a path the file names, relative to the
    working directory) or the named robot's; ``SimResult.scenario`` calls it on first access
    (a controller's factory only with ``build(allow_code=True)``: else a ValueError)."""

    text: str
    name: str
    controller_type: str
    settle_time: float
    sim: _core.SimConfig
    n_joints: int

    def build(self, allow_code: bool = False) -> Scenario:
        return Scenario.from_toml_string(self.text, allow_code=allow_code)


def _header_shape(f, name: str, path) -> tuple:
    """The shape the .npy header of member ``name`` declares (its data not read)."""
    if name not in f.files:
        raise ValueError(f"{path}: missing {name}")
    info = f.zip.getinfo(f"{name}.npy")
    _check_member_size(f, info, name, path)
    with f.zip.open(info) as member:
        return _read_header(member, name, path)[0]


def _read_header(member, name: str, path):
    """(shape, dtype) of the .npy header at the start of ``member``."""
    try:
        version = np.lib.format.read_magic(member)
        read_header = (np.lib.format.read_array_header_1_0 if version == (1, 0)
                       else np.lib.format.read_array_header_2_0)
        shape, _, dtype = read_header(member)
    except Exception as err:  # NumPy's parser of untrusted header text
        # raises what its tokenizer and literal_eval raise (tokenize.TokenError on an
        # unclosed bracket, ...), not only ValueError: every failure is the file's fault
        raise ValueError(f"{path}: {name} has an unreadable .npy header "
                         f"({type(err).__name__}: {err})") from None
    return shape, dtype


def _scalars(result) -> dict:
    return {
        "ticks": int(result.ticks),
        "diverged": bool(result.diverged),
        "torque_variation": float(result.torque_variation),
        "sign_changes": tuple(int(c) for c in result.sign_changes),
        "flag_ticks": json.dumps({str(k): int(v) for k, v in result.flag_ticks.items()}),
        "wall_seconds": float(result.wall_seconds),
        "plant_warnings": json.dumps([str(w) for w in result.plant_warnings]),
    }
