#!/usr/bin/env bash
# The coiling study's first runs (README.md, part 1), made at commit 3cba140 (before the model changed;
# the scene keys below are that commit's): the paper-literal root on a 60 mm strip of the paper bed and
# in vacuum, and one knob at a time. Usage: experiments/coiling/run_probes_before.sh BUILD_DIR OUT_DIR
set -euo pipefail
source "$(dirname "$0")/probe_runs.sh"
probe_runs "$1" "$2"
# The paper-literal mechanism: reaction on the neighbour, nothing anchored, the new cap along the last
# bond, no supply limit.
literal=(--set root.growth_reaction='"neighbour"' --set root.anchor_mature=false
         --set root.direction_span_mm=0.0 --set root.elongation_rate_mm_s=1000000.0)
run current
for seed in 1 2 3; do run literal_s$seed "${literal[@]}" --set scene.seed=$seed; done
run literal_vacuum "${literal[@]}" "${vacuum[@]}"
run literal_vacuum_ks0 "${literal[@]}" "${vacuum[@]}" --set contacts.root_root.ks_N_m=0.0
for k in 1000 3000 10000; do
  run literal_krr$k "${literal[@]}" --set contacts.root_root.kn_N_m=$k.0 --set numerics.allow_unstable=true
  run literal_vacuum_krr$k "${literal[@]}" "${vacuum[@]}" --set contacts.root_root.kn_N_m=$k.0 --set numerics.allow_unstable=true
done
run literal_ks0 "${literal[@]}" --set contacts.root_root.ks_N_m=0.0
run literal_ks1800 "${literal[@]}" --set contacts.root_root.ks_N_m=1800.0
run literal_damping_lighter "${literal[@]}" --set contacts.damping='"lighter_mass"'
run literal_dc015 "${literal[@]}" --set root.precompressed_length_mm=0.15
run literal_dc030 "${literal[@]}" --set root.precompressed_length_mm=0.30
run literal_L0_040 "${literal[@]}" --set root.spring_natural_length_mm=0.40
run literal_L0_050 "${literal[@]}" --set root.spring_natural_length_mm=0.50
run literal_kv300 "${literal[@]}" --set root.virtual_spring_kn_N_m=300.0
run literal_kv300_L0_040 "${literal[@]}" --set root.virtual_spring_kn_N_m=300.0 --set root.spring_natural_length_mm=0.40
run literal_vacuum_kv300_L0_040 "${literal[@]}" "${vacuum[@]}" --set root.virtual_spring_kn_N_m=300.0 --set root.spring_natural_length_mm=0.40
run literal_origin "${literal[@]}" --set root.growth_reaction='"origin"'
