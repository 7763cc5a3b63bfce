"""replicates(): copies of one scenario with independent seeds from a SeedSequence."""

import numpy as np
import pytest

import neurocore as nc


def noisy():
    return nc.Scenario.paper("hybrid", duration=0.2, settle_time=0.0, seed=3,
                             noise_std_q=[1e-2, 1e-2],
                             disturbance=nc.Disturbance(random_std=[1.0, 1.0]))


def without_seed(s):
    sim = s.sim.__getstate__()
    del sim["seed"]
    return s.name, s.controller, s.arm, s.reference, s.observer, sim, s.settle_time


def test_copies_differ_only_in_their_seed():
    base = noisy()
    copies = nc.replicates(base, 5, seed=42)
    assert len(copies) == 5
    seeds = [c.sim.seed for c in copies]
    assert len(set(seeds)) == 5 and base.sim.seed not in seeds
    for c in copies:
        assert c != base
        assert repr(without_seed(c)) == repr(without_seed(base))
        assert c.controller == base.controller and c.arm == base.arm
    assert base.sim.seed == 3  # the original is left as it was


def test_seeds_come_from_the_seed_sequence_and_are_reproducible():
    expected = [int(c.generate_state(1, dtype=np.uint64)[0])
                for c in np.random.SeedSequence(42).spawn(4)]
    assert nc.replicate_seeds(4, seed=42) == expected
    assert [c.sim.seed for c in nc.replicates(noisy(), 4, seed=42)] == expected
    assert nc.replicate_seeds(4, seed=43) != expected
    fresh = nc.replicate_seeds(4)  # fresh entropy: distinct from run to run
    assert fresh != nc.replicate_seeds(4) and len(set(fresh)) == 4
    assert any(s >= 2**32 for s in expected)  # 64-bit seeds, as SimConfig.seed takes


def test_noise_realizations_differ_and_repeat_with_the_seed():
    copies = nc.replicates(noisy(), 3, seed=7)
    runs = nc.sweep(copies, keep="results", progress=False)
    qbar = [it.result.qbar - it.result.q for it in runs]  # the measurement noise
    assert not np.array_equal(qbar[0], qbar[1]) and not np.array_equal(qbar[1], qbar[2])
    assert [it.seed for it in runs] == [c.sim.seed for c in copies]
    again = nc.simulate(nc.replicates(noisy(), 3, seed=7)[0])
    np.testing.assert_array_equal(again.qbar - again.q, qbar[0])
    # the same scenario swept twice without replicates repeats one realization
    twice = nc.sweep([noisy(), noisy()], keep="results", progress=False)
    np.testing.assert_array_equal(twice[0].result.qbar, twice[1].result.qbar)


@pytest.mark.parametrize("n, seed, match", [
    (-1, None, "n must be"), (2.0, None, "n must be"), (True, None, "n must be"),
    (2, -5, "seed must be"), (2, 1.5, "seed must be"),
])
def test_bad_arguments_are_refused(n, seed, match):
    with pytest.raises(ValueError, match=match):
        nc.replicates(noisy(), n, seed=seed)


def test_zero_copies_and_bad_scenario():
    assert nc.replicates(noisy(), 0) == []
    with pytest.raises(TypeError, match="Scenario"):
        nc.replicates("hybrid", 2)
