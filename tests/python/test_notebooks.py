"""The notebooks of docs/tutorials run as stored and show what their text says.

Each is executed by nbclient in a kernel of this test's own interpreter (a kernel spec written
for the test, its argv sys.executable, the kernel's PYTHONPATH leading with the folder this
process imports neurocore from), and what its cells print is checked: against runs made here,
and against the claims its prose makes. The stored notebooks carry no outputs (no generated
figures in git): the docs build executes them again to draw the figures on their pages."""

import json
import math
import os
import re
import sys
from pathlib import Path

import pytest
from robot_support import HAVE_DATA, HAVE_ROBOTS, WHY_NO_DATA, WHY_NOT

import neurocore as nc

ROOT = Path(__file__).resolve().parents[2]
TUTORIALS = ROOT / "docs" / "tutorials"
NOTEBOOKS = sorted(TUTORIALS.glob("*.ipynb"))
TIMEOUT = 300  # s per cell: a hung kernel fails the test instead of stalling the suite


def test_there_are_notebooks_and_they_are_stored_without_outputs():
    assert NOTEBOOKS, f"no notebook in {TUTORIALS}"
    for path in NOTEBOOKS:
        nb = json.loads(path.read_text())
        for i, cell in enumerate(nb["cells"]):
            if cell["cell_type"] == "code":
                assert cell["outputs"] == [], f"{path.name} cell {i} has outputs: clear them"
                assert cell["execution_count"] is None, f"{path.name} cell {i}: execution_count"


KERNEL = "neurocore-test"


def _install_kernel(tmp_path, monkeypatch):
    """A kernel spec named KERNEL, found first through JUPYTER_PATH: this interpreter, with the
    folder this process imports neurocore from leading its PYTHONPATH."""
    for module in ("nbclient", "ipykernel"):
        pytest.importorskip(module, reason=f'executing notebooks needs {module}: '
                                           'pip install ".[test]"')
    spec = tmp_path / "jupyter" / "kernels" / KERNEL
    spec.mkdir(parents=True)
    package_root = str(Path(nc.__file__).resolve().parents[1])
    path = os.pathsep.join([package_root] + [p for p in [os.environ.get("PYTHONPATH")] if p])
    (spec / "kernel.json").write_text(json.dumps({
        "argv": [sys.executable, "-m", "ipykernel_launcher", "-f", "{connection_file}"],
        "display_name": "neurocore test", "language": "python",
        "env": {"PYTHONPATH": path},
    }))
    monkeypatch.setenv("JUPYTER_PATH", str(tmp_path / "jupyter"))


# the cell the test appends to every notebook: which interpreter and package the kernel ran
PROBE = "import sys, neurocore\nprint(sys.executable)\nprint(neurocore.__file__)"


def _execute(path: Path, tmp_path, monkeypatch):
    _install_kernel(tmp_path, monkeypatch)
    import nbformat
    from nbclient import NotebookClient

    nb = nbformat.read(path, as_version=4)
    nb.cells.append(nbformat.v4.new_code_cell(PROBE))
    client = NotebookClient(nb, kernel_name=KERNEL, timeout=TIMEOUT,
                            resources={"metadata": {"path": str(tmp_path)}})
    client.execute()  # raises CellExecutionError, naming the cell, when one fails
    return nb


def _stdout(cell) -> str:
    return "".join(o["text"] for o in cell.outputs
                   if o["output_type"] == "stream" and o["name"] == "stdout")


def _tagged(nb, tag: str):
    cells = [c for c in nb.cells if tag in c.metadata.get("tags", [])]
    assert len(cells) == 1, f"one cell tagged {tag!r}, found {len(cells)}"
    return cells[0]


def _rows(text: str, columns: int):
    """A printed table: {first column: the other columns as floats}, from the lines after its
    heading (the line naming "RMS error [rad]")."""
    lines = text.splitlines()
    heading = next(i for i, line in enumerate(lines) if "RMS error [rad]" in line)
    rows = {}
    for line in lines[heading + 1:]:
        name, values = re.match(r"^(.+?)\s+((?:\S+\s*){%d})$" % columns, line).groups()
        rows[name.strip()] = [float(v) for v in values.split()]
    return rows


def _images(nb) -> int:
    return sum("image/png" in o.get("data", {}) for c in nb.cells if c.cell_type == "code"
               for o in c.outputs)


def check_first_hour(nb):
    # 1. the paper's hybrid run: the printed RMS error is what simulate gives in this process
    printed = _stdout(_tagged(nb, "paper-metrics"))
    rms = re.search(r"^RMS tracking error\s+(\S+) rad", printed, re.M).group(1)
    here = nc.simulate(nc.Scenario.paper("hybrid")).metrics()["rms_tracking_error"]
    assert rms == f"{here:.6g}"

    # the paper's kinds, as the prose reads them
    kinds = _rows(_stdout(_tagged(nb, "paper-kinds")), 3)
    assert list(kinds) == ["pd", "sliding", "sign", "hybrid"]
    (pd, _, _), (sliding, _, _) = kinds["pd"], kinds["sliding"]
    (sign, _, sign_variation), (hybrid, _, hybrid_variation) = kinds["sign"], kinds["hybrid"]
    assert hybrid == float(f"{here:.3g}")
    assert pd > 1.0                   # "over a radian off"
    assert 0.01 <= sliding < 0.1      # "hundredths of a radian"
    assert 0.001 <= hybrid < 0.01     # "thousandths"
    assert sign <= hybrid             # "tracks as closely"
    assert sign_variation > 1e4 * hybrid_variation  # "more than ten thousand times"

    # 2. the UR5: finite rows, the order the prose states, pd_gravity's row what simulate gives
    ur5 = _rows(_stdout(_tagged(nb, "ur5-table")), 3)
    assert list(ur5) == ["pd", "hybrid", "pd_gravity", "computed_torque", "slotine_li"]
    assert all(math.isfinite(v) for row in ur5.values() for v in row)
    rms_of = {name: row[0] for name, row in ur5.items()}
    assert min(rms_of, key=rms_of.get) == "slotine_li"  # "tracks best"
    assert rms_of["pd_gravity"] < rms_of["hybrid"] < rms_of["computed_torque"]
    robot = nc.robots.load("ur5", payload=1.0)
    errors = nc.ModelErrors(mass_scale=1.2, payload_known=False)
    pd_gravity = nc.simulate(nc.Scenario.paper("pd_gravity", arm=robot, duration=2.0,
                                               model_errors=errors)).metrics()
    assert rms_of["pd_gravity"] == float(f"{pd_gravity['rms_tracking_error']:.3g}")

    # 3. the PythonController. The gains: the rule's at omega = 10 rad/s (kp / kd = omega / 2),
    # which the text's stability bound for ki = 5 kp uses
    gains = re.search(r"kp = (\S+) N m/rad, kd = (\S+) N m s/rad",
                      _stdout(_tagged(nb, "python-gains"))).groups()
    assert float(gains[0]) / float(gains[1]) == pytest.approx(5.0, rel=1e-3)
    # With ki = 0, the built-in pd_gravity's torques (to rounding, of torques of tens of N m);
    # with the integral, finite and under a fifth of pd_gravity's RMS error ("below a fifth"),
    # at the same peak torque
    difference = float(re.search(r"pd_gravity: (\S+) N m", _stdout(_tagged(nb, "python-check")))
                       .group(1))
    assert 0.0 <= difference < 1e-9
    table = _rows(_stdout(_tagged(nb, "python-table")), 3)
    pid = table.pop("pid_gravity (Python)")
    assert table == ur5
    assert all(math.isfinite(v) for v in pid)
    assert pid[0] < rms_of["pd_gravity"] / 5
    assert abs(pid[2] - ur5["pd_gravity"][2]) <= 0.01 * ur5["pd_gravity"][2]

    # the figures inline: the overview and the two error plots
    assert _images(nb) == 3


CHECKS = {"first_hour.ipynb": check_first_hour}


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.name for p in NOTEBOOKS])
def test_notebook_runs_and_shows_what_it_says(path, tmp_path, monkeypatch):
    assert path.name in CHECKS, f"{path.name}: add the checks of what it shows to CHECKS"
    if "robots." in path.read_text() and not (HAVE_ROBOTS and HAVE_DATA):
        pytest.skip(WHY_NOT or f"needs example-robot-data's URDFs: {WHY_NO_DATA}")
    nb = _execute(path, tmp_path, monkeypatch)
    for i, cell in enumerate(nb.cells):
        for out in cell.get("outputs", []):
            # a warning, or anything else on stderr, is a fault of the notebook
            assert out["output_type"] != "stream" or out["name"] != "stderr", (i, out["text"])
    executable, package = _stdout(nb.cells[-1]).splitlines()
    assert (executable, package) == (sys.executable, nc.__file__)
    CHECKS[path.name](nb)
