"""The README's Python quick start runs as written and prints what it says."""

import re
from pathlib import Path

from reproduction_runs import all_runs

from neurocore import reproduce

README = Path(__file__).resolve().parents[2] / "README.md"


def test_quick_start_runs(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # it saves a figure
    blocks = re.findall(r"```python\n(.*?)```", README.read_text(), flags=re.S)
    assert blocks, "README has no python block"
    namespace = {}
    exec(compile(blocks[0], "README.md", "exec"), namespace)  # noqa: S102
    out = capsys.readouterr().out
    assert "ArmParams.m1 must be positive and finite, got -1" in out
    rms = float(out.splitlines()[0])
    assert rms < 0.01  # the README says 0.0054 rad
    r = namespace["r"]
    assert r.q.shape[1:] == (2,) and r.W.shape[1:] == (2, 2)
    assert r.scenario.controller.safety.torque_limit.tolist() == [50.0, 30.0]
    assert r.scenario.controller.identifier.leakage == 0.01
    assert (tmp_path / "hybrid.png").exists()


def test_sweep_example_runs(capsys):
    blocks = re.findall(r"```python\n(.*?)```", README.read_text(), flags=re.S)
    sweep_block = next(b for b in blocks if "nc.sweep" in b)
    exec(compile(sweep_block, "README.md", "exec"), {})  # noqa: S102
    assert 0 < float(capsys.readouterr().out) < 0.01  # the README says 0.0056 rad


def test_real_time_example_is_the_compiled_one():
    # the README quotes examples/minimal_loop.cpp, which the C++ build compiles
    block = re.search(r"```cpp\n// examples/minimal_loop.cpp\n(.*?)```", README.read_text(), re.S)
    source = (README.parent / "examples" / "minimal_loop.cpp").read_text()
    assert block and block.group(1) == source.split("\n", 1)[1]


def test_n_joint_example_is_the_compiled_one():
    # the README quotes examples/simulate_6dof.cpp, which the C++ build compiles
    block = re.search(r"```cpp\n// examples/simulate_6dof.cpp\n(.*?)```", README.read_text(), re.S)
    source = (README.parent / "examples" / "simulate_6dof.cpp").read_text()
    assert block and block.group(1) == source.split("\n", 1)[1]


def test_readme_claims_table_is_what_reproduce_measures():
    """Every verdict of `neurocore reproduce` stands in the README as report.md prints it: a
    table row whose cells are the claim, what it measures, its value (with the digits that
    separate it from the threshold), what it needs and the verdict. The runs are the
    reproduction's own, shared with test_claims and test_reproduce."""
    rows = {cells[0]: cells for cells in (
        [c.strip() for c in line.strip("|").split("|")]
        for line in README.read_text().splitlines() if line.startswith("| "))}
    cell = {"yes": "yes", "no": "**no**", "not shown": "**not shown**"}
    for v, _, _ in reproduce.verdicts(all_runs()):
        assert v.claim in rows, v.claim
        cells = rows[v.claim]
        assert cells[2] == v.value_text, (v.claim, cells[2])
        assert cells[4] == cell[v.outcome], v.claim
