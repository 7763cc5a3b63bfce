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


@pytest.mark.skipif(importlib.util.find_spec("mypy") is None, reason="mypy is not installed")
def test_the_optional_classes_have_their_stub_types_not_any(tmp_path):
    # nc.MujocoArm, nc.RobotArm and robots.load() resolve to the classes of _mujoco.pyi and
    # _robot.pyi (a module __getattr__ alone would make them Any), so mypy catches a misspelt
    # method on them
    import subprocess

    script = tmp_path / "user.py"
    script.write_text(
        "import neurocore as nc\n"
        "reveal_type(nc.MujocoArm)\n"
        "reveal_type(nc.robots.load('ur5'))\n"
        "reveal_type(nc.robots.load('ur5', engine='mujoco'))\n"
        "reveal_type(nc.mujoco.load('two_link'))\n"
        "reveal_type(nc.MujocoArmConfig().integrator)\n"
        "nc.MujocoArm.from_fille('arm.xml')\n")
    done = subprocess.run([sys.executable, "-m", "mypy", "--no-incremental", "--cache-dir",
                           str(tmp_path / "cache"), str(script)], capture_output=True, text=True)
    revealed = [line.split("Revealed type is ")[1] for line in done.stdout.splitlines()
                if "Revealed type is" in line]
    assert len(revealed) == 5 and "Any" not in "".join(revealed[1:]), done.stdout
    assert revealed[0].endswith('-> neurocore._mujoco.MujocoArm"'), done.stdout
    assert revealed[1:4] == ['"neurocore._robot.RobotArm"', '"neurocore._mujoco.MujocoArm"',
                             '"neurocore._mujoco.MujocoArm"']
    assert revealed[4] == '"neurocore._mujoco.MujocoIntegrator"'
    errors = [line for line in done.stdout.splitlines() if ": error:" in line]
    assert len(errors) == 1 and "from_fille" in errors[0], done.stdout
