"""Environment steps per second: neurocore.gym's single environment, its vectorized form at
several copy counts, and Gymnasium's own MuJoCo Reacher-v5, measured in the same process.

    python bench/gym_steps.py [--seconds 0.5] [--repeats 5] [--json bench/results/gym.json]

Every environment takes uniform random actions drawn before the timing (one array per step),
and autoresets (the single ones by reset() at an episode's end, the vectorized one by itself).
A neurocore step is one control period of 1 ms: 10 ticks of the 10 kHz plant (the paper's
two-link arm), the torque alone (``neurocore/TwoLink-v0``) or a residual over the hybrid
controller (``base="hybrid"``, which ticks at 10 kHz itself); a vectorized step of N copies
counts N environment steps. Reacher-v5 is one step of its own (two MuJoCo steps of 10 ms);
it needs Gymnasium's MuJoCo environments (`mujoco` and `imageio`), and is reported as missing
without them. Not a test: numbers, no thresholds.
"""

from __future__ import annotations

import argparse
import json
import pathlib
import time

import numpy as np

VECTOR_SIZES = (1, 16, 64)


def single_rate(make, seconds: float, repeats: int) -> list:
    """Steps per second of one environment, each repeat about ``seconds`` long."""
    env = make()
    rng = np.random.default_rng(0)
    env.reset(seed=0)
    rates = []
    for r in range(repeats + 1):  # the first is a warm-up
        actions = rng.uniform(-1, 1, (4096,) + env.action_space.shape).astype(
            env.action_space.dtype)
        steps, start = 0, time.perf_counter()
        while time.perf_counter() - start < seconds:
            for a in actions[:256]:
                _, _, terminated, truncated, _ = env.step(a)
                steps += 1
                if terminated or truncated:
                    env.reset()
        if r:
            rates.append(steps / (time.perf_counter() - start))
    env.close()
    return rates


def vector_rate(make, seconds: float, repeats: int) -> list:
    """Environment steps per second (copies x calls) of one vectorized environment."""
    env = make()
    rng = np.random.default_rng(0)
    env.reset(seed=0)
    rates = []
    for r in range(repeats + 1):
        actions = rng.uniform(-1, 1, (64,) + env.action_space.shape)
        calls, start = 0, time.perf_counter()
        while time.perf_counter() - start < seconds:
            for a in actions:
                env.step(a)
                calls += 1
        if r:
            rates.append(calls * env.num_envs / (time.perf_counter() - start))
    env.close()
    return rates


def measure(seconds: float, repeats: int) -> dict:
    import gymnasium

    from neurocore import gym as ncgym

    rows = {
        "single torque": ("neurocore/TwoLink-v0, one environment, torque action",
                          single_rate(lambda: ncgym.NeurocoreEnv(), seconds, repeats)),
        "single residual": ("neurocore/TwoLink-v0, one environment, residual over the hybrid",
                            single_rate(lambda: ncgym.NeurocoreEnv(base="hybrid"), seconds,
                                        repeats)),
    }
    for n in VECTOR_SIZES:
        rows[f"vector residual {n}"] = (
            f"neurocore.gym.VectorEnv, {n} cop{'y' if n == 1 else 'ies'}, residual over the hybrid",
            vector_rate(lambda n=n: ncgym.VectorEnv(n, base="hybrid"), seconds, repeats))
    rows[f"vector torque {VECTOR_SIZES[-1]}"] = (
        f"neurocore.gym.VectorEnv, {VECTOR_SIZES[-1]} copies, torque action",
        vector_rate(lambda: ncgym.VectorEnv(VECTOR_SIZES[-1]), seconds, repeats))
    missing = None
    try:
        gymnasium.make("Reacher-v5").close()
    except Exception as error:  # DependencyNotInstalled, ImportError: reported, not measured
        missing = f"{type(error).__name__}: {error}"
    if missing is None:
        rows["reacher"] = ("Gymnasium's Reacher-v5 (MuJoCo), one environment",
                           single_rate(lambda: gymnasium.make("Reacher-v5"), seconds, repeats))
    return {"rows": {k: {"label": label, "steps_per_s": rates} for k, (label, rates) in
                     rows.items()},
            "reacher_missing": missing, "seconds": seconds, "repeats": repeats}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=0.5, help="per repeat (default 0.5)")
    parser.add_argument("--repeats", type=int, default=5, help="timed repeats (default 5)")
    parser.add_argument("--json", type=pathlib.Path,
                        default=pathlib.Path(__file__).resolve().parent / "results" / "gym.json")
    args = parser.parse_args(argv)
    data = measure(args.seconds, args.repeats)
    for r in data["rows"].values():
        print(f"{r['label']:<64} {np.median(r['steps_per_s']):12,.0f} steps/s")
    if data["reacher_missing"]:
        print(f"Reacher-v5 not measured: {data['reacher_missing']}")
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps(data, indent=2) + "\n")
    print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
