"""neurocore: neural adaptive control of robot manipulators (the paper's two-link arm and
URDF robots), simulated in C++.

The maths runs in the C++ core (``neurocore._core``); this package adds scenarios, results as
NumPy arrays, plotting and a command line. One family of classes serves every joint count: a
config takes it first (``HybridConfig(n_joints=6, k=20.0)``; the paper's 2 by default), and
two joints run the fixed-size C++ core underneath (robots from URDF files: neurocore.robots).
"""

from neurocore._core import (
    ComputedTorqueConfig,
    ComputedTorqueController,
    ModelErrors,
    NominalModel,
    PDGravityConfig,
    PDGravityController,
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
    Reference,
    ReferenceSample,
    SafetyConfig,
    SampledReference,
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

from neurocore.data import load_result
from neurocore.replicates import replicate_seeds, replicates
from neurocore.robot_design import RobotDesign, design
from neurocore.results import SimResult, simulate
from neurocore.scenario import Scenario
from neurocore.status import Status, status_counts, status_names
from neurocore.sweeps import SweepError, SweepItem, SweepResult, scenario_grid, sweep
from neurocore.uncertainty import perturbed_arm

_ROBOT_NAMES = ("RobotArm", "RobotArmConfig", "RobotDynamics")


def __getattr__(name):
    # URDF robots (Pinocchio) are optional and load on first use: neurocore/robots.py
    if name in _ROBOT_NAMES or name == "robots":
        import importlib

        robots = importlib.import_module("neurocore.robots")
        return robots if name == "robots" else getattr(robots, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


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
    "Reference",
    "replicate_seeds",
    "replicates",
    "ReferenceSample",
    "riccati_residual",
    "RobotDesign",
    "SafetyConfig",
    "SampledReference",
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
    "SlotineLiConfig",
    "SlotineLiController",
    "TwoJointNominalModel",
    "TwoLinkNominalModel",
]
