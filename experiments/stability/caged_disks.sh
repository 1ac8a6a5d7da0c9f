#!/usr/bin/env bash
# Does the settled bed come to rest? Consolidates a bed of the paper's disks and laws for the
# paper's 1.0 s at each time step and seed, and reports the soil's residual motion (rootdem bench's
# "pairs.soil_speed_m_s" and "bed" sections): a stable step leaves every disk still; past the
# caged-disk limit a population of small disks rattles for ever (caged_disks.md).
# Usage: experiments/stability/caged_disks.sh [SEEDS] [STEPS_S] [JOBS] [WIDTH_MM] [COUNT]
#   defaults: 3 seeds, "2.5e-5 2.25e-5 2.0e-5 1.75e-5" s, 2 runs at a time (one thread each),
#   a 50 mm wide box of 6,000 disks (the paper's box: 200 and 28258)
# Writes experiments/stability/<date>_caged_disks.csv and prints it.
set -euo pipefail
cd "$(dirname "$0")/../.."
seeds=${1:-3}
steps=${2:-"2.5e-5 2.25e-5 2.0e-5 1.75e-5"}
jobs=${3:-2}
width=${4:-50}
count=${5:-6000}
source experiments/lib/bench_grid.sh
bench_grid_start CAGED_WORK
for s in $(seq 1 "$seeds"); do for dt in $steps; do echo "$s $dt"; done; done |
  xargs -P "$jobs" -n 2 sh -c '[ -s "$1/bed_s$5_dt$6.json" ] || "$2" bench --set scene.seed=$5 --set numerics.dt_s=$6 \
    --set box.width_mm=$3 --set soil.count=$4 --set root.n0_x_mm=$(awk "BEGIN { print $3 / 2 }") --threads 1 --steps 1 \
    --bed-cache "$1/beds" -q --out "$1/bed_s$5_dt$6.json" > "$1/log_s$5_dt$6.txt" 2>&1' _ "$work" "$rootdem" "$width" "$count" || true
bench_grid_refused 'log_s*_dt*.txt'
out=experiments/stability/$(date +%Y-%m-%d)_caged_disks.csv
python3 - "$out" "$work"/bed_s*_dt*.json <<'PY'
import csv, json, sys
rows = []
for path in sys.argv[2:]:
    d = json.load(open(path))
    b, p = d["bed"], d["pairs"]
    v = p["soil_speed_m_s"]
    rows.append({"seed": b["seed"], "dt_s": d["dt_s"], "particles": d["particles"],
                 "consolidation_wall_s": round(b.get("consolidation_wall_s", 0.0), 2),
                 "kinetic_energy_J": f'{b["kinetic_energy_J"]:.3g}', "max_speed_mm_s": round(1e3 * v["max"], 2),
                 "p999_speed_mm_s": round(1e3 * v["p999"], 2), "p99_speed_mm_s": round(1e3 * v["p99"], 2),
                 "p50_speed_mm_s": round(1e3 * v["p50"], 3), "surface_mm": round(b["surface_mm"], 3),
                 "packing_fraction": round(b["packing_fraction"], 4), "coordination": round(b["coordination_number"], 3),
                 "skin_mm": round(p["skin_mm"], 3), "listed_per_element": round(p["listed_per_element"], 3)})
rows.sort(key=lambda r: (r["seed"], -r["dt_s"]))
with open(sys.argv[1], "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)
print(open(sys.argv[1]).read())
PY
bench_grid_end
