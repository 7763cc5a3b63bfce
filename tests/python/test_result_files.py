"""Result files from outside: load_result refuses (ValueError) whatever is not a result file that
SimResult.save wrote, checking each array's header before its data is read; save() writes
atomically and never writes to a device."""

import io
import os
import zipfile
import zlib

import numpy as np
import pytest

import neurocore as nc
from neurocore import data


@pytest.fixture(scope="module")
def saved(tmp_path_factory):
    result = nc.simulate(nc.Scenario.paper("hybrid", duration=0.05, log_every=5))
    path = result.save(tmp_path_factory.mktemp("saved") / "run.npz")
    return result, path


def members(path):
    with np.load(path, allow_pickle=False) as f:
        return {name: f[name] for name in f.files}


def write_raw(path, out, **edits):
    """The archive at ``path`` with each member's .npy bytes passed through ``edits[name]``
    (bytes -> bytes), the others as np.save writes them, saved to ``out``."""
    with zipfile.ZipFile(out, "w") as z:
        for name, value in members(path).items():
            buffer = io.BytesIO()
            np.save(buffer, value)
            z.writestr(f"{name}.npy", edits.get(name, lambda raw: raw)(buffer.getvalue()))
    return out


def rewrite(path, out, **changes):
    """The archive at ``path`` with members replaced (None: removed), saved to ``out``."""
    values = members(path)
    for name, value in changes.items():
        if value is None:
            values.pop(name)
        else:
            values[name] = value
    np.savez(out, **values)
    return out


def test_the_saved_file_loads_back_equal(saved):
    result, path = saved
    again = nc.load_result(path)
    np.testing.assert_array_equal(again.tau, result.tau)
    assert again.scenario == result.scenario and again.metrics() == result.metrics()


@pytest.mark.parametrize("change, match", [
    (dict(tau=lambda v: np.zeros((len(v), 3))), r"tau has shape \(\d+, 3\), expected \(\d+, 2\)"),
    (dict(tau=lambda v: v.astype(complex)), "tau has dtype complex128"),
    (dict(q=lambda v: v.astype(np.float32)), None),  # float32 is a float: loads
    (dict(tau=lambda v: np.where(np.arange(len(v))[:, None] == 1, np.nan, v)), "tau holds NaN"),
    (dict(t=lambda v: v[::-1].copy()), "t is not increasing"),
    (dict(ticks=lambda v: np.array(-5)), "ticks = -5"),
    (dict(ticks=lambda v: np.array(10**9)), "ticks = 1000000000"),
    (dict(ticks=lambda v: np.array(1.5)), "ticks has dtype float64"),
    (dict(status=lambda v: v.astype(object)), "status"),
    (dict(W=lambda v: v[:, :1]), "W has shape"),
    (dict(t=lambda v: np.arange(10**4, dtype=float)), "more than the scenario logs"),
    (dict(sign_changes=lambda v: np.array([-1, 0])), "sign_changes"),
    (dict(torque_variation=lambda v: np.array(np.inf)), "torque_variation = inf"),
    (dict(flag_ticks=lambda v: np.array('{"torque_limited": -3}')), "flag_ticks"),
    (dict(flag_ticks=lambda v: np.array("[" * 100000 + "]" * 100000)), "flag_ticks|readable"),
    (dict(flag_ticks=lambda v: np.array("{not json")), "readable"),
    (dict(scenario=lambda v: np.array("x = " + "[" * 5000 + "]" * 5000)), "readable|unknown key"),
    (dict(scenario=lambda v: np.array("[sim]\nduration = 'long'\n")), "SimConfig.duration"),
    (dict(format=lambda v: np.array("neurocore.SimResult/0")), "not a neurocore result file"),
    (dict(W=None), "missing W"),
    (dict(ticks=None), "missing ticks"),
])
def test_load_refuses_a_tampered_member(saved, tmp_path, change, match):
    _, path = saved
    values = members(path)
    changed = {name: make(values[name]) if make else None for name, make in change.items()}
    bad = rewrite(path, tmp_path / "bad.npz", **changed)
    if match is None:
        nc.load_result(bad)
        return
    with pytest.raises((ValueError, TypeError), match=match) as caught:
        nc.load_result(bad)
    assert isinstance(caught.value, ValueError) or "settle_time" in str(caught.value) \
        or "SimConfig" in str(caught.value)


def test_load_refuses_a_bad_zip_and_a_truncated_file(saved, tmp_path):
    _, path = saved
    (tmp_path / "text.npz").write_text("not a zip at all")
    with pytest.raises(ValueError, match="not a neurocore result file"):
        nc.load_result(tmp_path / "text.npz")
    whole = path.read_bytes()
    for cut in (len(whole) // 2, len(whole) - 30, 100):
        (tmp_path / "cut.npz").write_bytes(whole[:cut])
        with pytest.raises(ValueError):
            nc.load_result(tmp_path / "cut.npz")
    np.save(tmp_path / "bare.npy", np.zeros(3))
    with pytest.raises(ValueError, match="not a zip archive"):
        nc.load_result(tmp_path / "bare.npy")


def test_a_zip_bomb_is_refused_from_its_header(saved, tmp_path, monkeypatch):
    """A deflated member that declares far more than it stores is refused before it is read:
    the header check runs first, and np.load never sees the data."""
    _, path = saved
    values = members(path)
    bomb = tmp_path / "bomb.npz"
    n = 10**6  # 16 MB of zeros that deflate to ~16 kB (a real bomb declares gigabytes)
    with zipfile.ZipFile(bomb, "w", compression=zipfile.ZIP_DEFLATED) as z:
        for name, value in values.items():
            buffer = io.BytesIO()
            np.save(buffer, np.zeros((n, 2)) if name == "tau" else value)
            z.writestr(f"{name}.npy", buffer.getvalue())
    read = []
    original = np.lib.npyio.NpzFile.__getitem__
    monkeypatch.setattr(np.lib.npyio.NpzFile, "__getitem__",
                        lambda self, key: read.append(key) or original(self, key))
    with pytest.raises(ValueError, match="tau declares"):
        nc.load_result(bomb)
    assert "tau" not in read


def test_a_member_whose_header_lies_about_its_size_is_refused(saved, tmp_path):
    _, path = saved
    liar = write_raw(path, tmp_path / "liar.npz", q=lambda raw: raw[:-8])  # 8 bytes short
    with pytest.raises(ValueError, match="q declares"):
        nc.load_result(liar)


@pytest.mark.parametrize("header", [
    "{'descr': '<U1', 'fortran_order': False, 'shape': (",  # unclosed: tokenize.TokenError
    "{'descr': '<U1', 'fortran_order': False, 'shape': ()} )",  # unbalanced: SyntaxError
    "not a dict at all",
])
def test_a_member_whose_header_text_is_garbage_is_refused(saved, tmp_path, header):
    # the member's header is NumPy's to parse; whatever its parser raises on a tampered header
    # (found by fuzz_api: a TokenError escaped load_result) is the file's fault: ValueError
    _, path = saved
    text = header.encode("latin1")
    text += b" " * (-(10 + len(text) + 1) % 64) + b"\n"  # padded as NumPy pads a header
    broken = write_raw(path, tmp_path / "broken.npz", scenario=lambda raw: (
        b"\x93NUMPY\x01\x00" + len(text).to_bytes(2, "little") + text))
    with pytest.raises(ValueError, match="scenario has an unreadable .npy header"):
        nc.load_result(broken)


def test_save_is_atomic_a_failed_write_leaves_the_old_file(saved, tmp_path, monkeypatch):
    result, _ = saved
    path = result.save(tmp_path / "run.npz")
    before = path.read_bytes()

    def full_disk(f, **members):
        f.write(b"PK\x03\x04 half a file")
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(data.np, "savez", full_disk)
    with pytest.raises(OSError, match="No space left"):
        result.save(path)
    assert path.read_bytes() == before  # the old file, whole
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run.npz"]  # no temporary left
    with pytest.raises(OSError):
        result.save(tmp_path / "new.npz")
    assert not (tmp_path / "new.npz").exists()


def test_save_gives_the_file_the_usual_permissions(saved, tmp_path):
    result, _ = saved
    path = result.save(tmp_path / "run")
    assert path.name == "run.npz"
    mask = os.umask(0)
    os.umask(mask)
    assert path.stat().st_mode & 0o777 == 0o666 & ~mask


@pytest.mark.skipif(not os.path.exists("/dev/full"), reason="no /dev/full here")
def test_save_to_a_device_is_refused_and_creates_nothing(saved):
    result, _ = saved
    with pytest.raises(ValueError, match="not a regular file"):
        result.save("/dev/full")
    assert not os.path.exists("/dev/full.npz")


def test_save_into_a_folder_name_is_refused(saved, tmp_path):
    result, _ = saved
    (tmp_path / "run.npz").mkdir()
    with pytest.raises(ValueError, match="not a regular file"):
        result.save(tmp_path / "run.npz")


def test_zlib_errors_are_value_errors(saved, tmp_path):
    _, path = saved
    values = members(path)
    broken = tmp_path / "broken.npz"
    with zipfile.ZipFile(broken, "w", compression=zipfile.ZIP_DEFLATED) as z:
        for name, value in values.items():
            buffer = io.BytesIO()
            np.save(buffer, value)
            z.writestr(f"{name}.npy", buffer.getvalue())
    raw = bytearray(broken.read_bytes())
    at = raw.index(b"tau.npy") + 40  # inside tau's deflated data
    raw[at:at + 16] = os.urandom(16)
    broken.write_bytes(bytes(raw))
    with pytest.raises(ValueError):
        nc.load_result(broken)
    assert zlib  # the error type this test is about
