"""neurocore for any number of joints: the classes of the top-level package, same names, fields
and methods, for n joints (the C++ ``Dynamic`` instantiations, module ``neurocore._core.njoint``).

The top-level classes (``neurocore.HybridConfig``, ...) are the paper's two joints, with sizes
fixed at compile time: the fast path. These take the joint count instead: a config is built with
it, ``HybridConfig(n_joints, **fields)``, and its defaults are the paper's sized n (Lambda = 1,
A = -2 I, K_bar = 10 I, Qc = I, W(0) = ones, ...); a vector or matrix of another size is refused
(ValueError naming the field, the expected and the given size). Controllers, identifiers and
references take configs and vectors of n; ``step_buffer`` takes 5n + 1 values.

:func:`simulate` drives a :class:`Plant` of n joints, a :class:`neurocore.RobotArm` (URDF robots,
optional), as :func:`neurocore._core.simulate` drives the two-link arm; it returns the same
:class:`neurocore.SimLog`, whose arrays have n columns. :class:`neurocore.Scenario` does all this
when its ``arm`` is a RobotArm. The enums (``Integrator``, ``SwitchingLaw``, ...) are the
top-level ones, shared by both families.

Example::

    import neurocore as nc
    from neurocore import njoint

    robot = nc.robots.load("ur5")
    config = njoint.HybridConfig(robot.n_joints, k=20.0)
    log = njoint.simulate(njoint.SimConfig(6, duration=2.0), robot,
                          njoint.HybridController(config),
                          njoint.ConstantReference([0.0, -1.57, 1.57, 0.0, 0.0, 0.0]))
"""

from neurocore._core import SimLog
from neurocore._core.njoint import (
    ConstantReference,
    ControlOutput,
    Controller,
    Disturbance,
    DnnIdentifier,
    HybridConfig,
    HybridController,
    IdentifierConfig,
    PDConfig,
    PDController,
    Plant,
    Reference,
    ReferenceSample,
    SafetyConfig,
    SampledReference,
    SimConfig,
    SinusoidReference,
    simulate,
)

__all__ = [
    "ConstantReference",
    "ControlOutput",
    "Controller",
    "Disturbance",
    "DnnIdentifier",
    "HybridConfig",
    "HybridController",
    "IdentifierConfig",
    "PDConfig",
    "PDController",
    "Plant",
    "Reference",
    "ReferenceSample",
    "SafetyConfig",
    "SampledReference",
    "SimConfig",
    "SimLog",
    "SinusoidReference",
    "simulate",
]
