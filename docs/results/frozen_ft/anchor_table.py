#!/usr/bin/env python3
"""Fine-tuning with and without the anchor on the CrossQ grid (seeds 0-4) and DroQ's (seeds 0-2), episodes 1000+:
evaluation velocity before and after in every scenario, from the anchored runs (anchor_runs/) and the
grid's banked fine-tunes without it (../grid/runs)."""
import json
import pathlib
import statistics

here = pathlib.Path(__file__).parent
grid = here.parent / "grid" / "runs"


def velocity(run, name):
    path = run / "eval" / f"{name}.json"
    return json.load(open(path))["forward_velocity_mps"]["mean"] if path.exists() else None


def row(label, runs, scenario):
    pairs = [(velocity(r, scenario + "_before"), velocity(r, scenario)) for r in runs]
    pairs = [(b, a) for b, a in pairs if b is not None and a is not None]
    if not pairs:
        return None
    before = statistics.mean(b for b, _ in pairs)
    after = statistics.mean(a for _, a in pairs)
    up = sum(a > b for b, a in pairs)
    return (f"| {label} | {scenario} | {len(pairs)} | {before:.3f} | {after:.3f} ({after / before - 1:+.1%}) | "
            f"{up} of {len(pairs)} | " + ", ".join(f"{b:.3f} → {a:.3f}" for b, a in pairs) + " |")


print("| fine-tuning | scenario | seeds | before | after | faster after | per seed |")
print("| --- | --- | --- | --- | --- | --- | --- |")
for method in ("aprl", "restricted"):
    for scenario in ("flat", "ramp", "mattress", "grass", "frozen_joint"):
        for label, runs in (
                (f"{method}, no anchor (banked grid)", [grid / f"{method}_s{s}_ft_{scenario}" for s in range(5)]),
                (f"{method}, anchor 100 to tanh μ₀ (first version)",
                 [here / "anchor_det_runs" / f"{method}_s{s}_ft_{scenario}" for s in range(5)]),
                (f"{method}, anchor 100", [here / "anchor_runs" / f"{method}_s{s}_ft_{scenario}" for s in range(5)])):
            line = row(label, runs, scenario)
            if line:
                print(line)
droq = here.parent / "droq_grid" / "runs"
for label, runs in (("DroQ aprl, no anchor (banked)", [droq / f"aprl_s{s}_ft_frozen_joint" for s in range(3)]),
                    ("DroQ aprl, anchor 100 to tanh μ₀ (first version)",
                     [here / "anchor_det_runs" / f"droq_aprl_s{s}_ft_frozen_joint" for s in range(3)]),
                    ("DroQ aprl, anchor 100", [here / "anchor_runs" / f"droq_aprl_s{s}_ft_frozen_joint" for s in range(3)])):
    line = row(label, runs, "frozen_joint")
    if line:
        print(line)
