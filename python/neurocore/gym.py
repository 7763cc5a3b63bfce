"""Gymnasium environments of neurocore's arms (issue 31; docs/gym.md): ``NeurocoreEnv``, and
``VectorEnv``, many of them stepped in C++ by one call.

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

The benchmark's conditions are options (``condition="noise"``, ``"disturbance"``, ``"masses +20
%"``, ``"payload"``, ``"friction x2"``, ``"combined"``, ``"point-to-point"``: the benchmark's own
run, :func:`benchmark_scenario`; not its ``"actuator"``, :data:`UNMODELLED_CONDITIONS`), and so
are the measurement noise and the disturbance themselves (``noise_std_q``, ``noise_std_qd``,
``disturbance``); an episode's noise is drawn from its reset seed. ``VectorEnv(num_envs, ...)``,
or ``gymnasium.make_vec("neurocore/TwoLink-v0", num_envs=...)``, steps ``num_envs`` copies in
one call into the C++ core, the episodes those of ``num_envs`` NeurocoreEnv of the same seeds.
"""

from __future__ import annotations

import dataclasses
from typing import Any, Dict, Optional, Sequence, Union

import gymnasium
import numpy as np
from gymnasium import spaces
from gymnasium.utils import seeding
from gymnasium.vector.utils import batch_space

from neurocore import _core, registry
from neurocore.gym_setup import (  # noqa: F401 (re-exported: the environments' public names)
    ENV_IDS, STATE_BOUND, TWO_LINK_TORQUE_LIMIT, UNMODELLED_CONDITIONS, _arm_of, _torque_limits,
    _weights, _with_conditions, benchmark_scenario, env_conditions)
from neurocore.scenario import Scenario

class NeurocoreEnv(gymnasium.Env):
    """A neurocore arm following its scenario's reference, as a Gymnasium environment.

    Built from ``scenario`` (a :class:`neurocore.Scenario`: its arm, reference, start, sim dt and
    integrator, noise, disturbance, model errors and controller), or, when it is None, from
    ``Scenario.paper(base or "hybrid", arm=...)`` of ``robot`` (``"two_link"``: the paper's arm;
    ``"ur5"``, ``"panda"``: the robots extra, with the robots' designed reference), or with
    ``condition`` from the benchmark's run of ``robot`` under that condition
    (:func:`benchmark_scenario`).

    - action: a (n,) in Box(-1, 1), the torque a_i τmax_i (τmax = ``env.torque_limit``) held
      for ``control_ticks`` plant ticks. ``base=None``: the joint torque; ``base`` a controller
      kind (or ``"scenario"``): a residual, the torque being base's + a τmax. Then clipped to
      ±τmax (a non-finite torque is held at 0), then the scenario's disturbance added.
    - observation: (q, q', q*, q*') at the step's end, a float64 Box of 4 n values within
      ±``state_bound``: the measurement (with the scenario's noise, what the base controller
      sees) and the reference.
    - reward: -(Σ w_q e_i² + Σ w_qd e'_i²) at the step's end (e = q - q*, of the true state)
      minus w_tau Σ (τ_i / τmax_i)² averaged over the step's ticks.
    - truncated when the episode reaches ``duration`` [s] (the scenario's sim.duration by
      default); terminated when the plant reports a fault (a non-finite result) or abs(q),
      abs(q') exceeds ``state_bound``: the observation is then the last finite state.
    - ``reset(seed=...)``: the start is the scenario's q0, qd0 (or ``options["q0"]``,
      ``options["qd0"]``), plus a Gaussian of std ``start_noise`` [rad, rad/s], and the seed of
      the episode's measurement noise and random disturbance (or ``options["noise_seed"]``),
      all drawn from the env's seeded generator: a seed reproduces the episode.

    The loop is the C++ core's (:class:`neurocore._core.VectorEnv`, one copy; ``VectorEnv`` of
    this module steps many in one call): each plant tick is simulate()'s, so a zero residual
    over a base controller runs ``neurocore.simulate(env.scenario)`` tick for tick, noise and
    disturbance included when the episode's noise seed is the scenario's ``sim.seed``.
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
                 condition: Optional[str] = None,
                 noise_std_q: Union[None, float, Sequence[float]] = None,
                 noise_std_qd: Union[None, float, Sequence[float]] = None,
                 disturbance: Optional[_core.Disturbance] = None,
                 state_bound: float = STATE_BOUND, render_mode: Optional[str] = None):
        if render_mode is not None:
            raise ValueError(f"NeurocoreEnv renders nothing, got render_mode={render_mode!r}")
        if condition is not None:
            # the benchmark's run: its scenario, its controller (by the benchmark's name) as base
            if scenario is not None:
                raise ValueError("condition builds the benchmark's scenario of robot: give "
                                 "condition or scenario, not both")
            if engine != "pinocchio":
                raise ValueError(f"condition runs the benchmark's arms (engine='pinocchio'), "
                                 f"got engine={engine!r}")
            if condition in UNMODELLED_CONDITIONS:
                raise ValueError(
                    f"condition={condition!r} models a real actuator and encoder, which an "
                    "environment does not (its control period is control_ticks; simulate() "
                    "runs benchmark_scenario(robot, condition)): condition must be one of "
                    f"{', '.join(map(repr, env_conditions()))}")
            scenario = benchmark_scenario(robot, condition, "pd" if base is None else base,
                                          duration=duration)
            base = None if base is None else "scenario"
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
        n = scenario.n_joints
        if any(v is not None for v in (noise_std_q, noise_std_qd, disturbance)):
            scenario = dataclasses.replace(scenario, sim=_with_conditions(
                scenario.sim, n, noise_std_q, noise_std_qd, disturbance))
        if isinstance(control_ticks, bool) or not isinstance(control_ticks, (int, np.integer)) \
                or control_ticks < 1:
            raise ValueError(f"control_ticks must be an integer >= 1, got {control_ticks!r}")
        self.torque_limit = _torque_limits(
            scenario, torque_limit, isinstance(scenario.arm, _core.ArmParams) or (
                built and robot == "two_link"))
        if getattr(scenario.controller, "safety", None) is not None:
            # the base clips where the env does (a Python law keeps its own); on a copy: the
            # controller's safety is a reference into it, so setting the caller's would change
            # the scenario passed in
            controller = dataclasses.replace(scenario).controller  # a copy
            safety = controller.safety
            safety.torque_limit = self.torque_limit
            controller.safety = safety
            scenario = dataclasses.replace(scenario, controller=controller)
        #: the scenario the env runs: ``neurocore.simulate(env.scenario)`` is its base
        #: controller's closed loop, what a zero residual at control_ticks=1 reproduces
        self.scenario = scenario
        self.base = base
        self.condition = condition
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
        # built here, so that a configuration the loop cannot run is refused here
        self._core = self._loop(1)

    # --- the loop ---------------------------------------------------------------------------

    def _loop(self, copies: int) -> "_Buffers":
        """``copies`` copies of the env's closed loop in one C++ object (each its own plant,
        base controller and reference, built from the scenario) with the arrays its step
        writes, allocated once."""
        plants, references, controllers = [], [], []
        for _ in range(copies):
            _, plant, controller, reference, _ = self.scenario.build()
            plants.append(plant)
            references.append(reference)
            controllers.append(controller if self.base is not None else None)
        core = _core.VectorEnv(self.scenario.sim, plants, references, controllers,
                               control_ticks=self.control_ticks, max_steps=self.max_steps,
                               torque_limit=self.torque_limit,
                               tracking_weight=self.tracking_weight,
                               velocity_weight=self.velocity_weight,
                               torque_weight=self.torque_weight, state_bound=self.state_bound)
        return _Buffers(core, copies, self.n_joints)

    def _start(self, rng: np.random.Generator, options: Optional[dict]):
        """An episode's start (q0, qd0) and noise seed, drawn from rng (reset's options win)."""
        options = options or {}
        n = self.n_joints
        q0 = np.array(options.get("q0", self.scenario.sim.q0), dtype=float).reshape(-1)
        qd0 = np.array(options.get("qd0", self.scenario.sim.qd0), dtype=float).reshape(-1)
        if q0.shape != (n,) or qd0.shape != (n,) or not (np.all(np.isfinite(q0))
                                                          and np.all(np.isfinite(qd0))):
            raise ValueError(f"reset: q0 and qd0 must be {n} finite numbers each, got {q0}, {qd0}")
        if self.start_noise > 0:
            q0 = q0 + rng.normal(0.0, self.start_noise, n)
            qd0 = qd0 + rng.normal(0.0, self.start_noise, n)
        seed = int(rng.integers(0, 2**63))
        if "noise_seed" in options:
            seed = int(options["noise_seed"])
            if not 0 <= seed < 2**64:
                raise ValueError(f"noise_seed must be an integer in [0, 2**64), got {seed}")
        return q0, qd0, seed

    def reset(self, *, seed: Optional[int] = None, options: Optional[dict] = None):
        super().reset(seed=seed)
        self._core.reset(0, *self._start(self.np_random, options))
        return self._core.core.observation(0), {"t": 0.0}

    def step(self, action):
        if self._core.core.done(0):
            raise RuntimeError("NeurocoreEnv.step: call reset() first (the episode ended)")
        action = np.asarray(action, dtype=float).reshape(-1)
        if action.shape != (self.n_joints,) or not np.all(np.isfinite(action)):
            raise ValueError(f"action must be {self.n_joints} finite numbers, got {action}")
        b = self._core
        b.action[0] = action
        b.step(None)
        diverged = bool(b.terminated[0])
        return (b.obs[0].copy(), float(b.reward[0]), diverged, bool(b.truncated[0]),
                {"t": float(b.t[0]), "status": int(b.status[0]), "diverged": diverged})


class _Buffers:
    """A ``_core.VectorEnv`` and the arrays its step() reads and writes, allocated once."""

    def __init__(self, core, copies: int, n: int):
        self.core = core
        self.action = np.zeros((copies, n))
        self.active = np.ones(copies, dtype=bool)
        self.obs = np.zeros((copies, 4 * n))
        self.reward = np.zeros(copies)
        self.terminated = np.zeros(copies, dtype=bool)
        self.truncated = np.zeros(copies, dtype=bool)
        self.status = np.zeros(copies, dtype=np.uint8)
        self.t = np.zeros(copies)

    def reset(self, i: int, q0, qd0, seed: int) -> None:
        self.core.reset(i, q0, qd0, seed)

    def step(self, active) -> None:
        self.core.step(self.action, self.active if active is None else active, self.obs,
                       self.reward, self.terminated, self.truncated, self.status, self.t)


class VectorEnv(gymnasium.vector.VectorEnv):
    """``num_envs`` copies of :class:`NeurocoreEnv` (built from the same keyword arguments)
    stepped together in C++: one ``step(actions)`` is one call into the core for every copy,
    each advancing by one control period, observations and rewards written into arrays
    allocated once.

    Its copies are those of ``gymnasium.vector.SyncVectorEnv`` over ``NeurocoreEnv``: the same
    spaces (batched), the same episodes from the same seeds (``reset(seed=s)`` seeds copy i
    with s + i, a list seeds each), the same autoreset, Gymnasium's default
    ``AutoresetMode.NEXT_STEP``: the step after a copy's episode ended resets it (ignoring its
    action) and returns its first observation, reward 0 and no flags. ``reset(options=...)``
    takes NeurocoreEnv's options for every copy, and ``"reset_mask"`` (num_envs bools) to reset
    only some. infos: ``t``, ``status`` and ``diverged``, arrays of num_envs (each with its
    ``_``-prefixed mask, all True). Also made by
    ``gymnasium.make_vec("neurocore/TwoLink-v0", num_envs=16)``.
    """

    metadata: Dict[str, Any] = {"render_modes": [],
                                "autoreset_mode": gymnasium.vector.AutoresetMode.NEXT_STEP}

    def __init__(self, num_envs: int = 1, **kwargs):
        if isinstance(num_envs, bool) or not isinstance(num_envs, (int, np.integer)) \
                or num_envs < 1:
            raise ValueError(f"num_envs must be an integer >= 1, got {num_envs!r}")
        kwargs.pop("max_episode_steps", None)  # make_vec's: the env's own duration decides
        #: the single environment whose copies this steps (its settings; never stepped itself)
        self.env = NeurocoreEnv(**kwargs)
        self.num_envs = int(num_envs)
        self.single_action_space = self.env.action_space
        self.single_observation_space = self.env.observation_space
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.render_mode = None
        self._loop = self.env._loop(self.num_envs)
        self._rngs = [None] * self.num_envs
        self._pending = np.zeros(self.num_envs, dtype=bool)  # autoreset at the next step
        self._started = False

    def reset(self, *, seed: Union[None, int, Sequence[Optional[int]]] = None,
              options: Optional[dict] = None):
        if seed is None or isinstance(seed, (int, np.integer)):
            seeds = [None if seed is None else int(seed) + i for i in range(self.num_envs)]
            super().reset(seed=None if seed is None else int(seed))
        else:
            seeds = list(seed)
            if len(seeds) != self.num_envs:
                raise ValueError(f"reset: give one seed per copy ({self.num_envs}), got "
                                 f"{len(seeds)}")
        options = dict(options or {})
        mask = np.asarray(options.pop("reset_mask", np.ones(self.num_envs, dtype=bool)))
        if mask.shape != (self.num_envs,) or mask.dtype != bool:
            raise ValueError(f"reset_mask must be {self.num_envs} bools, got {mask!r}")
        if not self._started and not mask.all():
            raise ValueError("reset: the first reset resets every copy (reset_mask all True)")
        for i in np.flatnonzero(mask):
            if seeds[i] is not None or self._rngs[i] is None:
                self._rngs[i], _ = seeding.np_random(seeds[i])
            self._loop.reset(int(i), *self.env._start(self._rngs[i], options))
        self._pending[mask] = False
        self._started = True
        self._loop.step(np.zeros(self.num_envs, dtype=bool))  # writes every observation
        return self._loop.obs.copy(), self._infos()

    def step(self, actions):
        if not self._started:
            raise RuntimeError("VectorEnv.step: call reset() first")
        b, n = self._loop, self.env.n_joints
        actions = np.asarray(actions, dtype=float)
        if actions.shape != (self.num_envs, n) or not np.all(np.isfinite(actions)):
            raise ValueError(f"actions must be ({self.num_envs}, {n}) finite numbers, got "
                             f"shape {actions.shape}")
        b.action[...] = actions
        for i in np.flatnonzero(self._pending):  # the copies whose episode ended: autoreset
            b.reset(int(i), *self.env._start(self._rngs[i], None))
        np.logical_not(self._pending, out=b.active)
        b.step(None)
        np.logical_or(b.terminated, b.truncated, out=self._pending)
        return (b.obs.copy(), b.reward.copy(), b.terminated.copy(), b.truncated.copy(),
                self._infos())

    def _infos(self) -> dict:
        b, every = self._loop, np.ones(self.num_envs, dtype=bool)
        return {"t": b.t.copy(), "_t": every, "status": b.status.copy(), "_status": every.copy(),
                "diverged": b.terminated.copy(), "_diverged": every.copy()}


def register_envs() -> None:
    """Register :data:`ENV_IDS` with Gymnasium (done on importing this module; again is a
    no-op). Loads no robot: ``gymnasium.make`` builds one."""
    for env_id, (robot, engine) in ENV_IDS.items():
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point="neurocore.gym:NeurocoreEnv",
                               vector_entry_point="neurocore.gym:VectorEnv",
                               kwargs={"robot": robot, "engine": engine})


register_envs()
