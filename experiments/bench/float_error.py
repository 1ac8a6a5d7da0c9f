#!/usr/bin/env python3
"""Single precision in the pair kernel: the error of each variant on a frozen settled bed.

Input: a snapshot's disks exported as CSV (`rootdem export RUN --format csv --time 0`). Every
touching soil pair's contact force (eqs. 1-5, the soil-soil constants of
experiments/scenes/paper_uniform.toml, shear history zero, one step of dt) is computed in double
precision, the reference, and in four single-precision variants that differ in what is still done
in double:

  all_float     positions rounded to float, everything in float;
  dx_double     the centre difference dx, dy in double, rounded to float, the rest in float;
  cell_origin   positions relative to their 2.6 mm grid cell's origin, in float (the issue's
                suggestion), the rest in float;
  gap_double    dx, dy, d^2 and R^2 - d^2 in double (R = r_i + r_j), the overlap then
                (R^2 - d^2) / (R + d) in float, the rest in float.

The error of each contact force is |f - f_ref| / |f_ref|, and also |f - f_ref| over the median
contact force (a relative error is unbounded on contacts that carry next to nothing). That of each element's net force, summed
over its contacts in the kernel's order, is |F - F_ref| over the largest contact force on the
element. The sum's rounding is counted in the same precision as the variant: the kernel writes
float records, which the double sums then add. numpy's float32 arithmetic rounds every operation
to single precision, as the vector kernel would.

Usage: float_error.py DISKS_CSV [--dt 2e-5]
"""
import argparse
import csv

import numpy as np
from scipy.spatial import cKDTree

KN, KS, CN, CS, MU = 1000.0, 250.0, 0.568104, 0.284052, 0.5  # soil-soil, paper_uniform.toml


def read_soil(path):
    rows = [r for r in csv.DictReader(open(path)) if r["kind"] == "soil"]
    col = lambda k, s=1e-3: np.array([float(r[k]) * s for r in rows])
    return col("x_mm"), col("y_mm"), col("radius_mm"), col("vx_mm_s"), col("vy_mm_s"), col("spin_rad_s", 1.0)


def touching_pairs(x, y, r):
    tree = cKDTree(np.column_stack([x, y]))
    pairs = tree.query_pairs(2.0 * r.max(), output_type="ndarray")
    i, j = pairs[:, 0], pairs[:, 1]
    keep = np.hypot(x[j] - x[i], y[j] - y[i]) < r[i] + r[j]
    i, j = i[keep], j[keep]
    order = np.lexsort((j, i))
    return i[order], j[order]


def law(F, dx, dy, d, overlap, dvx, dvy, wr, dt):
    """The contact law in the precision of type F, from the given geometry (already in F)."""
    one = F(1.0)
    inv = one / d
    nx, ny = dx * inv, dy * inv
    vn = dvx * nx + dvy * ny
    vt = -dvx * ny + dvy * nx - wr
    en = F(KN) * overlap
    es = F(KS) * vt * F(dt)
    limit = np.maximum(F(MU) * en, F(0))
    sliding = np.abs(es) > limit
    capped = np.maximum(np.minimum(es, limit), -limit)
    fn = en - F(CN) * vn
    fs = capped + np.where(sliding, F(0), F(CS) * vt)
    return -fn * nx - fs * ny, -fn * ny + fs * nx


def forces(variant, x, y, r, vx, vy, w, i, j, dt):
    f8, f4 = np.float64, np.float32
    if variant == "double":
        dx, dy = x[j] - x[i], y[j] - y[i]
        d = np.sqrt(dx * dx + dy * dy)
        return law(f8, dx, dy, d, r[i] + r[j] - d, vx[j] - vx[i], vy[j] - vy[i], w[i] * r[i] + w[j] * r[j], dt)
    v4 = lambda a: a.astype(f4)
    dvx, dvy = v4(vx)[j] - v4(vx)[i], v4(vy)[j] - v4(vy)[i]
    wr = v4(w)[i] * v4(r)[i] + v4(w)[j] * v4(r)[j]
    R4 = v4(r)[i] + v4(r)[j]
    if variant == "all_float":
        dx, dy = v4(x)[j] - v4(x)[i], v4(y)[j] - v4(y)[i]
    elif variant == "cell_origin":
        cell = 2.6e-3
        ox, oy = np.floor(x / cell) * cell, np.floor(y / cell) * cell
        # Each element's position relative to the lower element's cell origin, in float.
        dx = v4(x[j] - ox[i]) - v4(x[i] - ox[i])
        dy = v4(y[j] - oy[i]) - v4(y[i] - oy[i])
    else:
        dx8, dy8 = x[j] - x[i], y[j] - y[i]
        dx, dy = v4(dx8), v4(dy8)
    if variant == "gap_double":
        d2 = dx8 * dx8 + dy8 * dy8
        R8 = r[i] + r[j]
        d = np.sqrt(v4(d2))
        overlap = v4(R8 * R8 - d2) / (R4 + d)
    else:
        d = np.sqrt(dx * dx + dy * dy)
        overlap = R4 - d
    return law(f4, dx, dy, d, overlap, dvx, dvy, wr, dt)


def net_forces(n, i, j, fx, fy, F):
    """Each element's sum over its contacts in the kernel's order (own pairs, then reversed ones)."""
    Fx, Fy = np.zeros(n, F), np.zeros(n, F)
    for k in range(len(i)):  # sequential, as the element sums add
        Fx[i[k]] += fx[k]
        Fy[i[k]] += fy[k]
    for k in np.argsort(j, kind="stable"):
        Fx[j[k]] -= fx[k]
        Fy[j[k]] -= fy[k]
    return Fx, Fy


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("disks_csv")
    ap.add_argument("--dt", type=float, default=2e-5)
    a = ap.parse_args()
    x, y, r, vx, vy, w = read_soil(a.disks_csv)
    i, j = touching_pairs(x, y, r)
    n = len(x)
    overlap = r[i] + r[j] - np.hypot(x[j] - x[i], y[j] - y[i])
    print(f"{n} soil disks, {len(i)} touching pairs; overlap median {np.median(overlap) * 1e6:.2f} um, "
          f"10th percentile {np.percentile(overlap, 10) * 1e6:.3f} um, smallest {overlap.min() * 1e9:.2f} nm\n")
    rx, ry = forces("double", x, y, r, vx, vy, w, i, j, a.dt)
    ref = np.hypot(rx, ry)
    RX, RY = net_forces(n, i, j, rx, ry, np.float64)
    largest = np.zeros(n)
    np.maximum.at(largest, i, ref)
    np.maximum.at(largest, j, ref)
    has = largest > 0
    print("| variant | contact force: median relative error | 99th percentile | largest | contacts above 1e-5 "
          "| largest error over the median contact force | net force over largest contact: 99th percentile | largest |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for variant in ("all_float", "cell_origin", "dx_double", "gap_double"):
        fx, fy = forces(variant, x, y, r, vx, vy, w, i, j, a.dt)
        err = np.hypot(fx.astype(np.float64) - rx, fy.astype(np.float64) - ry) / ref
        FX, FY = net_forces(n, i, j, fx.astype(np.float64), fy.astype(np.float64), np.float64)
        net = np.hypot(FX - RX, FY - RY)[has] / largest[has]
        print(f"| {variant} | {np.median(err):.1e} | {np.percentile(err, 99):.1e} | {err.max():.1e} | "
              f"{np.mean(err > 1e-5) * 100:.1f} % | {(err * ref).max() / np.median(ref):.1e} | "
              f"{np.percentile(net, 99):.1e} | {net.max():.1e} |")
        if variant == "gap_double":
            worst = err > 1e-5
            print(f"\n(gap_double: the {worst.sum()} contacts above 1e-5 carry at most {ref[worst].max():.1e} N, "
                  f"{ref[worst].max() / np.median(ref):.1e} of the median contact force)")


if __name__ == "__main__":
    main()
