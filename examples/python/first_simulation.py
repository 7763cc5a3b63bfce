"""First simulation: the paper's hybrid controller on the two-link arm.

    python examples/python/first_simulation.py [--duration 20] [--out .]

Runs the scenario in C++, prints the headline metrics and writes first_simulation.png and the
whole run as first_simulation.npz (read it back with neurocore.load_result).
"""

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only, no window

import neurocore as nc  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--duration", type=float, default=20.0, help="simulated seconds")
parser.add_argument("--out", type=Path, default=Path("."), help="folder for the files")
args = parser.parse_args()

scenario = nc.Scenario.paper("hybrid", duration=args.duration,
                             settle_time=min(5.0, args.duration / 2))
result = nc.simulate(scenario)
print(result)  # a one-line summary
metrics = result.metrics()
print(f"rms tracking error after {metrics['settle_time']:g} s: "
      f"{metrics['rms_tracking_error']:.4g} rad")
print(f"peak torque: {metrics['peak_torque']:.4g} N m")

args.out.mkdir(parents=True, exist_ok=True)
result.plot().savefig(args.out / "first_simulation.png", dpi=100)
saved = result.save(args.out / "first_simulation.npz")
print(f"wrote {args.out / 'first_simulation.png'} and {saved}")
