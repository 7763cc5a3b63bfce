"""Gives the keyword constructors of the config types real signatures in the type stubs.

pybind11-stubgen writes ``def __init__(self, **kwargs)`` for them (they take any field by
keyword, bindings/fields.hpp), so an IDE or mypy cannot catch ``ArmParams(mload=1.0)``. This
rewrites each such ``__init__`` in ``_core.pyi`` with one keyword-only parameter per field, typed
from the field's default value. `make stubs` runs it after pybind11-stubgen.

    python bindings/stub_signatures.py python/neurocore/_core.pyi
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

import numpy as np

from neurocore import _core

KWARGS_INIT = "    def __init__(self, **kwargs) -> None:\n"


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


def signature(cls) -> str:
    params = ", ".join(f"{name}: {annotation(value)} = ..."
                       for name, value in cls().__getstate__().items())
    return f"    def __init__(self, *, {params}) -> None:\n"


def main(path: str) -> None:
    stub = Path(path)
    blocks = re.split(r"(?m)^(?=class )", stub.read_text())
    done = 0
    for i, block in enumerate(blocks):
        match = re.match(r"class (\w+)", block)
        if match and KWARGS_INIT in block:
            blocks[i] = block.replace(KWARGS_INIT, signature(getattr(_core, match.group(1))))
            done += 1
    if done == 0:
        raise SystemExit("no keyword constructor found: has the stub format changed?")
    stub.write_text("".join(blocks))
    print(f"{stub}: {done} keyword constructors with their fields")


if __name__ == "__main__":
    main(sys.argv[1])
