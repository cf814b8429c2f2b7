#!/usr/bin/env python3
"""Frozen-joint fine-tunes of the screening runs: evaluation velocity before and after, and the critic's
mean value per 1 000 steps, for every variant folder in runs/ (NAME_sS)."""
import csv
import json
import pathlib
import statistics
import sys

runs = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parent / "runs")
variants = {}
for run in sorted(runs.iterdir()):
    if not (run / "eval" / "frozen_joint.json").exists():
        continue
    name, seed = run.name.rsplit("_s", 1)
    velocity = lambda f: json.load(open(run / "eval" / f))["forward_velocity_mps"]["mean"]
    rows = list(csv.DictReader(open(run / "metrics.csv")))[-4:]
    q = [float(r["q_mean"]) for r in rows]
    train_v = [float(r["forward_velocity"]) for r in rows]
    variants.setdefault(name, []).append((int(seed), velocity("frozen_joint_before.json"),
                                          velocity("frozen_joint.json"), q, train_v))
print("| variant | seeds | before | after (per seed) | mean after | critic Q, last training 1 000 steps → each fine-tuning 1 000 | training velocity |")
print("| --- | --- | --- | --- | --- | --- | --- |")
for name, seeds in variants.items():
    after = [a for _, _, a, _, _ in seeds]
    print(f"| {name} | {', '.join(str(s) for s, *_ in seeds)} | "
          f"{statistics.mean(b for _, b, *_ in seeds):.3f} | {', '.join(f'{a:.3f}' for a in after)} | "
          f"{statistics.mean(after):.3f} | "
          + "; ".join(" → ".join(f"{x:.0f}" for x in q) for *_, q, _ in seeds) + " | "
          + "; ".join(" → ".join(f"{x:.2f}" for x in v) for *_, v in seeds) + " |")
