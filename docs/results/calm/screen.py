#!/usr/bin/env python3
"""The calm-growth screen's table (training metrics; the evaluation, episodes 1000+, is reported, not used to
choose): python3 docs/results/calm/screen.py [LABEL=RUN,RUN,... ...]; without arguments the banked screen."""
import csv, json, statistics, sys
from pathlib import Path

def stats(run):
    rows = list(csv.DictReader(open(Path(run) / "metrics.csv")))
    at = {int(r["step"]): r for r in rows}
    summ = json.load(open(Path(run) / "summary.json"))
    to03 = next((int(r["step"]) for r in rows if float(r["forward_velocity"]) >= 0.3), None)
    last = rows[-1]
    return dict(falls=summ["falls"], early=int(at[2000]["falls"]) - int(at[1000]["falls"]),
                f6=int(at[6000]["falls"]), a6=float(at[6000]["soft_limit"]), v6=float(at[6000]["forward_velocity"]),
                to03=to03, vend=float(last["forward_velocity"]), shrinks=summ["shrinks"],
                ev=summ.get("eval", {}).get("forward_velocity_mps", {}).get("mean", float("nan")))

def ms(xs):
    xs = [x for x in xs if x is not None]
    if len(xs) < 2: return f"{xs[0] if xs else float('nan'):.3g}"
    return f"{statistics.mean(xs):.3f} ± {statistics.stdev(xs)/len(xs)**0.5:.3f}"

print("| variant | falls | falls 1k-2k | falls by 6k | A at 6k | v at 6k | steps to 0.3 | v last 1k | shrinks | eval (reported) |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
here = Path(__file__).parent
default = [f"{label}=" + ",".join(str(here.parent / folder / f"{prefix}_s{s}") for s in (5, 6, 7))
           for label, folder, prefix in (("fit", "fit/runs", "fit"), ("calm3", "calm/runs", "calm3"),
                                         ("calm6", "calm/runs", "calm6"))]
for arg in sys.argv[1:] or default:
    label, runs = arg.split("=")
    ss = [stats(r) for r in runs.split(",") if (Path(r) / "summary.json").exists()]
    def col(k, fmt="{:.0f}"):
        return ms([s[k] for s in ss]) + " (" + ", ".join("-" if s[k] is None else fmt.format(s[k]) for s in ss) + ")"
    print(f"| {label} ({len(ss)}) | {col('falls')} | {col('early')} | {col('f6')} | {col('a6','{:.2f}')} | {col('v6','{:.2f}')} | {col('to03')} | {col('vend','{:.2f}')} | {col('shrinks')} | {col('ev','{:.3f}')} |")
