#!/usr/bin/env bash
# Where the two-thread speed-up over one thread comes from: `rootdem bench` on settled beds of
# several sizes (the paper's box, soil.count varied), 1 and 2 threads each, per-phase wall times.
# A cache effect shows as a speed-up above 2 only for beds whose working set fits the two cores'
# private caches when split but not one core's; a serial phase as a speed-up below 2 everywhere.
# Writes experiments/bench/<date>_thread_scaling.csv; experiments/bench/thread_scaling.py tabulates it.
# Usage: experiments/bench/thread_scaling.sh [STEPS] [COUNT...]   (default 2000; 2000 7000 14000 28258)
set -euo pipefail
cd "$(dirname "$0")/../.."
steps=${1:-2000}
shift || true
counts=("$@")
((${#counts[@]})) || counts=(2000 7000 14000 28258)  # the paper's box holds no more than its own bed
rootdem=build/release/app/rootdem
[[ -x $rootdem ]] || scripts/build.sh release
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
csv=experiments/bench/$(date +%Y-%m-%d)_thread_scaling.csv
echo "soil_count,threads,steps,particle_steps_per_s,phase,wall_s,cpu_s,load_1min" > "$work/rows.csv"
for n in "${counts[@]}"; do
  for t in 1 2 1 2; do  # twice each, interleaved: the best of two is the one least disturbed
    load=$(cut -d' ' -f1 /proc/loadavg)
    $rootdem bench --threads "$t" --steps "$steps" --set soil.count="$n" --bed-cache "$work/beds" -q \
      --out "$work/b.json" > /dev/null
    python3 - "$work/b.json" "$n" "$t" "$steps" "$load" >> "$work/rows.csv" <<'PY'
import json, sys
b = json.load(open(sys.argv[1]))
n, t, steps, load = sys.argv[2:6]
for name, ph in b["phases"].items():
    print(f'{n},{t},{steps},{b["particle_steps_per_s"]:.6g},{name},{ph["wall_s"]:.6g},{ph.get("cpu_s", "")},{load}')
PY
  done
done
mv "$work/rows.csv" "$csv"
python3 experiments/bench/thread_scaling.py "$csv"
