"""The hybrid controller and PD + gravity as policies in the Gymnasium environment (docs/gym.md).

Each is the base of a residual environment (``base="scenario"``) and the policy adds nothing
(a zero action): the episode is then the benchmark's run of that controller, so its RMS
tracking error is the benchmark's. The scenario is the benchmark's own
(:func:`neurocore.studies.benchmark.scenario`: the two-link arm, its torque limits, the
``exact`` condition, each controller at the benchmark's starting gains, before its 3 x 3 tuning
grid). The benchmark's number is :meth:`SimResult.metrics`' ``rms_tracking_error``,
sqrt(mean_k ‖q_k - q*_k‖²) over the samples logged every 10 ticks (1 ms) from the settle time
on; the environment at ``control_ticks=10`` (a 1 kHz policy) observes at those same instants,
so the same mean over its observations with t >= settle time gives the same number.

    python examples/python/gym_policy_eval.py [--duration 20]

Needs the ``gym`` extra (``pip install ".[gym]"``).
"""

import argparse

import numpy as np

import neurocore as nc
from neurocore.gym import NeurocoreEnv
from neurocore.studies import benchmark

POLICIES = {"hybrid_model": "hybrid (model-based gain rule)", "pd_gravity": "PD + gravity"}


def episode_rms(env: NeurocoreEnv, settle_time: float) -> float:
    """sqrt(mean ‖q - q*‖²) over the observations at t >= settle_time of a zero-action
    episode (the reset's observation is t = 0)."""
    n = env.n_joints
    obs, info = env.reset(seed=0)
    squares = []
    while True:
        if info["t"] >= settle_time:
            squares.append(np.sum((obs[:n] - obs[2 * n:3 * n]) ** 2))
        obs, _, terminated, truncated, info = env.step(np.zeros(n))
        if terminated or truncated:  # the last observation is at t = duration: not logged
            return float(np.sqrt(np.mean(squares))) if not terminated else float("nan")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=benchmark.DURATION["two_link"])
    args = parser.parse_args(argv)
    settle = min(benchmark.SETTLE["two_link"], args.duration / 2)
    setup = benchmark.arm_setup("two_link", duration=args.duration)
    print(f"two-link arm, exact model, {args.duration:g} s, RMS after {settle:g} s [rad]")
    print(f"{'policy':34s} {'environment':>12s} {'benchmark':>12s}")
    for name, label in POLICIES.items():
        a, b, va, vb = benchmark.start_gains(setup, name)
        scenario = benchmark.scenario(setup, name, "exact", {a: va, b: vb},
                                      duration=args.duration, settle_time=settle)
        env = NeurocoreEnv(scenario, base="scenario", control_ticks=10)
        ours = episode_rms(env, settle)
        theirs = nc.simulate(env.scenario).metrics()["rms_tracking_error"]
        print(f"{label:34s} {ours:12.6g} {theirs:12.6g}")
        assert abs(ours - theirs) <= 1e-9 * theirs, (ours, theirs)


if __name__ == "__main__":
    main()
