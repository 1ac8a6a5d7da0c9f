#!/usr/bin/env python3
"""Each phase of a rootdem step on the machine's roofline.

Inputs: the likwid-bench table written by roofline.sh (peak flops, stream-triad bandwidth per
working-set size and core count) and `rootdem bench` JSON files (per-phase wall time, pair counts).

Bytes and flops are counted from the kernels' source (sim/pair_kernel.*, sim/world_forces.cpp,
sim/integrator.cpp) as the compulsory traffic of one pass: every array element a phase touches,
once, 8 bytes a double and 4 an index; gathered element data counted once per element (perfect reuse of an element's record
by its pairs, the best case the cell-ordered layout aims at). Flops: add, sub, mul, div and sqrt
count one each; compares, min/max and selects count none. The count per pair or element is the
model's, the number of pairs and elements is the bench's, so a change of kernel needs a change of
the table below (kept next to the code it counts: see the comments in KERNELS).
"""
import argparse
import csv
import json
import sys

# Per unit of work: (bytes, flops). Units: "pair" (a listed pair), "element" (a soil element).
# The layout (SoA doubles, per-pair force records) decides the bytes; the arithmetic the flops.
KERNELS = {
    # pair_kernel (sim/pair_kernel.cpp): packs each soil element's x, y, vx, vy, w, r (48 B read)
    # into its rows (48 B written), then per pair streams lower, partner, kind (3 x 4 B), shear
    # history read+write (16 B) and writes the pair's 32-byte force record; the rows gathered once
    # per element (48 B). Flops: packing 1 mul per element; per pair geometry 2 sub + 2 mul + 1 add
    # + sqrt + div + 2 mul; relative velocity 2 sub + vn 2 mul 1 add + vt 2 mul 3 add; overlap 2;
    # Voigt law 1 + 3 + 1 + 1 + 2 + 1; force 4 mul 2 add.
    "pair_kernel": {"per_pair": (12 + 16 + 32, 36), "per_element": (48 + 48 + 48, 1)},
    # element_sums: each pair's force record read twice (by its lower and its upper element, 2 x 32 B);
    # per element the two fixed-width index rows (2 x 5 x 4 B), offsets (2 x 8 B), mass, radius,
    # x, y (32 B), wall flag (1 B) and fx, fy, torque written (24 B). Flops: 3 per pair per side
    # (the record's fourth lane is padding, not counted), gravity 2 mul, torque 1 mul.
    "element_sums": {"per_pair": (64, 6), "per_element": (40 + 16 + 32 + 1 + 24, 3)},
    # integration (leapfrog): reads f, torque, inverse mass and inertia, v, w, x, y, x and y at the
    # last rebuild (12 x 8 B), writes v, w, x, y (5 x 8 B). Flops: 3 x (2 mul + 1 add) velocity,
    # 2 x (1 mul + 1 add) position, displacement 2 sub 2 mul 1 add.
    "integration": {"per_pair": (0, 0), "per_element": (96 + 40, 18)},
}


def read_roofline(path):
    rows = list(csv.DictReader(open(path)))
    peak = {int(r["threads"]): float(r["mflops_per_s"]) / 1e3 for r in rows if r["kernel"] == "peakflops_avx"}
    bw = {(r["working_set"], int(r["threads"])): float(r["mbytes_per_s"]) / 1e3 for r in rows if r["kernel"] == "stream_avx"}
    return peak, bw


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--roofline", required=True)
    ap.add_argument("--bench", nargs="+", required=True)
    ap.add_argument("--load", default="?")
    a = ap.parse_args()
    peak, bw = read_roofline(a.roofline)
    out = sys.stdout
    out.write("# Roofline of this machine and rootdem's phases\n\n")
    out.write(f"Measured by `experiments/bench/roofline.sh` (load average at start: {a.load}).\n\n")
    out.write("| threads | peak DP GFLOP/s (add+mul, AVX2) | L1 GB/s | L2 GB/s | L3 GB/s | DRAM GB/s |\n|---|---|---|---|---|---|\n")
    for t in sorted(peak):
        out.write(f"| {t} | {peak[t]:.1f} | " + " | ".join(f"{bw.get((ws, t), float('nan')):.1f}" for ws in ("24kB", "384kB", "16MB", "2GB")) + " |\n")
    # The working set from the first bench: per element the SoA state and properties (14 doubles),
    # the packed rows (48 B) and the index rows (40 B); per listed pair the force record (32 B), the
    # shear history (8 B) and four indices (16 B).
    first = json.load(open(a.bench[0]))
    elements, listed = float(first["particles"]), float(first["pairs"]["listed_pairs"])
    mb = (elements * (14 * 8 + 48 + 40) + listed * (32 + 8 + 16)) / 1e6
    out.write(f"\nThe settled bed's working set ({elements:,.0f} elements, {listed:,.0f} listed pairs, SoA state and pair\n"
              f"records) is about {mb:.0f} MB: it fits in L3, so the relevant ceiling is L3 bandwidth, not DRAM.\n\n")
    out.write("| threads | phase | ns / particle-step | share of step | GB/s | GFLOP/s | flop/byte | roofline ceiling GFLOP/s (L3) | fraction of ceiling |\n")
    out.write("|---|---|---|---|---|---|---|---|---|\n")
    for path in a.bench:
        b = json.load(open(path))
        t = int(b["threads"])
        n = float(b["particles"])
        steps = float(b["steps"])
        pairs = float(b["pairs"]["listed_pairs"])
        phases = b["phases"]
        total = phases["total"]["wall_s"]
        for name, ph in phases.items():
            if name == "total" or ph.get("wall_s", 0) <= 0:
                continue
            wall = ph["wall_s"]
            row = f"| {t} | {name} | {1e9 * wall / (n * steps):.1f} | {100 * wall / total:.0f} % |"
            k = KERNELS.get(name)
            if k:
                bytes_ = steps * (pairs * k["per_pair"][0] + n * k["per_element"][0])
                flops = steps * (pairs * k["per_pair"][1] + n * k["per_element"][1])
                gbs, gfs = bytes_ / wall / 1e9, flops / wall / 1e9
                ai = flops / bytes_
                ceiling = min(peak[t], ai * bw[("16MB", t)])
                row += f" {gbs:.1f} | {gfs:.2f} | {ai:.2f} | {ceiling:.1f} | {100 * gfs / ceiling:.0f} % |"
            else:
                row += " – | – | – | – | – |"
            out.write(row + "\n")
        out.write(f"| {t} | **whole step** | {1e9 * total / (n * steps):.1f} | 100 % | | | | | |\n")
    out.write("\nPairs per element (listed / touching): " + ", ".join(
        f"{json.load(open(p))['pairs']['listed_per_element']:.2f} / {json.load(open(p))['pairs']['touching_per_element']:.2f}"
        for p in a.bench[:1]) + "\n")


if __name__ == "__main__":
    main()
