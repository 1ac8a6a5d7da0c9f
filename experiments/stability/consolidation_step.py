#!/usr/bin/env python3
"""Paired comparison of grown roots on beds consolidated at two time steps (same seeds).

Reads a sweep directory of experiments/sweeps/consolidation_step.toml (runs/*/summary.json) and
compares every reported quantity pair by pair with the project's rule (experiments/
paired_comparison.py: equivalent when the 90 % CI of the mean difference lies inside ± a quarter
of the reference's between-seed SD; different when the 95 % CI excludes zero). The correlation of
the pairs says how much the pairing helps: a changed step re-packs the bed, and granular
trajectories are chaotic, so pairs of grown roots may be no more alike than two seeds. Also the
wall times. Runs that stalled (the paper's stall rule) count: the stall is a result.
"""
import argparse
import collections
import glob
import json
import os
import statistics
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from paired_comparison import compare, write_csv  # noqa: E402

QUANTITIES = ["tip_depth_mm", "root_length_mm", "tip_x_mm", "lateral_deviation_mm", "tortuosity",
              "fractal_dimension", "elements", "stiffenings", "cap_reaction_mean_N",
              "cap_reaction_depth_slope_N_per_mm", "spring_mean_force_N", "surface_y_mm", "max_surface_heave_mm"]
COSTS = [("consolidation", "wall_time_s"), ("growth", "wall_time_s")]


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
        for q in QUANTITIES:
            pairs = [(ref[s].get(q), runs[dt][s].get(q)) for s in seeds]
            pairs = [(x, y) for x, y in pairs if isinstance(x, (int, float)) and isinstance(y, (int, float))]
            c = compare([x for x, _ in pairs], [y for _, y in pairs])
            if c is None:
                print(f"| {dt} | {q} | – | – | – | – | – | not evaluated ({len(pairs)} pairs) | – | – | – |")
                continue
            rows.append({"dt_s": dt, "quantity": q, **c})
            print(f"| {dt} | {q} | {c['reference_mean']:.5g} | {c['between_seed_sd']:.3g} | {c['mean_difference']:+.3g} | "
                  f"[{c['ci90_low']:+.3g}, {c['ci90_high']:+.3g}] | {c['margin']:.3g} | {'yes' if c['equivalent'] else 'no'} | "
                  f"[{c['ci95_low']:+.3g}, {c['ci95_high']:+.3g}] | {'yes' if c['different'] else 'no'} | "
                  f"{c['pair_correlation']:+.2f} |")
        for phase, key in COSTS:
            r = [ref[s][phase][key] for s in seeds]
            c = [runs[dt][s][phase][key] for s in seeds]
            if r:
                print(f"\n{phase} wall time, one thread: {statistics.mean(r):.1f} s at {a.reference} s, "
                      f"{statistics.mean(c):.1f} s at {dt} s ({statistics.mean(c) / statistics.mean(r):.2f}x, {len(seeds)} pairs)")
    if a.csv:
        write_csv(a.csv, rows)


if __name__ == "__main__":
    main()
