"""A custom scenario from a TOML file: custom_scenario.toml beside this script by default.

    python examples/python/custom_scenario.py [--config FILE] [--duration S] [--out .]

Loads the file, runs it, prints its metrics and writes the run's DataFrame as CSV.
"""

import argparse
import copy
import dataclasses
import json
from pathlib import Path

import neurocore as nc

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--config", type=Path, default=Path(__file__).with_name("custom_scenario.toml"))
parser.add_argument("--duration", type=float, help="override sim.duration [s]")
parser.add_argument("--out", type=Path, default=Path("."), help="folder for the files")
args = parser.parse_args()

scenario = nc.Scenario.from_toml(args.config)
if args.duration is not None:
    sim = copy.copy(scenario.sim)  # configs are values: change a copy
    sim.duration = args.duration
    scenario = dataclasses.replace(scenario, sim=sim,
                                   settle_time=min(scenario.settle_time, args.duration / 2))
print(scenario)  # only the fields that differ from the defaults
result = nc.simulate(scenario)
metrics = result.metrics()
print(json.dumps({k: metrics[k] for k in ("rms_tracking_error", "peak_torque", "diverged")}))

args.out.mkdir(parents=True, exist_ok=True)
result.to_pandas().to_csv(args.out / f"{scenario.name}.csv")
scenario.to_toml(args.out / f"{scenario.name}.toml")  # exactly what ran
print(f"wrote {args.out / (scenario.name + '.csv')} and {scenario.name}.toml")
