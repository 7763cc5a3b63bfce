"""neurocore: neural adaptive control of a two-link manipulator.

The maths runs in the C++ core (``neurocore._core``); this package adds scenarios, results as
NumPy arrays, plotting and a command line.
"""

from neurocore._core import (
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
    PDController,
    Reference,
    ReferenceSample,
    SafetyConfig,
    SampledReference,
    SimConfig,
    SimLog,
    SinusoidReference,
    Status,
    Structure,
    SwitchingLaw,
    TwoLinkArm,
    __version__,
    frequency_condition,
    is_fault,
    riccati_residual,
    solve_lyapunov,
    solve_riccati,
)

from neurocore.results import SimResult, simulate
from neurocore.scenario import Scenario
# the function shadows its module's name on the package: `neurocore.sweep(...)` runs a sweep,
# `from neurocore.sweep import SweepResult` still reaches the module
from neurocore.sweep import SweepItem, SweepResult, sweep
from neurocore.uncertainty import perturbed_arm

__all__ = [name for name in dir() if not name.startswith("_")] + ["__version__"]
