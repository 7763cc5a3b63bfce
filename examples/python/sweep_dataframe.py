"""A sweep into a DataFrame: payloads x independent noise replicates, hybrid controller.

    python examples/python/sweep_dataframe.py [--duration 4] [--replicates 4] [--out .]

Each payload runs --replicates times with independent seeds (neurocore.replicates); the
sweep's DataFrame is grouped by payload and written as CSV.
"""

import argparse
from pathlib import Path

import neurocore as nc

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--duration", type=float, default=4.0, help="simulated seconds per run")
parser.add_argument("--replicates", type=int, default=4, help="noise realizations per payload")
parser.add_argument("--out", type=Path, default=Path("."), help="folder for the CSV")
args = parser.parse_args()

scenarios = []
for m_load in (0.0, 0.5, 1.0):
    base = nc.Scenario.paper("hybrid", duration=args.duration, q0=(0.0, 1.0), qd0=(1.0, 0.0),
                             settle_time=min(1.0, args.duration / 2), noise_std_q=[1e-3, 1e-3],
                             arm=nc.ArmParams(m_load=m_load))
    scenarios += nc.replicates(base, args.replicates, seed=2024)

df = nc.sweep(scenarios).to_dataframe()
table = df.groupby("arm.m_load")["rms_tracking_error"].agg(["mean", "std", "count"])
for m_load, row in table.iterrows():
    print(f"m_load {m_load:.1f} kg: rms tracking error {row['mean']:.4g} rad "
          f"(std {row['std']:.2g}) over {int(row['count'])} runs")
args.out.mkdir(parents=True, exist_ok=True)
df.to_csv(args.out / "sweep.csv", index=False)
print(f"wrote {args.out / 'sweep.csv'} ({len(df)} runs, {df['seed'].nunique()} seeds)")
