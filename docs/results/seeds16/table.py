#!/usr/bin/env python3
"""The default rule against limits.level_shift=1.5 (CrossQ aprl with the fit) over every fitted seed banked:
0-4 (the grid), 5-7 (the screen) and 8-15 (runs/), with the frozen-joint and ramp fine-tunes where run."""
import json
import pathlib
import statistics
import sys

results = pathlib.Path(__file__).parent.parent
sys.path.insert(0, str(results))
from run_stats import STANDING, final_velocity, finetune, mean_se, shrinks  # noqa: E402
ARMS = {
    "default": [results / "fit_grid/runs" / f"aprl_s{s}" for s in range(5)] +
               [results / "fit/runs" / f"fit_s{s}" for s in range(5, 8)] +
               [results / "seeds16/runs" / f"aprl_s{s}" for s in range(8, 16)],
    "level_shift 1.5": [results / "level_fit/runs" / f"level_s{s}" for s in range(5)] +
                       [results / "level_fit/screen_runs" / f"level_s{s}" for s in range(5, 8)] +
                       [results / "seeds16/runs" / f"level_s{s}" for s in range(8, 16)],
}
def print_table(arms):
    print("| rule | seeds | eval velocity (m/s) | seeds below 0.3 m/s | falls | final training velocity | shrinks "
          "(below Δ_M) | frozen joint before → after (faster) | shrinks in its first 500 steps | ramp before → after "
          "(faster) | shrinks in its first 500 steps |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for arm, runs in arms.items():
        runs = [r for r in runs if (r / "summary.json").exists()]
        summaries = [json.load(open(r / "summary.json")) for r in runs]
        evals = [s["eval"]["forward_velocity_mps"]["mean"] for s in summaries]
        lost = [r.name.split("_s")[-1] for r, e in zip(runs, evals) if e < STANDING]
        all_shrinks = [shrinks(r, 0, 40000) for r in runs]
        quiet = sum(float(x["surprise"]) < 1.5 for rows in all_shrinks for x in rows)
        cells = [arm, str(len(runs)), mean_se(evals), f"{len(lost)} ({', '.join(lost) or '–'})",
                 mean_se([s["falls"] for s in summaries], 1), mean_se([final_velocity(r) for r in runs]),
                 f"{statistics.mean(len(x) for x in all_shrinks):.1f} ({quiet})"]
        for scenario in ("frozen_joint", "ramp"):
            fts = [f for f in (finetune(r, scenario) for r in runs) if f]
            b, a = statistics.mean(f[0] for f in fts), statistics.mean(f[1] for f in fts)
            cells += [f"{b:.3f} → {a:.3f} ({sum(f[1] > f[0] for f in fts)} of {len(fts)})",
                      f"{sum(f[2] > 0 for f in fts)} of {len(fts)}"]
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    print_table(ARMS)
