"""The hybrid controller and PD + gravity as policies in the Gymnasium environment (docs/gym.md).

Each is the base of a residual environment under one of the benchmark's conditions (every
one but its real actuator, which an environment does not model: ``neurocore.gym.env_conditions``;
``NeurocoreEnv(condition=..., base=...)``: the benchmark's own scenario,
:func:`neurocore.gym.benchmark_scenario`: the two-link arm, its torque limits, the condition's
truth, model errors, measurement noise and disturbance, each controller at the benchmark's
starting gains, before any tuning) and the policy adds nothing (a zero action): the
episode is then the benchmark's run of that controller, so its RMS tracking error is the
benchmark's. The benchmark's number is :meth:`SimResult.metrics`' ``rms_tracking_error``,
sqrt(mean_k ‖q_k - q*_k‖²) of the true state over the samples logged every 10 ticks (1 ms) from
the settle time on; the environment at ``control_ticks=10`` (a 1 kHz policy) ends its steps at
those same instants, and its reward with ``tracking_weight=1`` and nothing else is
-‖q - q*‖² of the true state there (the observation is the noisy measurement), so the same mean
over its steps ending at t >= settle time gives the same number. The episode's noise is seeded
as the benchmark seeds it (``reset(options={"noise_seed": env.scenario.sim.seed})``).

    python examples/python/gym_policy_eval.py [--duration 20] [--conditions exact noise ...]

Needs the ``gym`` extra (``pip install ".[gym]"``).
"""

import argparse

import numpy as np

import neurocore as nc
from neurocore.gym import NeurocoreEnv, env_conditions
from neurocore.studies import benchmark

POLICIES = {"hybrid_model": "hybrid (model-based gain rule)", "pd_gravity": "PD + gravity"}


def episode_rms(env: NeurocoreEnv, settle_time: float) -> float:
    """sqrt(mean ‖q - q*‖²) of the true state at the ends of the steps at t >= settle_time of
    a zero-action episode, from its rewards (-‖q - q*‖² with tracking_weight=1 alone)."""
    n = env.n_joints
    env.reset(seed=0, options={"noise_seed": env.scenario.sim.seed})
    squares = []
    while True:
        _, reward, terminated, truncated, info = env.step(np.zeros(n))
        if terminated:
            return float("nan")
        if truncated:  # the last step ends at t = duration: not logged
            return float(np.sqrt(np.mean(squares)))
        if info["t"] >= settle_time:  # the test SimResult.metrics makes
            squares.append(-reward)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=benchmark.DURATION["two_link"])
    conditions = env_conditions()  # the benchmark's but its real actuator: not an env's
    parser.add_argument("--conditions", nargs="+", default=list(conditions),
                        choices=conditions, metavar="CONDITION",
                        help=f"of {', '.join(conditions)} (default: all)")
    args = parser.parse_args(argv)
    settle = min(benchmark.SETTLE["two_link"], args.duration / 2)
    print(f"two-link arm, {args.duration:g} s, RMS tracking error after {settle:g} s [rad]")
    print(f"{'policy':32s} {'condition':14s} {'environment':>12s} {'benchmark':>12s}")
    for name, label in POLICIES.items():
        for condition in args.conditions:
            env = NeurocoreEnv(condition=condition, base=name, duration=args.duration,
                               control_ticks=10, tracking_weight=1.0, velocity_weight=0.0,
                               torque_weight=0.0)
            ours = episode_rms(env, settle)
            theirs = nc.simulate(env.scenario).metrics()["rms_tracking_error"]
            print(f"{label:32s} {condition:14s} {ours:12.6g} {theirs:12.6g}")
            assert abs(ours - theirs) <= 1e-9 * theirs, (name, condition, ours, theirs)


if __name__ == "__main__":
    main()
