"""Your controller in the benchmark: ``neurocore study benchmark --controller
package.module:make`` adds the column of the controller ``make`` builds (issue 31).

The protocol (docs/benchmark.md):

- ``make(arm, **gains)`` returns the controller of one run: a :class:`neurocore.PythonController`
  (its ``safety`` with the arm's torque limits) or the config of a built-in controller
  (``neurocore.PDGravityConfig(arm.n_joints, ...)``, its ``safety`` likewise). ``arm`` is a
  :class:`BenchmarkArm`: the arm's name, joint count, torque limits, control period and the
  nominal model the model-based controllers get under the run's condition (``arm.model``: a
  Python law may use it; a built-in model-based config gets it from the scenario as they do).
- ``make.gains``, optional, declares the two gains the tuning spans: ``{"kp": (start, lo, hi),
  "kd": (start, lo, hi)}`` with 0 < lo < start < hi, or a function ``gains(arm)`` returning
  that dict (the values scale with the arm). The column is then tuned by the same rule and
  budget as every built-in one: stage 1 a 5 x 5 log grid over [lo, hi] of each, stages 2 and 3
  refining or extending it; ``make`` is called with the gains by keyword. Without ``gains`` the
  column runs ``make(arm)`` untuned and its label says so.
- ``make.label``, optional: the column's name in the table (default: the factory's path).

A PythonController runs its law in this process: its runs go to a thread pool when the study's
executor is a process pool or Dask (the study says so in its notes).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Dict, Optional, Tuple, Union

import numpy as np

from neurocore import _core, controller_factory, registry
from neurocore.studies.benchmark.setups import ArmSetup, Column

#: what a column's label ends with when its factory declares no gains
UNTUNED = " (untuned)"


@dataclass(frozen=True)
class BenchmarkArm:
    """What a factory is told about the arm of a run: its ``name``, ``n_joints``,
    ``torque_limit`` (n,) [N m] (the safety limits every column runs under), ``dt`` [s] (the
    plant step; the control period is ``control_every`` of them in the actuator condition),
    ``m_heavy`` (the heaviest inertia of the nominal arm at the reference's centre [kg m²]: a
    scale for gains) and ``model``: the nominal model the model-based controllers are built on
    under the run's condition (the drawn arm with the condition's model errors)."""

    name: str
    n_joints: int
    torque_limit: np.ndarray
    dt: float
    m_heavy: float
    model: Any = None


def arm_of(setup: ArmSetup, model=None) -> BenchmarkArm:
    """The :class:`BenchmarkArm` of ``setup`` (``model``: the run's nominal model)."""
    d = setup.design
    return BenchmarkArm(setup.name, setup.n_joints, np.array(d.torque_limit, float), d.dt,
                        float(d.m_heavy), model)


def load(path: Union[str, Callable]) -> Callable:
    """The factory ``path`` names, ``"package.module:attribute"`` (a callable passes as it is);
    ValueError naming the module or the attribute that is not there."""
    if callable(path):
        return path
    if not isinstance(path, str) or controller_factory.FACTORY_FORM.match(path) is None:
        raise ValueError(f"--controller must be package.module:function, got {path!r}")
    return controller_factory.resolve(path, what=f"--controller {path}")


def _name(path: Union[str, Callable]) -> str:
    if isinstance(path, str):
        return path
    return f"{getattr(path, '__module__', '?')}:{getattr(path, '__qualname__', repr(path))}"


def declared_gains(factory: Callable, setup: ArmSetup, name: str
                   ) -> Dict[str, Tuple[float, float, float]]:
    """The gains ``factory`` declares on ``setup``'s arm (empty: none), checked: two of them,
    each (start, lo, hi) with 0 < lo < start < hi, finite."""
    gains = getattr(factory, "gains", None)
    if gains is None:
        return {}
    if callable(gains):
        gains = gains(arm_of(setup))
    if not isinstance(gains, dict) or len(gains) != 2:
        raise ValueError(f"--controller {name}: gains must declare two gains, "
                         f'{{"kp": (start, lo, hi), "kd": (start, lo, hi)}}, got {gains!r}')
    out = {}
    for key, value in gains.items():
        try:
            start, lo, hi = (float(v) for v in value)
        except (TypeError, ValueError):
            raise ValueError(f"--controller {name}: gain {key!r} must be (start, lo, hi), got "
                             f"{value!r}") from None
        if not (np.all(np.isfinite([start, lo, hi])) and 0 < lo < start < hi):
            raise ValueError(f"--controller {name}: gain {key!r} needs 0 < lo < start < hi, "
                             f"got {value!r}")
        out[str(key)] = (start, lo, hi)
    return out


def column(path: Union[str, Callable], setups: Dict[str, ArmSetup]) -> Column:
    """The table's column of the factory ``path``: its gains as the tuning's
    (:class:`neurocore.registry.BenchmarkGain`, start and range per arm), or none."""
    factory, name = load(path), _name(path)
    declared = {a: declared_gains(factory, s, name) for a, s in setups.items()}
    keys = {tuple(g) for g in declared.values()}
    if len(keys) > 1:
        raise ValueError(f"--controller {name}: gains must name the same gains on every arm, "
                         f"got {sorted(keys)}")
    label = str(getattr(factory, "label", name))
    if not keys or not next(iter(keys)):
        return Column(name, label + UNTUNED, (), factory=factory)

    def gain(key: str) -> registry.BenchmarkGain:
        # the start by arm; lo and hi as log10 factors on it, which BenchmarkGain holds per
        # column: the widest over the arms (a factory's range is usually the same factors)
        lo = min(np.log10(declared[a][key][1] / declared[a][key][0]) for a in declared)
        hi = max(np.log10(declared[a][key][2] / declared[a][key][0]) for a in declared)
        return registry.BenchmarkGain(key, lambda s: declared[s.name][key][0], float(lo),
                                      float(hi))

    return Column(name, label, tuple(gain(k) for k in next(iter(keys))), factory=factory)


def build(column: Column, setup: ArmSetup, gains: Dict[str, float], model=None):
    """What ``column``'s factory returns for one run, checked: a PythonController or a
    built-in config, of the arm's joint count, under the arm's torque limits."""
    arm = arm_of(setup, model)
    try:
        controller = column.factory(arm, **gains)
    except Exception as err:
        raise ValueError(f"--controller {column.name}: the factory raised "
                         f"{type(err).__name__}: {err}") from err
    try:
        registry.type_of(controller)
    except TypeError:
        raise ValueError(f"--controller {column.name}: the factory must return a "
                         "neurocore.PythonController or a controller config, got "
                         f"{type(controller).__name__}") from None
    n = controller.n_joints if isinstance(controller, _core.PythonController) else \
        len(np.atleast_1d(controller.safety.torque_limit))
    limit = np.asarray(controller.safety.torque_limit, float)
    if n != setup.n_joints or limit.shape != arm.torque_limit.shape \
            or not np.array_equal(limit, arm.torque_limit):
        raise ValueError(f"--controller {column.name}: on {setup.name} the controller must have "
                         f"{setup.n_joints} joints and safety.torque_limit = arm.torque_limit "
                         f"({list(arm.torque_limit)}), got {n} joints and {list(limit)}")
    return controller


def is_model_based(controller) -> bool:
    """A built-in model-based config (the scenario gives it the nominal model)."""
    return registry.type_of(controller).model_based


def model_of(truth, errors) -> Optional[Any]:
    """The nominal model of ``truth`` under ``errors``, None where the arm has none."""
    from neurocore.scenario import nominal_model_of

    try:
        return nominal_model_of(truth, errors)
    except ValueError:
        return None
