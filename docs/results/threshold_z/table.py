#!/usr/bin/env python3
"""limits.threshold_z = 4.5 against the default rule and non_adaptive, per learner, on the same seeds."""
import csv
import json
import pathlib
import statistics
import sys

results = pathlib.Path(__file__).parent.parent
sys.path.insert(0, str(results))
from run_stats import final_velocity, finetune, mean_se  # noqa: E402

z_runs = results / "threshold_z/runs"
ROWS = [
    ("CrossQ", "aprl (default)", [results / "fit_grid/runs" / f"aprl_s{s}" for s in range(5)]),
    ("CrossQ", "aprl, threshold_z 4.5", [z_runs / f"crossq_z_s{s}" for s in range(5)]),
    ("CrossQ", "non_adaptive", [results / "fit_grid/runs" / f"non_adaptive_s{s}" for s in range(5)]),
    ("DroQ", "aprl (default)", [results / "droq_fit/runs" / f"aprl_s{s}" for s in range(2)]),
    ("DroQ", "aprl, threshold_z 4.5", [z_runs / f"droq_z_s{s}" for s in range(2)]),
    ("DroQ", "non_adaptive", [results / "droq_na_fit/runs" / f"non_adaptive_s{s}" for s in range(2)]),
]


def mean_limit(run, start=6000):
    return statistics.mean(float(r["soft_limit"]) for r in csv.DictReader(open(run / "limits.csv"))
                           if int(r["step"]) > start)


print("| learner | rule | seeds | eval velocity (m/s) | falls | final training velocity | shrinks | mean A after step 6 000 "
      "| frozen joint before → after |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
for learner, rule, runs in ROWS:
    runs = [r for r in runs if (r / "summary.json").exists()]
    if not runs:
        continue
    s = [json.load(open(r / "summary.json")) for r in runs]
    fj = [f for f in (finetune(r, "frozen_joint") for r in runs) if f]
    fj_cell = (f"{statistics.mean(f[0] for f in fj):.3f} → {statistics.mean(f[1] for f in fj):.3f} "
               f"({sum(f[1] > f[0] for f in fj)} of {len(fj)})" if fj else "–")
    print(f"| {learner} | {rule} | {len(runs)} | {mean_se([x['eval']['forward_velocity_mps']['mean'] for x in s])} | "
          f"{mean_se([x['falls'] for x in s], 1)} | {mean_se([final_velocity(r) for r in runs])} | "
          f"{', '.join(str(x['shrinks']) for x in s)} | {statistics.mean(map(mean_limit, runs)):.3f} | {fj_cell} |")
