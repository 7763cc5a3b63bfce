"""The README's Python quick start runs as written and prints what it says."""

import re
from pathlib import Path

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
