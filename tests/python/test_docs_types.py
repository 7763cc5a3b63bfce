"""mypy on every Python snippet of the README and the docs pages, as a user's script: what the
docs show type-checks against the package's annotations and stubs (the snippets also run:
tests/python/test_readme.py). MuJoCo's own bindings have no type information; that is not an
error of ours (import-untyped is off). A snippet that does not type-check yet is listed in
NOT_YET with the reason, as a strict xfail: fixing it without removing it from the list fails
too."""

import importlib.util
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PAGES = [ROOT / "README.md"] + sorted((ROOT / "docs").glob("*.md"))

#: snippet id -> why mypy refuses it today
NOT_YET = {
    "docs/studies.md[0]": "its sweep table's values are typed object",
    "docs/python.md[1]": "status_counts() returns a _Flags the stubs do not give attributes",
    "docs/robots.md[3]": "Scenario.controller is a union of the config types: .k is HybridConfig's",
    "docs/baselines.md[0]": "the kind is a str variable, not the ControllerName literal, and "
                            "the keywords come as **dict[str, object]",
}


def _snippets():
    for page in PAGES:
        for i, block in enumerate(re.findall(r"```python\n(.*?)```", page.read_text(), re.S)):
            yield f"{page.relative_to(ROOT)}[{i}]", block


SNIPPETS = dict(_snippets())


def _file_name(snippet_id: str) -> str:
    return re.sub(r"\W", "_", snippet_id) + ".py"


@pytest.fixture(scope="module")
def mypy_errors(tmp_path_factory):
    """mypy run once over every snippet: file name -> its error lines."""
    if importlib.util.find_spec("mypy") is None:
        pytest.skip("mypy is not installed (pip install \".[test]\")")
    folder = tmp_path_factory.mktemp("snippets")
    for snippet_id, block in SNIPPETS.items():
        (folder / _file_name(snippet_id)).write_text(block)
    done = subprocess.run(
        [sys.executable, "-m", "mypy", "--no-incremental", "--cache-dir", str(folder / ".cache"),
         "--disable-error-code", "import-untyped", "--hide-error-context", "."],
        cwd=folder, capture_output=True, text=True, timeout=600)
    assert "error: " in done.stdout or done.returncode == 0, done.stdout + done.stderr
    errors: dict = {}
    for line in done.stdout.splitlines():
        if ": error:" in line:
            errors.setdefault(line.split(":", 1)[0], []).append(line)
    return errors


def test_every_page_with_python_has_snippets_here():
    # the pages whose Python this file checks: a change to the fence regex cannot empty it
    assert len(SNIPPETS) >= 12 and "docs/mujoco.md[1]" in SNIPPETS and "README.md[0]" in SNIPPETS
    assert set(NOT_YET) <= set(SNIPPETS)


@pytest.mark.parametrize("snippet_id", [
    pytest.param(s, marks=pytest.mark.xfail(reason=NOT_YET[s], strict=True)) if s in NOT_YET
    else s for s in SNIPPETS])
def test_snippet_type_checks(snippet_id, mypy_errors):
    assert mypy_errors.get(_file_name(snippet_id), []) == []


def test_mypy_does_report_errors_in_a_snippet(tmp_path):
    # the check above is not vacuous: a misspelt attribute and a wrong operand are reported
    pytest.importorskip("mypy")
    (tmp_path / "bad.py").write_text(
        "import neurocore as nc\n"
        "nc.robots.load('ur5').n_jointz\n"
        "nc.MujocoArm.from_file('arm.xml') + 1\n")
    done = subprocess.run([sys.executable, "-m", "mypy", "--no-incremental", "--cache-dir",
                           str(tmp_path / ".cache"), "bad.py"], cwd=tmp_path,
                          capture_output=True, text=True, timeout=600)
    assert [line.split(":")[1] for line in done.stdout.splitlines() if ": error:" in line] \
        == ["2", "3"], done.stdout
