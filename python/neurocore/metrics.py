"""The type of :meth:`neurocore.SimResult.metrics`'s dictionary: one key per metric, each with
its value's type, so that a type checker knows ``result.metrics()["rms_tracking_error"]`` is a
float (``Dict[str, object]`` made ``< 0.01`` on it an error) and catches a misspelt key. The
metrics themselves are defined in docs/theory.md section 8 and in ``SimResult.metrics``'s
docstring; tests/python/test_metrics_type.py checks that these keys are the ones it returns.

The ``*_identification_error*`` entries and the weight norms are None for a run without an
identifier; the ``*_per_joint`` lists and ``switching_frequency`` have one entry per joint.
"""

from __future__ import annotations

from typing import Dict, List, Optional, TypedDict

__all__ = ["Metrics"]


class Metrics(TypedDict):
    """What ``SimResult.metrics()`` returns (units in its docstring)."""

    rms_tracking_error: float
    rms_tracking_error_per_joint: List[float]
    max_tracking_error: float
    max_tracking_error_per_joint: List[float]
    rms_identification_error: Optional[float]
    rms_identification_error_per_joint: Optional[List[float]]
    max_identification_error: Optional[float]
    max_identification_error_per_joint: Optional[List[float]]
    peak_torque: float
    torque_variation: float
    switching_frequency: List[float]
    max_weight_norm: Optional[float]
    max_weight_element: Optional[float]
    final_weight_norm: Optional[float]
    diverged: bool
    ticks: int
    fault_ticks: Dict[str, int]
    settle_time: float
