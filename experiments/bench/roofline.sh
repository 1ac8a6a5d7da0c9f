#!/usr/bin/env bash
# The machine's roofline and where rootdem's step sits on it.
#   1. likwid-bench (user-space kernels; no hardware counters needed): peak double-precision flops
#      (add+mul, no FMA: rootdem builds with -ffp-contract=off) and the stream triad's bandwidth
#      with working sets in L1, L2, L3 and DRAM, on 1 and 2 cores, best of 5 (a shared machine
#      preempts; the best repetition is the one that ran alone).
#   2. rootdem bench on the settled paper bed at 1 and 2 threads, with its per-phase timers.
#   3. roofline.py: bytes and flops per pair and per element (counted from the kernels' source) over
#      each phase's time → each phase's GB/s, GFLOP/s and fraction of the roofline.
# Writes experiments/bench/<date>_roofline.csv and <date>_roofline.md (the table; _2, _3 ... for later
# runs the same day); prints the load.
# Usage: experiments/bench/roofline.sh [STEPS]   (default 2000 settled-bed steps per thread count)
set -euo pipefail
cd "$(dirname "$0")/../.."
steps=${1:-2000}
rootdem=build/release/app/rootdem
[[ -x $rootdem ]] || scripts/build.sh release
command -v likwid-bench >/dev/null || { echo "roofline: likwid-bench not found; apt-get install likwid" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
day=$(date +%Y-%m-%d)
stem=experiments/bench/${day}_roofline
# A second run on the same day gets its own files (_2, _3, ...): earlier measurements are kept.
for n in $(seq 2 99); do [[ -e $stem.csv ]] || break; stem=experiments/bench/${day}_roofline_$n; done
csv=$stem.csv
load_before=$(cut -d' ' -f1 /proc/loadavg)
echo "kernel,working_set,threads,mflops_per_s,mbytes_per_s,load_1min" > "$work/roof.csv"
best_of() {  # kernel size threads: best MFlops/s and MByte/s of 5 runs
  local best_f=0 best_b=0
  for _ in 1 2 3 4 5; do
    out=$(likwid-bench -t "$1" -w "S0:$2:$3" 2>/dev/null)
    f=$(awk '/^MFlops\/s:/ {print $2}' <<<"$out"); b=$(awk '/^MByte\/s:/ {print $2}' <<<"$out")
    best_f=$(awk -v a="$best_f" -v b="$f" 'BEGIN {print (b > a ? b : a)}')
    best_b=$(awk -v a="$best_b" -v b="$b" 'BEGIN {print (b > a ? b : a)}')
  done
  echo "$1,$2,$3,$best_f,$best_b,$(cut -d' ' -f1 /proc/loadavg)" >> "$work/roof.csv"
}
for t in 1 2; do
  best_of peakflops_avx 16kB "$t"
  for ws in 24kB 384kB 16MB 2GB; do best_of stream_avx "$ws" "$t"; done
done
mv "$work/roof.csv" "$csv"
cat "$csv"
for t in 1 2; do
  $rootdem bench --threads "$t" --steps "$steps" -q --out "$work/bench$t.json" > /dev/null
done
python3 experiments/bench/roofline.py --roofline "$csv" --bench "$work/bench1.json" "$work/bench2.json" \
  --load "$load_before" > "$stem.md"
cat "$stem.md"
