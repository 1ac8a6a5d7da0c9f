#!/usr/bin/env bash
# Is a shorter consolidation the same bed? Consolidates the paper's uniform bed for each seed and
# each duration (a shorter run is the first part of the longer one: same seed, same trajectory),
# measures each bed (surface, packing, coordination, contact forces, residual motion: rootdem bench's
# "bed" section) and compares each duration with 1.0 s by seed (consolidation_length.py).
# Usage: experiments/bench/consolidation_length.sh [SEEDS] [DURATIONS] [JOBS]
#   defaults: 8 seeds, "0.4 0.6 1.0" s, 2 runs at a time (one thread each)
# Writes experiments/bench/<date>_consolidation_length.csv and prints the comparison.
set -euo pipefail
cd "$(dirname "$0")/../.."
seeds=${1:-8}
durations=${2:-"0.4 0.6 1.0"}
jobs=${3:-2}
source experiments/lib/bench_grid.sh
bench_grid_start CONSOLIDATION_WORK
for s in $(seq 1 "$seeds"); do for d in $durations; do echo "$s $d"; done; done |
  xargs -P "$jobs" -n 2 sh -c '[ -s "$1/bed_s$3_d$4.json" ] || "$2" bench --scene experiments/scenes/paper_uniform.toml \
    --set scene.seed=$3 --set consolidation.duration_s=$4 --threads 1 --steps 1 --bed-cache "$1/beds" -q \
    --out "$1/bed_s$3_d$4.json" > "$1/log_s$3_d$4.txt" 2>&1' _ "$work" "$rootdem" || true
bench_grid_refused 'log_s*_d*.txt'
out=experiments/bench/$(date +%Y-%m-%d)_consolidation_length.csv
python3 experiments/bench/consolidation_length.py "$work"/bed_s*_d*.json --csv "$out"
bench_grid_end
