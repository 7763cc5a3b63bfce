"""The runs of `neurocore reproduce`, each simulated once per test session: test_claims and
test_reproduce share them (the long runs of the boundedness claims are most of the time)."""

import copy
from typing import List, Tuple

from neurocore import Scenario, SimResult, reproduce
from neurocore import simulate as _simulate

_done: List[Tuple[Scenario, SimResult]] = []


def simulate(scenario: Scenario) -> SimResult:
    """neurocore.simulate, but a scenario equal to one simulated before returns that result."""
    for seen, result in _done:
        if seen == scenario:
            return result
    result = _simulate(scenario)
    _done.append((copy.copy(scenario), result))
    return result


def run(name: str) -> SimResult:
    """The reproduction's run of that name (reproduce.SCENARIOS or reproduce.WARM_STARTS)."""
    if name in reproduce.WARM_STARTS:
        return simulate(reproduce.warm_start(name, run(reproduce.WARM_STARTS[name])))
    return simulate(reproduce.SCENARIOS[name]())


def all_runs():
    """Every run of the reproduction by name, as reproduce.verdicts() takes them."""
    return {name: run(name) for name in [*reproduce.SCENARIOS, *reproduce.WARM_STARTS]}
