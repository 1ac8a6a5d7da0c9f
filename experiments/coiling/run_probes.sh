#!/usr/bin/env bash
# The coiling study's second runs (README.md, part 2), with the momentum-conserving growth model:
# the paper-literal chain again, then one addition at a time (stiffer bonds, bending stiffness),
# on a 60 mm strip of the paper bed and in vacuum. Usage: run_probes.sh BUILD_DIR OUT_DIR
set -euo pipefail
source "$(dirname "$0")/probe_runs.sh"
probe_runs "$1" "$2"
# The growth mechanism of the paper scenes: reaction on the neighbour, nothing anchored but N0, the
# new cap along the last bond, no supply limit (probe_bed.toml keeps the old model's options).
literal=(--set root.growth_reaction='"neighbour"' --set root.anchor_mature=false
         --set root.direction_span_mm=0.0 --set root.supply_limit_mm_s=0.0)
# The paper scenes' chain: K_nrr 3000 N/m at a 1.25e-5 s growth step, the spring 500 → 800 N/m.
stiff=(--set contacts.root_root.kn_N_m=3000.0 --set numerics.growth_dt_s=1.25e-5
       --set root.virtual_spring_kn_N_m=500.0 --set root.max_virtual_spring_kn_N_m=800.0)
for seed in 1 2 3; do run new_literal_s$seed "${literal[@]}" --set scene.seed=$seed; done
run new_literal_vacuum "${literal[@]}" "${vacuum[@]}"
run new_stiff_ei0 "${literal[@]}" "${stiff[@]}"
run new_stiff_ei0_vacuum "${literal[@]}" "${stiff[@]}" "${vacuum[@]}"
run new_soft_ei1e-8 "${literal[@]}" --set root.bending_stiffness_N_m2=1e-8
for ei in 1e-9 1e-8 1e-7; do
  run new_stiff_ei$ei "${literal[@]}" "${stiff[@]}" --set root.bending_stiffness_N_m2=$ei
done
for seed in 2 3; do run new_stiff_ei1e-8_s$seed "${literal[@]}" "${stiff[@]}" --set root.bending_stiffness_N_m2=1e-8 --set scene.seed=$seed; done
run new_stiff_ei1e-8_ks0 "${literal[@]}" "${stiff[@]}" --set root.bending_stiffness_N_m2=1e-8 --set contacts.root_root.ks_N_m=0.0
run new_stiff_ei1e-8_vacuum "${literal[@]}" "${stiff[@]}" "${vacuum[@]}" --set root.bending_stiffness_N_m2=1e-8
for seed in 2 3; do run new_stiff_ei1e-7_s$seed "${literal[@]}" "${stiff[@]}" --set root.bending_stiffness_N_m2=1e-7 --set scene.seed=$seed; done
# The paper scenes' chain as shipped: EI 1e-6 N·m², whose bending zigzag needs the 4e-6 s growth step.
paper=("${literal[@]}" "${stiff[@]}" --set root.bending_stiffness_N_m2=1e-6 --set numerics.growth_dt_s=4e-6)
for seed in 1 2 3; do run new_paper_ei1e-6_s$seed "${paper[@]}" --set scene.seed=$seed; done
run new_paper_ei1e-6_ks0 "${paper[@]}" --set contacts.root_root.ks_N_m=0.0
run new_paper_ei1e-6_vacuum "${paper[@]}" "${vacuum[@]}"
