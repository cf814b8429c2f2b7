#!/usr/bin/python3
"""Draws the report's learning-curve figures from the curves.csv that `aprl report` writes.

One figure per --figure NAME=method,method,...: three panels (cumulative falls, forward velocity, episode
return) against environment steps, one line per method (the mean over seeds) with the standard error
shaded. Each figure is saved as NAME.png and NAME.svg; every line carries the SVG id
"series-<metric>-<method>", so a figure's series can be checked from the file.
"""
import argparse
import csv
import os
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PANELS = [("falls", "falls (cumulative)"), ("forward_velocity", "forward velocity (m/s)"),
          ("episode_return", "episode return")]
LABELS = {"aprl": "APRL", "restricted": "Restricted", "no_reg": "No regularization",
          "safety_critic": "Safety critic", "hard_constraint": "Hard constraint",
          "non_adaptive": "Non-adaptive regularization", "reward_reg": "Reward regularization",
          "reference": "APRL (released code)"}


def read_curves(path):
    """{(method, metric): [(step, mean, se), ...]} sorted by step."""
    curves = defaultdict(list)
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            curves[(row["method"], row["metric"])].append(
                (int(row["step"]), float(row["mean"]), float(row["se"])))
    for points in curves.values():
        points.sort()
    return curves


def draw(name, methods, curves, out):
    fig, axes = plt.subplots(1, len(PANELS), figsize=(15, 4.2))
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for ax, (metric, title) in zip(axes, PANELS):
        for k, method in enumerate(methods):
            points = curves.get((method, metric), [])
            if not points:
                continue
            steps = [p[0] for p in points]
            mean = [p[1] for p in points]
            low = [p[1] - p[2] for p in points]
            high = [p[1] + p[2] for p in points]
            color = colors[k % len(colors)]
            # returns are sparse (an episode ends only at a fall), so their points are marked
            marker = "o" if metric == "episode_return" else None
            (line,) = ax.plot(steps, mean, color=color, marker=marker, markersize=3,
                              label=LABELS.get(method, method))
            line.set_gid(f"series-{metric}-{method}")
            ax.fill_between(steps, low, high, color=color, alpha=0.25, linewidth=0)
        ax.set_title(title)
        ax.set_xlabel("environment steps")
        ax.grid(alpha=0.3)
    axes[0].legend(loc="upper left", fontsize=9)
    fig.suptitle(name.capitalize())
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out, f"{name}.{ext}"), dpi=110, metadata={"Date": None} if ext == "svg" else None)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--curves", required=True, help="curves.csv written by aprl report")
    parser.add_argument("--out", required=True, help="folder for NAME.png and NAME.svg")
    parser.add_argument("--figure", action="append", default=[], help="NAME=method,method,...")
    args = parser.parse_args()
    plt.rcParams["svg.hashsalt"] = "aprl"  # stable SVG ids, so reruns give the same files
    plt.rcParams["svg.fonttype"] = "none"
    curves = read_curves(args.curves)
    for spec in args.figure:
        name, _, methods = spec.partition("=")
        if not name or not methods:
            parser.error(f"--figure {spec!r}: write NAME=method,method")
        draw(name, methods.split(","), curves, args.out)


if __name__ == "__main__":
    main()
