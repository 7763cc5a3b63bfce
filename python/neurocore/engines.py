"""What plants neurocore simulates, in one place: the engines a scenario's ``arm`` can be, each
with everything the rest of the package needs to know about it.

A :class:`PlantEngine` carries how to recognise its arms, the plant a run steps (each run a
workspace of its own), the nominal model a model-based controller is built on (or none), and
its scenario-file codec: the ``engine =`` name of an ``[arm]`` table, the key that names its
model file, its config class and how it loads a named robot or a file. Scenario, the TOML
codec, ``robots.load(engine=)`` and the sweeps read :data:`ENGINES` instead of naming classes;
adding an engine is one entry here (docs/adding.md).

The engines' extension modules (``neurocore._robot``, ``neurocore._mujoco``) are optional and
loaded on first use: recognising an arm looks only at modules already loaded (an arm of a
module never imported cannot exist), so this module imports nothing but ``neurocore._core``.
"""

from __future__ import annotations

import copy
import importlib
import inspect
import pickle
import sys
from dataclasses import dataclass
from typing import Any, Callable, Dict, Optional

from neurocore import _core

__all__ = ["ENGINES", "PlantEngine", "check_picklable_arm", "copy_of_arm", "copy_of_user_object",
           "engine_of", "file_engine", "file_engines", "is_python_plant", "nominal_model_of",
           "plant_of"]


def is_python_plant(arm) -> bool:
    """``arm`` is an instance of a Plant subclass written in Python (its ``step`` a Python
    function), not a compiled plant (TwoLinkArm, RobotArm, MujocoArm)."""
    return isinstance(arm, _core.Plant) and inspect.isfunction(getattr(type(arm), "step", None))


def copy_of_user_object(obj, init_base):
    """The copy a run uses of a user's Python subclass of a bound class (a Plant, a
    PythonController), made as copy.copy copies a Python object: a new instance of its class
    whose bound base ``init_base(clone)`` builds afresh (its ``__init__`` not called again),
    holding the same attributes (a shallow copy: an array changed in place is shared); a class
    that defines ``__copy__`` gets that instead."""
    if hasattr(type(obj), "__copy__"):
        return copy.copy(obj)
    clone = type(obj).__new__(type(obj))
    init_base(clone)
    attributes = getattr(obj, "__dict__", None)  # None: the bound class itself, which has none
    if attributes:
        clone.__dict__.update(attributes)
    return clone


def _bound(module: str, name: str) -> Optional[type]:
    """The class ``name`` of the extension ``module`` when that module is loaded, else None."""
    loaded = sys.modules.get(module)
    return getattr(loaded, name, None) if loaded is not None else None


@dataclass(frozen=True)
class PlantEngine:
    """One kind of plant a scenario can hold as its ``arm``.

    ``module``/``arm_class``: where its class lives (``facade``: the Python module that loads
    that extension with a clear error when it is missing, and has ``load(name, config=)``).
    ``toml``: its ``engine =`` name in a scenario file, None for the paper's arm (an ``[arm]``
    of ArmParams fields) and for arms a file cannot hold; ``file_key`` the key naming its model
    file, ``path_attribute`` the arm's attribute holding that file, ``config`` its config
    class (in ``module``). ``nominal_model(arm, errors)``: what a model-based controller
    believes about the arm, None when there is none."""

    key: str
    #: what it is, as a sentence names it
    summary: str
    module: str
    arm_class: str
    plant: Callable[[Any], Any]
    nominal_model: Optional[Callable[[Any, Any], Any]] = None
    facade: Optional[str] = None
    toml: Optional[str] = None
    file_key: Optional[str] = None
    path_attribute: Optional[str] = None
    config: Optional[str] = None
    #: how an arm built from text (no file) is described when a scenario file would need one
    from_text: str = ""
    #: the factory that builds one from a model file: ``arm_class.<from_file>(path, config=)``
    from_file: str = "from_file"
    #: its name in a summary line ("6 joints, MuJoCo")
    title: str = ""
    #: whether ``arm`` is one of its arms; default: an instance of ``arm_class`` (looked up
    #: only when ``module`` is loaded: an arm of a module never imported cannot exist)
    recognise: Optional[Callable[[Any], bool]] = None

    def owns(self, arm) -> bool:
        """``arm`` is one of this engine's arms."""
        if self.recognise is not None:
            return self.recognise(arm)
        cls = _bound(self.module, self.arm_class)
        return cls is not None and isinstance(arm, cls)

    def extension(self):
        """The engine's extension module, through its facade (which says what to install when
        it is missing)."""
        if self.facade is None:
            return importlib.import_module(self.module)
        return importlib.import_module(self.facade)._extension()

    def load(self, name: str, config=None, **options):
        """The named robot (neurocore.robots.ROBOTS) on this engine."""
        if self.facade is None:
            raise ValueError(f"the {self.key} engine has no named robots")
        return importlib.import_module(self.facade).load(name, config=config, **options)

    def open(self, path, config=None):
        """The arm of a model file on this engine."""
        return getattr(getattr(self.extension(), self.arm_class), self.from_file)(
            path, config=config)

    def config_class(self):
        """The class of its arms' config (RobotArmConfig, MujocoArmConfig)."""
        return getattr(self.extension(), self.config)


def _robot_model(arm, errors):
    return sys.modules["neurocore._robot"].RobotNominalModel.of(arm, errors)


def _python_plant(arm):
    return copy_of_user_object(arm, lambda clone: _core.Plant.__init__(clone, arm.n_joints))


ENGINES: Dict[str, PlantEngine] = {
    e.key: e for e in (
        PlantEngine("paper", "the paper's arm (ArmParams)",
                    "neurocore._core", "ArmParams", plant=_core.TwoLinkArm,
                    nominal_model=_core.TwoLinkNominalModel.with_errors),
        PlantEngine("pinocchio", "a RobotArm (URDF, Pinocchio)",
                    "neurocore._robot", "RobotArm",
                    plant=copy.copy, nominal_model=_robot_model, facade="neurocore.robots",
                    toml="pinocchio", file_key="urdf", path_attribute="urdf_path",
                    config="RobotArmConfig", from_file="from_urdf",
                    from_text="a RobotArm built from URDF text (from_urdf_string)",
                    title="Pinocchio"),
        PlantEngine("mujoco", "a MujocoArm (MJCF or URDF, MuJoCo)",
                    "neurocore._mujoco", "MujocoArm",
                    plant=copy.copy, facade="neurocore.mujoco", toml="mujoco",
                    file_key="mjcf", path_attribute="xml_path", config="MujocoArmConfig",
                    from_text="a MujocoArm built from model text (from_string)",
                    title="MuJoCo"),
        PlantEngine("python", "a Python Plant (a neurocore.Plant subclass)",
                    "neurocore._core", "Plant", plant=_python_plant, recognise=is_python_plant,
                    title="Python"),
    )
}

#: the engine an [arm] table names when it names a robot or a file and no engine
DEFAULT_FILE_ENGINE = "pinocchio"


def engine_of(arm) -> Optional[PlantEngine]:
    """The engine of ``arm``, None for an object no engine owns (another compiled Plant)."""
    return next((e for e in ENGINES.values() if e.owns(arm)), None)


def file_engines() -> Dict[str, PlantEngine]:
    """The engines a scenario file (or ``robots.load(engine=)``) can name, by that name."""
    return {e.toml: e for e in ENGINES.values() if e.toml is not None}


def file_engine(name: str, where: str = "arm.engine") -> PlantEngine:
    """The engine a scenario file names (``engine = "mujoco"``): ValueError listing the known
    ones otherwise."""
    by_name = file_engines()
    if not isinstance(name, str) or name not in by_name:
        known = " or ".join(repr(k) for k in by_name)
        raise ValueError(f"{where}: expected {known}, got {name!r}")
    return by_name[name]


def plant_of(arm):
    """The plant a run of ``arm`` steps: a TwoLinkArm of ArmParams, or a copy of a RobotArm (or
    any other compiled neurocore.Plant; each run steps a workspace of its own; a Python Plant
    as :func:`copy_of_arm` says)."""
    engine = engine_of(arm)
    return engine.plant(arm) if engine is not None else copy.copy(arm)


def copy_of_arm(arm):
    """The copy of ``arm`` a run steps (a plant object is stepped by one run at a time: the C++
    loop refuses one that another run is inside). A compiled plant copies itself (a workspace
    of its own); a Python Plant is user code, copied by :func:`copy_of_user_object`."""
    return _python_plant(arm) if is_python_plant(arm) else copy.copy(arm)


def nominal_model_of(arm, errors: Optional[_core.ModelErrors] = None):
    """What a model-based controller believes about ``arm`` (docs/baselines.md): the arm's own
    model with ``errors`` (default: none) applied. ArmParams: a TwoLinkNominalModel (closed form,
    p = 9); a RobotArm: its RobotNominalModel (Pinocchio, p = 12 n). An engine without a
    nominal model (a MujocoArm, a Python Plant): ValueError naming its type."""
    errors = _core.ModelErrors() if errors is None else errors
    engine = engine_of(arm)
    if engine is not None and engine.nominal_model is not None:
        return engine.nominal_model(arm, errors)
    having = " or ".join(e.summary for e in ENGINES.values()
                         if e.nominal_model is not None)
    raise ValueError(f"a {type(arm).__name__} has no nominal model: the model-based "
                     f"controllers run on {having}")


def check_picklable_arm(arm, where: str = "Scenario.arm") -> None:
    """TypeError naming the arm and what to do, when ``arm`` is a Python Plant that does not
    pickle: a process pool or Dask sends scenarios to other processes by pickle."""
    if not is_python_plant(arm):
        return
    try:
        pickle.dumps(arm)
    except Exception as err:
        name = type(arm).__qualname__
        raise TypeError(
            f"{where}: the Python Plant {name} cannot be pickled ({err}), so a scenario of it "
            "cannot go to another process (a ProcessPoolExecutor, Dask): run it in this "
            "process (neurocore.simulate, or a sweep on a thread pool: the default, or a "
            f"ThreadPoolExecutor), or make {name} picklable (a module-level class with "
            "__reduce__ returning how to rebuild it)"
        ) from None
