"""SimResult out to pandas and xarray, to a pickle-free file and back; its repr."""

import sys
import zipfile

import numpy as np
import pytest

import neurocore as nc
from neurocore import data


@pytest.fixture(scope="module")
def result():
    s = nc.Scenario.paper("pd", duration=0.3, settle_time=0.1, seed=5,
                          noise_std_q=[1e-3, 1e-3],
                          reference=nc.SampledReference([0.0, 1.0], [[0.0, 0.0], [1.0, 0.5]]))
    return nc.simulate(s)


def test_to_pandas_is_time_indexed_with_labelled_columns(result):
    pd = pytest.importorskip("pandas")
    df = result.to_pandas()
    assert isinstance(df, pd.DataFrame) and df.index.name == "t" and len(df) == len(result.t)
    np.testing.assert_array_equal(df.index, result.t)
    expected = [f"{n}_{j}" for n in ("q", "qd", "q_ref", "qd_ref", "tau", "u1", "u2", "xhat",
                                     "qbar") for j in (1, 2)]
    expected += ["W_1_1", "W_1_2", "W_2_1", "W_2_2", "s", "status"]
    assert list(df.columns) == expected
    np.testing.assert_array_equal(df["q_2"], result.q[:, 1])
    np.testing.assert_array_equal(df["tau_1"], result.tau[:, 0])
    np.testing.assert_array_equal(df["W_1_2"], result.W[:, 0, 1])
    np.testing.assert_array_equal(df["W_2_1"], result.W[:, 1, 0])
    np.testing.assert_array_equal(df["status"], result.status)


def test_to_xarray_has_time_joint_and_row_col(result):
    xr = pytest.importorskip("xarray")
    ds = result.to_xarray()
    assert isinstance(ds, xr.Dataset)
    assert ds["q"].dims == ("time", "joint") and ds["W"].dims == ("time", "row", "col")
    assert ds["s"].dims == ("time",)
    assert ds["joint"].values.tolist() == [1, 2]
    np.testing.assert_array_equal(ds["time"], result.t)
    np.testing.assert_array_equal(ds["W"].sel(row=1, col=2), result.W[:, 0, 1])
    np.testing.assert_array_equal(ds["qd"].sel(joint=2), result.qd[:, 1])
    assert ds.attrs["ticks"] == result.ticks


def test_without_xarray_the_error_names_it(result, monkeypatch):
    monkeypatch.setitem(sys.modules, "xarray", None)
    with pytest.raises(ImportError, match=r"needs xarray: pip install \"\.\[data\]\""):
        result.to_xarray()


def test_save_and_load_give_an_equal_result(result, tmp_path):
    path = result.save(tmp_path / "run")
    assert path == tmp_path / "run.npz" and path.exists()
    back = nc.load_result(path)
    for name in data.ARRAYS:
        np.testing.assert_array_equal(getattr(back, name), getattr(result, name))
        assert getattr(back, name).dtype == getattr(result, name).dtype
    assert back.scenario == result.scenario
    assert back.metrics() == result.metrics()
    assert (back.ticks, back.diverged, back.torque_variation, back.sign_changes,
            back.flag_ticks, back.wall_seconds) == (
        result.ticks, result.diverged, result.torque_variation, result.sign_changes,
        result.flag_ticks, result.wall_seconds)


def test_the_file_holds_no_pickle(result, tmp_path):
    path = result.save(tmp_path / "run.npz")
    with np.load(path, allow_pickle=False) as f:  # would raise on an object array
        assert all(f[name].dtype != object for name in f.files)
        assert "[sim]" in str(f["scenario"])  # the scenario, as TOML text
    with zipfile.ZipFile(path) as z:
        assert all(name.endswith(".npy") for name in z.namelist())


def test_load_refuses_what_is_no_result_file(tmp_path):
    np.savez(tmp_path / "other.npz", q=np.zeros(3))
    with pytest.raises(ValueError, match="not a neurocore result file"):
        nc.load_result(tmp_path / "other.npz")


def test_repr_is_a_short_summary(result):
    text = repr(result)
    assert len(text) < 200, text
    assert f"{len(result.t)} samples" in text and "PDConfig" in text
    assert "diverged=False" in text
    assert f"rms_tracking_error={result.metrics()['rms_tracking_error']:.3g} rad" in text


def test_load_refuses_a_result_file_with_arrays_missing(result, tmp_path):
    path = result.save(tmp_path / "run.npz")
    with np.load(path, allow_pickle=False) as f:
        kept = {name: f[name] for name in f.files if name != "W"}
    np.savez(tmp_path / "cut.npz", **kept)
    with pytest.raises(ValueError, match="missing W"):
        nc.load_result(tmp_path / "cut.npz")
