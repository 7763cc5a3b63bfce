"""Gives the keyword constructors of the config types real signatures in the type stubs.

pybind11-stubgen writes ``def __init__(self, **kwargs)`` for them (they take any field by
keyword, bindings/fields.hpp), and ``def __init__(self, n_joints: int, **kwargs)`` for those of
``neurocore._core.njoint``, so an IDE or mypy cannot catch ``ArmParams(mload=1.0)``. This
rewrites each such ``__init__`` with one keyword-only parameter per field, typed from the field's
default value. `make stubs` runs it after pybind11-stubgen on both stub files of the package
``neurocore._core`` (``__init__.pyi`` and ``njoint.pyi``).

    python bindings/stub_signatures.py build/stubs/neurocore/_core/__init__.pyi \
        build/stubs/neurocore/_core/njoint.pyi

or, the whole of `make stubs` (pybind11-stubgen on every extension module, then this), into a
folder: ``python bindings/stub_signatures.py --generate build/stubs``.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

import numpy as np

from neurocore import _core

KWARGS_INIT = "    def __init__(self, **kwargs) -> None:\n"
NJOINT_INIT = re.compile(r"    def __init__\(self, n_joints: [^,]+, \*\*kwargs\) -> None:\n")


def annotation(value) -> str:
    if isinstance(value, bool):
        return "bool"
    if isinstance(value, int):
        return "int"
    if isinstance(value, float):
        return "float"
    if isinstance(value, np.ndarray):
        return "numpy.typing.ArrayLike"
    module = type(value).__module__
    if module == "neurocore._core.njoint":  # the stub of njoint itself: its own names
        return type(value).__name__
    if module == "neurocore._core":
        return type(value).__name__ if not NJOINT else f"neurocore._core.{type(value).__name__}"
    raise TypeError(f"no stub type for {type(value).__name__}")


NJOINT = False  # which stub main() is rewriting


def signature(cls) -> str:
    state = cls(1).__getstate__() if NJOINT else cls().__getstate__()
    state.pop("n_joints", None)
    params = ", ".join(f"{name}: {annotation(value)} = ..." for name, value in state.items())
    first = "n_joints: int, " if NJOINT else ""
    return f"    def __init__(self, {first}*, {params}) -> None:\n"


def rewrite(path: str) -> None:
    global NJOINT
    stub = Path(path)
    NJOINT = stub.name == "njoint.pyi"
    module = _core.njoint if NJOINT else _core
    blocks = re.split(r"(?m)^(?=class )", stub.read_text())
    done = 0
    for i, block in enumerate(blocks):
        match = re.match(r"class (\w+)", block)
        if not match:
            continue
        init = NJOINT_INIT.search(block) if NJOINT else (KWARGS_INIT in block or None)
        if init:
            old = init.group(0) if NJOINT else KWARGS_INIT
            blocks[i] = block.replace(old, signature(getattr(module, match.group(1))))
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
STUB_FILES = ("neurocore/_core/__init__.pyi", "neurocore/_core/njoint.pyi", "neurocore/_robot.pyi")


def generate(out: Path) -> list:
    """Runs pybind11-stubgen on the installed extension modules into ``out`` and gives the
    keyword constructors their signatures; returns the stub files written (relative to out;
    _robot's only when neurocore was built with it)."""
    import importlib
    import subprocess

    def stubgen(module: str) -> None:
        subprocess.run([sys.executable, "-m", "pybind11_stubgen", module, "-o", str(out)],
                       check=True, capture_output=True, text=True)

    stubgen("neurocore._core")
    main(*(str(out / name) for name in STUB_FILES[:2]))
    written = list(STUB_FILES[:2])
    try:
        importlib.import_module("neurocore._robot")
    except ImportError:
        return written
    stubgen("neurocore._robot")
    return written + [STUB_FILES[2]]


if __name__ == "__main__":
    if sys.argv[1:2] == ["--generate"]:  # make stubs: python stub_signatures.py --generate DIR
        print("\n".join(generate(Path(sys.argv[2]))))
    else:
        main(*sys.argv[1:])
