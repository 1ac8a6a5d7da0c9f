#!/usr/bin/env python3
"""Paired comparison of beds consolidated for different durations (same seeds).

For each observable and each shorter duration: the mean difference (short − 1.0 s) over seeds
with its 90 % confidence interval (t distribution), against an equivalence margin of a quarter of
the observable's between-seed standard deviation at 1.0 s (the spread a report's ensemble already
carries). Equivalent when the whole 90 % CI lies inside ± margin (two one-sided tests at 5 %;
experiments/paired_comparison.py).
"""
import argparse
import collections
import json
import os
import statistics
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from paired_comparison import compare, write_csv  # noqa: E402

OBSERVABLES = ["surface_mm", "packing_fraction", "coordination_number", "mean_normal_force_N",
               "p90_normal_force_N", "kinetic_energy_J", "p99_speed_m_s"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("json", nargs="+")
    ap.add_argument("--csv")
    ap.add_argument("--reference", type=float, default=1.0)
    a = ap.parse_args()
    beds = collections.defaultdict(dict)  # duration -> seed -> bed
    for path in a.json:
        b = json.load(open(path))["bed"]
        beds[b["consolidation_s"]][b["seed"]] = b
    ref = beds[a.reference]
    rows = []
    print(f"| duration s | observable | mean at {a.reference} s | between-seed SD | mean difference | 90 % CI | margin ± | equivalent |")
    print("|---|---|---|---|---|---|---|---|")
    for d in sorted(k for k in beds if k != a.reference):
        seeds = sorted(set(beds[d]) & set(ref))
        for o in OBSERVABLES:
            c = compare([ref[s][o] for s in seeds], [beds[d][s][o] for s in seeds])
            if c is None:
                continue
            rows.append({"duration_s": d, "observable": o, **c})
            print(f"| {d} | {o} | {c['reference_mean']:.5g} | {c['between_seed_sd']:.3g} | {c['mean_difference']:+.3g} | "
                  f"[{c['ci90_low']:+.3g}, {c['ci90_high']:+.3g}] | {c['margin']:.3g} | {'yes' if c['equivalent'] else 'no'} |")
        walls = [beds[d][s].get("consolidation_wall_s") for s in seeds if "consolidation_wall_s" in beds[d][s]]
        if walls:
            print(f"\nconsolidation of {d} s: mean wall {statistics.mean(walls):.1f} s on one thread ({len(walls)} beds)\n")
    if a.csv:
        write_csv(a.csv, rows)


if __name__ == "__main__":
    main()
