"""Shared test setup: bench/ on sys.path, so tests can import the reference loops in
bench/loops.py (independent re-implementations of the closed loop)."""

import pathlib
import sys

_BENCH = pathlib.Path(__file__).resolve().parents[2] / "bench"
if str(_BENCH) not in sys.path:
    sys.path.insert(0, str(_BENCH))
