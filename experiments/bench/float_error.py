#!/usr/bin/env python3
"""Single precision in the pair kernel: the error of each variant on a frozen settled bed.

Input: a snapshot exported as CSV (`rootdem export RUN --format csv --time 0`): its disks file and,
beside it, its contacts file. Every touching soil pair's contact force (eqs. 1-5, one step of dt)
is computed in double precision, the reference, and in single-precision variants that differ in
what is still done in double:

  all_float         positions rounded to float, everything in float;
  cell_origin       both positions relative to the lower element's 2.6 mm grid cell origin, in
                    float (the issue's suggestion), the rest in float;
  dx_double         the centre difference dx, dy in double, rounded to float, the rest in float;
  gap_double        dx, dy, d^2, R = r_i + r_j and R^2 - d^2 in double, the overlap then
                    (R^2 - d^2) / (R + d) in float, the rest in float;
  gap_float_radii   the same with R^2 - d^2 formed from the radii rounded to float.

The constants are the scene's: the soil-soil springs of experiments/scenes/paper_uniform.toml
and its "pair_critical" dashpots, 2 sqrt(m K) with the pair's reduced mass (normal) and the
reduced mass of two rotating disks, m/3 each (shear), as sim/species.cpp computes them. The shear
spring's history is the snapshot's shear force of the contact (spring and dashpot, stored in
float): an approximation that keeps the contacts at the Coulomb cap where they are in the bed, so
that the slider's decision is tested where it matters.

The error of each contact force is |f - f_ref| / |f_ref|, and also |f - f_ref| over the median
contact force (a relative error is unbounded on contacts that carry next to nothing). Each
element's net force adds the float records in double, in the kernel's order, as the element sums
would; its error is |F - F_ref| over the largest contact force on the element. numpy's float32
arithmetic rounds every operation to single precision, as the vector kernel would.

Usage: float_error.py DISKS_CSV [--dt 2e-5]
"""
import argparse
import csv

import numpy as np
from scipy.spatial import cKDTree

KN, KS, MU = 1000.0, 250.0, 0.5  # soil-soil springs and friction, paper_uniform.toml (stiffness rule "table")


def read_soil(path):
    rows = [r for r in csv.DictReader(open(path)) if r["kind"] == "soil"]
    col = lambda k, s=1e-3: np.array([float(r[k]) * s for r in rows])
    return (col("x_mm"), col("y_mm"), col("radius_mm"), col("vx_mm_s"), col("vy_mm_s"), col("spin_rad_s", 1.0),
            col("mass_kg", 1.0))


def read_contacts(path, i, j):
    """The snapshot's normal and shear force of each listed pair (i < j), the shear signed for the
    lower element (0 for a pair the snapshot does not hold)."""
    normal, shear = {}, {}
    for r in csv.DictReader(open(path)):
        if r["kind"] != "soil_soil":
            continue
        a, b = int(r["a"]), int(r["b"])
        key = (a, b) if a < b else (b, a)
        normal[key] = float(r["normal_N"])
        shear[key] = float(r["shear_N"]) * (1 if a < b else -1)
    keys = list(zip(i.tolist(), j.tolist()))
    return np.array([normal.get(k, 0.0) for k in keys]), np.array([shear.get(k, 0.0) for k in keys])


def dashpots(m, i, j):
    """pair_critical (sim/species.cpp): 2 sqrt(m K), normal with the reduced mass, shear with the
    reduced mass of two rotating disks (inverse 3/m_i + 3/m_j)."""
    normal = m[i] * m[j] / (m[i] + m[j])
    tangential = 1.0 / (3.0 / m[i] + 3.0 / m[j])
    return 2.0 * np.sqrt(normal * KN), 2.0 * np.sqrt(tangential * KS)


def touching_pairs(x, y, r):
    tree = cKDTree(np.column_stack([x, y]))
    pairs = tree.query_pairs(2.0 * r.max(), output_type="ndarray")
    i, j = pairs[:, 0], pairs[:, 1]
    keep = np.hypot(x[j] - x[i], y[j] - y[i]) < r[i] + r[j]
    i, j = i[keep], j[keep]
    order = np.lexsort((j, i))
    return i[order], j[order]


def law(F, dx, dy, d, overlap, dvx, dvy, wr, dt, cn, cs, history):
    """The contact law in the precision of type F, from the given geometry (already in F); the shear
    spring's history is added in double, as the kernel would keep it."""
    one = F(1.0)
    inv = one / d
    nx, ny = dx * inv, dy * inv
    vn = dvx * nx + dvy * ny
    vt = -dvx * ny + dvy * nx - wr
    cn, cs = cn.astype(F), cs.astype(F)
    en = F(KN) * overlap
    es = history + (F(KS) * vt * F(dt)).astype(np.float64)
    limit = np.maximum(F(MU) * en, F(0)).astype(np.float64)
    sliding = np.abs(es) > limit
    capped = np.maximum(np.minimum(es, limit), -limit).astype(F)
    fn = en - cn * vn
    fs = capped + np.where(sliding, F(0), cs * vt)
    return -fn * nx - fs * ny, -fn * ny + fs * nx


def forces(variant, x, y, r, vx, vy, w, i, j, dt, cn, cs, history):
    f8, f4 = np.float64, np.float32
    if variant == "double":
        dx, dy = x[j] - x[i], y[j] - y[i]
        d = np.sqrt(dx * dx + dy * dy)
        return law(f8, dx, dy, d, r[i] + r[j] - d, vx[j] - vx[i], vy[j] - vy[i], w[i] * r[i] + w[j] * r[j], dt, cn, cs,
                   history)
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
    if variant in ("gap_double", "gap_float_radii"):
        d2 = dx8 * dx8 + dy8 * dy8
        # The radii as a float row would hold them, or in double.
        R8 = R4.astype(f8) if variant == "gap_float_radii" else r[i] + r[j]
        d = np.sqrt(v4(d2))
        overlap = v4(R8 * R8 - d2) / (R4 + d)
    else:
        d = np.sqrt(dx * dx + dy * dy)
        overlap = R4 - d
    return law(f4, dx, dy, d, overlap, dvx, dvy, wr, dt, cn, cs, history)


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
    x, y, r, vx, vy, w, m = read_soil(a.disks_csv)
    i, j = touching_pairs(x, y, r)
    n = len(x)
    cn, cs = dashpots(m, i, j)
    snapshot_normal, history = read_contacts(a.disks_csv.replace("_disks.csv", "_contacts.csv"), i, j)
    overlap = r[i] + r[j] - np.hypot(x[j] - x[i], y[j] - y[i])
    print(f"{n} soil disks, {len(i)} touching pairs; overlap median {np.median(overlap) * 1e6:.2f} um, "
          f"10th percentile {np.percentile(overlap, 10) * 1e6:.3f} um, smallest {overlap.min() * 1e9:.2f} nm\n")
    ref_args = (x, y, r, vx, vy, w, i, j, a.dt, cn, cs, history)
    rx, ry = forces("double", *ref_args)
    at_cap = np.abs(history) >= 0.999 * MU * KN * np.maximum(overlap, 0)
    print(f"shear history from the snapshot: {np.count_nonzero(history)} contacts, {at_cap.sum()} at the Coulomb cap")
    # The reference's normal force against the simulator's own (stored in float): the constants check.
    d = np.hypot(x[j] - x[i], y[j] - y[i])
    dvx, dvy = vx[j] - vx[i], vy[j] - vy[i]
    fn_ref = KN * overlap - cn * (dvx * (x[j] - x[i]) + dvy * (y[j] - y[i])) / d
    agree = np.abs(fn_ref - snapshot_normal) / np.abs(snapshot_normal)
    print(f"reference normal forces against the snapshot's: median relative difference {np.median(agree):.1e}\n")
    ref = np.hypot(rx, ry)
    RX, RY = net_forces(n, i, j, rx, ry, np.float64)
    largest = np.zeros(n)
    np.maximum.at(largest, i, ref)
    np.maximum.at(largest, j, ref)
    has = largest > 0
    print("| variant | contact force: median relative error | 99th percentile | largest | contacts above 1e-5 "
          "| largest error over the median contact force | net force over largest contact: 99th percentile | largest |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for variant in ("all_float", "cell_origin", "dx_double", "gap_float_radii", "gap_double"):
        fx, fy = forces(variant, *ref_args[:9], cn, cs, history)
        err = np.hypot(fx.astype(np.float64) - rx, fy.astype(np.float64) - ry) / ref
        FX, FY = net_forces(n, i, j, fx.astype(np.float64), fy.astype(np.float64), np.float64)
        net = np.hypot(FX - RX, FY - RY)[has] / largest[has]
        print(f"| {variant} | {np.median(err):.1e} | {np.percentile(err, 99):.1e} | {err.max():.1e} | "
              f"{np.mean(err > 1e-5) * 100:.2f} % | {(err * ref).max() / np.median(ref):.1e} | "
              f"{np.percentile(net, 99):.1e} | {net.max():.1e} |")
        if variant == "gap_double":
            worst = err > 1e-5
            print(f"\n(gap_double: the {worst.sum()} contacts above 1e-5 carry at most {ref[worst].max():.1e} N, "
                  f"{ref[worst].max() / np.median(ref):.1e} of the median contact force)")


if __name__ == "__main__":
    main()
