#!/usr/bin/env python3
"""The fit grid's policies evaluated with path pursuit (2 m), episodes 1000-1002, from the JSON files beside
this script, written by:
  for R in sweeps/fitgrid/aprl_s{0..4} sweeps/fitgrid_na/non_adaptive_s{0..4}; do
    aprl eval --run $R --json --set task.path_lookahead=2 eval.seed=1000 > docs/results/fit_grid/pursuit/$(basename $R).json
  done
"""
import json
import statistics as st
from pathlib import Path

here = Path(__file__).parent
for method in ("aprl", "non_adaptive"):
    velocity, drifts, falls = [], [], []
    for seed in range(5):
        e = json.load(open(here / f"{method}_s{seed}.json"))
        velocity.append(st.mean(x["forward_velocity_mps"] for x in e["episodes"]))
        drifts.append(e["drifts"]["mean"])
        falls.append(sum(x["falls"] for x in e["episodes"]))
    se = st.stdev(velocity) / len(velocity) ** 0.5
    print(f"{method}: {st.mean(velocity):.3f} ± {se:.3f} m/s ({', '.join(f'{v:.3f}' for v in velocity)}), "
          f"put-backs per 20 s {st.mean(drifts):.1f}, falls {sum(falls)}")
