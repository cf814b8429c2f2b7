#!/usr/bin/env python3
"""Fine-tuning (3 000 steps, the anchor of train.finetune_anchor = 100) of the fit grid's aprl runs (runs/)
against that of the grid before the fit (../frozen_ft/anchor_runs), episodes 1000+: evaluation velocity
before and after in each scenario."""
import json
import pathlib
import statistics

here = pathlib.Path(__file__).parent
before_fit = here.parent / "frozen_ft" / "anchor_runs"


def velocity(run, name):
    path = run / "eval" / f"{name}.json"
    return json.load(open(path))["forward_velocity_mps"]["mean"] if path.exists() else None


print("| aprl, seeds 0–4 | scenario | before | after | faster after | per seed |")
print("| --- | --- | --- | --- | --- | --- |")
for scenario in ("ramp", "mattress", "grass", "frozen_joint"):
    for label, folder in (("before the fit", before_fit), ("with the fit", here / "runs")):
        pairs = [(velocity(folder / f"aprl_s{s}_ft_{scenario}", scenario + "_before"),
                  velocity(folder / f"aprl_s{s}_ft_{scenario}", scenario)) for s in range(5)]
        pairs = [(b, a) for b, a in pairs if b is not None and a is not None]
        if not pairs:
            continue
        b = statistics.mean(p[0] for p in pairs)
        a = statistics.mean(p[1] for p in pairs)
        print(f"| {label} | {scenario} | {b:.3f} | {a:.3f} ({a / b - 1:+.1%}) | {sum(y > x for x, y in pairs)} of "
              f"{len(pairs)} | " + ", ".join(f"{x:.3f} → {y:.3f}" for x, y in pairs) + " |")
