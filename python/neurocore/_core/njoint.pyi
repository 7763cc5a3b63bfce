"""
The classes of neurocore._core for any number of joints n (C++ N = Dynamic), with the same names, fields and methods: configs are constructed with the joint count, ``HybridConfig(n_joints, **fields)``, and their defaults are the paper's sized n. The enums are those of neurocore._core.
"""
from __future__ import annotations
import neurocore._core
import numpy
import numpy.typing
import typing
__all__: list[str] = ['ConstantReference', 'ControlOutput', 'Controller', 'Disturbance', 'DnnIdentifier', 'HybridConfig', 'HybridController', 'IdentifierConfig', 'PDConfig', 'PDController', 'Plant', 'Reference', 'ReferenceSample', 'SafetyConfig', 'SampledReference', 'SimConfig', 'SinusoidReference', 'simulate']
class IdentifierConfig:
    """
    Dynamic neural network identifier configuration (theory §3), paper defaults. Vectors (n,), matrices (n, n). ``Lambda`` is the diagonal of Lambda in eq. (3).
    """
    __hash__: typing.ClassVar[None] = None
    gain_source: neurocore._core.GainSource
    structure: neurocore._core.IdentifierStructure
    def __copy__(self) -> IdentifierConfig:
        ...
    def __deepcopy__(self, memo: dict) -> IdentifierConfig:
        ...
    def __eq__(self, arg0: IdentifierConfig) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, n_joints: int, *, structure: neurocore._core.IdentifierStructure = ..., A: numpy.typing.ArrayLike = ..., sigma_a: numpy.typing.ArrayLike = ..., sigma_b: numpy.typing.ArrayLike = ..., sigma_c: numpy.typing.ArrayLike = ..., Lambda: numpy.typing.ArrayLike = ..., gain_source: neurocore._core.GainSource = ..., K_bar: numpy.typing.ArrayLike = ..., K: numpy.typing.ArrayLike = ..., W_bar: numpy.typing.ArrayLike = ..., Lambda_f: numpy.typing.ArrayLike = ..., D_sigma: numpy.typing.ArrayLike = ..., Q0: numpy.typing.ArrayLike = ..., eta_bar: float = ..., xhat0: numpy.typing.ArrayLike = ..., W0: numpy.typing.ArrayLike = ..., leakage: float = ..., w_max: float = ..., xhat_bound: float = ..., w_bound: float = ...) -> None:
        """
        Construction with the joint count and field values by keyword; the other fields keep the paper's defaults, sized n_joints.
        """
    def __ne__(self, arg0: IdentifierConfig) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def validate(self) -> None:
        """
        Raises ValueError naming the first bad field.
        """
    @property
    def A(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @A.setter
    def A(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    @property
    def D_sigma(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @D_sigma.setter
    def D_sigma(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    @property
    def K(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @K.setter
    def K(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    @property
    def K_bar(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @K_bar.setter
    def K_bar(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    @property
    def Lambda(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @Lambda.setter
    def Lambda(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def Lambda_f(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @Lambda_f.setter
    def Lambda_f(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    @property
    def Q0(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @Q0.setter
    def Q0(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    @property
    def W0(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @W0.setter
    def W0(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    @property
    def W_bar(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @W_bar.setter
    def W_bar(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    @property
    def eta_bar(self) -> float:
        ...
    @eta_bar.setter
    def eta_bar(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def leakage(self) -> float:
        ...
    @leakage.setter
    def leakage(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def n_joints(self) -> int:
        """
        The joint count every vector (n,) and matrix (n, n) field has.
        """
    @property
    def sigma_a(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @sigma_a.setter
    def sigma_a(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def sigma_b(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @sigma_b.setter
    def sigma_b(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def sigma_c(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @sigma_c.setter
    def sigma_c(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def w_bound(self) -> float:
        ...
    @w_bound.setter
    def w_bound(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def w_max(self) -> float:
        ...
    @w_max.setter
    def w_max(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def xhat0(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @xhat0.setter
    def xhat0(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def xhat_bound(self) -> float:
        ...
    @xhat_bound.setter
    def xhat_bound(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class DnnIdentifier:
    """
    Parallel / series-parallel DNN identifier with dead-zone learning.
    """
    def __init__(self, config: IdentifierConfig) -> None:
        ...
    def measure(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> neurocore._core.Status:
        """
        Form qbar = qd + Lambda q (eq. 3) from the measurement (n,); returns Status.
        """
    def neural_term(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        W sigma at the current state (sigma of qbar for series-parallel), (n,).
        """
    def qbar_of(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        qbar = qd + Lambda q (eq. 3) with this identifier's Lambda, without measuring.
        """
    def reset(self) -> None:
        ...
    def sigma(self, z: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        sigma(z) of eq. (6), (n,).
        """
    def step(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], dt: typing.SupportsFloat | typing.SupportsIndex, learn: bool = True) -> neurocore._core.Status:
        """
        One tick: measure(q, qd) then update(u, dt, learn). q [rad], qd [rad/s], applied input u [N m] (n,), dt [s]; returns Status.
        """
    def update(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], dt: typing.SupportsFloat | typing.SupportsIndex, learn: bool = True) -> neurocore._core.Status:
        """
        Advance xhat and W by dt [s] from the last measured qbar and applied u (n,) [N m]; learn=False freezes W; returns Status.
        """
    @property
    def P(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Riccati / Lyapunov solution (n, n)
        """
    @property
    def W(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        W (n, n)
        """
    @property
    def config(self) -> IdentifierConfig:
        ...
    @property
    def dead_zone_threshold(self) -> float:
        ...
    @property
    def error(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Delta = xhat - qbar of the last update
        """
    @property
    def gain(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        K_bar in use (n, n)
        """
    @property
    def learning_active(self) -> bool:
        """
        dead-zone flag s of the last step
        """
    @property
    def n_joints(self) -> int:
        ...
    @property
    def qbar(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        qbar = qd + Lambda q of the last measurement (n,) [rad/s]
        """
    @property
    def xhat(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        xhat (n,)
        """
class ReferenceSample:
    """
    q*, q*', q*'' at one time: q, qd, qdd, each (n,).
    """
    __hash__: typing.ClassVar[None] = None
    def __copy__(self) -> ReferenceSample:
        ...
    def __deepcopy__(self, memo: dict) -> ReferenceSample:
        ...
    def __eq__(self, arg0: ReferenceSample) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, n_joints: int, *, q: numpy.typing.ArrayLike = ..., qd: numpy.typing.ArrayLike = ..., qdd: numpy.typing.ArrayLike = ...) -> None:
        """
        Construction with the joint count and field values by keyword; the other fields keep the paper's defaults, sized n_joints.
        """
    def __ne__(self, arg0: ReferenceSample) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def n_joints(self) -> int:
        """
        The joint count every vector (n,) and matrix (n, n) field has.
        """
    @property
    def q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @q.setter
    def q(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def qd(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @qd.setter
    def qd(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def qdd(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @qdd.setter
    def qdd(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
class Reference:
    """
    A reference trajectory.
    """
    def sample(self, t: typing.SupportsFloat | typing.SupportsIndex) -> ReferenceSample:
        """
        q*, q*', q*'' at time t [s].
        """
    @property
    def n_joints(self) -> int:
        ...
class SinusoidReference(Reference):
    """
    q*_i = offset_i + amplitude_i sin(frequency_i t + phase_i).
    """
    @staticmethod
    def paper() -> SinusoidReference:
        """
        The paper's q* = (sin t, cos t), two joints.
        """
    def __eq__(self, arg0: SinusoidReference) -> bool:
        ...
    def __getstate__(self) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
        ...
    def __hash__(self) -> int:
        ...
    def __init__(self, amplitude: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], frequency: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], phase: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], offset: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    def __ne__(self, arg0: SinusoidReference) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def amplitude(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def frequency(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def offset(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def phase(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
class ConstantReference(Reference):
    """
    A set point q* (n,).
    """
    def __eq__(self, arg0: ConstantReference) -> bool:
        ...
    def __getstate__(self) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
        ...
    def __hash__(self) -> int:
        ...
    def __init__(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    def __ne__(self, arg0: ConstantReference) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def value(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
class SampledReference(Reference):
    """
    Trajectory from samples t (N,) strictly increasing and q (N, n), interpolated by a natural cubic spline; holds the end values outside [t[0], t[-1]].
    """
    def __eq__(self, arg0: SampledReference) -> bool:
        ...
    def __getstate__(self) -> tuple[typing.Any, typing.Any]:
        ...
    def __hash__(self) -> int:
        ...
    def __init__(self, t: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    def __ne__(self, arg0: SampledReference) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def times(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def values(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
class SafetyConfig:
    """
    Torque limits torque_limit (n,) [N m] (inf = off), measurement_bound (abs(q), abs(q') above it count as faults), the fault torque policy, and the fault timeout: after max_hold_ticks consecutive fault ticks the controller commands safe_torque (n,) [N m] and latches Status.fault_timeout until recovery_ticks consecutive valid ticks or reset().
    """
    __hash__: typing.ClassVar[None] = None
    fault_torque: neurocore._core.FaultTorque
    def __copy__(self) -> SafetyConfig:
        ...
    def __deepcopy__(self, memo: dict) -> SafetyConfig:
        ...
    def __eq__(self, arg0: SafetyConfig) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, n_joints: int, *, torque_limit: numpy.typing.ArrayLike = ..., measurement_bound: float = ..., fault_torque: neurocore._core.FaultTorque = ..., max_hold_ticks: int = ..., safe_torque: numpy.typing.ArrayLike = ..., recovery_ticks: int = ...) -> None:
        """
        Construction with the joint count and field values by keyword; the other fields keep the paper's defaults, sized n_joints.
        """
    def __ne__(self, arg0: SafetyConfig) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def validate(self, arg0: str) -> None:
        """
        Raises ValueError naming the first bad field.
        """
    @property
    def max_hold_ticks(self) -> int:
        ...
    @max_hold_ticks.setter
    def max_hold_ticks(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def measurement_bound(self) -> float:
        ...
    @measurement_bound.setter
    def measurement_bound(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def n_joints(self) -> int:
        """
        The joint count every vector (n,) and matrix (n, n) field has.
        """
    @property
    def recovery_ticks(self) -> int:
        ...
    @recovery_ticks.setter
    def recovery_ticks(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def safe_torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @safe_torque.setter
    def safe_torque(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def torque_limit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @torque_limit.setter
    def torque_limit(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
class ControlOutput:
    """
    One tick's output: tau, u1, u2, delta_star (n,) and status.
    """
    __hash__: typing.ClassVar[None] = None
    status: neurocore._core.Status
    def __copy__(self) -> ControlOutput:
        ...
    def __deepcopy__(self, memo: dict) -> ControlOutput:
        ...
    def __eq__(self, arg0: ControlOutput) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, n_joints: int, *, tau: numpy.typing.ArrayLike = ..., u1: numpy.typing.ArrayLike = ..., u2: numpy.typing.ArrayLike = ..., delta_star: numpy.typing.ArrayLike = ..., status: neurocore._core.Status = ...) -> None:
        """
        Construction with the joint count and field values by keyword; the other fields keep the paper's defaults, sized n_joints.
        """
    def __ne__(self, arg0: ControlOutput) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def delta_star(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @delta_star.setter
    def delta_star(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def n_joints(self) -> int:
        """
        The joint count every vector (n,) and matrix (n, n) field has.
        """
    @property
    def tau(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @tau.setter
    def tau(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def u1(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @u1.setter
    def u1(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def u2(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @u2.setter
    def u2(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
class PDConfig:
    """
    PD baseline of eq. (36): kp, kd, safety.
    """
    __hash__: typing.ClassVar[None] = None
    safety: SafetyConfig
    def __copy__(self) -> PDConfig:
        ...
    def __deepcopy__(self, memo: dict) -> PDConfig:
        ...
    def __eq__(self, arg0: PDConfig) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, n_joints: int, *, kp: float = ..., kd: float = ..., safety: SafetyConfig = ...) -> None:
        """
        Construction with the joint count and field values by keyword; the other fields keep the paper's defaults, sized n_joints.
        """
    def __ne__(self, arg0: PDConfig) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def validate(self) -> None:
        """
        Raises ValueError naming the first bad field.
        """
    @property
    def kd(self) -> float:
        ...
    @kd.setter
    def kd(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kp(self) -> float:
        ...
    @kp.setter
    def kp(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def n_joints(self) -> int:
        """
        The joint count every vector (n,) and matrix (n, n) field has.
        """
class HybridConfig:
    """
    Hybrid neuro / sliding-mode controller (theory §4): identifier, k, delta, Qc (n, n), switching, learning (False: K_bar = 0), neural_term (False: sliding mode alone), safety.
    """
    __hash__: typing.ClassVar[None] = None
    identifier: IdentifierConfig
    learning: bool
    neural_term: bool
    safety: SafetyConfig
    switching: neurocore._core.SwitchingLaw
    def __copy__(self) -> HybridConfig:
        ...
    def __deepcopy__(self, memo: dict) -> HybridConfig:
        ...
    def __eq__(self, arg0: HybridConfig) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, n_joints: int, *, identifier: IdentifierConfig = ..., k: float = ..., delta: float = ..., Qc: numpy.typing.ArrayLike = ..., switching: neurocore._core.SwitchingLaw = ..., learning: bool = ..., neural_term: bool = ..., safety: SafetyConfig = ...) -> None:
        """
        Construction with the joint count and field values by keyword; the other fields keep the paper's defaults, sized n_joints.
        """
    def __ne__(self, arg0: HybridConfig) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def validate(self) -> None:
        """
        Raises ValueError naming the first bad field.
        """
    @property
    def Qc(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @Qc.setter
    def Qc(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    @property
    def delta(self) -> float:
        ...
    @delta.setter
    def delta(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def k(self) -> float:
        ...
    @k.setter
    def k(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def n_joints(self) -> int:
        """
        The joint count every vector (n,) and matrix (n, n) field has.
        """
class Controller:
    """
    A per-tick controller.
    """
    def reset(self) -> None:
        """
        Back to the initial state (identifier included); not while a simulate() runs it.
        """
    def step(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], ref: ReferenceSample, dt: typing.SupportsFloat | typing.SupportsIndex) -> ControlOutput:
        """
        One tick: measured q, qd (n,), ReferenceSample ref, period dt [s] -> ControlOutput.
        """
    def step_buffer(self, inputs: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], tau: numpy.ndarray) -> int:
        """
        Fastest per-tick call: inputs (5n+1,) = [q (n values), qd, q*, q*', q*'', dt]; writes the torque into tau (n,) and returns the Status bits as int.
        """
    def step_into(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], ref: ReferenceSample, dt: typing.SupportsFloat | typing.SupportsIndex, out: ControlOutput) -> neurocore._core.Status:
        """
        Like step(), but writes into out (a ControlOutput you keep) and returns its status: out.tau and the other fields are views, so a Python loop creates no array per tick.
        """
    @property
    def n_joints(self) -> int:
        ...
class PDController(Controller):
    """
    tau = -kp (q - q*) - kd (q' - q*').
    """
    def __init__(self, config: PDConfig) -> None:
        ...
    @property
    def config(self) -> PDConfig:
        ...
class HybridController(Controller):
    """
    u = u1 + u2: direct linearization on the DNN identifier plus a sliding-mode compensator.
    """
    def __init__(self, config: HybridConfig) -> None:
        ...
    @property
    def Pc(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Pc (n, n) of A^T Pc + Pc A = -Qc
        """
    @property
    def config(self) -> HybridConfig:
        ...
    @property
    def identifier(self) -> DnnIdentifier:
        ...
class Disturbance:
    """
    External joint torque, the sum of: constant (n,), sine_amplitude (n,) at sine_frequency (n,) [rad/s], step (n,) from step_time [s], band-limited Gaussian random_std (n,) with corner random_bandwidth [Hz]. All [N m]; zero is off.
    """
    __hash__: typing.ClassVar[None] = None
    def __copy__(self) -> Disturbance:
        ...
    def __deepcopy__(self, memo: dict) -> Disturbance:
        ...
    def __eq__(self, arg0: Disturbance) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, n_joints: int, *, constant: numpy.typing.ArrayLike = ..., sine_amplitude: numpy.typing.ArrayLike = ..., sine_frequency: numpy.typing.ArrayLike = ..., step: numpy.typing.ArrayLike = ..., step_time: float = ..., random_std: numpy.typing.ArrayLike = ..., random_bandwidth: float = ...) -> None:
        """
        Construction with the joint count and field values by keyword; the other fields keep the paper's defaults, sized n_joints.
        """
    def __ne__(self, arg0: Disturbance) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def validate(self) -> None:
        """
        Raises ValueError naming the first bad field.
        """
    @property
    def constant(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @constant.setter
    def constant(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def n_joints(self) -> int:
        """
        The joint count every vector (n,) and matrix (n, n) field has.
        """
    @property
    def random_bandwidth(self) -> float:
        ...
    @random_bandwidth.setter
    def random_bandwidth(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def random_std(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @random_std.setter
    def random_std(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def sine_amplitude(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @sine_amplitude.setter
    def sine_amplitude(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def sine_frequency(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @sine_frequency.setter
    def sine_frequency(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def step(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @step.setter
    def step(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def step_time(self) -> float:
        ...
    @step_time.setter
    def step_time(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SimConfig:
    """
    Closed-loop run: dt [s], duration [s], log_every, integrator, q0, qd0 (n,), measurement noise_std_q / noise_std_qd (n,), disturbance, seed, max_log_bytes (the log is allocated up front; a run whose log needs more is refused, see log_bytes). q0 and qd0 default to zeros.
    """
    __hash__: typing.ClassVar[None] = None
    disturbance: Disturbance
    integrator: neurocore._core.Integrator
    def __copy__(self) -> SimConfig:
        ...
    def __deepcopy__(self, memo: dict) -> SimConfig:
        ...
    def __eq__(self, arg0: SimConfig) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, n_joints: int, *, dt: float = ..., duration: float = ..., log_every: int = ..., integrator: neurocore._core.Integrator = ..., q0: numpy.typing.ArrayLike = ..., qd0: numpy.typing.ArrayLike = ..., noise_std_q: numpy.typing.ArrayLike = ..., noise_std_qd: numpy.typing.ArrayLike = ..., disturbance: Disturbance = ..., seed: int = ..., max_log_bytes: int = ...) -> None:
        """
        Construction with the joint count and field values by keyword; the other fields keep the paper's defaults, sized n_joints.
        """
    def __ne__(self, arg0: SimConfig) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def validate(self) -> None:
        """
        Raises ValueError naming the first bad field.
        """
    @property
    def dt(self) -> float:
        ...
    @dt.setter
    def dt(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def duration(self) -> float:
        ...
    @duration.setter
    def duration(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def log_bytes(self) -> int:
        """
        bytes the run's log needs (refused above max_log_bytes)
        """
    @property
    def log_every(self) -> int:
        ...
    @log_every.setter
    def log_every(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def log_samples(self) -> int:
        ...
    @property
    def max_log_bytes(self) -> int:
        ...
    @max_log_bytes.setter
    def max_log_bytes(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def n_joints(self) -> int:
        """
        The joint count every vector (n,) and matrix (n, n) field has.
        """
    @property
    def noise_std_q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @noise_std_q.setter
    def noise_std_q(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def noise_std_qd(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @noise_std_qd.setter
    def noise_std_qd(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def q0(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @q0.setter
    def q0(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def qd0(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @qd0.setter
    def qd0(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def seed(self) -> int:
        ...
    @seed.setter
    def seed(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def steps(self) -> int:
        ...
class Plant:
    """
    A simulated arm of n joints that simulate() can drive: neurocore.RobotArm (URDF robots, optional).
    """
    @property
    def n_joints(self) -> int:
        ...
def simulate(config: SimConfig, plant: Plant, controller: Controller, reference: Reference, observer: DnnIdentifier = None) -> neurocore._core.SimLog:
    """
    Run the closed loop in C++ with the GIL released; returns SimLog. observer: a DnnIdentifier run beside the controller on the applied torque (identification under PD). Ctrl-C (KeyboardInterrupt) stops the run within milliseconds. The controller and observer may not be used from another thread while the run lasts (RuntimeError). The joint counts of config, plant, controller, reference and observer must agree (ValueError naming each otherwise); the plant (a RobotArm) may not be used from another thread while the run lasts either.
    """
