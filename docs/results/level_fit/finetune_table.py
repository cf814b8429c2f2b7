#!/usr/bin/env python3
"""Fine-tunes (3 000 steps, anchor 100, episodes 1000+) of the level-shift rule with the fit (runs/) against
those of the fit grid (../fit_grid/runs), and the shrinks in each fine-tune's first 500 steps."""
import csv
import json
import pathlib
import statistics

here = pathlib.Path(__file__).parent


def velocity(run, name):
    path = run / "eval" / f"{name}.json"
    return json.load(open(path))["forward_velocity_mps"]["mean"] if path.exists() else None


def early_shrinks(run, start=40000, within=500):
    rows = csv.DictReader(open(run / "shrinks.csv"))
    return sum(start < int(r["step"]) <= start + within for r in rows)


print("| rule | scenario | before | after | faster after | shrinks in the first 500 steps | per seed |")
print("| --- | --- | --- | --- | --- | --- | --- |")
for scenario in ("frozen_joint", "ramp", "mattress", "grass"):
    for label, folder, prefix in (("fit grid", here.parent / "fit_grid" / "runs", "aprl"),
                                  ("+ level_shift 1.5", here / "runs", "level")):
        runs = [folder / f"{prefix}_s{s}_ft_{scenario}" for s in range(5)]
        runs = [r for r in runs if (r / "summary.json").exists()]
        pairs = [(velocity(r, scenario + "_before"), velocity(r, scenario)) for r in runs]
        if not pairs:
            continue
        b = statistics.mean(p[0] for p in pairs)
        a = statistics.mean(p[1] for p in pairs)
        shrinks = [early_shrinks(r) for r in runs]
        print(f"| {label} | {scenario} | {b:.3f} | {a:.3f} ({a / b - 1:+.1%}) | {sum(y > x for x, y in pairs)} of "
              f"{len(pairs)} | {sum(s > 0 for s in shrinks)} of {len(runs)} | " +
              ", ".join(f"{x:.3f} → {y:.3f}" for x, y in pairs) + " |")
