"""Building from source: the CMake project takes Eigen from the cmeel-eigen build requirement
when the system has none (how `pip install .` works off Debian), and the C++ install line of
docs/install.md needs no GoogleTest. Each configures the project in a temporary folder; the
first also compiles one translation unit."""

import importlib.metadata
import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
CMAKE = shutil.which("cmake")

pytestmark = [
    pytest.mark.skipif(
        not CMAKE or not shutil.which("ninja"), reason="needs cmake and ninja on PATH"
    ),
    # the sanitizer run re-runs this suite against the sanitized extension; these tests run
    # CMake and the compiler, no extension code, and ASan preloaded into them only slows them
    pytest.mark.skipif("ASAN_OPTIONS" in os.environ, reason="not a sanitizer test"),
]

# Every system prefix: /usr (Debian's /usr/share/eigen3/cmake), /usr/local, and / (with
# merged /usr, /lib/x86_64-linux-gnu/cmake is /usr/lib/... under another prefix).
HIDE_SYSTEM = "-DCMAKE_IGNORE_PREFIX_PATH=/usr;/usr/local;/"


def _env():
    env = dict(os.environ)
    for var in ("CMAKE_PREFIX_PATH", "Eigen3_DIR", "Eigen3_ROOT", "EIGEN3_ROOT", "GTest_DIR"):
        env.pop(var, None)
    env.pop("LD_PRELOAD", None)
    return env


def _run(*args, cwd=ROOT):
    proc = subprocess.run(
        args, cwd=cwd, env=_env(), capture_output=True, text=True, check=False, timeout=600
    )
    assert proc.returncode == 0, f"{' '.join(map(str, args))}\n{proc.stdout}\n{proc.stderr}"
    return proc.stdout


def _cache(build: Path) -> dict:
    entries = {}
    for line in (build / "CMakeCache.txt").read_text().splitlines():
        m = re.match(r"([^#/][^:=]*):[A-Z]+=(.*)", line)
        if m:
            entries[m.group(1)] = m.group(2)
    return entries


def _cmake_supports_ignore_prefix_path():
    out = subprocess.run([CMAKE, "--version"], capture_output=True, text=True).stdout
    major, minor = map(int, re.search(r"(\d+)\.(\d+)", out).groups())
    return (major, minor) >= (3, 23)


def test_eigen_from_cmeel_when_the_system_has_none(tmp_path):
    try:
        prefix = Path(importlib.metadata.distribution("cmeel-eigen").locate_file("cmeel.prefix"))
    except importlib.metadata.PackageNotFoundError:
        pytest.skip("cmeel-eigen is not installed (a build requirement; `make` installs it)")
    if not _cmake_supports_ignore_prefix_path():
        pytest.skip("CMAKE_IGNORE_PREFIX_PATH needs CMake >= 3.23")
    build = tmp_path / "build"
    out = _run(
        CMAKE, "-S", ROOT, "-B", build, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
        "-DNEUROCORE_BUILD_TESTS=OFF", "-DNEUROCORE_BUILD_PYTHON=OFF",
        "-DCMAKE_EXPORT_COMPILE_COMMANDS=ON", f"-DPython_EXECUTABLE={sys.executable}",
        HIDE_SYSTEM,
    )
    eigen_dir = Path(_cache(build)["Eigen3_DIR"])
    assert eigen_dir == prefix / "share" / "eigen3" / "cmake", out
    assert "neurocore: Eigen 3.4" in out

    # compile one translation unit that uses Eigen (the arm model, ~2 s) with cmeel's headers
    commands = json.loads((build / "compile_commands.json").read_text())
    arm = next(c for c in commands if c["file"].endswith("cpp/src/two_link_arm.cpp"))
    assert str(prefix / "include" / "eigen3") in arm["command"]
    assert "/usr/include/eigen3" not in arm["command"]
    # ninja names objects relative to the build folder; the output field may be absolute
    target = os.path.relpath(build / arm["output"], build)
    _run(CMAKE, "--build", build, "--target", target)
    assert (build / target).is_file()


def test_docs_install_line_needs_no_googletest(tmp_path):
    readme = (ROOT / "docs" / "install.md").read_text()
    block = next(
        b for b in re.findall(r"```sh\n(.*?)```", readme, flags=re.S) if "cmake --install" in b
    )
    configure = block.splitlines()[0].split()
    assert configure[:5] == ["cmake", "-S", ".", "-B", "build/release"], block
    build = tmp_path / "build"
    _run(
        CMAKE, *configure[1:4], build, *configure[5:],
        "-DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON", "-DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON",
    )
    assert _cache(build)["NEUROCORE_BUILD_TESTS"] == "OFF"


def test_every_pip_build_has_robotarm_and_runs_it_with_the_robots_extra():
    # RobotArm is compiled in every pip build (a build that cannot find Pinocchio fails rather
    # than dropping it), against the libpinocchio range the robots extra installs to run it
    try:
        import tomllib
    except ModuleNotFoundError:  # Python < 3.11
        import tomli as tomllib

    project = tomllib.loads((ROOT / "pyproject.toml").read_text())
    requires = project["build-system"]["requires"]
    runtime = project["project"]["optional-dependencies"]["robots"]
    pin = [r for r in requires if r.startswith("libpinocchio")]
    assert pin and pin[0] in runtime, (requires, runtime)
    assert "cmeel-urdfdom-headers" in requires
    defines = project["tool"]["scikit-build"]["cmake"]["define"]
    assert defines["NEUROCORE_WITH_PINOCCHIO"] == "ON"


def test_every_pip_build_has_mujocoarm_against_the_mujoco_the_extra_installs():
    # MujocoArm likewise: mujoco-core (libmujoco and its headers) is a build requirement, and the
    # mujoco extra installs the same minor version, which libmujoco's soname names
    try:
        import tomllib
    except ModuleNotFoundError:  # Python < 3.11
        import tomli as tomllib

    project = tomllib.loads((ROOT / "pyproject.toml").read_text())
    requires = project["build-system"]["requires"]
    runtime = project["project"]["optional-dependencies"]["mujoco"]
    built = [r for r in requires if r.startswith("mujoco-core")]
    assert len(built) == 1 and runtime == built, (requires, runtime)
    # not PyPI's `mujoco`, which adds MuJoCo's viewer (mujoco-studio, websockets, glfw,
    # pyopengl) to mujoco-core's library: the plant runs on the library alone
    assert not [r for r in runtime if r.split(">")[0].split("=")[0].strip() == "mujoco"]
    defines = project["tool"]["scikit-build"]["cmake"]["define"]
    assert defines["NEUROCORE_WITH_MUJOCO"] == "ON"


@pytest.mark.parametrize(
    "value, mode",
    [("auto", "AUTO"), ("ON", "ON"), ("yes", "ON"), ("OFF", "OFF"), ("0", "OFF"), ("maybe", None)],
)
def test_the_optional_components_read_auto_on_off_in_one_way(tmp_path, value, mode):
    # NEUROCORE_WITH_PINOCCHIO and NEUROCORE_WITH_MUJOCO both go through this one function
    # (cmake/NeurocoreTristate.cmake): CMake's boolean spellings map to ON or OFF, anything
    # else fails the configure naming the option and the value
    for name in ("NeurocorePinocchio.cmake", "NeurocoreMujoco.cmake"):
        assert "neurocore_tristate_option(" in (ROOT / "cmake" / name).read_text()
    src = tmp_path / "src"
    src.mkdir()
    (src / "CMakeLists.txt").write_text(
        "cmake_minimum_required(VERSION 3.18)\nproject(t LANGUAGES NONE)\n"
        f'include("{ROOT / "cmake" / "NeurocoreTristate.cmake"}")\n'
        'neurocore_tristate_option(NC_TEST_OPTION "a test option" mode)\n'
        'message(STATUS "mode=[${mode}]")\n')
    proc = subprocess.run([CMAKE, "-S", str(src), "-B", str(tmp_path / "b"),
                           f"-DNC_TEST_OPTION={value}"],
                          env=_env(), capture_output=True, text=True, check=False, timeout=120)
    if mode is None:
        assert proc.returncode != 0
        assert f"NC_TEST_OPTION must be AUTO, ON or OFF, got '{value}'" in proc.stderr
    else:
        assert proc.returncode == 0, proc.stderr
        assert f"mode=[{mode}]" in proc.stdout


def test_cibuildwheel_repairs_with_the_exclude_list_make_wheel_uses():
    # make wheel (tested by make wheel-check) and cibuildwheel's repair both leave Pinocchio's
    # and MuJoCo's libraries to their own wheels; one list, the same in both places
    try:
        import tomllib
    except ModuleNotFoundError:  # Python < 3.11
        import tomli as tomllib
    makefile = (ROOT / "Makefile").read_text()
    listed = re.search(r"^WHEEL_EXCLUDE := (.*?)(?<!\\)$", makefile, flags=re.M | re.S).group(1)
    make_list = listed.replace("\\\n", " ").split()
    command = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["cibuildwheel"][
        "repair-wheel-command"]
    assert re.findall(r"--exclude '([^']+)'", command) == make_list
    assert {"libpinocchio_*.so*", "libmujoco.so*"} <= set(make_list)
