"""`import neurocore` and `neurocore --help` load no heavy module: matplotlib, pandas, tqdm, SciPy,
Dask and the studies load on first use (a property of the import, not a timing)."""

import json
import subprocess
import sys

import pytest

HEAVY = ("matplotlib", "pandas", "tqdm", "scipy", "dask", "distributed", "xarray",
         "neurocore.studies", "neurocore.plotting",
         # the optional plants: their extension modules link Pinocchio and MuJoCo
         "neurocore._robot", "neurocore._mujoco", "pinocchio", "mujoco",
         # the Gymnasium environment (neurocore.gym, the gym extra): imported only when used
         "neurocore.gym", "gymnasium")


def loaded_after(code: str):
    probe = code + "\nimport json, sys\nprint(json.dumps(sorted(sys.modules)))"
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                         check=True).stdout
    return set(json.loads(out.splitlines()[-1]))


def heavy_in(modules):
    return sorted(m for m in modules if any(m == h or m.startswith(h + ".") for h in HEAVY))


def test_import_neurocore_loads_no_heavy_module():
    modules = loaded_after("import neurocore")
    assert "neurocore._core" in modules
    assert heavy_in(modules) == []


def test_listing_the_lazy_names_loads_no_plant():
    # dir(nc) lists RobotArm and MujocoArm, and nc.robots / nc.mujoco are the light modules:
    # none of that loads Pinocchio or MuJoCo, only the first use of a class does
    modules = loaded_after("import neurocore as nc\n"
                           "assert {'MujocoArm', 'RobotArm', 'mujoco', 'robots'} <= set(dir(nc))\n"
                           "nc.robots, nc.mujoco")
    assert {"neurocore.robots", "neurocore.mujoco"} <= modules
    assert heavy_in(modules) == []


def test_the_cli_parser_and_help_load_no_heavy_module():
    modules = loaded_after(
        "import contextlib, io\n"
        "from neurocore import cli\n"
        "cli.build_parser()\n"
        "with contextlib.redirect_stdout(io.StringIO()):\n"
        "    try:\n"
        "        cli.main(['--help'])\n"
        "    except SystemExit:\n"
        "        pass\n")
    assert heavy_in(modules) == []


def test_what_is_deferred_still_loads_on_first_use():
    modules = loaded_after("import neurocore as nc\n"
                           "nc.sweep([nc.Scenario.paper('pd', duration=0.01)], progress=True)")
    assert "tqdm" in modules


@pytest.mark.parametrize("code", ["import neurocore.robots", "import neurocore.sweeps",
                                  "import neurocore.data", "import neurocore.report"])
def test_the_light_modules_stay_light(code):
    assert heavy_in(loaded_after(code)) == []
