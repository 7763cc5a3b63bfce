"""The committed type stubs are what the build generates: a binding changed without `make stubs`
fails here, naming the stub file and the first lines that differ."""

import difflib
import importlib.util
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.skipif(importlib.util.find_spec("pybind11_stubgen") is None,
                    reason="pybind11-stubgen is not installed (make test installs it)")
def test_committed_stubs_are_the_generated_ones(tmp_path):
    sys.path.insert(0, str(ROOT / "bindings"))
    try:
        import stub_signatures
    finally:
        sys.path.pop(0)
    written = stub_signatures.generate(tmp_path)
    assert written[:1] == list(stub_signatures.STUB_FILES[:1])
    for name in written:
        committed = (ROOT / "python" / name).read_text().splitlines()
        generated = (tmp_path / name).read_text().splitlines()
        diff = list(difflib.unified_diff(committed, generated, f"python/{name}", "generated",
                                         lineterm="", n=1))
        assert not diff, f"python/{name} is stale: run make stubs\n" + "\n".join(diff[:40])
