"""
neurocore C++ core: two-link arm, DNN identifier, controllers, simulator, for any joint count.
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
__all__: list[str] = ['ArmParams', 'ArmState', 'ComputedTorqueConfig', 'ComputedTorqueController', 'ConfigError', 'ConstantReference', 'ControlOutput', 'Controller', 'Disturbance', 'DnnIdentifier', 'FaultTorque', 'FrequencyCondition', 'FrictionModel', 'GainSource', 'HybridConfig', 'HybridController', 'IdentifierConfig', 'IdentifierStructure', 'Integrator', 'ModelErrors', 'NominalModel', 'PDConfig', 'PDController', 'PDGravityConfig', 'PDGravityController', 'PIDGravityConfig', 'PIDGravityController', 'Plant', 'PointToPointReference', 'PythonController', 'Reference', 'ReferenceSample', 'SafetyConfig', 'SampledReference', 'SimConfig', 'SimLog', 'SinusoidReference', 'SlotineLiConfig', 'SlotineLiController', 'Status', 'SwitchingLaw', 'TwoJointNominalModel', 'TwoLinkArm', 'TwoLinkNominalModel', 'U1Regressor', 'VectorEnv', 'cancel_runs', 'frequency_condition', 'is_fault', 'riccati_residual', 'simulate', 'solve_lyapunov', 'solve_riccati']
class ConfigError(ValueError):
    pass
class Status:
    """
    Per-tick status flags, as the per-tick calls return them. neurocore.Status is the enum.IntFlag of the same bits (combine with ``|``, test with ``&``, prints its flags). A Status compares equal to the int of its bits (so to neurocore.Status), ``&`` and ``|`` with an int give an int, and it is false when no flag is set; every call that takes a Status also takes such an int.
    
    Members:
    
      ok
    
      torque_limited
    
      measurement_fault
    
      identifier_fault
    
      plant_fault
    
      fault_timeout
    """
    __members__: typing.ClassVar[dict[str, Status]]
    fault_timeout: typing.ClassVar[Status]
    identifier_fault: typing.ClassVar[Status]
    measurement_fault: typing.ClassVar[Status]
    ok: typing.ClassVar[Status]
    plant_fault: typing.ClassVar[Status]
    torque_limited: typing.ClassVar[Status]
    def __and__(self, other: typing.Any) -> typing.Any:
        ...
    def __bool__(self) -> bool:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    @typing.overload
    def __ge__(self, other: Status) -> bool:
        ...
    @typing.overload
    def __ge__(self, other: typing.Any) -> None:
        ...
    def __getstate__(self) -> int:
        ...
    @typing.overload
    def __gt__(self, other: Status) -> bool:
        ...
    @typing.overload
    def __gt__(self, other: typing.Any) -> None:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __le__(self, other: Status) -> bool:
        ...
    @typing.overload
    def __le__(self, other: typing.Any) -> None:
        ...
    @typing.overload
    def __lt__(self, other: Status) -> bool:
        ...
    @typing.overload
    def __lt__(self, other: typing.Any) -> None:
        ...
    def __ne__(self, other: typing.Any) -> typing.Any:
        ...
    def __or__(self, other: typing.Any) -> typing.Any:
        ...
    def __rand__(self, other: typing.Any) -> typing.Any:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __ror__(self, other: typing.Any) -> typing.Any:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class FrictionModel:
    """
    Coulomb friction model of F(q').
    
    Members:
    
      sign : κ sign(q'), the paper's exact model
    
      smooth : κ tanh(q'/ε), for variable-step integrators
    """
    __members__: typing.ClassVar[dict[str, FrictionModel]]
    sign: typing.ClassVar[FrictionModel]
    smooth: typing.ClassVar[FrictionModel]
    @typing.overload
    def __eq__(self, other: FrictionModel) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: FrictionModel) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class Integrator:
    """
    Fixed-step integrator, torque held over the step.
    
    Members:
    
      rk4
    
      semi_implicit_euler
    """
    __members__: typing.ClassVar[dict[str, Integrator]]
    rk4: typing.ClassVar[Integrator]
    semi_implicit_euler: typing.ClassVar[Integrator]
    @typing.overload
    def __eq__(self, other: Integrator) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: Integrator) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class ArmParams:
    """
    Two-link arm parameters (theory §2), paper defaults. Masses [kg], lengths and radii [m], g [m/s^2], nu (2,) viscous [N m s/rad], kappa (2,) Coulomb [N m].
    """
    __hash__: typing.ClassVar[None] = None
    def __copy__(self) -> ArmParams:
        ...
    def __deepcopy__(self, memo: dict) -> ArmParams:
        ...
    def __eq__(self, arg0: ArmParams) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, m1: float = ..., m2: float = ..., l1: float = ..., l2: float = ..., r1: float = ..., r2: float = ..., m_load: float = ..., g: float = ..., nu: numpy.typing.ArrayLike = ..., kappa: numpy.typing.ArrayLike = ..., friction_model: FrictionModel = ..., friction_epsilon: float = ...) -> None:
        """
        Keyword construction from field values; the others keep the paper's defaults.
        """
    def __ne__(self, arg0: ArmParams) -> bool:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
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
    def friction_epsilon(self) -> float:
        """
        ε of the smooth friction model κ tanh(q'/ε) [rad/s]
        """
    @friction_epsilon.setter
    def friction_epsilon(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def friction_model(self) -> FrictionModel:
        """
        FrictionModel of F's Coulomb term: sign, κ sgn(q') (the paper's), or smooth, κ tanh(q'/ε)
        """
    @friction_model.setter
    def friction_model(self, arg1: FrictionModel) -> None:
        ...
    @property
    def g(self) -> float:
        """
        g: gravitational acceleration in G(q) [m/s²]
        """
    @g.setter
    def g(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kappa(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        κ_i: Coulomb friction of F(q'), (2,) [N m]
        """
    @kappa.setter
    def kappa(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def l1(self) -> float:
        """
        l1: length of link 1 [m]
        """
    @l1.setter
    def l1(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def l2(self) -> float:
        """
        l2: length of link 2 [m]
        """
    @l2.setter
    def l2(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def m1(self) -> float:
        """
        m1: mass of link 1, a solid cylinder [kg]
        """
    @m1.setter
    def m1(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def m2(self) -> float:
        """
        m2: mass of link 2, a solid cylinder [kg]
        """
    @m2.setter
    def m2(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def m_load(self) -> float:
        """
        m_L: point payload at the tip of link 2; 0 is none [kg]
        """
    @m_load.setter
    def m_load(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def nu(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        ν_i: viscous friction of F(q') = ν q' + κ sgn(q'), (2,) [N m s/rad]
        """
    @nu.setter
    def nu(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def r1(self) -> float:
        """
        r1: radius of link 1 (its inertia about the joint is m1 (r1²/4 + l1²/3)) [m]
        """
    @r1.setter
    def r1(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def r2(self) -> float:
        """
        r2: radius of link 2 [m]
        """
    @r2.setter
    def r2(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ArmState:
    """
    Arm state x = (q, q') of any plant: q (n,) [rad or m], qd (n,) [rad/s or m/s]; ArmState(q=q, qd=qd) takes n from q.
    """
    __hash__: typing.ClassVar[None] = None
    def __copy__(self) -> ArmState:
        ...
    def __deepcopy__(self, memo: dict) -> ArmState:
        ...
    def __eq__(self, arg0: ArmState) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, n_joints: typing.SupportsInt | typing.SupportsIndex | None = None, *, q: numpy.typing.ArrayLike = ..., qd: numpy.typing.ArrayLike = ...) -> None:
        """
        Construction from field values by keyword: q and qd of n values each (n_joints, when given, must agree), or at rest at zero with n_joints joints (2 when neither is given).
        """
    def __ne__(self, arg0: ArmState) -> bool:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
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
        q: joint positions, (n,) [rad] (or [m] for a prismatic joint); for the two-link arm q1 from the horizontal, q2 relative to link 1; for a robot in joint_names() order
        """
    @q.setter
    def q(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def qd(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        q': joint velocities, (n,) [rad/s] (or [m/s])
        """
    @qd.setter
    def qd(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
class FrequencyCondition:
    """
    Result of the frequency condition (paper eq. 10).
    """
    def __bool__(self) -> bool:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def min_eigenvalue(self) -> float:
        ...
    @property
    def satisfied(self) -> bool:
        ...
class IdentifierStructure:
    """
    Which signal the identifier's sigma is evaluated on.
    
    Members:
    
      parallel : sigma(xhat): the paper's choice
    
      series_parallel : sigma(qbar): Remark 2
    """
    __members__: typing.ClassVar[dict[str, IdentifierStructure]]
    parallel: typing.ClassVar[IdentifierStructure]
    series_parallel: typing.ClassVar[IdentifierStructure]
    @typing.overload
    def __eq__(self, other: IdentifierStructure) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: IdentifierStructure) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class GainSource:
    """
    Where the learning gain K_bar comes from.
    
    Members:
    
      direct : K_bar as given (Remark 3)
    
      solved : K_bar = K P, P from Riccati / Lyapunov
    """
    __members__: typing.ClassVar[dict[str, GainSource]]
    direct: typing.ClassVar[GainSource]
    solved: typing.ClassVar[GainSource]
    @typing.overload
    def __eq__(self, other: GainSource) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: GainSource) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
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
    def __init__(self, n_joints: typing.SupportsInt | typing.SupportsIndex = 2, *, structure: IdentifierStructure = ..., A: numpy.typing.ArrayLike = ..., sigma_a: numpy.typing.ArrayLike = ..., sigma_b: numpy.typing.ArrayLike = ..., sigma_c: numpy.typing.ArrayLike = ..., Lambda: numpy.typing.ArrayLike = ..., gain_source: GainSource = ..., K_bar: numpy.typing.ArrayLike = ..., K: numpy.typing.ArrayLike = ..., W_bar: numpy.typing.ArrayLike = ..., Lambda_f: numpy.typing.ArrayLike = ..., D_sigma: numpy.typing.ArrayLike = ..., Q0: numpy.typing.ArrayLike = ..., eta_bar: float = ..., xhat0: numpy.typing.ArrayLike = ..., W0: numpy.typing.ArrayLike = ..., leakage: float = ..., w_max: float = ..., xhat_bound: float = ..., w_bound: float = ...) -> None:
        """
        Construction with the joint count (the paper's 2 by default) and field values by keyword; the other fields keep the paper's defaults, sized n_joints.
        """
    def __ne__(self, arg0: IdentifierConfig) -> bool:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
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
    def gain_source(self) -> GainSource:
        """
        GainSource of K̄: direct, K_bar as given (Remark 3), or solved, K̄ = K P with P from the Riccati (parallel) or Lyapunov (series-parallel) equation
        """
    @gain_source.setter
    def gain_source(self, arg1: GainSource) -> None:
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
    def structure(self) -> IdentifierStructure:
        """
        IdentifierStructure: parallel, σ(x̂) in x̂' = A x̂ + W σ + u (the paper's), or series_parallel, σ(q̄) (Remark 2)
        """
    @structure.setter
    def structure(self, arg1: IdentifierStructure) -> None:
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
    Parallel / series-parallel DNN identifier with dead-zone learning, of the config's joint count n.
    """
    def __init__(self, config: IdentifierConfig = ...) -> None:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
        ...
    def measure(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> Status:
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
    def step(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], dt: typing.SupportsFloat | typing.SupportsIndex, learn: bool = True) -> Status:
        """
        One tick: measure(q, qd) then update(u, dt, learn). q [rad], qd [rad/s], applied input u [N m] (n,), dt [s]; returns Status.
        """
    def update(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], dt: typing.SupportsFloat | typing.SupportsIndex, learn: bool = True) -> Status:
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
        """
        A read-only copy of the configuration the identifier was built with (a write raises AttributeError: build a new one from copy.copy(identifier.config)).
        """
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
    def __init__(self, n_joints: typing.SupportsInt | typing.SupportsIndex = 2, *, q: numpy.typing.ArrayLike = ..., qd: numpy.typing.ArrayLike = ..., qdd: numpy.typing.ArrayLike = ...) -> None:
        """
        Construction with the joint count (the paper's 2 by default) and field values by keyword; the other fields keep the paper's defaults, sized n_joints.
        """
    def __ne__(self, arg0: ReferenceSample) -> bool:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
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
    A reference trajectory of n joints.
    """
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
        ...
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
    def __getstate__(self) -> tuple[..., ..., ..., ...]:
        ...
    def __hash__(self) -> int:
        ...
    def __init__(self, amplitude: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], frequency: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], phase: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], offset: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    def __ne__(self, arg0: SinusoidReference) -> bool:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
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
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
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
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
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
class PointToPointReference(Reference):
    """
    A move from start to goal (each (n,)) in move_time [s] by the minimum-jerk profile q* = start + (goal - start) s(t / move_time), s(τ) = 10 τ³ - 15 τ⁴ + 6 τ⁵ (at rest at both ends), a hold of hold_time [s] at goal, the move back and a hold at start, repeated every 2 (move_time + hold_time); start before t = 0.
    """
    def __eq__(self, arg0: PointToPointReference) -> bool:
        ...
    def __getstate__(self) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], float, float]:
        ...
    def __hash__(self) -> int:
        ...
    def __init__(self, start: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], goal: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], move_time: typing.SupportsFloat | typing.SupportsIndex, hold_time: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __ne__(self, arg0: PointToPointReference) -> bool:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def goal(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        where the move goes, (n,) [rad]
        """
    @property
    def hold_time(self) -> float:
        """
        the rest at each end between moves [s]
        """
    @property
    def move_time(self) -> float:
        """
        the duration of one move [s]
        """
    @property
    def start(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        where every move begins and the back move ends, (n,) [rad]
        """
class FaultTorque:
    """
    Torque output on a fault tick.
    
    Members:
    
      hold_last : repeat the last valid torque
    
      zero : command zero torque
    """
    __members__: typing.ClassVar[dict[str, FaultTorque]]
    hold_last: typing.ClassVar[FaultTorque]
    zero: typing.ClassVar[FaultTorque]
    @typing.overload
    def __eq__(self, other: FaultTorque) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: FaultTorque) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class SwitchingLaw:
    """
    Sliding-mode switching function of u2.
    
    Members:
    
      boundary_layer : sat(Delta*/delta), eq. (35)
    
      sign : sign(Delta*), eq. (34)
    """
    __members__: typing.ClassVar[dict[str, SwitchingLaw]]
    boundary_layer: typing.ClassVar[SwitchingLaw]
    sign: typing.ClassVar[SwitchingLaw]
    @typing.overload
    def __eq__(self, other: SwitchingLaw) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: SwitchingLaw) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class U1Regressor:
    """
    Which sigma the neural term W sigma of u1 uses.
    
    Members:
    
      identifier : the identifier's own: sigma(xhat) parallel, sigma(qbar) series-parallel
    
      xhat : sigma(xhat) for either structure, as printed
    """
    __members__: typing.ClassVar[dict[str, U1Regressor]]
    identifier: typing.ClassVar[U1Regressor]
    xhat: typing.ClassVar[U1Regressor]
    @typing.overload
    def __eq__(self, other: U1Regressor) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: U1Regressor) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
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
    def __init__(self, n_joints: typing.SupportsInt | typing.SupportsIndex = 2, *, torque_limit: numpy.typing.ArrayLike = ..., measurement_bound: float = ..., fault_torque: FaultTorque = ..., max_hold_ticks: int = ..., safe_torque: numpy.typing.ArrayLike = ..., recovery_ticks: int = ...) -> None:
        """
        Construction with the joint count (the paper's 2 by default) and field values by keyword; the other fields keep the paper's defaults, sized n_joints.
        """
    def __ne__(self, arg0: SafetyConfig) -> bool:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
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
    def fault_torque(self) -> FaultTorque:
        """
        FaultTorque of a fault tick: hold_last repeats the last valid torque, zero commands 0
        """
    @fault_torque.setter
    def fault_torque(self, arg1: FaultTorque) -> None:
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
    def __init__(self, n_joints: typing.SupportsInt | typing.SupportsIndex = 2, *, tau: numpy.typing.ArrayLike = ..., u1: numpy.typing.ArrayLike = ..., u2: numpy.typing.ArrayLike = ..., delta_star: numpy.typing.ArrayLike = ..., status: Status = ...) -> None:
        """
        Construction with the joint count (the paper's 2 by default) and field values by keyword; the other fields keep the paper's defaults, sized n_joints.
        """
    def __ne__(self, arg0: ControlOutput) -> bool:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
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
    def status(self) -> Status:
        """
        Status flags of the tick (flag bits; Status.ok is none)
        """
    @status.setter
    def status(self, arg1: Status) -> None:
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
    def __init__(self, n_joints: typing.SupportsInt | typing.SupportsIndex = 2, *, kp: float = ..., kd: float = ..., safety: SafetyConfig = ...) -> None:
        """
        Construction with the joint count (the paper's 2 by default) and field values by keyword; the other fields keep the paper's defaults, sized n_joints.
        """
    def __ne__(self, arg0: PDConfig) -> bool:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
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
    def __init__(self, n_joints: typing.SupportsInt | typing.SupportsIndex = 2, *, identifier: IdentifierConfig = ..., k: float = ..., delta: float = ..., Qc: numpy.typing.ArrayLike = ..., switching: SwitchingLaw = ..., learning: bool = ..., neural_term: bool = ..., safety: SafetyConfig = ..., u1_regressor: U1Regressor = ...) -> None:
        """
        Construction with the joint count (the paper's 2 by default) and field values by keyword; the other fields keep the paper's defaults, sized n_joints.
        """
    def __ne__(self, arg0: HybridConfig) -> bool:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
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
    def switching(self) -> SwitchingLaw:
        """
        SwitchingLaw of u2: boundary_layer, sat(Δ*/δ) of eq. (35), or sign, sgn(Δ*) of eq. (34), which chatters
        """
    @switching.setter
    def switching(self, arg1: SwitchingLaw) -> None:
        ...
    @property
    def u1_regressor(self) -> U1Regressor:
        """
        which σ u1 cancels: identifier = the identifier's own regressor (σ(q̄) series-parallel, σ(x̂) parallel), xhat = σ(x̂) always, the printed law
        """
    @u1_regressor.setter
    def u1_regressor(self, arg1: U1Regressor) -> None:
        ...
class Controller:
    """
    A per-tick controller of n joints.
    """
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
        ...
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
    def step_into(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], ref: ReferenceSample, dt: typing.SupportsFloat | typing.SupportsIndex, out: ControlOutput) -> Status:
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
    def __init__(self, config: PDConfig = ...) -> None:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
        ...
    @property
    def config(self) -> PDConfig:
        """
        A read-only copy of the configuration the controller was built with (a write raises AttributeError: build a new controller from copy.copy(controller.config)).
        """
class HybridController(Controller):
    """
    u = u1 + u2: direct linearization on the DNN identifier plus a sliding-mode compensator.
    """
    def __init__(self, config: HybridConfig = ...) -> None:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
        ...
    @property
    def Pc(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Pc (n, n) of A^T Pc + Pc A = -Qc
        """
    @property
    def config(self) -> HybridConfig:
        """
        A read-only copy of the configuration the controller was built with (a write raises AttributeError: build a new controller from copy.copy(controller.config)).
        """
    @property
    def identifier(self) -> DnnIdentifier:
        ...
class ModelErrors:
    """
    How a nominal model differs from the true plant: mass_scale (links' masses and inertias scaled; a known payload is the truth's, not scaled), payload_known (False: the tip payload is left out), friction_scale (nu and kappa scaled; 0: friction unknown).
    """
    __hash__: typing.ClassVar[None] = None
    def __copy__(self) -> ModelErrors:
        ...
    def __deepcopy__(self, memo: dict) -> ModelErrors:
        ...
    def __eq__(self, arg0: ModelErrors) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, mass_scale: float = ..., payload_known: bool = ..., friction_scale: float = ...) -> None:
        """
        Keyword construction from field values; the others keep the paper's defaults.
        """
    def __ne__(self, arg0: ModelErrors) -> bool:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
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
    def friction_scale(self) -> float:
        """
        the model's ν and κ = the truth's times this; 0 is friction unknown [dimensionless]
        """
    @friction_scale.setter
    def friction_scale(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mass_scale(self) -> float:
        """
        the model's link masses and inertias = the truth's times this, > 0 [dimensionless]
        """
    @mass_scale.setter
    def mass_scale(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def payload_known(self) -> bool:
        """
        flag: False leaves the truth's tip payload out of the model
        """
    @payload_known.setter
    def payload_known(self, arg1: bool) -> None:
        ...
class NominalModel:
    """
    What a model-based controller believes about the arm (theory §11): gravity, inverse dynamics and the regressor Y with Y theta = M(q) qr'' + C(q, q') qr' + g(q) + F(q'), linear in the parameters theta. A controller keeps its own copy of the model it is given.
    """
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
        ...
    def gravity(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        g(q) of the model, (n,) [N m].
        """
    def inverse_dynamics(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], qdd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], v: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        M(q) qdd + C(q, qd) qd + g(q) + F(v) of the model, (n,) [N m]; v = qd when not given (the model's inverse dynamics). Computed torque passes v = q*'.
        """
    def regressor(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], qr_d: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], qr_dd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Y (n, p): Y theta = M(q) qr_dd + C(q, qd) qr_d + g(q) + F(qr_d) for every theta, C the Christoffel Coriolis matrix, the friction at the reference velocity qr_d.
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
class TwoJointNominalModel:
    """
    A nominal model of two joints in fixed size (the base of TwoLinkNominalModel), with NominalModel's methods.
    """
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
        ...
    def gravity(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        g(q) of the model, (n,) [N m].
        """
    def inverse_dynamics(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], qdd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], v: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"] | None = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        M(q) qdd + C(q, qd) qd + g(q) + F(v) of the model, (n,) [N m]; v = qd when not given (the model's inverse dynamics). Computed torque passes v = q*'.
        """
    def regressor(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], qr_d: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], qr_dd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Y (n, p): Y theta = M(q) qr_dd + C(q, qd) qr_d + g(q) + F(qr_d) for every theta, C the Christoffel Coriolis matrix, the friction at the reference velocity qr_d.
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
class TwoLinkNominalModel(TwoJointNominalModel):
    """
    The paper's two-link arm as a nominal model, in closed form: theta = (a, b, d, e, f, nu1, nu2, kappa1, kappa2) (theory §11), p = 9.
    """
    @staticmethod
    def apply(truth: ArmParams, errors: ModelErrors) -> ArmParams:
        """
        The ArmParams a model with these errors has.
        """
    @staticmethod
    def with_errors(truth: ArmParams, errors: ModelErrors = ...) -> TwoLinkNominalModel:
        """
        The true arm's parameters with the stated errors applied.
        """
    def __init__(self, params: ArmParams) -> None:
        """
        The model is the arm these parameters describe.
        """
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
        ...
    @property
    def params(self) -> ArmParams:
        """
        The model's ArmParams.
        """
class PDGravityConfig:
    """
    PD + gravity compensation (theory §11): kp, kd (n,), safety.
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
    def __init__(self, n_joints: typing.SupportsInt | typing.SupportsIndex = 2, *, kp: numpy.typing.ArrayLike = ..., kd: numpy.typing.ArrayLike = ..., safety: SafetyConfig = ...) -> None:
        """
        Construction with the joint count (the paper's 2 by default) and field values by keyword; the other fields keep the paper's defaults, sized n_joints.
        """
    def __ne__(self, arg0: PDGravityConfig) -> bool:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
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
    Computed torque (theory §11): kp, kd (n,), safety.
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
    def __init__(self, n_joints: typing.SupportsInt | typing.SupportsIndex = 2, *, kp: numpy.typing.ArrayLike = ..., kd: numpy.typing.ArrayLike = ..., safety: SafetyConfig = ...) -> None:
        """
        Construction with the joint count (the paper's 2 by default) and field values by keyword; the other fields keep the paper's defaults, sized n_joints.
        """
    def __ne__(self, arg0: ComputedTorqueConfig) -> bool:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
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
    Slotine-Li adaptive control (theory §11): Lambda, k (n,), the adaptation gain Gamma (p, p), the optional box theta_min, theta_max (p,), safety. Checked against the model's p when the controller is built (validate(parameters)).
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
    def __init__(self, n_joints: typing.SupportsInt | typing.SupportsIndex = 2, *, Lambda: numpy.typing.ArrayLike = ..., k: numpy.typing.ArrayLike = ..., Gamma: numpy.typing.ArrayLike = ..., theta_min: numpy.typing.ArrayLike = ..., theta_max: numpy.typing.ArrayLike = ..., safety: SafetyConfig = ...) -> None:
        """
        Construction with the joint count (the paper's 2 by default) and field values by keyword; the other fields keep the paper's defaults, sized n_joints.
        """
    def __ne__(self, arg0: SlotineLiConfig) -> bool:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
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
    @typing.overload
    def __init__(self, config: PDGravityConfig, model: TwoJointNominalModel) -> None:
        ...
    @typing.overload
    def __init__(self, config: PDGravityConfig, model: NominalModel) -> None:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
        ...
    @property
    def config(self) -> PDGravityConfig:
        """
        A read-only copy of the configuration the controller was built with (a write raises AttributeError: build a new controller from copy.copy(controller.config)).
        """
    @property
    def model(self) -> typing.Any:
        """
        A copy of the controller's nominal model.
        """
class ComputedTorqueController(Controller):
    """
    tau = M_hat(q) (q*'' - kd e' - kp e) + C_hat q' + g_hat + F_hat: depends on all of the model.
    """
    @typing.overload
    def __init__(self, config: ComputedTorqueConfig, model: TwoJointNominalModel) -> None:
        ...
    @typing.overload
    def __init__(self, config: ComputedTorqueConfig, model: NominalModel) -> None:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
        ...
    @property
    def config(self) -> ComputedTorqueConfig:
        """
        A read-only copy of the configuration the controller was built with (a write raises AttributeError: build a new controller from copy.copy(controller.config)).
        """
    @property
    def model(self) -> typing.Any:
        """
        A copy of the controller's nominal model.
        """
class SlotineLiController(Controller):
    """
    tau = Y(q, q', qr', qr'') theta_hat - k s, theta_hat' = -Gamma Y^T s (explicit Euler after each valid tick; frozen on fault ticks): depends on the model's structure and theta_hat(0) = its parameters.
    """
    @typing.overload
    def __init__(self, config: SlotineLiConfig, model: TwoJointNominalModel) -> None:
        ...
    @typing.overload
    def __init__(self, config: SlotineLiConfig, model: NominalModel) -> None:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
        ...
    @property
    def config(self) -> SlotineLiConfig:
        """
        A read-only copy of the configuration the controller was built with (a write raises AttributeError: build a new controller from copy.copy(controller.config)).
        """
    @property
    def model(self) -> typing.Any:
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
class PIDGravityConfig:
    """
    PID + gravity compensation (docs/baselines.md): kp, ki, kd, integral_limit (n,), safety.
    """
    __hash__: typing.ClassVar[None] = None
    def __copy__(self) -> PIDGravityConfig:
        ...
    def __deepcopy__(self, memo: dict) -> PIDGravityConfig:
        ...
    def __eq__(self, arg0: PIDGravityConfig) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, n_joints: typing.SupportsInt | typing.SupportsIndex = 2, *, kp: numpy.typing.ArrayLike = ..., ki: numpy.typing.ArrayLike = ..., kd: numpy.typing.ArrayLike = ..., integral_limit: numpy.typing.ArrayLike = ..., safety: SafetyConfig = ...) -> None:
        """
        Construction with the joint count (the paper's 2 by default) and field values by keyword; the other fields keep the paper's defaults, sized n_joints.
        """
    def __ne__(self, arg0: PIDGravityConfig) -> bool:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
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
    def integral_limit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        anti-windup clamp abs(∫e_i dt) <= integral_limit_i, > 0; inf is off (the default), (n,) [rad s]
        """
    @integral_limit.setter
    def integral_limit(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def kd(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Kd of τ = -Kp e - Ki ∫e dt - Kd e' + ĝ(q), per joint, (n,) [N m s/rad]
        """
    @kd.setter
    def kd(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def ki(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Ki of τ = -Kp e - Ki ∫e dt - Kd e' + ĝ(q), per joint, (n,) [N m/(rad s)]
        """
    @ki.setter
    def ki(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def kp(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Kp of τ = -Kp e - Ki ∫e dt - Kd e' + ĝ(q), per joint, (n,) [N m/rad]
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
class PIDGravityController(Controller):
    """
    tau = -kp e - ki I - kd e' + g_hat(q), I = integral of e = q - q* dt (explicit Euler after each tick), clamped to +-integral_limit and not integrated on a torque-limited or fault tick (anti-windup); reset() sets I = 0. Depends on the model's gravity only.
    """
    @typing.overload
    def __init__(self, config: PIDGravityConfig, model: TwoJointNominalModel) -> None:
        ...
    @typing.overload
    def __init__(self, config: PIDGravityConfig, model: NominalModel) -> None:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
        ...
    @property
    def config(self) -> PIDGravityConfig:
        """
        A read-only copy of the configuration the controller was built with (a write raises AttributeError: build a new controller from copy.copy(controller.config)).
        """
    @property
    def integral(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        I (n,), the integral of e = q - q* the next tick's torque uses [rad s] (a copy).
        """
    @property
    def model(self) -> typing.Any:
        """
        A copy of the controller's nominal model.
        """
class PythonController(Controller):
    """
    A controller written in Python: tau = law(q, qd, ref, dt) every valid tick (q, qd (n,) arrays, ref a ReferenceSample, dt [s]; return n torques [N m]). Give law= a function, or subclass PythonController (call PythonController.__init__(self, n_joints, ...)) and define law(self, q, qd, ref, dt). simulate(), step(), step_into() and step_buffer() drive it like a built-in controller, through the same safety guard (SafetyConfig): its torque is limited, a non-finite one is replaced by the fault rule's (identifier_fault), bad measurements never reach it. An exception from law, or a result that is not n real numbers, stops calling it (the fault rule's torque until the run ends) and is raised again by the call that ran it. With the GIL, microseconds a tick: for trying a law, not for the real-time path.
    """
    def __init__(self, n_joints: typing.SupportsInt | typing.SupportsIndex = 2, *, safety: typing.Any = None, law: typing.Any = None) -> None:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
        ...
    @property
    def function(self) -> typing.Any:
        """
        The function given as law=, or None when the law is a subclass's method.
        """
    @property
    def safety(self) -> SafetyConfig:
        """
        A read-only copy of the SafetyConfig the controller runs under.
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
    def __init__(self, n_joints: typing.SupportsInt | typing.SupportsIndex = 2, *, constant: numpy.typing.ArrayLike = ..., sine_amplitude: numpy.typing.ArrayLike = ..., sine_frequency: numpy.typing.ArrayLike = ..., step: numpy.typing.ArrayLike = ..., step_time: float = ..., random_std: numpy.typing.ArrayLike = ..., random_bandwidth: float = ...) -> None:
        """
        Construction with the joint count (the paper's 2 by default) and field values by keyword; the other fields keep the paper's defaults, sized n_joints.
        """
    def __ne__(self, arg0: Disturbance) -> bool:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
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
    Closed-loop run: dt [s], duration [s], log_every, integrator, q0, qd0 (n,), measurement noise_std_q / noise_std_qd (n,), disturbance, seed, max_log_bytes (the log is allocated up front; a run whose log needs more is refused, see log_bytes); real actuators and sensors, each off by default: control_every, actuator_time_constant, torque_rate_limit (n,), encoder_resolution. q0 and qd0 default to the paper's (0, 0) and (3.14, 0.6) for two joints, to zeros for any other count.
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
    def __init__(self, n_joints: typing.SupportsInt | typing.SupportsIndex = 2, *, dt: float = ..., duration: float = ..., log_every: int = ..., integrator: Integrator = ..., q0: numpy.typing.ArrayLike = ..., qd0: numpy.typing.ArrayLike = ..., noise_std_q: numpy.typing.ArrayLike = ..., noise_std_qd: numpy.typing.ArrayLike = ..., disturbance: Disturbance = ..., seed: int = ..., max_log_bytes: int = ..., control_every: int = ..., actuator_time_constant: float = ..., torque_rate_limit: numpy.typing.ArrayLike = ..., encoder_resolution: float = ...) -> None:
        """
        Construction with the joint count (the paper's 2 by default) and field values by keyword; the other fields keep the paper's defaults, sized n_joints.
        """
    def __ne__(self, arg0: SimConfig) -> bool:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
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
    def actuator_time_constant(self) -> float:
        """
        T_a of the first-order torque lag tau_applied' = (tau_cmd - tau_applied) / T_a, integrated exactly over each plant step, from rest (0: off) [s]
        """
    @actuator_time_constant.setter
    def actuator_time_constant(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def control_every(self) -> int:
        """
        the control period in plant steps: the controller (and the observer) runs every control_every-th tick with dt = control_every dt, its torque held between (1: every tick) [ticks]
        """
    @control_every.setter
    def control_every(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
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
    def encoder_resolution(self) -> float:
        """
        angle per encoder count: the controller sees q rounded to a multiple of it and q' = the difference of two readings / the control period (0 on the first), not the true velocity (0: off) [rad]
        """
    @encoder_resolution.setter
    def encoder_resolution(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def integrator(self) -> Integrator:
        """
        Integrator of the plant: rk4 (the default) or semi_implicit_euler; the torque is held over the step
        """
    @integrator.setter
    def integrator(self, arg1: Integrator) -> None:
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
    @property
    def torque_rate_limit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        bound on abs(tau_applied') per joint, after the lag (inf: off), (n,) [N m/s]
        """
    @torque_rate_limit.setter
    def torque_rate_limit(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
class SimLog:
    """
    Recorded samples of one run; arrays are read-only views, time-major, n = joints: vectors (samples, n), W (samples, n, n).
    """
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
        ...
    @property
    def W(self) -> numpy.ndarray:
        ...
    @property
    def diverged(self) -> bool:
        ...
    @property
    def fixed_size(self) -> bool:
        """
        the run took the fixed-size C++ loop of its joint count (for 2, 6 and 7 joints), not the Dynamic one (any other count)
        """
    @property
    def flag_ticks(self) -> dict:
        ...
    @property
    def joints(self) -> int:
        """
        the joint count n of the run
        """
    @property
    def q(self) -> numpy.ndarray:
        ...
    @property
    def q_ref(self) -> numpy.ndarray:
        ...
    @property
    def qbar(self) -> numpy.ndarray:
        ...
    @property
    def qd(self) -> numpy.ndarray:
        ...
    @property
    def qd_ref(self) -> numpy.ndarray:
        ...
    @property
    def s(self) -> numpy.ndarray:
        ...
    @property
    def samples(self) -> int:
        ...
    @property
    def sign_changes(self) -> tuple:
        """
        per joint, sign changes of tau between consecutive ticks (zeros skipped), every tick
        """
    @property
    def status(self) -> numpy.ndarray:
        ...
    @property
    def stopped(self) -> bool:
        """
        the run was stopped (Ctrl-C) before its end
        """
    @property
    def t(self) -> numpy.ndarray:
        ...
    @property
    def tau(self) -> numpy.ndarray:
        ...
    @property
    def ticks(self) -> int:
        ...
    @property
    def torque_variation(self) -> float:
        """
        sum over every tick and joint of abs(tau_k - tau_k-1) [N m]
        """
    @property
    def u1(self) -> numpy.ndarray:
        ...
    @property
    def u2(self) -> numpy.ndarray:
        ...
    @property
    def wall_seconds(self) -> float:
        ...
    @property
    def xhat(self) -> numpy.ndarray:
        ...
class Plant:
    """
    A simulated arm of n joints that simulate() can drive: neurocore.TwoLinkArm, neurocore.RobotArm (URDF robots, optional), or a class of your own: subclass Plant, call Plant.__init__(self, n_joints) and define step(q, qd, tau, dt) returning (q, qd), the state after dt [s] with tau (n,) held. simulate() then calls it every tick (with the GIL: microseconds a tick); a non-finite result ends the run as diverged, an exception ends it and is raised again.
    """
    def __init__(self, n_joints: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
        ...
    @property
    def n_joints(self) -> int:
        ...
class TwoLinkArm(Plant):
    """
    Planar two-link arm M(q) q'' + V(q, q') q' + G(q) + F(q') = tau: a neurocore.Plant of two joints, which simulate() steps directly (the fixed-size loop).
    """
    def __init__(self, params: ArmParams = ...) -> None:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def coriolis_matrix(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"]:
        """
        V(q, q'), (2, 2), the paper's centripetal-Coriolis matrix.
        """
    def energy(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> float:
        """
        Kinetic plus potential energy [J].
        """
    def forward_dynamics(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], tau: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        q'' (2,) [rad/s^2] for torque tau (2,) [N m].
        """
    def friction(self, qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        F(q'), (2,) [N m].
        """
    def gravity(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        G(q), (2,) [N m].
        """
    def inverse_dynamics(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], qdd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        tau (2,) [N m] that produces q''.
        """
    def kinetic_energy(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> float:
        ...
    def mass_matrix(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"]:
        """
        M(q), (2, 2).
        """
    def potential_energy(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> float:
        ...
    def step(self, state: ArmState, tau: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> Status:
        """
        Advances state (ArmState of 2 joints, in place) by dt [s] with tau (2,) held; returns Status. Raises ValueError when the state has another size than 2; on a non-finite result the state is kept and Status.plant_fault returned.
        """
    @property
    def params(self) -> ArmParams:
        """
        A read-only copy of the parameters the arm was built with (a write raises AttributeError: build a new arm from copy.copy(arm.params)).
        """
class VectorEnv:
    """
    Copies of one closed loop, each advanced by control_ticks plant ticks per step() call: what neurocore.gym's environments run on (use those: neurocore.gym.NeurocoreEnv, neurocore.gym.VectorEnv). Each copy steps plants[i] under references[i] with controllers[i] as its base (None: the action is the torque), the torque clipped to torque_limit, sim's noise and disturbance drawn as simulate() draws them from reset()'s seed. Every copy starts done: reset() it first.
    """
    def __init__(self, sim: SimConfig, plants: collections.abc.Sequence[typing.Any], references: collections.abc.Sequence[typing.Any], controllers: collections.abc.Sequence[typing.Any], control_ticks: typing.SupportsInt | typing.SupportsIndex, max_steps: typing.SupportsInt | typing.SupportsIndex, torque_limit: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], tracking_weight: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], velocity_weight: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], torque_weight: typing.SupportsFloat | typing.SupportsIndex, state_bound: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
        ...
    def done(self, i: typing.SupportsInt | typing.SupportsIndex) -> bool:
        """
        copy i's episode has ended (or not started)
        """
    def observation(self, i: typing.SupportsInt | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.float64]:
        """
        copy i's observation now: (q, qd, q_ref, qd_ref), 4 n values
        """
    def reset(self, i: typing.SupportsInt | typing.SupportsIndex, q0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], qd0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], seed: typing.SupportsInt | typing.SupportsIndex) -> None:
        """
        start copy i at (q0, qd0), t = 0, its noise drawn from seed, its controller reset
        """
    def step(self, action: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], active: numpy.ndarray, obs: numpy.ndarray, reward: numpy.ndarray, terminated: numpy.ndarray, truncated: numpy.ndarray, status: numpy.ndarray, t: numpy.ndarray) -> None:
        """
        advance every active copy whose episode runs by one step under its row of action (size, n) in [-1, 1] (times torque_limit); writes each copy's entry of obs (size, 4 n), reward, terminated, truncated (bool), status (uint8) and t (size,), arrays the caller allocated once; a copy not advanced gets its observation, reward 0, no flags. One call, no Python per copy.
        """
    @property
    def n_joints(self) -> int:
        ...
    @property
    def size(self) -> int:
        """
        how many copies
        """
def cancel_runs() -> None:
    """
    Stop every simulate() under way in this process, on any thread, within about 10 ms (each raises RuntimeError). What sweep() calls on Ctrl-C.
    """
def frequency_condition(A: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], R: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], Q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> FrequencyCondition:
    """
    Check A^T R^-1 A - Q >= 1/4 (A^T R^-1 - R^-1 A) R (A^T R^-1 - R^-1 A)^T, sufficient for a positive Riccati solution. R must be positive definite.
    """
def is_fault(status: Status) -> bool:
    ...
def riccati_residual(A: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], R: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], Q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], P: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> float:
    """
    Relative Frobenius residual of the Riccati equation at P.
    """
def simulate(config: SimConfig, plant: Plant, controller: Controller, reference: Reference, observer: DnnIdentifier = None) -> SimLog:
    """
    Run the closed loop in C++ with the GIL released; returns SimLog. observer: a DnnIdentifier run beside the controller on the applied torque (identification under PD), never the controller's own identifier. The run reads a copy of config taken at the call. Ctrl-C (KeyboardInterrupt) stops the run within milliseconds. The controller and observer may not be used from another thread while the run lasts (RuntimeError). The joint counts of config, plant, controller, reference and observer must agree (ValueError naming each otherwise); the plant (a RobotArm) may not be used from another thread while the run lasts either.
    """
def solve_lyapunov(A: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], Q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
    """
    Solve  A^T P + P A = -Q  for P; A (n, n) Hurwitz, Q (n, n) symmetric (P > 0 when
    Q > 0). O(n^3) (Bartels-Stewart). SciPy's solve_continuous_lyapunov(a, q) solves
    a X + X a^H = q, so the same P is solve_continuous_lyapunov(A.T, -Q):
    
    >>> import numpy as np, scipy.linalg
    >>> from neurocore import solve_lyapunov
    >>> A = np.array([[-1.0, 2.0], [0.0, -3.0]]); Q = np.array([[2.0, 0.5], [0.5, 1.0]])
    >>> X = scipy.linalg.solve_continuous_lyapunov(A.T, -Q)
    >>> np.allclose(solve_lyapunov(A, Q), X, rtol=1e-12, atol=0)
    True
    """
def solve_riccati(A: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], R: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], Q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
    """
    Solve  A^T P + P A + P R P + Q = 0  (paper eq. 11) for the symmetric P > 0 with
    A + R P Hurwitz (the stabilizing solution). A, R, Q: (n, n); A Hurwitz, R and Q symmetric
    positive semidefinite. O(n^3) (Hamiltonian sign function, Newton refinement). Raises ValueError
    saying why when no stabilizing solution exists (for scalars: when a^2 <= r q) or it is not
    positive definite.
    
    Note the sign of P R P: this is not SciPy's CARE  a^T X + X a - X b r^-1 b^T X + q = 0, whose
    argument names these resemble. The same equation is the CARE with b = B and r = -I for any
    factor R = B B^T, or with b = I and r = -R^-1 when R is invertible; SciPy accepts such a
    negative definite r and returns the stabilizing solution, the one neurocore returns:
    
    >>> import numpy as np, scipy.linalg
    >>> from neurocore import solve_riccati
    >>> A = np.array([[-2.0, 0.3], [0.0, -2.0]]); R = np.eye(2); Q = 1.5 * np.eye(2)
    >>> P = solve_riccati(A, R, Q)
    >>> X = scipy.linalg.solve_continuous_are(A, np.eye(2), Q, -np.linalg.inv(R))
    >>> np.allclose(P, X, rtol=1e-12, atol=0)
    True
    >>> B = np.array([[1.0], [0.5]])  # R = B B^T of rank 1
    >>> X = scipy.linalg.solve_continuous_are(A, B, Q, -np.eye(1))
    >>> np.allclose(solve_riccati(A, B @ B.T, Q), X, rtol=1e-12, atol=0)
    True
    """
__version__: str = '0.1.0'
