"""
neurocore RobotArm: robots from URDF files simulated by Pinocchio (optional).
"""
from __future__ import annotations
import collections.abc
import neurocore._core
import numpy
import numpy.typing
import typing
__all__: list[str] = ['RobotArm', 'RobotArmConfig', 'RobotDynamics', 'RobotNominalModel', 'pinocchio_version']
class RobotDynamics:
    """
    The forward dynamics of RobotArm.step and forward_dynamics.
    
    Members:
    
      automatic : the serial-chain articulated-body algorithm when the robot is a serial chain of revolute and prismatic joints, else pinocchio.aba (default)
    
      pinocchio : pinocchio.aba always: the reference
    """
    __members__: typing.ClassVar[dict[str, RobotDynamics]]
    automatic: typing.ClassVar[RobotDynamics]
    pinocchio: typing.ClassVar[RobotDynamics]
    @typing.overload
    def __eq__(self, other: RobotDynamics) -> bool:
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
    def __ne__(self, other: RobotDynamics) -> bool:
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
class RobotArmConfig:
    """
    RobotArm options: nu, kappa (n,) per-joint viscous [N m s/rad] and Coulomb [N m] friction (empty: zero), friction_model, friction_epsilon [rad/s], payload_mass [kg] at payload_offset (3,) [m] in payload_frame (empty: the last joint's child link), locked_joints (names), dynamics (RobotDynamics). Sizes and names are checked when the robot is built.
    """
    __hash__: typing.ClassVar[None] = None
    def __copy__(self) -> RobotArmConfig:
        ...
    def __deepcopy__(self, memo: dict) -> RobotArmConfig:
        ...
    def __eq__(self, arg0: RobotArmConfig) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Keyword construction from field values; the others keep the paper's defaults.
        """
    def __ne__(self, arg0: RobotArmConfig) -> bool:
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
    def dynamics(self) -> RobotDynamics:
        """
        RobotDynamics of step and forward_dynamics: automatic (neurocore's serial-chain articulated-body algorithm when the robot is a serial chain, else Pinocchio's) or pinocchio (pinocchio.aba always, the reference)
        """
    @dynamics.setter
    def dynamics(self, arg1: RobotDynamics) -> None:
        ...
    @property
    def friction_epsilon(self) -> float:
        """
        ε of the smooth friction model κ tanh(q'/ε) [rad/s]
        """
    @friction_epsilon.setter
    def friction_epsilon(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def friction_model(self) -> neurocore._core.FrictionModel:
        """
        FrictionModel of the Coulomb term: sign, κ sgn(q'), or smooth, κ tanh(q'/ε)
        """
    @friction_model.setter
    def friction_model(self, arg1: neurocore._core.FrictionModel) -> None:
        ...
    @property
    def kappa(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        κ_i: Coulomb friction per unlocked joint; empty is zero, (n,) [N m]
        """
    @kappa.setter
    def kappa(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def locked_joints(self) -> list[str]:
        """
        names of the joints held at 0 and removed from q (a gripper's fingers, say)
        """
    @locked_joints.setter
    def locked_joints(self, arg1: collections.abc.Sequence[str]) -> None:
        ...
    @property
    def nu(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        ν_i: viscous friction per unlocked joint, in joint_names() order; empty is zero, (n,) [N m s/rad]
        """
    @nu.setter
    def nu(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def payload_frame(self) -> str:
        """
        name of the URDF link or frame the payload is fixed to; empty: the child link of the last joint
        """
    @payload_frame.setter
    def payload_frame(self, arg1: str) -> None:
        ...
    @property
    def payload_mass(self) -> float:
        """
        point payload at payload_offset in payload_frame; 0 is none [kg]
        """
    @payload_mass.setter
    def payload_mass(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def payload_offset(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        the payload's position in payload_frame, (3,) [m]
        """
    @payload_offset.setter
    def payload_offset(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
class RobotArm(neurocore._core.Plant):
    """
    A fixed-base robot from a URDF, M(q) q'' + C(q, q') q' + G(q) + F(q') = tau, with Pinocchio's model and neurocore's friction F (forward dynamics: neurocore's serial-chain articulated-body algorithm on a serial chain, else pinocchio.aba; see dynamics): a neurocore.Plant, which neurocore.simulate() drives. Not for use by two threads at once (it owns one workspace); copy.copy gives another. Robots compare equal when their URDF text and config are; they pickle as both.
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def from_urdf(path: typing.Any, *, friction: typing.Any = None, payload: typing.Any = None, locked_joints: typing.Any = None, dynamics: typing.Any = None, config: typing.Any = None) -> RobotArm:
        """
        Builds the robot of a URDF file (path: str or os.PathLike). Keywords: friction = dict(nu=[...], kappa=[...], model=FrictionModel, epsilon=float), per-joint viscous [N m s/rad] and Coulomb [N m] friction (default zero); payload = a mass [kg] at the child link of the last joint, or dict(mass=, frame=link or frame name, offset=(3,) [m] in that frame); locked_joints = joint names held at 0 and removed (a gripper's fingers); dynamics = 'automatic' (default: the serial-chain articulated-body algorithm when the robot is a serial chain, else Pinocchio's) or 'pinocchio' (pinocchio.aba always, the reference), or a RobotDynamics; config = a RobotArmConfig the other keywords override. Meshes are never loaded. Raises ConfigError (a ValueError) naming the bad field.
        """
    @staticmethod
    def from_urdf_string(urdf: str, *, friction: typing.Any = None, payload: typing.Any = None, locked_joints: typing.Any = None, dynamics: typing.Any = None, config: typing.Any = None) -> RobotArm:
        """
        Like from_urdf, from the URDF's XML text.
        """
    def __copy__(self) -> RobotArm:
        ...
    def __deepcopy__(self, memo: dict) -> RobotArm:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __getstate__(self) -> tuple:
        ...
    def __ne__(self, arg0: typing.Any) -> bool:
        ...
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def coriolis_times_qd(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        C(q, q') q', (n,), the Coriolis and centripetal torques.
        """
    def forward_dynamics(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], tau: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        q'' (n,) for torque tau (n,), by the articulated-body algorithm.
        """
    def friction(self, qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        F(q'), (n,).
        """
    def gravity(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        G(q), (n,).
        """
    def inverse_dynamics(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], qdd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        tau (n,) that produces q'' (recursive Newton-Euler plus friction).
        """
    def mass_matrix(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        M(q), (n, n), symmetric.
        """
    def step(self, state: neurocore._core.ArmState, tau: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], dt: typing.SupportsFloat | typing.SupportsIndex, method: neurocore._core.Integrator = ...) -> neurocore._core.Status:
        """
        Advances state (ArmState, in place) by dt [s] with tau (n,) held; returns Status. Raises ValueError naming the argument when tau or the state has another size than n_joints; on a non-finite result or a bad dt the state is kept and Status.plant_fault returned.
        """
    @property
    def config(self) -> RobotArmConfig:
        """
        A read-only copy of the RobotArmConfig in use (nu and kappa of n_joints values; a write raises AttributeError: build a new arm from copy.copy(arm.config)).
        """
    @property
    def dynamics(self) -> str:
        """
        The forward dynamics step and forward_dynamics run: 'serial_aba' (neurocore's articulated-body algorithm for serial chains) or 'pinocchio' (pinocchio.aba); config.dynamics chooses, dynamics_reason says why.
        """
    @property
    def dynamics_reason(self) -> str:
        """
        Why dynamics is what it is, in a sentence (a tree, say: which joint does not hang from the one before it).
        """
    @property
    def effort_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (n,) joint torque (force) limits from the URDF [N m or N].
        """
    @property
    def joint_names(self) -> list[str]:
        """
        The unlocked joints' URDF names, in the order of q.
        """
    @property
    def n_joints(self) -> int:
        """
        Unlocked 1-DoF joints, the size of q, q' and tau [count].
        """
    @property
    def name(self) -> str:
        """
        The URDF's robot name.
        """
    @property
    def position_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (n, 2) array of [lower, upper] joint positions from the URDF [rad or m].
        """
    @property
    def urdf(self) -> str:
        """
        The URDF text the robot was built from.
        """
    @property
    def urdf_path(self) -> typing.Any:
        """
        The absolute path of the URDF file it was built from (from_urdf), or None.
        """
    @property
    def velocity_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (n,) joint speed limits from the URDF [rad/s or m/s].
        """
class RobotNominalModel(neurocore._core.NominalModel):
    """
    The nominal model of a URDF robot through Pinocchio: the model RobotArm builds from the same URDF and config (truth), with ModelErrors applied. theta = the 10 dynamic parameters of each body, then nu and kappa per joint: p = 12 n.
    """
    @staticmethod
    def from_urdf(path: typing.Any, truth: RobotArmConfig = ..., errors: neurocore._core.ModelErrors = ...) -> RobotNominalModel:
        """
        From a URDF file (str or os.PathLike) and the true robot's RobotArmConfig.
        """
    @staticmethod
    def from_urdf_string(urdf: str, truth: RobotArmConfig = ..., errors: neurocore._core.ModelErrors = ...) -> RobotNominalModel:
        """
        Like from_urdf, from the URDF's XML text.
        """
    @staticmethod
    def of(robot: typing.Any, errors: neurocore._core.ModelErrors = ...) -> RobotNominalModel:
        """
        The nominal model of a RobotArm (its URDF text and config) with these errors.
        """
    def __reduce__(self) -> tuple:
        ...
    def __reduce_ex__(self, protocol: typing.Any) -> tuple:
        ...
    def coriolis_matrix(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        C(q, q') of the model (Pinocchio's), (n, n).
        """
    def mass_matrix(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        M(q) of the model, (n, n).
        """
    @property
    def config(self) -> RobotArmConfig:
        """
        The model's RobotArmConfig: the truth's with the errors applied.
        """
pinocchio_version: str = '4.1.0'
