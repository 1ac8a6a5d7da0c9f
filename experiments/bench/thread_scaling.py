#!/usr/bin/env python3
"""Two-thread speed-up per bed size and per phase, from thread_scaling.sh's CSV (best of the repeats)."""
import csv
import sys
from collections import defaultdict

rows = list(csv.DictReader(open(sys.argv[1])))
# best (smallest) wall time per (count, threads, phase) over the repeats; the rate of the best total
best = defaultdict(lambda: float("inf"))
rate = defaultdict(float)
for r in rows:
    key = (int(r["soil_count"]), int(r["threads"]), r["phase"])
    best[key] = min(best[key], float(r["wall_s"]))
    if r["phase"] == "total":
        rate[key[:2]] = max(rate[key[:2]], float(r["particle_steps_per_s"]))
counts = sorted({k[0] for k in best})
phases = [p for p in dict.fromkeys(r["phase"] for r in rows) if p != "total"]
print("| soil elements | 1 thread M particle-steps/s | 2 threads | speed-up | " + " | ".join(phases) + " |")
print("|---" * (4 + len(phases)) + "|")
for n in counts:
    r1, r2 = rate[(n, 1)], rate[(n, 2)]
    cells = []
    for p in phases:
        a, b = best[(n, 1, p)], best[(n, 2, p)]
        cells.append(f"{a / b:.2f}" if b > 0 and a < float("inf") and b < float("inf") and a > 1e-4 else "–")
    print(f"| {n} | {r1 / 1e6:.1f} | {r2 / 1e6:.1f} | {r2 / r1:.2f} | " + " | ".join(cells) + " |")
print("\nPhase columns: one-thread wall time over two-thread wall time (best of the repeats).")
