"""neurocore.Status: an enum.IntFlag of the C++ status bits, read from the binding; the
binding's own enum (what the per-tick calls return) compares with it bit for bit, and the
bindings that take a Status take it."""

import math
import pickle

import numpy as np
import pytest

import neurocore as nc
from neurocore import _core
from neurocore.status import FLAGS, STATUS_FLAGS, status_counts, status_names

S = nc.Status


def test_the_intflag_mirrors_the_binding():
    assert S is not _core.Status
    assert {n: int(v) for n, v in S.__members__.items()} == \
        {n: int(v) for n, v in _core.Status.__members__.items()}
    assert STATUS_FLAGS == ("torque_limited", "measurement_fault", "identifier_fault",
                            "plant_fault", "fault_timeout") == tuple(f.name for f in FLAGS)
    assert nc.results.STATUS_FLAGS == STATUS_FLAGS


def test_flags_combine_test_and_print():
    both = S.measurement_fault | S.torque_limited
    assert both == S(3) == 3 and isinstance(both, S)
    assert both & S.measurement_fault and not both & S.plant_fault
    assert str(both) == "torque_limited|measurement_fault" and str(S.ok) == "ok"
    assert "torque_limited" in repr(S(3)) and "measurement_fault" in repr(S(3))
    assert pickle.loads(pickle.dumps(both)) == both
    for bad in (32, -1, 255):
        with pytest.raises(ValueError, match="bits that are no flag of Status"):
            S(bad)


def test_what_the_binding_returns_compares_with_the_intflag():
    ctl = nc.PDController()
    out = ctl.step([math.nan, 0.0], [0.0, 0.0], nc.ReferenceSample(), 1e-4)
    assert isinstance(out.status, _core.Status)
    assert out.status == S.measurement_fault and S.measurement_fault == out.status
    assert out.status != S.ok and out.status == 2
    assert out.status & S.measurement_fault and not out.status & S.torque_limited
    assert S.measurement_fault & out.status == 2 and (out.status | S.torque_limited) == 3
    assert S(out.status) is S.measurement_fault and S(_core.Status(3)) == S(3)
    assert not _core.Status.ok and _core.Status.plant_fault  # false when no flag is set
    assert {S.plant_fault: "x"}[_core.Status.plant_fault] == "x"  # equal values hash alike
    assert str(S(out.status)) == "measurement_fault"


def test_the_bindings_that_take_a_status_take_the_intflag():
    assert nc.is_fault(S.measurement_fault) and not nc.is_fault(S.torque_limited)
    assert nc.is_fault(S.torque_limited | S.plant_fault) and nc.is_fault(4)
    out = nc.ControlOutput(status=S.torque_limited | S.identifier_fault)
    assert out.status == 5 and isinstance(out.status, _core.Status)
    out.status = S.ok
    assert out.status == _core.Status.ok
    with pytest.raises(TypeError):
        nc.is_fault(32)  # no Status has that bit
    with pytest.raises(TypeError, match="ControlOutput.status"):
        nc.ControlOutput(status=2.0)


def test_a_status_array_tests_and_decodes():
    # torque limits low enough to clip, every tick logged: the array holds every tick's status
    scenario = nc.Scenario.paper("hybrid", duration=0.5, log_every=1)
    scenario.controller.safety.torque_limit = [40.0, 10.0]
    r = nc.simulate(scenario)
    limited = (r.status & S.torque_limited) != 0
    assert 0 < limited.sum() < len(r.status)
    # the clipped ticks are the ones whose torque sits on a limit
    on_limit = np.any(np.abs(r.tau) >= [40.0, 10.0], axis=1)
    np.testing.assert_array_equal(limited, on_limit)
    counts = status_counts(r.status)
    assert counts == r.flag_ticks  # the C++ tally of every tick
    assert counts["torque_limited"] == limited.sum() and counts["plant_fault"] == 0
    names = status_names(r.status)
    assert len(names) == len(r.status)
    assert {n for n, clipped in zip(names, limited) if clipped} == {("torque_limited",)}
    assert status_names(S(9)) == ("torque_limited", "plant_fault") and status_names(0) == ()
    with pytest.raises(TypeError, match="integer array"):
        status_counts(np.zeros(3))
