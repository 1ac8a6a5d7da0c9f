#!/usr/bin/env bash
# Throughput of rootdem beside LAMMPS on the paper's settled 28,258-disk bed, in the same shell, one
# after the other (absolute figures drift on a shared machine; the ratio is what to compare), and
# the end-to-end figures of the speed targets.
# Writes experiments/bench/<date>_<cores>cores.csv: one row per measure, with the 1-minute load
# average when it started (a shared machine's figures are only comparable at low load).
# The settled-bed measures alternate: LAMMPS then rootdem at 1, then at 2 cores, `--repeat` times,
# so each ratio is taken from two runs a few seconds apart (a host whose speed drifts by tens of
# per cent over minutes moves both); the last rows give each repetition's ratios.
# Usage: experiments/bench/run_bench.sh [--report] [--repeat N] [SHARED_BENCH_DIR]   (default ../shared/bench)
#   --report     also time `rootdem report --cases uniform` from an empty bed cache and with it filled
#   --repeat N   settled-bed rounds (default 1)
set -euo pipefail
cd "$(dirname "$0")/../.."
with_report=0
repeat=1
while [[ ${1:-} == --* ]]; do
  case $1 in
    --report) with_report=1; shift ;;
    --repeat) [[ ${2:-} =~ ^[1-9][0-9]?$ ]] || { echo "run_bench: --repeat takes 1 to 99" >&2; exit 2; }
              repeat=$2; shift 2 ;;
    *) echo "run_bench: unknown option $1 (allowed: --report, --repeat N)" >&2; exit 2 ;;
  esac
done
bench_dir=$(realpath "${1:-../shared/bench}")
rootdem=build/release/app/rootdem
[[ -x $rootdem ]] || scripts/build.sh release
command -v lmp >/dev/null || { echo "run_bench: LAMMPS (lmp) not found; apt-get install lammps" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
out=experiments/bench/$(date +%Y-%m-%d)_$(nproc)cores.csv
# A second run on the same day gets its own file: earlier measurements are kept, not overwritten.
for n in $(seq 2 99); do [[ -e $out ]] || break; out=experiments/bench/$(date +%Y-%m-%d)_$(nproc)cores_$n.csv; done
rows=$work/rows.csv
echo "program,threads,measure,particle_steps_per_s,wall_s,load_1min,note" > "$rows"
load() { cut -d' ' -f1 /proc/loadavg; }
row() { echo "$1,$2,$3,$4,$5,$6,$7" >> "$rows"; }
json() { python3 -c "import json,sys; d=json.load(open(sys.argv[1]))
for k in sys.argv[2].split('.'): d=d[k]
print(f'{d:.6g}' if isinstance(d, float) else d)" "$1" "$2"; }

# LAMMPS: settle the bed once (1.0 s at 2.5e-5 s), then time 4,000 steps on it (1 and 2 ranks).
l=$(load)
( cd "$work" && /usr/bin/time -f %e -o settle.t lmp -in "$bench_dir/lammps_settle.in" -var NSTEPS 40000 \
    -var DT 2.5e-5 -var NOUT bed.data -log none > settle.log )
row lammps 1 consolidation "" "$(cat "$work/settle.t")" "$l" "1.0 s consolidation"
lammps_rate() { awk '/^Loop time of/ {printf "%.0f", 4000 * 28258 / $4}' "$1"; }
( cd "$work" && sed 's/^read_data/processors 2 1 1\nread_data/' "$bench_dir/lammps_bed.in" > bed2.in )

# rootdem: a full consolidation from scratch on 2 threads (its bed is cached for what follows).
l=$(load)
$rootdem bench --threads 2 --steps 1 --consolidation --bed-cache "$work/beds" -q --out "$work/consolidation.json" > /dev/null
row rootdem 2 consolidation "$(json "$work/consolidation.json" consolidation_particle_steps_per_s)" \
  "$(json "$work/consolidation.json" consolidation_wall_s)" "$l" "1.0 s consolidation"

# The settled bed, 4,000 steps: LAMMPS then rootdem, at 1 core then 2, in rounds.
ratios=()
for rep in $(seq "$repeat"); do
  for t in 1 2; do
    l=$(load)
    if (( t == 1 )); then
      ( cd "$work" && lmp -in "$bench_dir/lammps_bed.in" -var BED bed.data -log none > bed$t.log )
    elif command -v mpirun >/dev/null; then
      ( cd "$work" && mpirun -np 2 --allow-run-as-root lmp -in bed2.in -var BED bed.data -log none > bed$t.log )
    else
      continue
    fi
    lr=$(lammps_rate "$work/bed$t.log")
    row lammps "$t" settled_bed "$lr" "" "$l" "4000 steps$( (( t == 2 )) && echo ' (2 MPI ranks)'); round $rep"
    l=$(load)
    $rootdem bench --threads "$t" --steps 4000 --bed-cache "$work/beds" -q --out "$work/rootdem$t.json" > /dev/null
    rr=$(json "$work/rootdem$t.json" particle_steps_per_s)
    row rootdem "$t" settled_bed "$rr" "$(json "$work/rootdem$t.json" wall_time_s)" \
      "$l" "4000 steps; $(json "$work/rootdem$t.json" pairs.listed_per_element) listed pairs per element; peak RSS $(json "$work/rootdem$t.json" peak_rss_mb) MB; round $rep"
    ratios+=("round $rep, $t core(s): $(awk -v a="$rr" -v b="$lr" 'BEGIN {printf "%.2f", a / b}')x;")
  done
done
echo "run_bench: rootdem / LAMMPS ${ratios[*]}" >&2

# One paper-bed run end to end (consolidation, 0.20 s growth, 16 frames, analysis) on 2 cores,
# then the same run with its bed cached.
scene=experiments/scenes/paper_uniform.toml
for cache in empty cached; do
  l=$(load)
  /usr/bin/time -f %e -o "$work/run.t" $rootdem simulate "$scene" --out "$work/run-$cache" --bed-cache "$work/run-beds" -q > /dev/null
  row rootdem 2 "run_end_to_end_$cache" "" "$(cat "$work/run.t")" "$l" "paper_uniform.toml, bed cache $cache"
done

if (( with_report )); then
  for cache in empty cached; do
    l=$(load)
    [[ $cache == cached ]] && rm -rf "$work/report/ensembles"
    /usr/bin/time -f %e -o "$work/report.t" $rootdem report --cases uniform --bed-cache "$work/report-beds" \
      --out "$work/report" -q > /dev/null || true
    row rootdem 2 "report_uniform_$cache" "" "$(cat "$work/report.t")" "$l" "rootdem report --cases uniform (default seeds), bed cache $cache"
  done
fi
mv "$rows" "$out"
cat "$out"
