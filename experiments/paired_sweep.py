#!/usr/bin/env python3
"""Paired comparison of a sweep over one scene value (same seeds): does the change move the grown root?

Reads a sweep directory (runs/*/summary.json), groups the runs by the swept value (--key: a
summary.json key such as "dt_s" for experiments/sweeps/consolidation_step.toml, or a dotted scene
key read from the run's scene.toml, such as "numerics.growth_soil_step_multiple" for
experiments/sweeps/soil_step_multiple.toml) and compares every reported quantity of each value
with the reference value's, pair by pair, with the project's rule (experiments/paired_comparison.py:
equivalent when the 90 % CI of the mean difference lies inside ± a quarter of the reference's
between-seed SD; different when the 95 % CI excludes zero). The correlation of the pairs says how
much the pairing helps: granular trajectories are chaotic, so pairs of grown roots may be no more
alike than two seeds. Also the wall times. Runs that stalled (the paper's stall rule) count: the
stall is a result.
"""
import argparse
import collections
import glob
import json
import os
import statistics
import sys
import tomllib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paired_comparison import compare, write_csv  # noqa: E402

QUANTITIES = ["tip_depth_mm", "root_length_mm", "tip_x_mm", "lateral_deviation_mm", "tortuosity",
              "fractal_dimension", "elements", "stiffenings", "cap_reaction_mean_N",
              "cap_reaction_depth_slope_N_per_mm", "spring_mean_force_N", "surface_y_mm", "max_surface_heave_mm"]
COSTS = [("consolidation", "wall_time_s"), ("growth", "wall_time_s")]


def swept_value(summary_path, summary, key):
    """The run's value of `key`: a summary.json key, or a dotted key of the run's scene.toml."""
    if "." not in key:
        return summary[key]
    node = tomllib.load(open(os.path.join(os.path.dirname(summary_path), "scene.toml"), "rb"))
    for part in key.split("."):
        node = node[part]
    return node


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sweep_dir")
    ap.add_argument("--key", default="dt_s", help="summary.json key, or dotted scene key, of the swept value")
    ap.add_argument("--reference", type=float, default=2.5e-5, help="the value the others are compared with")
    ap.add_argument("--csv")
    a = ap.parse_args()
    runs = collections.defaultdict(dict)  # swept value -> seed -> summary
    for path in glob.glob(os.path.join(a.sweep_dir, "runs", "*", "summary.json")):
        s = json.load(open(path))
        if s.get("status") not in ("ok", "stalled"):
            print(f"left out (status {s.get('status')}): {path}")
            continue
        runs[float(swept_value(path, s, a.key))][s["seed"]] = s
    ref = runs.get(a.reference, {})
    rows = []
    print(f"| {a.key} | quantity | mean at reference | between-seed SD | mean difference | 90 % CI | margin ± | equivalent |"
          " 95 % CI | different | pair correlation |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for v in sorted(k for k in runs if k != a.reference):
        seeds = sorted(set(runs[v]) & set(ref))
        for q in QUANTITIES:
            pairs = [(ref[s].get(q), runs[v][s].get(q)) for s in seeds]
            pairs = [(x, y) for x, y in pairs if isinstance(x, (int, float)) and isinstance(y, (int, float))]
            c = compare([x for x, _ in pairs], [y for _, y in pairs])
            if c is None:
                print(f"| {v:g} | {q} | – | – | – | – | – | not evaluated ({len(pairs)} pairs) | – | – | – |")
                continue
            rows.append({a.key: v, "quantity": q, **c})
            print(f"| {v:g} | {q} | {c['reference_mean']:.5g} | {c['between_seed_sd']:.3g} | {c['mean_difference']:+.3g} | "
                  f"[{c['ci90_low']:+.3g}, {c['ci90_high']:+.3g}] | {c['margin']:.3g} | {'yes' if c['equivalent'] else 'no'} | "
                  f"[{c['ci95_low']:+.3g}, {c['ci95_high']:+.3g}] | {'yes' if c['different'] else 'no'} | "
                  f"{c['pair_correlation']:+.2f} |")
        for phase, key in COSTS:
            r = [ref[s][phase][key] for s in seeds]
            c = [runs[v][s][phase][key] for s in seeds]
            if r and statistics.mean(r) > 0:  # a bed from the cache has no consolidation time
                print(f"\n{phase} wall time: {statistics.mean(r):.1f} s at {a.key} = {a.reference:g}, "
                      f"{statistics.mean(c):.1f} s at {v:g} ({statistics.mean(c) / statistics.mean(r):.2f}x, {len(seeds)} pairs)")
    if a.csv:
        write_csv(a.csv, rows)


if __name__ == "__main__":
    main()
