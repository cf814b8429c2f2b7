#!/usr/bin/env python3
"""Grass fine-tunes (3 000 steps, anchor 100) of the fit grid's aprl runs on the grass sampled every 25 cm
(runs/) against the same fine-tunes on the grass sampled every 10 cm (../fit_grid/runs), episodes 1000+."""
import json
import pathlib
import statistics

here = pathlib.Path(__file__).parent


def velocity(run, name):
    return json.load(open(run / "eval" / f"{name}.json"))["forward_velocity_mps"]["mean"]


print("| grass | before | after | faster after | per seed |")
print("| --- | --- | --- | --- | --- |")
for label, folder in (("sampled every 10 cm", here.parent / "fit_grid" / "runs"), ("every 25 cm", here / "runs")):
    pairs = [(velocity(folder / f"aprl_s{s}_ft_grass", "grass_before"),
              velocity(folder / f"aprl_s{s}_ft_grass", "grass")) for s in range(5)]
    b = statistics.mean(p[0] for p in pairs)
    a = statistics.mean(p[1] for p in pairs)
    print(f"| {label} | {b:.3f} | {a:.3f} ({a / b - 1:+.1%}) | {sum(y > x for x, y in pairs)} of 5 | " +
          ", ".join(f"{x:.3f} → {y:.3f}" for x, y in pairs) + " |")
