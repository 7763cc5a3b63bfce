"""Gymnasium environments of neurocore's arms (issue 31; docs/gym.md): ``NeurocoreEnv``.

Optional: ``import neurocore`` does not import this module or Gymnasium (the ``gym`` extra,
``pip install ".[gym]"``). Importing it registers ``neurocore/TwoLink-v0``, ``neurocore/UR5-v0``
and ``neurocore/Panda-v0``, and their MuJoCo variants ``neurocore/TwoLinkMujoco-v0``,
``neurocore/UR5Mujoco-v0`` and ``neurocore/PandaMujoco-v0`` (the same robots simulated by
MuJoCo: the mujoco extra) with Gymnasium (:func:`register_envs`), so::

    import gymnasium
    env = gymnasium.make("neurocore.gym:neurocore/TwoLink-v0")   # imports neurocore.gym first

Gymnasium 1.x has no plugin loading (0.26-0.29 read the ``gymnasium.envs`` entry points, 1.0
removed it): an id is found once the module that registers it is imported, which the
``"module:id"`` form of ``gymnasium.make`` does. Registering loads neither Pinocchio nor the
robot data: making ``UR5-v0`` or ``Panda-v0`` does, and raises neurocore's own ImportError
naming the ``robots`` extra when they are missing.

One environment step is ``control_ticks`` ticks of the scenario's plant (``sim.dt``, 1e-4 s in
the paper: ``control_ticks=10`` is a 1 kHz policy over the 10 kHz plant). The action is held
over those ticks: the joint torque itself (``base=None``), or a residual added to the torque of
a built-in controller that still ticks at the plant's rate (``base="hybrid"``, ``"pd_gravity"``,
any kind of :data:`neurocore.registry.KINDS`, or ``"scenario"`` for the scenario's own
controller). The torque the plant receives is clipped to the torque limits either way.
"""

from __future__ import annotations

import dataclasses
from typing import Any, Dict, Optional, Sequence, Union

import gymnasium
import numpy as np
from gymnasium import spaces

from neurocore import _core, engines, registry
from neurocore.paper_setup import usable_limits
from neurocore.scenario import Scenario

#: the ids :func:`register_envs` registers, with the robot each one runs and its engine
#: (neurocore.engines: "pinocchio" is the paper's closed-form arm for two_link, a RobotArm for
#: the others; "mujoco" the same robot simulated by MuJoCo, the mujoco extra)
ENV_IDS = {"neurocore/TwoLink-v0": ("two_link", "pinocchio"),
           "neurocore/UR5-v0": ("ur5", "pinocchio"),
           "neurocore/Panda-v0": ("panda", "pinocchio"),
           "neurocore/TwoLinkMujoco-v0": ("two_link", "mujoco"),
           "neurocore/UR5Mujoco-v0": ("ur5", "mujoco"),
           "neurocore/PandaMujoco-v0": ("panda", "mujoco")}
#: the torque limit [N m] of the paper's two-link arm where its controller's is infinite: the
#: effort limits of the shipped two-link URDF (data/two_link_arm.urdf), those the benchmark
#: gives the two-link arm (neurocore.studies.benchmark.two_link_torque_limit)
TWO_LINK_TORQUE_LIMIT = 100.0
#: abs(q_i) or abs(q'_i) beyond this ends the episode as diverged (terminated); it is the
#: SafetyConfig's default measurement_bound, what the controllers already take for absurd
STATE_BOUND = 1e3


def _weights(value, n: int, what: str) -> np.ndarray:
    w = np.broadcast_to(np.asarray(value, dtype=float), (n,)).copy()
    if not np.all(np.isfinite(w)) or np.any(w < 0):
        raise ValueError(f"{what} must be finite and >= 0 (a number or {n} numbers), got {value!r}")
    return w


def _check_plain(sim: _core.SimConfig) -> None:
    """The env models neither the measurement noise nor the disturbance of SimConfig (they are
    drawn inside the C++ loop): refuse a scenario that has them rather than run another one."""
    noisy = np.max(sim.noise_std_q) > 0 or np.max(sim.noise_std_qd) > 0
    d = sim.disturbance
    disturbed = (np.any(np.asarray(d.constant) != 0) or np.any(np.asarray(d.sine_amplitude) != 0)
                 or np.any(np.asarray(d.step) != 0) or np.max(d.random_std) > 0)
    if noisy or disturbed:
        raise ValueError("NeurocoreEnv: the scenario's sim has measurement noise or a "
                         "disturbance, which the environment does not model yet; give a "
                         "scenario without them (SimConfig's noise_std_q, noise_std_qd and "
                         "disturbance at zero)")


def _arm_of(robot: str, engine: str = "pinocchio"):
    if robot == "two_link" and engine == "pinocchio":
        return _core.ArmParams()  # the paper's arm, closed form: no Pinocchio
    from neurocore import robots

    # the robots or mujoco extra's clear ImportError without it; ValueError for an unknown
    # robot or engine
    return robots.load(robot, **({} if engine == "pinocchio" else {"engine": engine}))


def _torque_limits(scenario: Scenario, given, two_link: bool) -> np.ndarray:
    n = scenario.n_joints
    if given is not None:
        limits = _weights(given, n, "torque_limit")
    else:
        safety = getattr(scenario.controller, "safety", None)
        limits = (np.asarray(safety.torque_limit, dtype=float).copy() if safety is not None
                  else np.full(n, np.inf))
        effort = usable_limits(getattr(scenario.arm, "effort_limits", np.full(n, np.inf)))
        limits = np.where(np.isfinite(limits), limits, effort)
        if two_link:  # the paper's arm, closed form or its shipped MJCF: the URDF's limits
            limits = np.where(np.isfinite(limits), limits, TWO_LINK_TORQUE_LIMIT)
    if not np.all(np.isfinite(limits)) or np.any(limits <= 0):
        raise ValueError(f"NeurocoreEnv: the torque limits must be finite and > 0 (the action "
                         f"space is bounded by them), got {limits}; give torque_limit=")
    return limits


class NeurocoreEnv(gymnasium.Env):
    """A neurocore arm following its scenario's reference, as a Gymnasium environment.

    Built from ``scenario`` (a :class:`neurocore.Scenario`: its arm, reference, start, sim dt and
    integrator, model errors and controller), or, when it is None, from
    ``Scenario.paper(base or "hybrid", arm=...)`` of ``robot`` (``"two_link"``: the paper's arm;
    ``"ur5"``, ``"panda"``: the robots extra, with the robots' designed reference).

    - action: a (n,) in Box(-1, 1), the torque a_i τmax_i (τmax = ``env.torque_limit``) held
      for ``control_ticks`` plant ticks. ``base=None``: the joint torque; ``base`` a controller
      kind (or ``"scenario"``): a residual, the torque being base's + a τmax. Then clipped to
      ±τmax.
    - observation: (q, q', q*, q*') at the step's end, a float64 Box of 4 n values within
      ±``state_bound``.
    - reward: -(Σ w_q e_i² + Σ w_qd e'_i²) at the step's end (e = q - q*) minus
      w_tau Σ (τ_i / τmax_i)² averaged over the step's ticks.
    - truncated when the episode reaches ``duration`` [s] (the scenario's sim.duration by
      default); terminated when the plant reports a fault (a non-finite result) or abs(q),
      abs(q') exceeds ``state_bound``: the observation is then the last finite state.
    - ``reset(seed=...)``: the start is the scenario's q0, qd0, plus a Gaussian of std
      ``start_noise`` [rad, rad/s] drawn from the env's seeded generator (0: no draw).
    """

    metadata: Dict[str, Any] = {"render_modes": []}

    def __init__(self, scenario: Optional[Scenario] = None, *, robot: str = "two_link",
                 engine: str = "pinocchio", base: Optional[str] = None, control_ticks: int = 10,
                 duration: Optional[float] = None,
                 torque_limit: Union[None, float, Sequence[float]] = None,
                 tracking_weight: Union[float, Sequence[float]] = 1.0,
                 velocity_weight: Union[float, Sequence[float]] = 0.0,
                 torque_weight: float = 1e-3, start_noise: float = 0.0,
                 model_errors: Optional[_core.ModelErrors] = None,
                 state_bound: float = STATE_BOUND, render_mode: Optional[str] = None):
        if render_mode is not None:
            raise ValueError(f"NeurocoreEnv renders nothing, got render_mode={render_mode!r}")
        if base is not None and base != "scenario" and base not in registry.KINDS:
            raise ValueError(f"base must be None, 'scenario' or one of "
                             f"{', '.join(registry.KINDS)}, got {base!r}")
        built = scenario is None  # the env's own scenario of ``robot``
        if scenario is None:
            if base == "scenario":
                raise ValueError("base='scenario' needs a scenario")
            scenario = Scenario.paper(base or "hybrid", arm=_arm_of(robot, engine))
        elif not isinstance(scenario, Scenario):
            raise TypeError(f"scenario must be a neurocore.Scenario, got {type(scenario).__name__}")
        elif base is not None and base != "scenario":  # the kind's paper config on this arm
            kind = Scenario.paper(base, arm=scenario.arm)
            scenario = dataclasses.replace(scenario, name=base, controller=kind.controller)
        if model_errors is not None:
            scenario = dataclasses.replace(scenario, model_errors=model_errors)
        _check_plain(scenario.sim)
        if isinstance(control_ticks, bool) or not isinstance(control_ticks, (int, np.integer)) \
                or control_ticks < 1:
            raise ValueError(f"control_ticks must be an integer >= 1, got {control_ticks!r}")
        n = scenario.n_joints
        self.torque_limit = _torque_limits(
            scenario, torque_limit, isinstance(scenario.arm, _core.ArmParams) or (
                built and robot == "two_link"))
        safety = getattr(scenario.controller, "safety", None)
        if safety is not None:  # the base clips where the env does (a Python law keeps its own)
            controller = dataclasses.replace(scenario).controller  # a copy
            safety.torque_limit = self.torque_limit
            controller.safety = safety
            scenario = dataclasses.replace(scenario, controller=controller)
        #: the scenario the env runs: ``neurocore.simulate(env.scenario)`` is its base
        #: controller's closed loop, what a zero residual at control_ticks=1 reproduces
        self.scenario = scenario
        self.base = base
        self.n_joints = n
        self.dt = float(scenario.sim.dt)
        self.control_ticks = int(control_ticks)
        self.duration = float(scenario.sim.duration if duration is None else duration)
        if not (np.isfinite(self.duration) and self.duration > 0):
            raise ValueError(f"duration must be finite and > 0, got {duration!r}")
        #: the episode's length in steps (truncated after it)
        self.max_steps = int(np.ceil(self.duration / (self.dt * self.control_ticks) - 1e-9))
        self.tracking_weight = _weights(tracking_weight, n, "tracking_weight")
        self.velocity_weight = _weights(velocity_weight, n, "velocity_weight")
        self.torque_weight = float(_weights(torque_weight, 1, "torque_weight")[0])
        self.start_noise = float(_weights(start_noise, 1, "start_noise")[0])
        # normalized, as Gymnasium's checker recommends: a_i = 1 is torque_limit_i
        self.state_bound = float(state_bound)
        if not (np.isfinite(self.state_bound) and self.state_bound > 0):
            raise ValueError(f"state_bound must be finite and > 0, got {state_bound!r}")
        self.action_space = spaces.Box(-1.0, 1.0, shape=(n,), dtype=np.float64)
        self.observation_space = spaces.Box(-self.state_bound, self.state_bound, shape=(4 * n,),
                                            dtype=np.float64)
        self.render_mode = None
        # MuJoCo integrates with its own integrator (MujocoArmConfig.integrator)
        mujoco = engines.engine_of(scenario.arm) is engines.ENGINES["mujoco"]
        self._method = () if mujoco else (scenario.sim.integrator,)
        self._plant = None

    # --- the loop ---------------------------------------------------------------------------

    def reset(self, *, seed: Optional[int] = None, options: Optional[dict] = None):
        super().reset(seed=seed)
        _, self._plant, controller, self._reference, _ = self.scenario.build()
        self._controller = controller if self.base is not None else None
        q0 = np.array(self.scenario.sim.q0, dtype=float)
        qd0 = np.array(self.scenario.sim.qd0, dtype=float)
        if self.start_noise > 0:
            q0 = q0 + self.np_random.normal(0.0, self.start_noise, self.n_joints)
            qd0 = qd0 + self.np_random.normal(0.0, self.start_noise, self.n_joints)
        self._state = _core.ArmState(q=q0, qd=qd0)
        self._tick = 0
        self._steps = 0
        self._done = False
        return self._observation(), {"t": 0.0}

    def step(self, action):
        if self._plant is None or self._done:
            raise RuntimeError("NeurocoreEnv.step: call reset() first (the episode ended)")
        action = np.asarray(action, dtype=float).reshape(-1)
        if action.shape != (self.n_joints,) or not np.all(np.isfinite(action)):
            raise ValueError(f"action must be {self.n_joints} finite numbers, got {action}")
        limit = self.torque_limit
        action = action * limit  # [-1, 1] -> [N m]
        effort = 0.0
        status = 0
        diverged = False
        for _ in range(self.control_ticks):
            t = self._tick * self.dt
            tau = action
            if self._controller is not None:
                ref = self._reference.sample(t)
                out = self._controller.step(self._state.q, self._state.qd, ref, self.dt)
                status |= int(out.status)
                tau = out.tau + action
            tau = np.clip(tau, -limit, limit)
            before = (self._state.q.copy(), self._state.qd.copy())  # q is a view of x
            plant_status = self._plant.step(self._state, tau, self.dt, *self._method)
            status |= int(plant_status)
            self._tick += 1
            effort += float(np.sum((tau / limit) ** 2))
            bound = self.state_bound
            if _core.is_fault(plant_status) or not (np.all(np.abs(self._state.q) <= bound)
                                                    and np.all(np.abs(self._state.qd) <= bound)):
                # a fault, NaN or a state beyond the bound: the episode ends on the last state
                # inside the observation space
                self._state = _core.ArmState(q=before[0], qd=before[1])
                diverged = True
                break
        ticks = self._tick - self._steps * self.control_ticks
        self._steps += 1
        obs = self._observation()
        if np.any(np.abs(obs) > self.state_bound):  # the reference itself leaves the box
            obs = np.clip(obs, -self.state_bound, self.state_bound)
            diverged = True
        e, ed = obs[:self.n_joints] - obs[2 * self.n_joints:3 * self.n_joints], \
            obs[self.n_joints:2 * self.n_joints] - obs[3 * self.n_joints:]
        reward = -(float(self.tracking_weight @ e ** 2) + float(self.velocity_weight @ ed ** 2)
                   + self.torque_weight * effort / ticks)
        truncated = not diverged and self._steps >= self.max_steps
        self._done = diverged or truncated
        return obs, reward, diverged, truncated, {"t": self._tick * self.dt, "status": status,
                                                  "diverged": diverged}

    def _observation(self) -> np.ndarray:
        ref = self._reference.sample(self._tick * self.dt)
        return np.concatenate([self._state.q, self._state.qd, ref.q, ref.qd]).astype(np.float64)


def register_envs() -> None:
    """Register :data:`ENV_IDS` with Gymnasium (done on importing this module; again is a
    no-op). Loads no robot: ``gymnasium.make`` builds one."""
    for env_id, (robot, engine) in ENV_IDS.items():
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point="neurocore.gym:NeurocoreEnv",
                               kwargs={"robot": robot, "engine": engine})


register_envs()
