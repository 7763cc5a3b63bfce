"""What a result file names and claims is data: load_result never opens a model file the
scenario names (a robot's arm stays unbuilt until asked for), and never allocates what a member
claims before checking the claim against what the member really holds."""

import io
import os
import re
import subprocess
import sys
import textwrap
import tracemalloc
import zipfile

import numpy as np
import pytest
from robot_support import HAVE_MUJOCO, needs_robots

import neurocore as nc
from neurocore import robots


def members(path):
    with np.load(path, allow_pickle=False) as f:
        return {name: f[name] for name in f.files}


def with_scenario_text(path, out, edit):
    """The archive at ``path`` with its scenario's TOML text passed through ``edit``."""
    values = members(path)
    values["scenario"] = np.array(edit(str(values["scenario"])))
    np.savez(out, **values)
    return out


ENGINES = [pytest.param("pinocchio", marks=needs_robots),
           pytest.param("mujoco", marks=pytest.mark.skipif(not HAVE_MUJOCO,
                                                           reason="no MujocoArm here"))]


@pytest.fixture(scope="module", params=ENGINES)
def robot_result(request, tmp_path_factory):
    """A saved run of the shipped two-link robot (RobotArm or MujocoArm) and its result."""
    engine = request.param
    arm = robots.load("two_link", **({"engine": "mujoco"} if engine == "mujoco" else {}))
    result = nc.simulate(nc.Scenario.paper("pd", arm=arm, duration=0.05, log_every=5))
    path = result.save(tmp_path_factory.mktemp(engine) / "run.npz")
    return engine, result, path


def model_key(engine):
    return "mjcf" if engine == "mujoco" else "urdf"


def naming(engine, target):
    """An edit of the scenario's text: the arm names the model file ``target``."""
    return lambda text: text.replace('robot = "two_link"',
                                     f'{model_key(engine)} = "{target}"')


@pytest.mark.skipif(sys.platform == "win32", reason="FIFOs")
def test_loading_a_result_that_names_a_fifo_opens_nothing(robot_result, tmp_path):
    engine, result, path = robot_result
    fifo = tmp_path / "model.fifo"
    os.mkfifo(fifo)
    crafted = with_scenario_text(path, tmp_path / "crafted.npz", naming(engine, fifo))
    # in a subprocess: before the fix the loader opened the FIFO and blocked forever
    code = textwrap.dedent(f"""
        import json, neurocore as nc
        r = nc.load_result({str(crafted)!r})
        print(json.dumps([r.scenario_built, r.metrics()["rms_tracking_error"], repr(r),
                          r.scenario_name]))
    """)
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=60)
    assert proc.returncode == 0, proc.stderr
    built, rms, text, name = __import__("json").loads(proc.stdout)
    assert built is False and name == "pd" and "SimResult('pd'" in text
    assert rms == result.metrics()["rms_tracking_error"]
    # asked for, the scenario is built, and a FIFO is refused rather than read
    loaded = nc.load_result(crafted)
    with pytest.raises(ValueError, match=r"arm\.(urdf|mjcf): .*model\.fifo.* not a regular "):
        _ = loaded.scenario
    assert not loaded.scenario_built


def test_a_robot_result_builds_its_scenario_only_when_asked(robot_result, tmp_path):
    engine, result, path = robot_result
    model = robots.urdf_path("two_link") if engine == "pinocchio" else \
        __import__("neurocore.mujoco").mujoco.model_path()
    copied = tmp_path / model.name
    copied.write_bytes(model.read_bytes())
    crafted = with_scenario_text(path, tmp_path / "named.npz", naming(engine, copied))
    loaded = nc.load_result(crafted)
    assert not loaded.scenario_built
    assert loaded.metrics() == result.metrics()
    np.testing.assert_array_equal(loaded.q, result.q)
    loaded.plot()  # the plot's title is the scenario's name: no build for it
    assert not loaded.scenario_built
    again = loaded.save(tmp_path / "again.npz")  # the text as it was, still unbuilt
    assert not loaded.scenario_built and str(members(again)["scenario"]) == loaded.scenario_toml
    scenario = loaded.scenario  # the explicit request
    assert loaded.scenario_built and scenario.n_joints == 2
    assert type(scenario.arm).__name__ == type(result.scenario.arm).__name__
    assert scenario.controller == result.scenario.controller
    assert nc.simulate(scenario).metrics() == result.metrics()  # the same run


def test_an_unbuilt_scenario_is_still_checked_against_the_arrays(robot_result, tmp_path):
    engine, result, path = robot_result
    crafted = with_scenario_text(path, tmp_path / "q0.npz",
                                 lambda text: re.sub(r"\nq0 = \[[^\]]*\]", "\nq0 = [0.0, 0.0, 0.0]",
                                                     text))
    with pytest.raises(ValueError, match=r"scenario: sim.*q0"):
        nc.load_result(crafted)


def claiming(path, out, name, claim_bytes):
    """The archive at ``path`` whose member ``name`` (stored, 1-D float64) declares, in its
    .npy header and in the zip's central directory, ``claim_bytes`` of data, while it holds its
    real few hundred: the central directory is what zipfile trusts, the header what NumPy
    allocates for."""
    values = members(path)
    with zipfile.ZipFile(out, "w") as z:
        for member, value in values.items():
            buffer = io.BytesIO()
            np.save(buffer, value)
            raw = buffer.getvalue()
            if member == name:
                real = raw
                header = np.lib.format.header_data_from_array_1_0(value)
                header["shape"] = (claim_bytes // value.itemsize,)
                head = io.BytesIO()
                np.lib.format.write_array_header_1_0(head, header)
                raw = head.getvalue() + real[len(raw) - value.nbytes:]
                z.writestr(f"{member}.npy", raw)
                info = z.getinfo(f"{member}.npy")
                info.file_size = info.compress_size = len(head.getvalue()) + claim_bytes
            else:
                z.writestr(f"{member}.npy", raw)
    return out


@pytest.fixture(scope="module")
def paper_result(tmp_path_factory):
    result = nc.simulate(nc.Scenario.paper("pd", duration=0.05, log_every=5))
    return result, result.save(tmp_path_factory.mktemp("paper") / "run.npz")


@pytest.mark.parametrize("claim", [100 * 10**9, 3_800_000_000])
def test_a_member_claiming_gigabytes_is_a_value_error(paper_result, tmp_path, claim):
    _, path = paper_result
    crafted = claiming(path, tmp_path / "claim.npz", "t", claim)
    assert crafted.stat().st_size < 200_000
    with pytest.raises(ValueError, match=r"claim.npz: t claims .* stored bytes .* past the end"):
        nc.load_result(crafted)


def test_a_claim_is_refused_before_anything_is_allocated(paper_result, tmp_path):
    _, path = paper_result
    crafted = claiming(path, tmp_path / "claim.npz", "t", 300 * 10**6)
    tracemalloc.start()
    try:
        with pytest.raises(ValueError, match=r"claim.npz: t "):
            nc.load_result(crafted)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 20 * 10**6, f"{peak} bytes allocated for a refused claim"


def test_more_rows_than_the_scenario_logs_is_refused_from_the_header(paper_result, tmp_path):
    result, path = paper_result
    values = members(path)
    values["t"] = np.arange(2_000_000, dtype=float)  # 16 MB: far more than 0.05 s logs
    np.savez(tmp_path / "long.npz", **values)
    tracemalloc.start()
    try:
        with pytest.raises(ValueError, match=r"t has 2000000 rows, more than the scenario logs"):
            nc.load_result(tmp_path / "long.npz")
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 8 * 10**6


def test_a_compressed_member_must_hold_what_it_declares(paper_result, tmp_path):
    _, path = paper_result
    values = members(path)
    np.savez_compressed(tmp_path / "packed.npz", **values)
    loaded = nc.load_result(tmp_path / "packed.npz")  # an honest compressed file loads
    np.testing.assert_array_equal(loaded.tau, values["tau"])
    out = tmp_path / "short.npz"
    with zipfile.ZipFile(tmp_path / "packed.npz") as src, zipfile.ZipFile(out, "w") as dst:
        for info in src.infolist():
            dst.writestr(info, src.read(info))
        dst.getinfo("tau.npy").file_size += 8  # a claim beyond what inflates
    with pytest.raises(ValueError, match=r"tau declares \d+ bytes, it holds \d+"):
        nc.load_result(out)
