"""neurocore: neural adaptive control of robot manipulators (the paper's two-link arm and
URDF robots), simulated in C++.

The maths runs in the C++ core (``neurocore._core``); this package adds scenarios, results as
NumPy arrays, plotting and a command line. One family of classes serves every joint count: a
config takes it first (``HybridConfig(n_joints=6, k=20.0)``; the paper's 2 by default), and
2, 6 and 7 joints run the fixed-size C++ core underneath (any other count the Dynamic one).

The optional plants load on first use, so ``import neurocore`` loads neither Pinocchio nor
MuJoCo: ``nc.robots`` and ``nc.RobotArm`` (URDF robots through Pinocchio, the ``robots``
extra), ``nc.mujoco`` and ``nc.MujocoArm`` (MJCF/URDF robots through MuJoCo, the ``mujoco``
extra); without its extra, the first use raises an ImportError naming the ``pip install``.
"""

from neurocore._core import (
    ComputedTorqueConfig,
    ComputedTorqueController,
    ModelErrors,
    NominalModel,
    PDGravityConfig,
    PDGravityController,
    PIDGravityConfig,
    PIDGravityController,
    SlotineLiConfig,
    SlotineLiController,
    TwoJointNominalModel,
    TwoLinkNominalModel,
    ArmParams,
    ArmState,
    ConfigError,
    ConstantReference,
    ControlOutput,
    Controller,
    DnnIdentifier,
    Disturbance,
    FaultTorque,
    FrequencyCondition,
    FrictionModel,
    GainSource,
    HybridConfig,
    HybridController,
    IdentifierConfig,
    Integrator,
    PDConfig,
    Plant,
    PDController,
    PythonController,
    Reference,
    ReferenceSample,
    SafetyConfig,
    SampledReference,
    PointToPointReference,
    SimConfig,
    SimLog,
    SinusoidReference,
    IdentifierStructure,
    SwitchingLaw,
    TwoLinkArm,
    U1Regressor,
    __version__,
    frequency_condition,
    is_fault,
    riccati_residual,
    solve_lyapunov,
    solve_riccati,
)

from typing import TYPE_CHECKING

from neurocore.results import load_result
from neurocore.replicates import replicate_seeds, replicates
from neurocore.robot_design import RobotDesign, design
from neurocore.results import SimResult, simulate
from neurocore.scenario import Scenario
from neurocore.status import Status, status_counts, status_names
from neurocore.sweeps import SweepError, SweepItem, SweepResult, scenario_grid, sweep
from neurocore.uncertainty import perturbed_arm

if TYPE_CHECKING:  # what type checkers see (the stubs' classes); at run time: __getattr__
    from neurocore import mujoco as mujoco
    from neurocore import robots as robots
    from neurocore._mujoco import MujocoArm as MujocoArm
    from neurocore._mujoco import MujocoArmConfig as MujocoArmConfig
    from neurocore._mujoco import MujocoIntegrator as MujocoIntegrator
    from neurocore._robot import RobotArm as RobotArm
    from neurocore._robot import RobotArmConfig as RobotArmConfig
    from neurocore._robot import RobotDynamics as RobotDynamics

#: the optional parts, loaded on first use (PEP 562): ``nc.robots`` and ``nc.mujoco`` are the
#: modules neurocore.robots and neurocore.mujoco (light: neither loads Pinocchio or MuJoCo), and
#: the classes below come from their extension modules, which link Pinocchio and MuJoCo; a
#: missing extra raises the module's ImportError naming the exact ``pip install``
_LAZY_MODULES = ("robots", "mujoco")
_LAZY_CLASSES = {
    "RobotArm": "robots",
    "RobotArmConfig": "robots",
    "RobotDynamics": "robots",
    "MujocoArm": "mujoco",
    "MujocoArmConfig": "mujoco",
    "MujocoIntegrator": "mujoco",
}


def __getattr__(name):
    if name in _LAZY_MODULES or name in _LAZY_CLASSES:
        import importlib

        module = importlib.import_module(f"neurocore.{_LAZY_CLASSES.get(name, name)}")
        return module if name in _LAZY_MODULES else getattr(module, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    # completion lists the lazy names too, before their first use
    return sorted(set(globals()) | set(_LAZY_MODULES) | set(_LAZY_CLASSES))


# __all__ (what ``from neurocore import *`` binds) leaves out the lazy classes, which a star
# import would load (and which need their extras), and ``mujoco``, which would shadow MuJoCo's
# own ``mujoco`` package in the importer's namespace; ``robots`` is only a light module
__all__ = [
    "ArmParams",
    "ArmState",
    "ConfigError",
    "ConstantReference",
    "Controller",
    "ControlOutput",
    "Disturbance",
    "design",
    "DnnIdentifier",
    "FaultTorque",
    "frequency_condition",
    "FrequencyCondition",
    "FrictionModel",
    "GainSource",
    "HybridConfig",
    "HybridController",
    "IdentifierConfig",
    "Integrator",
    "is_fault",
    "load_result",
    "PDConfig",
    "PDController",
    "perturbed_arm",
    "Plant",
    "PythonController",
    "Reference",
    "replicate_seeds",
    "replicates",
    "ReferenceSample",
    "riccati_residual",
    "RobotDesign",
    "robots",
    "SafetyConfig",
    "SampledReference",
    "PointToPointReference",
    "Scenario",
    "scenario_grid",
    "SimConfig",
    "SimLog",
    "SimResult",
    "simulate",
    "SinusoidReference",
    "solve_lyapunov",
    "solve_riccati",
    "Status",
    "status_counts",
    "status_names",
    "IdentifierStructure",
    "sweep",
    "SweepError",
    "SweepItem",
    "SweepResult",
    "SwitchingLaw",
    "TwoLinkArm",
    "U1Regressor",
    "__version__",
    "ComputedTorqueConfig",
    "ComputedTorqueController",
    "ModelErrors",
    "NominalModel",
    "PDGravityConfig",
    "PDGravityController",
    "PIDGravityConfig",
    "PIDGravityController",
    "SlotineLiConfig",
    "SlotineLiController",
    "TwoJointNominalModel",
    "TwoLinkNominalModel",
]
