"""What the Gymnasium environments are built from (neurocore.gym; docs/gym.md), without
Gymnasium: their ids and robots, the torque limits that bound their action space, the
benchmark's conditions they run (:func:`benchmark_scenario`, :func:`env_conditions`) and the
measurement noise and disturbance options. ``neurocore.gym`` re-exports the public names."""

from __future__ import annotations

import copy
from typing import Optional

import numpy as np

from neurocore import _core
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
#: the benchmark's conditions an environment does not run (``condition=`` refuses them): the
#: real actuator's 1 kHz control, torque lag and encoder are simulate()'s loop
#: (SimConfig.control_every, actuator_time_constant, encoder_resolution), which the
#: environment's is not (its control period is control_ticks)
UNMODELLED_CONDITIONS = ("actuator",)
#: abs(q_i) or abs(q'_i) beyond this ends the episode as diverged (terminated); it is the
#: SafetyConfig's default measurement_bound, what the controllers already take for absurd
STATE_BOUND = 1e3


def _weights(value, n: int, what: str) -> np.ndarray:
    w = np.broadcast_to(np.asarray(value, dtype=float), (n,)).copy()
    if not np.all(np.isfinite(w)) or np.any(w < 0):
        raise ValueError(f"{what} must be finite and >= 0 (a number or {n} numbers), got {value!r}")
    return w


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


def env_conditions() -> tuple:
    """The benchmark's conditions an environment runs (``NeurocoreEnv(condition=...)``): every
    one of :data:`neurocore.studies.benchmark.CONDITIONS` but :data:`UNMODELLED_CONDITIONS`."""
    from neurocore.studies import benchmark

    return tuple(c for c in benchmark.CONDITIONS if c not in UNMODELLED_CONDITIONS)


def benchmark_scenario(robot: str = "two_link", condition: str = "exact", controller: str = "pd",
                       *, duration: Optional[float] = None, draw: int = 0) -> Scenario:
    """The benchmark's run of ``controller`` on ``robot`` under ``condition``
    (:func:`neurocore.studies.benchmark.scenario`: the condition's truth, model errors, noise
    and disturbance, the arm's designed reference, torque limits and duration, draw ``draw``
    of the arm), the controller at the benchmark's starting gains
    (:func:`neurocore.studies.benchmark.start_gains`), what ``NeurocoreEnv(condition=...)``
    runs."""
    from neurocore.studies import benchmark

    if condition not in benchmark.CONDITIONS:
        raise ValueError(f"condition must be one of {', '.join(map(repr, benchmark.CONDITIONS))}, "
                         f"got {condition!r}")
    names = [name for name, _, _ in benchmark.CONTROLLERS]
    if controller not in names:
        raise ValueError(f"the benchmark's controller must be one of {', '.join(names)}, got "
                         f"{controller!r}")
    setup = benchmark.arm_setup(robot, duration=duration)
    horizon = float(benchmark.DURATION[robot] if duration is None else duration)
    a, b, va, vb = benchmark.start_gains(setup, controller)
    return benchmark.scenario(setup, controller, condition, {a: va, b: vb}, duration=horizon,
                              settle_time=min(benchmark.SETTLE[robot], horizon / 2), draw=draw)


def _with_conditions(sim: _core.SimConfig, n: int, noise_std_q, noise_std_qd,
                     disturbance) -> _core.SimConfig:
    sim = copy.copy(sim)
    if noise_std_q is not None:
        sim.noise_std_q = _weights(noise_std_q, n, "noise_std_q")
    if noise_std_qd is not None:
        sim.noise_std_qd = _weights(noise_std_qd, n, "noise_std_qd")
    if disturbance is not None:
        if not isinstance(disturbance, _core.Disturbance):
            raise TypeError(f"disturbance must be a neurocore.Disturbance, got "
                            f"{type(disturbance).__name__}")
        sim.disturbance = disturbance
    return sim
