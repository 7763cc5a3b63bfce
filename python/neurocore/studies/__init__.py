"""Studies beyond the paper, each a sweep of C++ runs that writes PNG figures, a CSV of every
run and a markdown summary: ``neurocore study NAME --out DIR [--large]`` (``neurocore study
NAME --help`` says what it runs, how long it takes and its options).

- ``noise``: parallel against series-parallel identifier under rising measurement noise
- ``payload``: PD, sliding-only and hybrid over a Monte-Carlo range of payloads and frictions
- ``gains``: tracking error and chattering over a grid of the sliding gain k and layer δ
- ``animate``: the arm following the reference, as a GIF (or MP4)
- ``robots``: PD, sliding-only and hybrid on the UR5 (6 joints) and the Panda (7 joints), gains
  by documented rules (needs neurocore built with Pinocchio: see the README's section
  "Robots from URDF")
- ``benchmark``: every controller (PD, PD + gravity, PID + gravity, computed torque,
  Slotine-Li, the hybrid with a model-based and with a model-free gain rule, sliding only:
  the registry's columns) on the two-link arm, the UR5 and the Panda under nine conditions,
  tuned with the same budget, with a generated reading

Each study is a module with a ``run_NAME(...)`` that runs and returns the data
(:class:`StudyData`), a ``write_NAME(data, out)`` that writes its figures and tables, and
``NAME_study(out, ...)`` doing both (:class:`StudyResult`). The default sizes run in well under
two minutes on two cores, except the benchmark, whose summary states its time; ``large=True``
runs more (the benchmark's default is its full size: ``quick=True`` runs a shorter one, never
published).
"""

from __future__ import annotations

from typing import Dict, Literal, Optional

from neurocore.studies.animate import (
    animate_study,
    animation_figure,
    arm_points,
    run_animate,
    write_animate,
)
from neurocore.studies.benchmark import benchmark_study, run_benchmark, write_benchmark
from neurocore.studies.common import StudyData, StudyResult
from neurocore.studies.gains import (
    LOST_THRESHOLD,
    discrete_gain_limit,
    gains_study,
    run_gains,
    write_gains,
)
from neurocore.studies.noise import (
    LOOPS,
    NOISE_LEVELS,
    STRUCTURES,
    identification_truth,
    noise_study,
    run_noise,
    write_noise,
)
from neurocore.studies.payload import CONTROLLERS, payload_study, run_payload, write_payload
from neurocore.studies.robots import (
    CASES,
    ROBOT_NAMES,
    RobotDesign,
    StudyUnavailable,
    robots_study,
    run_robots,
    write_robots,
)
from neurocore.studies.robots import unavailable_reason as _robots_unavailable

#: The studies by name, as a type (mypy catches a misspelt one).
StudyName = Literal["noise", "payload", "gains", "animate", "robots", "benchmark"]

#: name -> (function, keyword arguments of the large run)
STUDIES: Dict[str, tuple] = {
    "noise": (noise_study, dict(levels=(0.0, 3e-4, 1e-3, 3e-3, 1e-2, 3e-2, 0.1, 0.3), seeds=10)),
    "payload": (payload_study, dict(n_plants=5000, duration=10.0, settle_time=5.0)),
    "gains": (gains_study, dict(n=32)),
    "animate": (animate_study, dict(duration=20.0, frame_ms=40)),
    "robots": (robots_study, dict(duration=30.0, settle_time=5.0)),
    # the benchmark's default is already its full size (its time is stated in its summary)
    "benchmark": (benchmark_study, {}),
}

#: name -> a function saying why that study cannot run here (None when it can)
_REQUIREMENTS = {"robots": _robots_unavailable}


def unavailable(name: str) -> Optional[str]:
    """Why the study ``name`` cannot run in this installation, or None when it can."""
    check = _REQUIREMENTS.get(name)
    return None if check is None else check()


def run_study(name: StudyName, out, *, large: bool = False, executor=None,
              progress: Optional[bool] = None, **kwargs) -> StudyResult:
    """Run one study by name into ``out``; ``large`` picks the bigger configuration, keywords
    override either."""
    if name not in STUDIES:
        raise ValueError(f"study must be one of {', '.join(STUDIES)}, got {name!r}")
    function, large_kwargs = STUDIES[name]
    options = dict(large_kwargs) if large else {}
    options.update(kwargs)
    return function(out, executor=executor, progress=progress, **options)


__all__ = [
    "CASES", "CONTROLLERS", "LOOPS", "LOST_THRESHOLD", "NOISE_LEVELS", "ROBOT_NAMES",
    "STRUCTURES", "STUDIES", "RobotDesign", "StudyData", "StudyName", "StudyResult",
    "StudyUnavailable", "animate_study", "animation_figure", "arm_points", "benchmark_study",
    "discrete_gain_limit", "gains_study", "identification_truth", "noise_study", "payload_study",
    "robots_study",
    "run_animate", "run_benchmark", "run_gains", "run_noise", "run_payload", "run_robots",
    "run_study", "unavailable", "write_animate", "write_benchmark", "write_gains", "write_noise",
    "write_payload", "write_robots",
]
