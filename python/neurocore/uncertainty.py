"""Plant uncertainty: arms drawn at random around a nominal ArmParams, for Monte-Carlo studies.

The controllers are designed on the paper's nominal arm; a study asks how they fare on the arms
a real plant might be (an unknown payload, worn joints, a heavier link). Ranges are uniform and
every joint draws its own factor, so the two joints of one arm differ as real joints do.
"""

from __future__ import annotations

import math
from typing import Optional, Tuple

import numpy as np

from neurocore import _core

Range = Tuple[float, float]


def _range(name: str, value, minimum: float, strict: bool) -> Range:
    """(lo, hi) as floats, finite, lo <= hi and above minimum; ValueError naming the bad one."""
    try:
        lo, hi = (float(v) for v in value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a (lo, hi) pair of numbers, got {value!r}") from None
    if not (math.isfinite(lo) and math.isfinite(hi)) or lo > hi:
        raise ValueError(f"{name} must be finite with lo <= hi, got {value!r}")
    if lo < minimum or (strict and lo == minimum):
        bound = f"> {minimum:g}" if strict else f">= {minimum:g}"
        raise ValueError(f"{name} must be {bound}, got {value!r}")
    return lo, hi


def perturbed_arm(
    rng: np.random.Generator,
    base: Optional[_core.ArmParams] = None,
    *,
    payload: Optional[Range] = None,
    mass_scale: Optional[Range] = None,
    friction_scale: Optional[Range] = None,
    length_scale: Optional[Range] = None,
) -> _core.ArmParams:
    """One arm drawn uniformly around ``base`` (default: the paper's arm).

    ``payload`` is the range of the tip mass m_load [kg] itself; the scales are ranges of
    factors on the base values: ``mass_scale`` on each of m1, m2; ``friction_scale`` on each
    of ν1, ν2, κ1, κ2 (viscous and Coulomb); ``length_scale`` on each of l1, l2. Every factor
    is its own draw. A range left at None keeps the base value (and draws nothing).
    """
    if not isinstance(rng, np.random.Generator):
        raise TypeError(
            f"rng must be a numpy.random.Generator (np.random.default_rng(seed)), "
            f"got {type(rng).__name__}"
        )
    if base is None:
        base = _core.ArmParams()
    if not isinstance(base, _core.ArmParams):
        raise TypeError(f"base must be an ArmParams, got {type(base).__name__}")
    ranges = {
        "payload": (payload, 0.0, False),
        "mass_scale": (mass_scale, 0.0, True),
        "friction_scale": (friction_scale, 0.0, False),
        "length_scale": (length_scale, 0.0, True),
    }
    checked = {name: _range(name, value, minimum, strict) for name, (value, minimum, strict)
               in ranges.items() if value is not None}  # all checked before any is drawn

    def factors(name: str, n: int = 2) -> np.ndarray:
        r = checked.get(name)
        return np.ones(n) if r is None else rng.uniform(r[0], r[1], size=n)

    arm = _core.ArmParams(**base.__getstate__())  # a copy: base stays as it was
    if "payload" in checked:
        arm.m_load = float(rng.uniform(*checked["payload"]))
    arm.m1, arm.m2 = np.array([base.m1, base.m2]) * factors("mass_scale")
    arm.l1, arm.l2 = np.array([base.l1, base.l2]) * factors("length_scale")
    f = factors("friction_scale", 4)
    arm.nu = np.asarray(base.nu) * f[:2]
    arm.kappa = np.asarray(base.kappa) * f[2:]
    arm.validate()
    return arm
