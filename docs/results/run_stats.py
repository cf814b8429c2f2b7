"""What the result tables read from banked run folders (tools/keep_results.sh): shared by the tables'
scripts, which put this folder on sys.path."""
import csv
import json
import math
import statistics
import tomllib

STANDING = 0.3  # m/s: an evaluation below this is a policy that does not walk


def se(xs):
    """The standard error of the mean; 0 for a single value."""
    return statistics.stdev(xs) / math.sqrt(len(xs)) if len(xs) > 1 else 0.0


def mean_se(xs, digits=3):
    return f"{statistics.mean(xs):.{digits}f} ± {se(xs):.{digits}f}"


def final_velocity(run):
    """The report's final velocity: the mean training velocity over the last 10 % of the steps."""
    rows = list(csv.DictReader(open(run / "metrics.csv")))
    last = int(rows[-1]["step"])
    return statistics.mean(float(r["forward_velocity"]) for r in rows if int(r["step"]) > 0.9 * last)


def shrinks(run, start=0, end=10**9):
    return [r for r in csv.DictReader(open(run / "shrinks.csv")) if start < int(r["step"]) <= end]


def finetune(run, scenario):
    """(velocity before, velocity after, shrinks in the first 500 steps) of the run's fine-tune in a scenario."""
    ft = run.parent / f"{run.name}_ft_{scenario}"
    if not (ft / "summary.json").exists():
        return None
    v = lambda name: json.load(open(ft / "eval" / f"{name}.json"))["forward_velocity_mps"]["mean"]
    # a fine-tune starts at its parent's delivered policy's step (eval.select_policy), not always 40 000
    start = tomllib.load(open(ft / "config.toml", "rb"))["train"]["finetune_start"]
    return v(scenario + "_before"), v(scenario), len(shrinks(ft, start, start + 500))
