"""Every Python example runs (short durations, in a temporary folder) and does what it says."""

import json
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import neurocore as nc

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "python"


def run(script, *args, cwd):
    proc = subprocess.run([sys.executable, str(EXAMPLES / script), *map(str, args)], cwd=cwd,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    return proc.stdout


def test_every_example_has_a_test():
    tested = set(re.findall(r'run\("(\w+\.py)"', Path(__file__).read_text()))
    assert {p.name for p in EXAMPLES.glob("*.py")} == tested


def test_first_simulation(tmp_path):
    out = run("first_simulation.py", "--duration", 1.0, "--out", tmp_path, cwd=tmp_path)
    result = nc.load_result(tmp_path / "first_simulation.npz")
    assert result.scenario == nc.Scenario.paper("hybrid", duration=1.0, settle_time=0.5)
    rms = result.metrics()["rms_tracking_error"]
    assert f"rms tracking error after 0.5 s: {rms:.4g} rad" in out
    assert (tmp_path / "first_simulation.png").read_bytes()[:4] == b"\x89PNG"


def test_custom_scenario_from_the_toml_beside_it(tmp_path):
    pytest.importorskip("pandas")
    out = run("custom_scenario.py", "--duration", 0.5, "--out", tmp_path, cwd=tmp_path)
    shipped = nc.Scenario.from_toml(EXAMPLES / "custom_scenario.toml")
    ran = nc.Scenario.from_toml(tmp_path / "heavy_noisy.toml")
    assert ran.sim.duration == 0.5 and ran.arm.m_load == 0.5 and ran.sim.seed == 7
    assert ran.controller == shipped.controller and ran.sim.disturbance == shipped.sim.disturbance
    printed = json.loads(out.splitlines()[1])
    assert printed["rms_tracking_error"] == nc.simulate(ran).metrics()["rms_tracking_error"]
    csv = np.genfromtxt(tmp_path / "heavy_noisy.csv", delimiter=",", names=True)
    assert len(csv) == len(nc.simulate(ran).t) and "W_1_2" in csv.dtype.names


def test_sweep_dataframe(tmp_path):
    pd = pytest.importorskip("pandas")
    out = run("sweep_dataframe.py", "--duration", 0.5, "--replicates", 2, "--out", tmp_path,
              cwd=tmp_path)
    df = pd.read_csv(tmp_path / "sweep.csv")
    assert len(df) == 6 and df["seed"].nunique() == 2  # the same two seeds for each payload
    assert sorted(df["arm.m_load"].unique()) == [0.0, 0.5, 1.0]
    assert "wrote" in out and "(6 runs, 2 seeds)" in out
    means = df.groupby("arm.m_load")["rms_tracking_error"].mean()
    for m_load, mean in means.items():
        assert f"m_load {m_load:.1f} kg: rms tracking error {mean:.4g} rad" in out, out


def test_per_tick_control_matches_the_cpp_loop(tmp_path):
    out = run("per_tick_control.py", "--duration", 0.2, cwd=tmp_path)
    found = re.findall(r"(step_into|step_buffer): 2000 ticks, .* simulate\(\): (\S+) rad", out)
    assert [m for m, _ in found] == ["step_into", "step_buffer"], out
    assert all(float(d) <= 1e-12 for _, d in found), out


def test_mujoco_tick_by_tick_matches_the_cpp_loop(tmp_path):
    pytest.importorskip("mujoco")
    from neurocore import mujoco as ncm

    out = run("mujoco_tick_by_tick.py", "--duration", 0.2, cwd=tmp_path)
    assert re.search(r"python loop: 2000 ticks, \S+ us a tick", out), out
    try:
        ncm._extension()
    except ncm.MujocoSupportUnavailable:
        assert "no in-C++ comparison" in out, out
        return
    assert re.search(r"c\+\+ loop: 2000 ticks, \S+ us a tick", out), out
    diff = float(re.search(r"max abs difference python - c\+\+: (\S+) rad", out).group(1))
    assert diff <= 1e-12, out


def test_numpy_plant_loop(tmp_path):
    """A controller driving a plant that is not neurocore's: PD's steady-state error on the
    loaded joints is the closed form -g0 / kp, and the hybrid tracks the paper's sinusoid."""
    out = run("numpy_plant_loop.py", "--duration", 10.0, cwd=tmp_path)
    lists = re.search(r"error: \[(.*)\] rad, predicted -g0/kp: \[(.*)\] rad", out)
    measured, predicted = (np.array(json.loads(f"[{g}]")) for g in lists.groups())
    np.testing.assert_allclose(measured, predicted, rtol=1e-3)
    assert np.all(np.abs(predicted) > 1e-2)  # the load is felt: the check is not 0 == 0
    rms = float(re.search(r"hybrid rms tracking error over the second half: (\S+) rad",
                          out).group(1))
    assert rms < 0.02  # the paper's hybrid on its own arm: about 2e-3 rad after 5 s
    assert re.search(r"controller call: \d+\.\d+ us a tick", out)


def test_gym_policy_eval_gets_the_benchmarks_numbers_back(tmp_path):
    """The hybrid and PD + gravity as zero-residual policies under every benchmark condition an
    environment runs (all but the real actuator, neurocore.gym.env_conditions): the
    environment's RMS error is the benchmark's (SimResult.metrics of the same scenario), and
    the policies and conditions differ."""
    pytest.importorskip("gymnasium", reason="Gymnasium is not installed (the gym extra)")
    from neurocore.gym import env_conditions

    conditions = env_conditions()
    out = run("gym_policy_eval.py", "--duration", 2.0, cwd=tmp_path)
    rows = re.findall(r"^(hybrid \(model-based gain rule\)|PD \+ gravity)\s+(.+?)\s+(\S+)\s+(\S+)$",
                      out, re.M)
    labels = ["hybrid (model-based gain rule)", "PD + gravity"]
    assert [(r[0], r[1]) for r in rows] == [(p, c) for p in labels
                                            for c in conditions], out
    env_rms, bench_rms = (np.array([float(r[i]) for r in rows]) for i in (2, 3))
    np.testing.assert_allclose(env_rms, bench_rms, rtol=1e-5)  # printed to 6 digits
    assert np.all(bench_rms > 0)
    by_policy = bench_rms.reshape(2, len(conditions))
    assert abs(by_policy[0, 0] - by_policy[1, 0]) > 1e-4 * bench_rms.max()
    assert len(set(by_policy[1])) == len(conditions)  # each condition its own run
