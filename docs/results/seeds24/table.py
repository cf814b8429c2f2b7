#!/usr/bin/env python3
"""The replication on fresh seeds 16-23 (runs/; 35 000-step snapshots: snapshots_35000/, from
`aprl eval --run R --checkpoint 35000 --json`): the rule written before it (docs/results/README.md, "The
level-shift rule replicated on fresh seeds"), then the table over every fitted seed, 0-23."""
import json
import pathlib
import statistics
import sys

here = pathlib.Path(__file__).parent
sys.path[:0] = [str(here.parent), str(here.parent / "seeds16")]
import table as seeds16  # noqa: E402  (the 16-seed table's runs)
from run_stats import STANDING, final_velocity, finetune, se  # noqa: E402

FRESH = range(16, 24)
NAMES = {"default": "aprl", "level_shift 1.5": "level"}


def arm(name):
    runs = [here / "runs" / f"{NAMES[name]}_s{s}" for s in FRESH]
    summaries = [json.load(open(r / "summary.json")) for r in runs]
    final = [s["eval"]["forward_velocity_mps"]["mean"] for s in summaries]
    snap = [json.load(open(here / "snapshots_35000" / f"{r.name}.json"))["forward_velocity_mps"]["mean"]
            for r in runs]
    frozen = [finetune(r, "frozen_joint") for r in runs]
    return {"falls": [s["falls"] for s in summaries],
            "train": [final_velocity(r) for r in runs],
            "lost": sum(v < STANDING for v in final + snap),
            "both": [(a + b) / 2 for a, b in zip(final, snap)],
            "before": statistics.mean(f[0] for f in frozen), "after": statistics.mean(f[1] for f in frozen),
            "onset": sum(f[2] > 0 for f in frozen)}


d, l = arm("default"), arm("level_shift 1.5")
m = statistics.mean
print("| seeds 16–23 | falls | final training velocity | snapshots below 0.3 m/s (of 16) | eval velocity, mean of "
      "35 000 and 40 000 | frozen joint before → after | shrinks in its first 500 steps |")
print("| --- | --- | --- | --- | --- | --- | --- |")
for name, a in (("default", d), ("level_shift 1.5", l)):
    print(f"| {name} | {m(a['falls']):.1f} ± {se(a['falls']):.1f} | {m(a['train']):.3f} ± {se(a['train']):.3f} | "
          f"{a['lost']} | {m(a['both']):.3f} ± {se(a['both']):.3f} | {a['before']:.3f} → {a['after']:.3f} | "
          f"{a['onset']} of {len(FRESH)} |")
criteria = {"falls no more": m(l["falls"]) <= m(d["falls"]),
            "training velocity within one SE": m(l["train"]) >= m(d["train"]) - se(d["train"]),
            "at most one more snapshot lost": l["lost"] <= d["lost"] + 1,
            "eval velocity within one SE": m(l["both"]) >= m(d["both"]) - se(d["both"]),
            "more frozen-joint onset shrinks": l["onset"] > d["onset"],
            "frozen joint faster after": l["after"] >= l["before"]}
print("\n" + ", ".join(f"{k}: {'yes' if v else 'no'}" for k, v in criteria.items()))
print("level_shift 1.5 becomes the default" if all(criteria.values()) else "the rule stays off")
print()
seeds16.print_table({name: runs + [here / "runs" / f"{NAMES[name]}_s{s}" for s in FRESH]
                     for name, runs in seeds16.ARMS.items()})
