"""
neurocore MujocoArm: MJCF/URDF robots simulated by MuJoCo (optional).
"""
from __future__ import annotations
import collections.abc
import neurocore._core
import numpy
import numpy.typing
import typing
__all__: list[str] = ['MujocoArm', 'MujocoArmConfig', 'MujocoIntegrator', 'mujoco_header_version', 'mujoco_version']
class MujocoIntegrator:
    """
    MuJoCo's integrator for a MujocoArm (mjOption.integrator).
    
    Members:
    
      model : the model's <option integrator>
    
      euler : semi-implicit Euler, damping implicit
    
      rk4 : 4th-order Runge-Kutta (default)
    
      implicit : implicit in velocity
    
      implicitfast : implicit in velocity, no RNE derivative
    """
    __members__: typing.ClassVar[dict[str, MujocoIntegrator]]
    euler: typing.ClassVar[MujocoIntegrator]
    implicit: typing.ClassVar[MujocoIntegrator]
    implicitfast: typing.ClassVar[MujocoIntegrator]
    model: typing.ClassVar[MujocoIntegrator]
    rk4: typing.ClassVar[MujocoIntegrator]
    @typing.overload
    def __eq__(self, other: MujocoIntegrator) -> bool:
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
    def __ne__(self, other: MujocoIntegrator) -> bool:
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
class MujocoArmConfig:
    """
    MujocoArm options: timestep [s] (MuJoCo's; 0 keeps the model's), integrator, contact, joint_limits, friction_loss (False disables each in MuJoCo), locked_joints (names removed before compiling, their bodies welded).
    """
    __hash__: typing.ClassVar[None] = None
    def __copy__(self) -> MujocoArmConfig:
        ...
    def __deepcopy__(self, memo: dict) -> MujocoArmConfig:
        ...
    def __eq__(self, arg0: MujocoArmConfig) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Keyword construction from field values; the others keep the paper's defaults.
        """
    def __ne__(self, arg0: MujocoArmConfig) -> bool:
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
    def contact(self) -> bool:
        """
        flag: False disables contact forces (mjDSBL_CONTACT)
        """
    @contact.setter
    def contact(self, arg1: bool) -> None:
        ...
    @property
    def friction_loss(self) -> bool:
        """
        flag: False drops the joints' dry friction (mjDSBL_FRICTIONLOSS)
        """
    @friction_loss.setter
    def friction_loss(self, arg1: bool) -> None:
        ...
    @property
    def integrator(self) -> MujocoIntegrator:
        """
        MujocoIntegrator: rk4 (default), euler, implicit, implicitfast, or model (the model's <option>)
        """
    @integrator.setter
    def integrator(self, arg1: MujocoIntegrator) -> None:
        ...
    @property
    def joint_limits(self) -> bool:
        """
        flag: False stops enforcing joint ranges (mjDSBL_LIMIT)
        """
    @joint_limits.setter
    def joint_limits(self, arg1: bool) -> None:
        ...
    @property
    def locked_joints(self) -> list[str]:
        """
        names of the joints removed before compiling, their bodies welded at the reference pose
        """
    @locked_joints.setter
    def locked_joints(self, arg1: collections.abc.Sequence[str]) -> None:
        ...
    @property
    def timestep(self) -> float:
        """
        MuJoCo's opt.timestep h; step(dt) runs dt/h MuJoCo steps, so dt must be a whole multiple; 0 keeps the model's [s]
        """
    @timestep.setter
    def timestep(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class MujocoArm(neurocore._core.Plant):
    """
    A robot simulated by MuJoCo from an MJCF or URDF model: a neurocore.Plant, which neurocore._core.simulate() drives. The torque enters as generalized forces (qfrc_applied); the model's damping, armature, friction loss, joint limits and contact act as MuJoCo computes them. The compiled model is shared between copies (copy.copy), each has its own mjData. Robots compare equal when their model text and config are; they pickle as both.
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def from_file(path: typing.Any, *, config: typing.Any = None, **kwargs) -> MujocoArm:
        """
        Builds the robot of an MJCF or URDF file (path: str or os.PathLike; MuJoCo tells them apart). config = a MujocoArmConfig; keywords set its fields (timestep=, integrator=, contact=, joint_limits=, friction_loss=, locked_joints=). The joint torque enters as qfrc_applied (the model's actuators are switched off); MuJoCo integrates at config.timestep with config.integrator (RK4 by default). Mesh geoms are dropped. Raises ConfigError (a ValueError) naming the cause.
        """
    @staticmethod
    def from_string(xml: str, *, config: typing.Any = None, **kwargs) -> MujocoArm:
        """
        Like from_file, from MJCF or URDF text.
        """
    def __copy__(self) -> MujocoArm:
        ...
    def __deepcopy__(self, memo: dict) -> MujocoArm:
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
    def bias(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        C(q, q') q' + G(q), (n,) (mjData.qfrc_bias).
        """
    def check_integrator(self, method: neurocore._core.Integrator) -> None:
        """
        Raises ValueError naming SimConfig.integrator unless method is this arm's integrator (what simulate() checks before a run).
        """
    def check_step(self, dt: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Raises ValueError naming SimConfig.dt unless dt is a whole multiple k timestep, 1 <= k <= 10000 (what simulate() checks before a run).
        """
    def forward_dynamics(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], tau: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        q'' (n,) for torque tau (n,) from mj_forward, constraints (contact, limits) included.
        """
    def mass_matrix(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        M(q), (n, n), armature included (mj_fullM).
        """
    def step(self, state: neurocore._core.ArmState, tau: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], dt: typing.SupportsFloat | typing.SupportsIndex, method: neurocore._core.Integrator | None = None) -> neurocore._core.Status:
        """
        Advances state (ArmState, in place) by dt [s], a whole multiple of timestep, with tau (n,) held, by MuJoCo's integrator; returns Status. method: None or the arm's integrator (another raises ValueError: MuJoCo's integrator is fixed when the arm is built). On a non-finite input or result, a MuJoCo instability warning or a bad dt the state is kept and Status.plant_fault returned; a state or tau of another size than n_joints raises ValueError naming it.
        """
    @property
    def armature(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (n,) the model's joint armature [kg m²].
        """
    @property
    def config(self) -> MujocoArmConfig:
        """
        A read-only copy of the MujocoArmConfig the robot was built with (a write raises AttributeError: build a new arm from copy.copy(arm.config)).
        """
    @property
    def damping(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (n,) the model's joint damping b [N m s/rad].
        """
    @property
    def effort_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (n,) the joints' force limits from the model (a URDF's <limit effort>, an MJCF joint's actuatorfrcrange), inf where none [N m or N]; Scenario.paper makes them the torque limits.
        """
    @property
    def home(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (n,) the model's reference configuration qpos0 [rad or m].
        """
    @property
    def integrator(self) -> neurocore._core.Integrator:
        """
        The Integrator this arm steps with, the SimConfig.integrator its runs take: rk4 for MuJoCo's RK4, semi_implicit_euler for its euler, implicit and implicitfast.
        """
    @property
    def joint_names(self) -> list[str]:
        """
        The joints' names in the model, in the order of q.
        """
    @property
    def last_warning(self) -> str:
        """
        The text of MuJoCo's last warning on this robot ('' if none).
        """
    @property
    def n_joints(self) -> int:
        """
        Hinge and slide joints, the size of q, q' and tau [count].
        """
    @property
    def position_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (n, 2) array of [lower, upper] joint ranges, ±inf where unlimited [rad or m].
        """
    @property
    def timestep(self) -> float:
        """
        MuJoCo's opt.timestep h in use; step(dt) needs dt = k h [s].
        """
    @property
    def warning_count(self) -> int:
        """
        MuJoCo's warnings on this robot so far: the compiler's, and each instability mj_step found (a step that returned plant_fault) [count].
        """
    @property
    def xml(self) -> str:
        """
        The model as self-contained MJCF, as MuJoCo parsed it (includes expanded, a URDF converted): from_string(arm.xml, config=arm.config) builds the same robot anywhere.
        """
    @property
    def xml_path(self) -> typing.Any:
        """
        The absolute path of the model file it was built from (from_file), or None.
        """
mujoco_header_version: int = 4002000
mujoco_version: str = '4.2.0'
