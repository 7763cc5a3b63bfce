"""Status flags as Python users expect them: an :class:`enum.IntFlag` of the C++ bits.

``neurocore.Status`` is this IntFlag: ``Status.measurement_fault | Status.torque_limited``,
``status & Status.measurement_fault`` (also on a ``SimResult.status`` array), ``Status(3)``
prints its flags. Its members are read from the binding's enum, ``neurocore._core.Status``,
which is what the per-tick calls (``Controller.step``, ``TwoLinkArm.step``, ...) return: the two
compare equal bit for bit, ``Status(s)`` turns the binding's into this one, and every binding
that takes a Status also takes this one (or an int of known bits).
"""

from __future__ import annotations

import enum
import operator
from typing import Dict, List, Tuple, Union

import numpy as np

from neurocore import _core


class _Flags(enum.IntFlag):
    """Per-tick status flags (C++ neurocore::Status); they combine, and 0 (``ok``) is none."""

    def __str__(self) -> str:
        return "|".join(status_names(self)) or "ok"

    @classmethod
    def _missing_(cls, value):
        if not isinstance(value, int) and hasattr(type(value), "__index__"):
            return cls(operator.index(value))  # the binding's own Status, a NumPy integer
        if isinstance(value, int):
            mask = sum(int(m) for m in cls.__members__.values())
            if value < 0 or value & ~mask:
                raise ValueError(f"{cls.__name__}({value}): bits that are no flag of "
                                 f"{cls.__name__} ({', '.join(cls.__members__)})")
        return super()._missing_(value)


Status = _Flags("Status", {name: int(value) for name, value in _core.Status.__members__.items()},
                module=__name__, qualname="Status")
Status.__doc__ = _Flags.__doc__

#: the single flags, in bit order
FLAGS: Tuple[Status, ...] = tuple(sorted((m for m in Status.__members__.values() if m),
                                         key=int))
#: their names: the keys of SimResult.flag_ticks and of the metrics' fault counts
STATUS_FLAGS: Tuple[str, ...] = tuple(f.name for f in FLAGS)


def status_names(status) -> Union[Tuple[str, ...], List[Tuple[str, ...]]]:
    """The names of the flags set, in bit order: a tuple for one status (``()`` for ok), a
    list of tuples for an array of them (``SimResult.status``)."""
    if np.ndim(status) == 0:
        bits = operator.index(status)
        return tuple(f.name for f in FLAGS if bits & f)
    return [status_names(s) for s in np.asarray(status).tolist()]


def status_counts(status) -> Dict[str, int]:
    """How many entries of a status array carry each flag (every flag, zeros included)."""
    bits = np.asarray(status)
    if bits.dtype.kind not in "iu":
        raise TypeError(f"status must be an integer array, got {bits.dtype}")
    return {f.name: int(np.count_nonzero(bits & int(f))) for f in FLAGS}
