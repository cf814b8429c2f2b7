#!/usr/bin/env python3
"""Falls and actions outside A in the first 1 000 steps of learning (steps 1 000-2 000), against the run's
falls, for the run folders given: python3 docs/results/fit/early_falls.py RUN..."""
import csv
import json
import sys
from pathlib import Path


def row_at(rows, step):
    return next(r for r in rows if int(r["step"]) == step)


def main(runs):
    print("| run | falls in steps 1 000-2 000 | action dimensions outside A there | falls in 40 000 steps | share in the first 1 000 |")
    print("| --- | --- | --- | --- | --- |")
    for run in runs:
        rows = list(csv.DictReader(open(Path(run) / "metrics.csv")))
        falls = json.load(open(Path(run) / "summary.json"))["falls"]
        first = int(row_at(rows, 2000)["falls"]) - int(row_at(rows, 1000)["falls"])
        outside = float(row_at(rows, 2000)["fraction_outside"])
        name = f"{Path(run).parent.parent.name}/{Path(run).name}"  # e.g. grid/aprl_s0
        print(f"| {name} | {first} | {outside:.2f} | {falls} | {first / max(falls, 1):.0%} |")


if __name__ == "__main__":
    main(sys.argv[1:])
