#!/usr/bin/env python3
"""Where DroQ's extra shrinks come from, from the banked training logs (limits.csv) of the fitted runs:
DroQ (../droq_fit, ../droq_na_fit, seeds 0-2) against CrossQ (../fit_grid, seeds 0-4), steps 6 000-20 000.

1. How often a step without a fall reaches Δ_M = 1.5, by steps since the last shrink. non_adaptive never
   shrinks, so its shrinks are replayed: the paper's rule with the 500-step cooldown, on its own log.
2. Whether those surprising steps come before a fall (within 50 steps), against any step.
3. The open-loop replay of limits.threshold_z: how many shrinks each run's own surprises would have made."""
import csv
import math
import pathlib

results = pathlib.Path(__file__).parent.parent
DELTA_M, COOLDOWN, HORIZON, WINDOW = 1.5, 500, 50, (6000, 20000)
RUNS = {
    "DroQ aprl": [results / "droq_fit/runs" / f"aprl_s{s}" for s in range(3)],
    "DroQ non_adaptive": [results / "droq_na_fit/runs" / f"non_adaptive_s{s}" for s in range(3)],
    "CrossQ aprl": [results / "fit_grid/runs" / f"aprl_s{s}" for s in range(5)],
    "CrossQ non_adaptive": [results / "fit_grid/runs" / f"non_adaptive_s{s}" for s in range(5)],
}
BINS = ((1, 500), (501, 1500), (1501, 3000), (3001, 10**9))


def rows(run):
    # "signal" is the error the rule saw: 0 while no surprise counts yet (limits.surprise_start).
    return [(int(r["step"]), float(r["signal"]), r["fell"] == "1", r["shrunk"] == "1")
            for r in csv.DictReader(open(run / "limits.csv"))]


def since_shrink_rates(group, runs):
    adaptive = "non_adaptive" not in group
    counts = {b: [0, 0] for b in BINS}
    for run in runs:
        last = -10**9
        for step, x, fell, shrunk in rows(run):
            if WINDOW[0] < step <= WINDOW[1] and not fell:
                b = next(b for b in BINS if b[0] <= step - last <= b[1])
                counts[b][0] += 1
                counts[b][1] += x >= DELTA_M
            replayed = x >= DELTA_M and step - last > COOLDOWN
            if shrunk if adaptive else replayed:
                last = step
    return " | ".join(f"{1000 * k / n:.2f}" if n else "–" for n, k in counts.values())


def before_falls(runs):
    surprising = ahead = steps = any_ahead = falls = 0
    for run in runs:
        r = rows(run)
        fell = [x[2] for x in r]
        for i, (step, x, f, _) in enumerate(r):
            if not WINDOW[0] < step <= WINDOW[1]:
                continue
            falls += f
            if f:
                continue
            soon = any(fell[i + 1:i + 1 + HORIZON])
            steps += 1
            any_ahead += soon
            if x >= DELTA_M:
                surprising += 1
                ahead += soon
    n = len(runs)
    return f"{surprising / n:.1f} | {ahead / max(surprising, 1):.0%} | {any_ahead / steps:.1%} | {falls / n:.1f}"


def replay_shrinks(run, z, halflife=2000):
    """Shrinks of the newest-error rule with threshold max(Δ_M, exp(μ + zσ)) of the running log-surprise."""
    w = 1 - 2 ** (-1 / halflife)
    mean = var = 0.0
    n = shrinks = 0
    last = -10**9
    for step, x, _, _ in rows(run):
        if not x > 0:
            continue
        threshold = DELTA_M if z <= 0 or n < halflife else max(DELTA_M, math.exp(mean + z * math.sqrt(var)))
        if x >= threshold and step - last > COOLDOWN:
            shrinks += 1
            last = step
        d = math.log(x) - mean
        mean, var = (math.log(x), 0.0) if n == 0 else (mean + w * d, (1 - w) * (var + w * d * d))
        n += 1
    return shrinks


print("| runs | steps without a fall reaching Δ_M, per 1 000 steps: 1–500 after a shrink | 501–1 500 | 1 501–3 000 "
      "| later |\n| --- | --- | --- | --- | --- |")
for group, runs in RUNS.items():
    print(f"| {group}{' (replayed shrinks)' if 'non_adaptive' in group else ''} | {since_shrink_rates(group, runs)} |")
print("\n| runs | steps without a fall reaching Δ_M, per seed | a fall within 50 steps after one | after any step "
      "| falls per seed |\n| --- | --- | --- | --- | --- |")
for group, runs in RUNS.items():
    print(f"| {group} | {before_falls(runs)} |")
print("\n| threshold_z | " + " | ".join(f"{g} (per seed)" for g in RUNS if "aprl" in g) + " |\n| --- | --- | --- |")
for z in (0, 3, 4, 4.5, 5):
    print(f"| {z} | " + " | ".join(", ".join(str(replay_shrinks(r, z)) for r in runs)
                                  for g, runs in RUNS.items() if "aprl" in g) + " |")
