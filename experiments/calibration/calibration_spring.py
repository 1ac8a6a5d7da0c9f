#!/usr/bin/env python3
"""Tip depth against the growth spring's initial stiffness K_v, over packings: can K_v reach its target?

Reads a sweep directory of experiments/sweeps/calibration_spring.toml (runs/*/scene.toml for each
run's K_v, runs/*/summary.json and runs/*/timeseries.csv for what it grew) and prints, for each K_v,
the ensemble mean and 95 % CI of tip depth, root length and tortuosity at t_sim = 0.20 s, and how
many roots ended at a side wall, left the soil, or had stopped (the tip moved less than 2 mm in the
last 0.05 s). Paired by seed, each K_v's tip depth is also compared with the shipped value's.
The calibration target (tip depth 150-200 mm) is read from the scene's [[calibration]] table.
"""
import argparse
import collections
import csv
import glob
import json
import math
import os
import sys
import tomllib

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from paired_comparison import compare, mean_ci  # noqa: E402

# A tip this close to a side wall (mm, beyond its own radius) has reached it.
WALL_MM = 1.5
# A tip that moved less than this over the last STALL_WINDOW_S of growth has stopped (a growing tip
# moves about 30 mm in that time; a stalled root still creeps as new elements compress its chain).
STALL_MM = 2.0
STALL_WINDOW_S = 0.05


def stopped(timeseries_path):
    rows = list(csv.DictReader(open(timeseries_path)))
    t_end = float(rows[-1]["t_sim_s"])
    before = [r for r in rows if float(r["t_sim_s"]) <= t_end - STALL_WINDOW_S]
    if not before:
        return False
    a, b = before[-1], rows[-1]
    return math.hypot(float(b["tip_x_mm"]) - float(a["tip_x_mm"]), float(b["tip_depth_mm"]) - float(a["tip_depth_mm"])) < STALL_MM


def load(sweep_dir):
    runs = collections.defaultdict(dict)  # K_v -> seed -> record
    target = None
    for run in sorted(glob.glob(os.path.join(sweep_dir, "runs", "*"))):
        try:
            scene = tomllib.load(open(os.path.join(run, "scene.toml"), "rb"))
            summary = json.load(open(os.path.join(run, "summary.json")))
        except FileNotFoundError:
            continue  # not finished
        if summary.get("status") not in ("ok", "stalled"):
            print(f"left out (status {summary.get('status')}): {run}")
            continue
        for entry in scene.get("calibration", []):
            if entry["quantity"] == "tip_depth_mm":
                target = entry["target"]
        width = scene["box"]["width_mm"]
        tip_x = summary["tip_x_mm"]
        radius = scene["root"]["zone_diameters_mm"][0] / 2 if "zone_diameters_mm" in scene["root"] else 0.0
        runs[scene["root"]["virtual_spring_kn_N_m"]][summary["seed"]] = {
            "tip_depth_mm": summary["tip_depth_mm"],
            "root_length_mm": summary["root_length_mm"],
            "tortuosity": summary["tortuosity"],
            "at_wall": min(tip_x, width - tip_x) < radius + WALL_MM,
            "left_soil": summary["min_tip_depth_mm"] < 0,
            "stopped": stopped(os.path.join(run, "timeseries.csv")),
        }
    return runs, target


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sweep_dir")
    ap.add_argument("--shipped", type=float, default=500.0, help="the scene's K_v (N/m), the pairing reference")
    ap.add_argument("--csv")
    a = ap.parse_args()
    runs, target = load(a.sweep_dir)
    if not runs:
        sys.exit("no finished runs in " + a.sweep_dir)
    rows = []
    ref = runs.get(a.shipped, {})
    for kv in sorted(runs):
        by_seed = runs[kv]
        row = {"virtual_spring_kn_N_m": kv, "runs": len(by_seed)}
        for q in ("tip_depth_mm", "root_length_mm", "tortuosity"):
            m, lo, hi = mean_ci([r[q] for r in by_seed.values()])
            row.update({q: m, q + "_ci95_low": lo, q + "_ci95_high": hi})
        for flag in ("at_wall", "left_soil", "stopped"):
            row[flag] = sum(r[flag] for r in by_seed.values())
        seeds = sorted(set(by_seed) & set(ref))
        c = compare([ref[s]["tip_depth_mm"] for s in seeds], [by_seed[s]["tip_depth_mm"] for s in seeds]) if kv != a.shipped else None
        row["tip_depth_vs_shipped_mm"] = c["mean_difference"] if c else ""
        row["tip_depth_vs_shipped_ci95"] = f"[{c['ci95_low']:.1f}, {c['ci95_high']:.1f}]" if c else ""
        if target:
            row["meets_target"] = target[0] <= row["tip_depth_mm_ci95_low"] and row["tip_depth_mm_ci95_high"] <= target[1]
        rows.append(row)
    print(f"target: tip depth {target[0]:.0f}-{target[1]:.0f} mm at 0.20 s" if target else "no tip-depth target in the scene")
    print("K_v N/m | runs | tip depth mm [95 % CI] | length mm | tortuosity | at wall | left soil | stopped | depth vs shipped")
    for r in rows:
        print(f"{r['virtual_spring_kn_N_m']:.0f} | {r['runs']} | {r['tip_depth_mm']:.1f} [{r['tip_depth_mm_ci95_low']:.1f}, "
              f"{r['tip_depth_mm_ci95_high']:.1f}] | {r['root_length_mm']:.1f} | {r['tortuosity']:.2f} | {r['at_wall']} | "
              f"{r['left_soil']} | {r['stopped']} | {r['tip_depth_vs_shipped_mm'] if r['tip_depth_vs_shipped_mm'] == '' else round(r['tip_depth_vs_shipped_mm'], 1)} {r['tip_depth_vs_shipped_ci95']}")
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
            w.writeheader()
            w.writerows(rows)


if __name__ == "__main__":
    main()
