#!/usr/bin/env python3
"""Tables of docs/results/README.md's section on the delivered policy (eval.select_policy, issue 16):
the protocol's runs (protocol/runs) with the delivered policy against the last step's (and the delivered
policy with path pursuit, pursuit/<run>.json), and both rules'
CrossQ runs of seeds 0-4 and 8-23 reselected (seeds24/<rule>/aprl_s<k>: summary.json of the ending with the
choice, summary_last_step.json of the original ending), the level rule against non_adaptive on those seeds
(na24/runs). Run: /usr/bin/python3 docs/results/selection/table.py"""
import json
import pathlib
import sys

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
from run_stats import STANDING, finetune, mean_se  # noqa: E402

# where each method's original ending (the last step's policy) is banked
LAST_STEP = {"aprl": "level_default/runs", "non_adaptive": "fit_grid/runs", "no_reg": "grid/runs",
             "restricted": "grid/runs"}
SEEDS = [0, 1, 2, 3, 4] + list(range(8, 24))  # the fitted seeds of both rules (5-7 were the screens')


def load(path):
    return json.load(open(path))


def velocity(summary):
    return summary["eval"]["forward_velocity_mps"]["mean"]


def earlier(summary):
    """Whether the run delivers a policy of an earlier step than its last."""
    return summary["selection"]["policy_step"] < summary["steps"]


def protocol_table():
    print("| method | eval, last step's policy (m/s) | eval, delivered policy (m/s) | earlier policies | "
          "put-backs / 20 s (delivered) | with path pursuit: velocity, put-backs | falls |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for method in ["aprl", "non_adaptive", "no_reg", "restricted"]:
        names = [f"{method}_s{s}" for s in range(5)]
        runs = [load(HERE / "protocol/runs" / n / "summary.json") for n in names]
        last = [velocity(load(HERE.parent / LAST_STEP[method] / n / "summary.json")) for n in names]
        # the delivered policy with path pursuit: `aprl eval --set task.path_lookahead=2` into pursuit/
        followed = [load(HERE / "pursuit" / f"{n}.json") for n in names]
        seeds = [n[-1] for n, s in zip(names, runs) if earlier(s)]
        print(f"| {method} | {mean_se(last)} | {mean_se([velocity(s) for s in runs])} | {len(seeds)} of 5"
              f"{' (seed ' + ', '.join(seeds) + ')' if seeds else ''} | "
              f"{mean_se([s['eval']['drifts']['mean'] for s in runs], 1)} | "
              f"{mean_se([e['forward_velocity_mps']['mean'] for e in followed])}, "
              f"{sum(e['drifts']['mean'] for e in followed) / len(followed):.1f} | "
              f"{mean_se([s['falls'] for s in runs], 1)} |")


def finetune_table():
    print("\nFine-tunes of the protocol's runs (3 000 steps from the delivered policy, episodes 1000-1002):\n")
    print("| method | scenario | before | after | faster after | shrinks in the first 500 steps | per seed |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for method in ["aprl", "restricted"]:
        for scenario in ["ramp", "mattress", "grass", "frozen_joint"]:
            fts = [finetune(HERE / "protocol/runs" / f"{method}_s{s}", scenario) for s in range(5)]
            before, after = [f[0] for f in fts], [f[1] for f in fts]
            b, a = sum(before) / 5, sum(after) / 5
            print(f"| {method} | {scenario} | {b:.3f} | {a:.3f} ({a / b - 1:+.1%}) | "
                  f"{sum(y > x for x, y in zip(before, after))} of 5 | {sum(f[2] > 0 for f in fts)} of 5 | " +
                  ", ".join(f"{x:.3f} → {y:.3f}" for x, y in zip(before, after)) + " |")


def seeds_table():
    print(f"\n{len(SEEDS)} seeds (0-4, 8-23), CrossQ, 40 000 steps:\n")
    print("| rule | eval, last step's policy (m/s) | stand (< 0.3 m/s) | eval, delivered (m/s) | stand | "
          "earlier policies | of which the last step's walked |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for rule, name in [("delta", "Δ_M alone"), ("level", "level_shift 1.5")]:
        runs = [HERE / "seeds24" / rule / f"aprl_s{s}" for s in SEEDS]
        last = [velocity(load(r / "summary_last_step.json")) for r in runs]
        summaries = [load(r / "summary.json") for r in runs]
        delivered = [velocity(s) for s in summaries]
        picked = [k for k, s in enumerate(summaries) if earlier(s)]
        walked = [k for k in picked if last[k] >= STANDING]
        changes = ", ".join(f"s{SEEDS[k]} {last[k]:.3f} → {delivered[k]:.3f}" for k in picked)
        print(f"| {name} | {mean_se(last)} | {sum(v < STANDING for v in last)} | {mean_se(delivered)} | "
              f"{sum(v < STANDING for v in delivered)} | {len(picked)} ({changes}) | {len(walked)} |")


def against_non_adaptive_table():
    """aprl (the level rule, delivered) against non_adaptive (delivered) on the 21 seeds: non_adaptive's
    seeds 0-4 are the protocol's runs, 8-23 those of na24/runs."""
    arms = [("aprl (level_shift 1.5)", [HERE / "seeds24/level" / f"aprl_s{s}" for s in SEEDS]),
            ("non_adaptive", [HERE / ("protocol/runs" if s < 5 else "na24/runs") / f"non_adaptive_s{s}"
                              for s in SEEDS])]
    print(f"\n{len(SEEDS)} seeds (0-4, 8-23), CrossQ, 40 000 steps, delivered policies:\n")
    print("| method | eval velocity (m/s) | stand (< 0.3 m/s) | earlier policies | falls | per seed (velocity) |")
    print("| --- | --- | --- | --- | --- | --- |")
    for name, runs in arms:
        summaries = [load(r / "summary.json") for r in runs]
        v = [velocity(s) for s in summaries]
        print(f"| {name} | {mean_se(v)} | {sum(x < STANDING for x in v)} | {sum(map(earlier, summaries))} | "
              f"{mean_se([s['falls'] for s in summaries], 1)} | " + ", ".join(f"{x:.3f}" for x in v) + " |")


if __name__ == "__main__":
    protocol_table()
    finetune_table()
    seeds_table()
    against_non_adaptive_table()
