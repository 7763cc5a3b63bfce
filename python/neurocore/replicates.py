"""Independent replicates of one scenario: the same run with independent random seeds.

How seeds compose: the C++ loop seeds one ``std::mt19937_64`` from ``SimConfig.seed`` and draws
from it both the measurement noise (``noise_std_q``, ``noise_std_qd``) and the band-limited
random disturbance (``Disturbance.random_std``). Two runs with the same seed see the same noise
and disturbance, so sweeping one scenario N times repeats one realization N times.
:func:`replicates` gives each copy its own seed from ``numpy.random.SeedSequence(seed)``: the
children of ``spawn(n)`` are independent streams by construction, and each copy's
``sim.seed`` is the first 64-bit word of its child's ``generate_state``. The same parent seed
gives the same seeds again; ``seed=None`` draws fresh entropy (read it back from
``copies[i].sim.seed``, or from the sweep's ``item.seed``).
"""

from __future__ import annotations

import copy
import dataclasses
from typing import List, Optional

import numpy as np

from neurocore.scenario import Scenario


def replicate_seeds(n: int, seed: Optional[int] = None) -> List[int]:
    """``n`` independent 64-bit seeds from ``numpy.random.SeedSequence(seed).spawn(n)``."""
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 0:
        raise ValueError(f"n must be an integer >= 0, got {n!r}")
    if seed is not None and (isinstance(seed, bool) or not isinstance(seed, (int, np.integer))
                             or seed < 0):
        raise ValueError(f"seed must be None or an integer >= 0, got {seed!r}")
    children = np.random.SeedSequence(seed).spawn(int(n))
    return [int(child.generate_state(1, dtype=np.uint64)[0]) for child in children]


def replicates(scenario: Scenario, n: int, seed: Optional[int] = None) -> List[Scenario]:
    """``n`` copies of ``scenario`` that differ only in ``sim.seed`` (see the module
    docstring for how the seeds are made and what they drive)::

        runs = nc.sweep(nc.replicates(nc.Scenario.paper("hybrid", noise_std_q=[1e-3] * 2), 20,
                                      seed=1))
    """
    if not isinstance(scenario, Scenario):
        raise TypeError(f"replicates() takes a Scenario, got {type(scenario).__name__}")
    out = []
    for child_seed in replicate_seeds(n, seed):
        sim = copy.copy(scenario.sim)
        sim.seed = child_seed
        out.append(dataclasses.replace(scenario, sim=sim))
    return out
