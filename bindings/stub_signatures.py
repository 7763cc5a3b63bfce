"""Gives the keyword constructors of the config types real signatures in the type stubs.

pybind11-stubgen writes ``def __init__(self, **kwargs)`` for them (they take any field by
keyword, bindings/fields.hpp), or ``def __init__(self, n_joints: int = 2, **kwargs)`` for those
built with a joint count, so an IDE or mypy cannot catch ``ArmParams(mload=1.0)``. This
rewrites each such ``__init__`` with one keyword-only parameter per field, typed from the
field's default value. `make stubs` runs it after pybind11-stubgen on the stub of
``neurocore._core``:

    python bindings/stub_signatures.py build/stubs/neurocore/_core.pyi

or, the whole of `make stubs` (pybind11-stubgen on every extension module, then this), into a
folder: ``python bindings/stub_signatures.py --generate build/stubs``.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

import numpy as np

from neurocore import _core

#: what pybind11-stubgen writes for a keyword constructor: ``(self, **kwargs)``, or with the
#: joint count first, ``(self, n_joints: int = 2, **kwargs)`` (``int | None = None`` for
#: ArmState, which its vectors may size)
KWARGS_INIT = re.compile(r"    def __init__\(self, (?:(n_joints: [^,]+), )?\*\*kwargs\) -> None:\n")


def annotation(value) -> str:
    if isinstance(value, bool):
        return "bool"
    if isinstance(value, int):
        return "int"
    if isinstance(value, float):
        return "float"
    if isinstance(value, np.ndarray):
        return "numpy.typing.ArrayLike"
    if type(value).__module__ == "neurocore._core":
        return type(value).__name__
    raise TypeError(f"no stub type for {type(value).__name__}")


def signature(cls, joints: str | None) -> str:
    """joints: the joint count parameter as pybind11-stubgen wrote it, or None."""
    state = cls().__getstate__()
    sized = state.pop("n_joints", None) is not None  # built with the joint count
    params = ", ".join(f"{name}: {annotation(value)} = ..." for name, value in state.items())
    first = f"{joints or 'n_joints: int = 2'}, " if sized else ""
    return f"    def __init__(self, {first}*, {params}) -> None:\n"


def rewrite(path: str) -> None:
    stub = Path(path)
    blocks = re.split(r"(?m)^(?=class )", stub.read_text())
    done = 0
    for i, block in enumerate(blocks):
        match = re.match(r"class (\w+)", block)
        init = KWARGS_INIT.search(block) if match else None
        if init:
            cls = getattr(_core, match.group(1))
            blocks[i] = block.replace(init.group(0), signature(cls, init.group(1)))
            done += 1
    if done == 0:
        raise SystemExit(f"{stub}: no keyword constructor found: has the stub format changed?")
    stub.write_text("".join(blocks))
    print(f"{stub}: {done} keyword constructors with their fields", file=sys.stderr)


def main(*paths: str) -> None:
    for path in paths:
        rewrite(path)


#: the stub files of the package, relative to python/: what `make stubs` writes and the tests
#: compare (tests/python/test_stubs.py)
STUB_FILES = ("neurocore/_core.pyi", "neurocore/_robot.pyi", "neurocore/_mujoco.pyi")

#: the optional extension modules (RobotArm, MujocoArm) and their stub files
OPTIONAL_MODULES = (("neurocore._robot", STUB_FILES[1]), ("neurocore._mujoco", STUB_FILES[2]))


def generate(out: Path) -> list:
    """Runs pybind11-stubgen on the installed extension modules into ``out`` and gives the
    keyword constructors their signatures; returns the stub files written (relative to out;
    _robot's and _mujoco's only when neurocore was built with them and they load here)."""
    import importlib
    import subprocess

    def stubgen(module: str) -> None:
        subprocess.run([sys.executable, "-m", "pybind11_stubgen", module, "-o", str(out)],
                       check=True, capture_output=True, text=True)

    stubgen("neurocore._core")
    main(str(out / STUB_FILES[0]))
    written = [STUB_FILES[0]]
    for module, stub in OPTIONAL_MODULES:
        try:
            importlib.import_module(module)
        except ImportError:
            continue
        stubgen(module)
        written.append(stub)
    return written


if __name__ == "__main__":
    if sys.argv[1:2] == ["--generate"]:  # make stubs: python stub_signatures.py --generate DIR
        print("\n".join(generate(Path(sys.argv[2]))))
    else:
        main(*sys.argv[1:])
