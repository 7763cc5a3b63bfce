"""
The classes of neurocore._core for any number of joints n (C++ N = Dynamic), with the same names, fields and methods: configs are constructed with the joint count, ``HybridConfig(n_joints, **fields)``, and their defaults are the paper's sized n. The enums are those of neurocore._core.
"""
from __future__ import annotations
import neurocore._core
import numpy
import numpy.typing
import typing
__all__: list[str] = ['ComputedTorqueConfig', 'ComputedTorqueController', 'ConstantReference', 'ControlOutput', 'Controller', 'Disturbance', 'DnnIdentifier', 'HybridConfig', 'HybridController', 'IdentifierConfig', 'NominalModel', 'PDConfig', 'PDController', 'PDGravityConfig', 'PDGravityController', 'Plant', 'Reference', 'ReferenceSample', 'SafetyConfig', 'SampledReference', 'SimConfig', 'SinusoidReference', 'SlotineLiConfig', 'SlotineLiController', 'simulate']
class IdentifierConfig:
    """
    Dynamic neural network identifier configuration (theory §3), paper defaults. Vectors (n,), matrices (n, n). ``Lambda`` is the diagonal of Lambda in eq. (3).
    """
    __hash__: typing.ClassVar[None] = None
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
        """
        A in eq. (5): the network's stable (Hurwitz) linear part, (n, n) [1/s]
        """
    @A.setter
    def A(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    @property
    def D_sigma(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Dσ of A1, the sigmoid's Lipschitz bound; Q = Q0 + Dσ, (n, n) [1/s]
        """
    @D_sigma.setter
    def D_sigma(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    @property
    def K(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        K in eq. (12): K̄ = K P when gain_source is solved, (n, n) [1/s²] (P dimensionless)
        """
    @K.setter
    def K(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    @property
    def K_bar(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        K̄ = K P of the learning law W' = -s K̄ Δ σᵀ, used as given when gain_source is direct, (n, n) [1/s²]
        """
    @K_bar.setter
    def K_bar(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    @property
    def Lambda(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        diagonal of Λ in eq. (3), q̄ = q' + Λ q: positive filter gains, (n,) [1/s]
        """
    @Lambda.setter
    def Lambda(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def Lambda_f(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Λf of A2, the modelling error's weight; R = W̄ + Λf⁻¹, (n, n) [s]
        """
    @Lambda_f.setter
    def Lambda_f(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    @property
    def Q0(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Q0 of A3: Q = Q0 + Dσ, and the dead zone: W learns only while ‖Δ‖ > sqrt(η̄ / λmin(Q0)), (n, n) [1/s]
        """
    @Q0.setter
    def Q0(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    @property
    def W0(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        W(0): the initial weights, (n, n) [rad/s²] (σ is dimensionless, and u = τ enters x̂' with unit gain)
        """
    @W0.setter
    def W0(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    @property
    def W_bar(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        W̄ of eq. (8), the bound on the ideal weights; R = W̄ + Λf⁻¹ in the Riccati equation, (n, n) [1/s]
        """
    @W_bar.setter
    def W_bar(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    @property
    def eta_bar(self) -> float:
        """
        η̄ of A2: the modelling-error bound; the dead zone is sqrt(η̄ / λmin(Q0)) in rad/s [rad²/s³]
        """
    @eta_bar.setter
    def eta_bar(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gain_source(self) -> neurocore._core.GainSource:
        """
        GainSource of K̄: direct, K_bar as given (Remark 3), or solved, K̄ = K P with P from the Riccati (parallel) or Lyapunov (series-parallel) equation
        """
    @gain_source.setter
    def gain_source(self, arg1: neurocore._core.GainSource) -> None:
        ...
    @property
    def leakage(self) -> float:
        """
        σ_w of the σ-modification W' = -s K̄ Δ σᵀ - σ_w K̄ W (beyond the paper; 0 is off) [s]
        """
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
        """
        a_i of σ_i(z) = a_i / (1 + exp(-b_i z_i)) - c_i, eq. (6): the sigmoid's range, (n,) [dimensionless]
        """
    @sigma_a.setter
    def sigma_a(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def sigma_b(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        b_i of eq. (6): the sigmoid's steepness, z being x̂ or q̄, (n,) [s/rad]
        """
    @sigma_b.setter
    def sigma_b(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def sigma_c(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        c_i of eq. (6): the sigmoid's offset, (n,) [dimensionless]
        """
    @sigma_c.setter
    def sigma_c(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def structure(self) -> neurocore._core.IdentifierStructure:
        """
        IdentifierStructure: parallel, σ(x̂) in x̂' = A x̂ + W σ + u (the paper's), or series_parallel, σ(q̄) (Remark 2)
        """
    @structure.setter
    def structure(self, arg1: neurocore._core.IdentifierStructure) -> None:
        ...
    @property
    def w_bound(self) -> float:
        """
        divergence guard: an update that takes ‖W‖_F beyond it is rejected (Status.identifier_fault) [rad/s²]
        """
    @w_bound.setter
    def w_bound(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def w_max(self) -> float:
        """
        W_max: W is projected onto ‖W‖_F <= W_max (beyond the paper; inf is off) [rad/s²]
        """
    @w_max.setter
    def w_max(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def xhat0(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        x̂(0): the network's initial state, an estimate of q̄, (n,) [rad/s]
        """
    @xhat0.setter
    def xhat0(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def xhat_bound(self) -> float:
        """
        divergence guard: an update that takes some abs(x̂_i) beyond it is rejected (Status.identifier_fault) [rad/s]
        """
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
    def neural_term_xhat(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        W sigma(xhat) whatever the structure, (n,): u1's neural term as the paper prints it (HybridConfig.u1_regressor = xhat).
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
        """
        q*: the reference angles, (n,) [rad]
        """
    @q.setter
    def q(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def qd(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        q*': the reference velocities, (n,) [rad/s]
        """
    @qd.setter
    def qd(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def qdd(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        q*'': the reference accelerations, (n,) [rad/s²]
        """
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
        """
        amplitude_i of q*_i = offset_i + amplitude_i sin(frequency_i t + phase_i), (n,) [rad]
        """
    @property
    def frequency(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        frequency_i: the angular frequency ω_i of sin(ω_i t + phase_i), ω = 2π f, (n,) [rad/s]
        """
    @property
    def offset(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        offset_i: the centre of q*_i, (n,) [rad]
        """
    @property
    def phase(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        phase_i of sin(frequency_i t + phase_i), (n,) [rad]
        """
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
        """
        q*: the set point, (n,) [rad]
        """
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
        """
        the sample times t, strictly increasing, (N,) [s]
        """
    @property
    def values(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        q* at the sample times, (N, n) [rad]
        """
class SafetyConfig:
    """
    Torque limits torque_limit (n,) [N m] (inf = off), measurement_bound (abs(q), abs(q') above it count as faults), the fault torque policy, and the fault timeout: after max_hold_ticks consecutive fault ticks the controller commands safe_torque (n,) [N m] and latches Status.fault_timeout until recovery_ticks consecutive valid ticks or reset().
    """
    __hash__: typing.ClassVar[None] = None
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
    def fault_torque(self) -> neurocore._core.FaultTorque:
        """
        FaultTorque of a fault tick: hold_last repeats the last valid torque, zero commands 0
        """
    @fault_torque.setter
    def fault_torque(self, arg1: neurocore._core.FaultTorque) -> None:
        ...
    @property
    def max_hold_ticks(self) -> int:
        """
        consecutive fault ticks after which the controller commands safe_torque and latches Status.fault_timeout (100: 10 ms at 10 kHz) [ticks]
        """
    @max_hold_ticks.setter
    def max_hold_ticks(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def measurement_bound(self) -> float:
        """
        a measured abs(q_i) or abs(q'_i), or a reference abs(q*_i), abs(q*'_i) or abs(q*''_i), above this is treated like NaN (Status.measurement_fault) [rad, rad/s or rad/s², as the quantity]
        """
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
        """
        consecutive valid ticks that clear the fault-timeout latch; the last of them commands the normal torque [ticks]
        """
    @recovery_ticks.setter
    def recovery_ticks(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def safe_torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        torque while the fault timeout is latched; finite and within torque_limit, (n,) [N m]
        """
    @safe_torque.setter
    def safe_torque(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def torque_limit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        per-joint limit abs(τ_i) <= torque_limit_i: the torque is clipped (Status.torque_limited); inf is off (the default), (n,) [N m]
        """
    @torque_limit.setter
    def torque_limit(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
class ControlOutput:
    """
    One tick's output: tau, u1, u2, delta_star (n,) and status.
    """
    __hash__: typing.ClassVar[None] = None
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
        """
        Δ* = q̄ - x* = e' + Λ e: the sliding variable (hybrid; 0 for PD and on a fault tick), (n,) [rad/s]
        """
    @delta_star.setter
    def delta_star(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def n_joints(self) -> int:
        """
        The joint count every vector (n,) and matrix (n, n) field has.
        """
    @property
    def status(self) -> neurocore._core.Status:
        """
        Status flags of the tick (flag bits; Status.ok is none)
        """
    @status.setter
    def status(self, arg1: neurocore._core.Status) -> None:
        ...
    @property
    def tau(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        τ: the torque to apply, u1 + u2 after the limits (or the fault torque), always finite, (n,) [N m]
        """
    @tau.setter
    def tau(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def u1(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        u1 of eq. (28): direct linearization φ - A x* - W σ (hybrid; 0 for PD and on a fault tick), (n,) [N m]
        """
    @u1.setter
    def u1(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def u2(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        u2 of eqs. (34)/(35): sliding-mode compensator -k Pc⁻¹ sat(Δ*/δ) (hybrid; 0 for PD and on a fault tick), (n,) [N m]
        """
    @u2.setter
    def u2(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
class PDConfig:
    """
    PD baseline of eq. (36): kp, kd, safety.
    """
    __hash__: typing.ClassVar[None] = None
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
        """
        kd of eq. (36): velocity gain [N m s/rad]
        """
    @kd.setter
    def kd(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kp(self) -> float:
        """
        kp of eq. (36), τ = -kp (q - q*) - kd (q' - q*'): position gain [N m/rad]
        """
    @kp.setter
    def kp(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def n_joints(self) -> int:
        """
        The joint count every vector (n,) and matrix (n, n) field has.
        """
    @property
    def safety(self) -> SafetyConfig:
        """
        SafetyConfig: torque limits and what a fault tick commands
        """
    @safety.setter
    def safety(self, arg1: SafetyConfig) -> None:
        ...
class HybridConfig:
    """
    Hybrid neuro / sliding-mode controller (theory §4): identifier, k, delta, Qc (n, n), switching, learning (False: K_bar = 0), neural_term (False: sliding mode alone), u1_regressor (the sigma of u1's W sigma: U1Regressor), safety.
    """
    __hash__: typing.ClassVar[None] = None
    def __copy__(self) -> HybridConfig:
        ...
    def __deepcopy__(self, memo: dict) -> HybridConfig:
        ...
    def __eq__(self, arg0: HybridConfig) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, n_joints: int, *, identifier: IdentifierConfig = ..., k: float = ..., delta: float = ..., Qc: numpy.typing.ArrayLike = ..., switching: neurocore._core.SwitchingLaw = ..., learning: bool = ..., neural_term: bool = ..., safety: SafetyConfig = ..., u1_regressor: neurocore._core.U1Regressor = ...) -> None:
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
        """
        Qc in Aᵀ Pc + Pc A = -Qc, the Lyapunov equation that gives the Pc of u2, (n, n) [1/s] (Pc dimensionless)
        """
    @Qc.setter
    def Qc(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    @property
    def delta(self) -> float:
        """
        δ in eq. (35): boundary-layer width of sat(Δ*/δ); once inside the layer abs(e_i) <= δ/λ_i [rad/s]
        """
    @delta.setter
    def delta(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def identifier(self) -> IdentifierConfig:
        """
        IdentifierConfig of the DNN of eq. (5) the controller owns; its Λ and A are the controller's too
        """
    @identifier.setter
    def identifier(self, arg1: IdentifierConfig) -> None:
        ...
    @property
    def k(self) -> float:
        """
        k in eqs. (34)/(35): sliding-mode gain, u2 = -k Pc⁻¹ sat(Δ*/δ) [N m]; Theorem 2 needs k > λmax(Pc)·sup‖d‖
        """
    @k.setter
    def k(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def learning(self) -> bool:
        """
        flag: False freezes W at W(0) (K̄ = 0, no leakage)
        """
    @learning.setter
    def learning(self, arg1: bool) -> None:
        ...
    @property
    def n_joints(self) -> int:
        """
        The joint count every vector (n,) and matrix (n, n) field has.
        """
    @property
    def neural_term(self) -> bool:
        """
        flag: False leaves W σ out of u1 (u1 = φ - A x*): the sliding-mode compensator alone
        """
    @neural_term.setter
    def neural_term(self, arg1: bool) -> None:
        ...
    @property
    def safety(self) -> SafetyConfig:
        """
        SafetyConfig: torque limits and what a fault tick commands
        """
    @safety.setter
    def safety(self, arg1: SafetyConfig) -> None:
        ...
    @property
    def switching(self) -> neurocore._core.SwitchingLaw:
        """
        SwitchingLaw of u2: boundary_layer, sat(Δ*/δ) of eq. (35), or sign, sgn(Δ*) of eq. (34), which chatters
        """
    @switching.setter
    def switching(self, arg1: neurocore._core.SwitchingLaw) -> None:
        ...
    @property
    def u1_regressor(self) -> neurocore._core.U1Regressor:
        """
        which σ u1 cancels: identifier = the identifier's own regressor (σ(q̄) series-parallel, σ(x̂) parallel), xhat = σ(x̂) always, the printed law
        """
    @u1_regressor.setter
    def u1_regressor(self, arg1: neurocore._core.U1Regressor) -> None:
        ...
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
class NominalModel:
    """
    What a model-based controller believes about the arm (theory §10): gravity, inverse dynamics and the regressor Y with Y theta = M(q) qr'' + C(q, q') qr' + g(q) + F(q'), linear in the parameters theta. A controller keeps its own copy of the model it is given.
    """
    def gravity(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        g(q) of the model, (n,) [N m].
        """
    def inverse_dynamics(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], qdd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        M(q) qdd + C(q, qd) qd + g(q) + F(qd) of the model, (n,) [N m].
        """
    def regressor(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], qr_d: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], qr_dd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Y (2, p): Y theta = M(q) qr_dd + C(q, qd) qr_d + g(q) + F(qd) for every theta, C the Christoffel Coriolis matrix.
        """
    @property
    def n_joints(self) -> int:
        ...
    @property
    def parameter_count(self) -> int:
        """
        p, the size of theta [count].
        """
    @property
    def parameters(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        theta (p,): the model's parameters (a copy).
        """
class PDGravityConfig:
    """
    PD + gravity compensation (theory §10): kp, kd (n,), safety.
    """
    __hash__: typing.ClassVar[None] = None
    def __copy__(self) -> PDGravityConfig:
        ...
    def __deepcopy__(self, memo: dict) -> PDGravityConfig:
        ...
    def __eq__(self, arg0: PDGravityConfig) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, n_joints: int, *, kp: numpy.typing.ArrayLike = ..., kd: numpy.typing.ArrayLike = ..., safety: SafetyConfig = ...) -> None:
        """
        Construction with the joint count and field values by keyword; the other fields keep the paper's defaults, sized n_joints.
        """
    def __ne__(self, arg0: PDGravityConfig) -> bool:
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
    def kd(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Kd of τ = -Kp e - Kd e' + ĝ(q), per joint, (n,) [N m s/rad]
        """
    @kd.setter
    def kd(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def kp(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Kp of τ = -Kp e - Kd e' + ĝ(q), per joint, (n,) [N m/rad]
        """
    @kp.setter
    def kp(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def n_joints(self) -> int:
        """
        The joint count every vector (n,) and matrix (n, n) field has.
        """
    @property
    def safety(self) -> SafetyConfig:
        """
        SafetyConfig: torque limits and what a fault tick commands
        """
    @safety.setter
    def safety(self, arg1: SafetyConfig) -> None:
        ...
class ComputedTorqueConfig:
    """
    Computed torque (theory §10): kp, kd (n,), safety.
    """
    __hash__: typing.ClassVar[None] = None
    def __copy__(self) -> ComputedTorqueConfig:
        ...
    def __deepcopy__(self, memo: dict) -> ComputedTorqueConfig:
        ...
    def __eq__(self, arg0: ComputedTorqueConfig) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, n_joints: int, *, kp: numpy.typing.ArrayLike = ..., kd: numpy.typing.ArrayLike = ..., safety: SafetyConfig = ...) -> None:
        """
        Construction with the joint count and field values by keyword; the other fields keep the paper's defaults, sized n_joints.
        """
    def __ne__(self, arg0: ComputedTorqueConfig) -> bool:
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
    def kd(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Kd = 2ω of e'' + Kd e' + Kp e = 0, per joint, (n,) [1/s]
        """
    @kd.setter
    def kd(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def kp(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Kp = ω² of e'' + Kd e' + Kp e = 0 (exact model), per joint, (n,) [1/s²]
        """
    @kp.setter
    def kp(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def n_joints(self) -> int:
        """
        The joint count every vector (n,) and matrix (n, n) field has.
        """
    @property
    def safety(self) -> SafetyConfig:
        """
        SafetyConfig: torque limits and what a fault tick commands
        """
    @safety.setter
    def safety(self, arg1: SafetyConfig) -> None:
        ...
class SlotineLiConfig:
    """
    Slotine-Li adaptive control (theory §10): Lambda, k (n,), the adaptation gain Gamma (p, p), the optional box theta_min, theta_max (p,), safety. Checked against the model's p when the controller is built (validate(parameters)).
    """
    __hash__: typing.ClassVar[None] = None
    def __copy__(self) -> SlotineLiConfig:
        ...
    def __deepcopy__(self, memo: dict) -> SlotineLiConfig:
        ...
    def __eq__(self, arg0: SlotineLiConfig) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, n_joints: int, *, Lambda: numpy.typing.ArrayLike = ..., k: numpy.typing.ArrayLike = ..., Gamma: numpy.typing.ArrayLike = ..., theta_min: numpy.typing.ArrayLike = ..., theta_max: numpy.typing.ArrayLike = ..., safety: SafetyConfig = ...) -> None:
        """
        Construction with the joint count and field values by keyword; the other fields keep the paper's defaults, sized n_joints.
        """
    def __ne__(self, arg0: SlotineLiConfig) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def validate(self, parameters: typing.SupportsInt | typing.SupportsIndex) -> None:
        """
        Raises ValueError naming the first bad field, for a model of p = parameters.
        """
    @property
    def Gamma(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Γ of θ̂' = -Γ Yᵀ s: symmetric positive semidefinite, (p, p); 0 turns adaptation off [θ² per (N m rad/s s), per entry]
        """
    @Gamma.setter
    def Gamma(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    @property
    def Lambda(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Λ of s = e' + Λ e and q'r = q*' - Λ e, per joint, (n,) [1/s]
        """
    @Lambda.setter
    def Lambda(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def k(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        K of the feedback -K s, per joint, (n,) [N m s/rad]
        """
    @k.setter
    def k(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def n_joints(self) -> int:
        """
        The joint count every vector (n,) and matrix (n, n) field has.
        """
    @property
    def safety(self) -> SafetyConfig:
        """
        SafetyConfig: torque limits and what a fault tick commands
        """
    @safety.setter
    def safety(self, arg1: SafetyConfig) -> None:
        ...
    @property
    def theta_max(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        upper bounds of the projection box of θ̂, (p,) or empty; the model's θ must lie in the box [θ's units]
        """
    @theta_max.setter
    def theta_max(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def theta_min(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        lower bounds of the projection box of θ̂, (p,) or empty (no projection); -inf leaves one open [θ's units]
        """
    @theta_min.setter
    def theta_min(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
class PDGravityController(Controller):
    """
    tau = -kp (q - q*) - kd (q' - q*') + g_hat(q): depends on the model's gravity only.
    """
    def __init__(self, config: PDGravityConfig, model: NominalModel) -> None:
        ...
    @property
    def config(self) -> PDGravityConfig:
        ...
    @property
    def model(self) -> NominalModel:
        """
        A copy of the controller's nominal model.
        """
class ComputedTorqueController(Controller):
    """
    tau = M_hat(q) (q*'' - kd e' - kp e) + C_hat q' + g_hat + F_hat: depends on all of the model.
    """
    def __init__(self, config: ComputedTorqueConfig, model: NominalModel) -> None:
        ...
    @property
    def config(self) -> ComputedTorqueConfig:
        ...
    @property
    def model(self) -> NominalModel:
        """
        A copy of the controller's nominal model.
        """
class SlotineLiController(Controller):
    """
    tau = Y(q, q', qr', qr'') theta_hat - k s, theta_hat' = -Gamma Y^T s (explicit Euler after each valid tick; frozen on fault ticks): depends on the model's structure and theta_hat(0) = its parameters.
    """
    def __init__(self, config: SlotineLiConfig, model: NominalModel) -> None:
        ...
    @property
    def config(self) -> SlotineLiConfig:
        ...
    @property
    def model(self) -> NominalModel:
        """
        A copy of the controller's nominal model.
        """
    @property
    def s(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        s = e' + Lambda e of the last valid tick, (n,) [rad/s] (a copy).
        """
    @property
    def theta_hat(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        theta_hat (p,), the adapted parameters (a copy).
        """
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
        """
        constant torque, (n,) [N m]
        """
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
        """
        corner frequency f_c of the random torque's first-order filter, in Hz, not rad/s (its correlation at a lag h is exp(-2π f_c h)) [Hz]
        """
    @random_bandwidth.setter
    def random_bandwidth(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def random_std(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        stationary standard deviation of the band-limited Gaussian torque (first-order filtered white noise), 0 is off, (n,) [N m]
        """
    @random_std.setter
    def random_std(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def sine_amplitude(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        amplitude of the sine torque sine_amplitude_i sin(sine_frequency_i t), (n,) [N m]
        """
    @sine_amplitude.setter
    def sine_amplitude(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def sine_frequency(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        angular frequency ω_i of the sine torque sin(ω_i t), in rad/s, not Hz (ω = 2π f), (n,) [rad/s]
        """
    @sine_frequency.setter
    def sine_frequency(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def step(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        step torque, applied from step_time on, (n,) [N m]
        """
    @step.setter
    def step(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def step_time(self) -> float:
        """
        time the step torque starts [s]
        """
    @step_time.setter
    def step_time(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SimConfig:
    """
    Closed-loop run: dt [s], duration [s], log_every, integrator, q0, qd0 (n,), measurement noise_std_q / noise_std_qd (n,), disturbance, seed, max_log_bytes (the log is allocated up front; a run whose log needs more is refused, see log_bytes). q0 and qd0 default to zeros.
    """
    __hash__: typing.ClassVar[None] = None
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
    def disturbance(self) -> Disturbance:
        """
        Disturbance: the external joint torque d(t) on the plant (the controller and identifier do not see it)
        """
    @disturbance.setter
    def disturbance(self, arg1: Disturbance) -> None:
        ...
    @property
    def dt(self) -> float:
        """
        control and integration step, at most 1e-2 (1e-4: 10 kHz) [s]
        """
    @dt.setter
    def dt(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def duration(self) -> float:
        """
        simulated time [s]
        """
    @duration.setter
    def duration(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def integrator(self) -> neurocore._core.Integrator:
        """
        Integrator of the plant: rk4 (the default) or semi_implicit_euler; the torque is held over the step
        """
    @integrator.setter
    def integrator(self, arg1: neurocore._core.Integrator) -> None:
        ...
    @property
    def log_bytes(self) -> int:
        """
        what the run's log needs (refused above max_log_bytes) [bytes]
        """
    @property
    def log_every(self) -> int:
        """
        record every log_every-th tick [ticks]
        """
    @log_every.setter
    def log_every(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def log_samples(self) -> int:
        """
        samples the log holds, ceil(steps / log_every) [count]
        """
    @property
    def max_log_bytes(self) -> int:
        """
        cap on the log, which is allocated before the loop: a run whose log needs more is refused (default 4 GiB) [bytes]
        """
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
        """
        standard deviation of the Gaussian measurement noise on q, white at the control rate, (n,) [rad]
        """
    @noise_std_q.setter
    def noise_std_q(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def noise_std_qd(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        standard deviation of the Gaussian measurement noise on q', (n,) [rad/s]
        """
    @noise_std_qd.setter
    def noise_std_qd(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def q0(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        q(0): initial joint angles, (n,) [rad]
        """
    @q0.setter
    def q0(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def qd0(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        q'(0): initial joint velocities, (n,) [rad/s]
        """
    @qd0.setter
    def qd0(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def seed(self) -> int:
        """
        seeds the measurement noise and the random disturbance (an integer, dimensionless)
        """
    @seed.setter
    def seed(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def steps(self) -> int:
        """
        ticks the run takes, round(duration / dt) [ticks]
        """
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
