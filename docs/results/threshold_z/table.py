#!/usr/bin/env python3
"""limits.threshold_z = 4.5 against the default rule and non_adaptive, per learner, on the same seeds."""
import csv
import json
import math
import pathlib
import statistics

results = pathlib.Path(__file__).parent.parent
z_runs = results / "threshold_z/runs"
ROWS = [
    ("CrossQ", "aprl (default)", [results / "fit_grid/runs" / f"aprl_s{s}" for s in range(5)]),
    ("CrossQ", "aprl, threshold_z 4.5", [z_runs / f"crossq_z_s{s}" for s in range(5)]),
    ("CrossQ", "non_adaptive", [results / "fit_grid/runs" / f"non_adaptive_s{s}" for s in range(5)]),
    ("DroQ", "aprl (default)", [results / "droq_fit/runs" / f"aprl_s{s}" for s in range(2)]),
    ("DroQ", "aprl, threshold_z 4.5", [z_runs / f"droq_z_s{s}" for s in range(2)]),
    ("DroQ", "non_adaptive", [results / "droq_na_fit/runs" / f"non_adaptive_s{s}" for s in range(2)]),
]


def mean_se(xs, digits=3):
    se = statistics.stdev(xs) / math.sqrt(len(xs)) if len(xs) > 1 else 0.0
    return f"{statistics.mean(xs):.{digits}f} ± {se:.{digits}f}"


def final_velocity(run):
    """The report's final velocity: the mean training velocity over the last 10 % of the steps."""
    rows = list(csv.DictReader(open(run / "metrics.csv")))
    last = int(rows[-1]["step"])
    return statistics.mean(float(r["forward_velocity"]) for r in rows if int(r["step"]) > 0.9 * last)


def mean_limit(run, start=6000):
    return statistics.mean(float(r["soft_limit"]) for r in csv.DictReader(open(run / "limits.csv"))
                           if int(r["step"]) > start)


def frozen_joint(run):
    ft = run.parent / f"{run.name}_ft_frozen_joint"
    if not (ft / "summary.json").exists():
        return None
    v = lambda name: json.load(open(ft / "eval" / f"{name}.json"))["forward_velocity_mps"]["mean"]
    return v("frozen_joint_before"), v("frozen_joint")


print("| learner | rule | seeds | eval velocity (m/s) | falls | final training velocity | shrinks | mean A after step 6 000 "
      "| frozen joint before → after |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
for learner, rule, runs in ROWS:
    runs = [r for r in runs if (r / "summary.json").exists()]
    if not runs:
        continue
    s = [json.load(open(r / "summary.json")) for r in runs]
    fj = [f for f in map(frozen_joint, runs) if f]
    fj_cell = (f"{statistics.mean(f[0] for f in fj):.3f} → {statistics.mean(f[1] for f in fj):.3f} "
               f"({sum(f[1] > f[0] for f in fj)} of {len(fj)})" if fj else "–")
    print(f"| {learner} | {rule} | {len(runs)} | {mean_se([x['eval']['forward_velocity_mps']['mean'] for x in s])} | "
          f"{mean_se([x['falls'] for x in s], 1)} | {mean_se([final_velocity(r) for r in runs])} | "
          f"{', '.join(str(x['shrinks']) for x in s)} | {statistics.mean(map(mean_limit, runs)):.3f} | {fj_cell} |")
