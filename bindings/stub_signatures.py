"""Gives the keyword constructors of the config types real signatures in the type stubs.

pybind11-stubgen writes ``def __init__(self, **kwargs)`` for them (they take any field by
keyword, bindings/fields.hpp), and ``def __init__(self, n_joints: int, **kwargs)`` for those of
``neurocore._core.njoint``, so an IDE or mypy cannot catch ``ArmParams(mload=1.0)``. This
rewrites each such ``__init__`` with one keyword-only parameter per field, typed from the field's
default value. `make stubs` runs it after pybind11-stubgen on both stub files of the package
``neurocore._core`` (``__init__.pyi`` and ``njoint.pyi``).

    python bindings/stub_signatures.py build/stubs/neurocore/_core/__init__.pyi \
        build/stubs/neurocore/_core/njoint.pyi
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
    print(f"{stub}: {done} keyword constructors with their fields")


def main(*paths: str) -> None:
    for path in paths:
        rewrite(path)


if __name__ == "__main__":
    main(*sys.argv[1:])
