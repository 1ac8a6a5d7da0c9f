#!/usr/bin/env python3
"""Paired comparison of grown roots on beds consolidated at two time steps (same seeds).

Reads a sweep directory of experiments/sweeps/consolidation_step.toml (runs/*/summary.json). For
each reported quantity: the mean difference (candidate step − reference step) over seeds with its
90 % confidence interval (t distribution), against the equivalence margin the project uses for
such questions (tests/sim/test_sleeping_equivalence.cpp, experiments/bench/consolidation_length.py):
a quarter of the quantity's between-seed standard deviation at the reference step. Equivalent when
the whole 90 % CI lies inside ± margin (two one-sided tests at 5 %); different when the 95 % CI
excludes zero. The correlation of the pairs says how much the pairing helps: a changed step
re-packs the bed, and granular trajectories are chaotic, so pairs of grown roots may be no more
alike than two seeds. Also the wall times. Runs that stalled (the paper's stall rule) count: the
stall is a result.
"""
import argparse
import collections
import csv
import glob
import json
import math
import os
import statistics

QUANTITIES = ["tip_depth_mm", "root_length_mm", "tip_x_mm", "lateral_deviation_mm", "tortuosity",
              "fractal_dimension", "elements", "stiffenings", "cap_reaction_mean_N",
              "cap_reaction_depth_slope_N_per_mm", "spring_mean_force_N", "surface_y_mm", "max_surface_heave_mm"]
COSTS = [("consolidation", "wall_time_s"), ("growth", "wall_time_s")]
MARGIN_OF_SPREAD = 0.25
T95 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262, 10: 2.228,
       11: 2.201, 12: 2.179, 13: 2.160, 14: 2.145, 15: 2.131}
T90 = {1: 6.314, 2: 2.920, 3: 2.353, 4: 2.132, 5: 2.015, 6: 1.943, 7: 1.895, 8: 1.860, 9: 1.833, 10: 1.812,
       11: 1.796, 12: 1.782, 13: 1.771, 14: 1.761, 15: 1.753}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sweep_dir")
    ap.add_argument("--reference", type=float, default=2.5e-5)
    ap.add_argument("--csv")
    a = ap.parse_args()
    runs = collections.defaultdict(dict)  # dt -> seed -> summary
    for path in glob.glob(os.path.join(a.sweep_dir, "runs", "*", "summary.json")):
        s = json.load(open(path))
        if s.get("status") not in ("ok", "stalled"):
            print(f"left out (status {s.get('status')}): {path}")
            continue
        runs[s["dt_s"]][s["seed"]] = s
    ref = runs.get(a.reference, {})
    rows = []
    print("| step s | quantity | mean at reference | between-seed SD | mean difference | 90 % CI | margin ± | equivalent |"
          " 95 % CI | different | pair correlation |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for dt in sorted(k for k in runs if k != a.reference):
        seeds = sorted(set(runs[dt]) & set(ref))
        if len(seeds) < 2:
            continue
        for q in QUANTITIES:
            pairs = [(ref[s].get(q), runs[dt][s].get(q)) for s in seeds]
            pairs = [(x, y) for x, y in pairs if isinstance(x, (int, float)) and isinstance(y, (int, float))]
            if len(pairs) < 2:
                print(f"| {dt} | {q} | – | – | – | – | – | not evaluated ({len(pairs)} pairs) |")
                continue
            base = [x for x, _ in pairs]
            diff = [y - x for x, y in pairs]
            sd = statistics.stdev(base)
            mean = statistics.mean(diff)
            half = T90[min(len(pairs) - 1, 15)] * statistics.stdev(diff) / math.sqrt(len(pairs))
            margin = MARGIN_OF_SPREAD * sd
            half95 = T95[min(len(pairs) - 1, 15)] * statistics.stdev(diff) / math.sqrt(len(pairs))
            ok = sd > 0 and abs(mean) + half <= margin
            different = abs(mean) > half95
            other = [y for _, y in pairs]
            corr = statistics.correlation(base, other) if sd > 0 and statistics.stdev(other) > 0 else float("nan")
            rows.append({"dt_s": dt, "quantity": q, "pairs": len(pairs), "reference_mean": statistics.mean(base),
                         "between_seed_sd": sd, "mean_difference": mean, "ci90_low": mean - half,
                         "ci90_high": mean + half, "margin": margin, "equivalent": ok, "ci95_low": mean - half95,
                         "ci95_high": mean + half95, "different": different, "pair_correlation": corr})
            print(f"| {dt} | {q} | {statistics.mean(base):.5g} | {sd:.3g} | {mean:+.3g} | "
                  f"[{mean - half:+.3g}, {mean + half:+.3g}] | {margin:.3g} | {'yes' if ok else 'no'} | "
                  f"[{mean - half95:+.3g}, {mean + half95:+.3g}] | {'yes' if different else 'no'} | {corr:+.2f} |")
        for phase, key in COSTS:
            r = [ref[s][phase][key] for s in seeds]
            c = [runs[dt][s][phase][key] for s in seeds]
            print(f"\n{phase} wall time, one thread: {statistics.mean(r):.1f} s at {a.reference} s, "
                  f"{statistics.mean(c):.1f} s at {dt} s ({statistics.mean(c) / statistics.mean(r):.2f}x, {len(seeds)} pairs)")
    if a.csv and rows:
        with open(a.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)


if __name__ == "__main__":
    main()
