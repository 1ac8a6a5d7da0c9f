"""The penetrometer figure of the validation report, beside its Fig. 10 analogue.

Usage: report_penetrometer.py PENETROMETER.json OUT.png

PENETROMETER.json: report.json's "penetrometer" section plus "roots" (each uniform run's
tip_depth_mm and cap_reaction_N rows). Three panels: (a) tip resistance (N) against depth for each
probe, ensemble mean with its 95 % band across beds, the roots' cap reaction (running means, grey;
ensemble mean, black), the growth spring's largest push (dashed) and the push left at a complete
element (dotted), with the depths where the root-like probe's band reaches the largest push;
(b) tip pressure F / (D x 10 mm) in kPa, so the 1 mm and 10 mm probes share an axis; (c) shaft
against tip force of the 1 mm probes, the friction part.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import rootdem_style  # noqa: E402

WINDOW = 9
THICKNESS_MM = 10.0


def running_mean(y, n=WINDOW):
    y = np.asarray(y, float)
    if len(y) < n:
        return y
    pad = n // 2
    return np.convolve(np.pad(y, pad, mode="edge"), np.ones(n) / n, mode="valid")


def binned_mean(runs, step=2.0):
    """Mean over runs of each run's bin means (bins every `step` mm), where every run has a bin."""
    if not runs:
        return np.array([]), np.array([])
    top = max(max(r["tip_depth_mm"], default=0) for r in runs)
    edges = np.arange(0, top + step, step)
    per_run = []
    for r in runs:
        d = np.asarray(r["tip_depth_mm"], float)
        v = np.asarray(r["cap_reaction_N"], float)
        m = np.full(len(edges) - 1, np.nan)
        for k in range(len(edges) - 1):
            sel = (d >= edges[k]) & (d < edges[k + 1])
            if sel.any():
                m[k] = v[sel].mean()
        per_run.append(m)
    a = np.array(per_run)
    ok = ~np.isnan(a).any(0)
    return 0.5 * (edges[:-1] + edges[1:])[ok], a[:, ok].mean(0)


def draw(plt, d):
    fig, (ax_f, ax_p, ax_s) = plt.subplots(1, 3, figsize=(15, 4.6))
    for k, p in enumerate(d.get("probes", [])):
        tip = p["tip"]
        if not tip["depth_mm"]:
            continue
        x = np.asarray(tip["depth_mm"])
        c = f"C{k}"
        label = f'{p["label"]} (n = {p["runs"]})'
        ax_f.fill_between(x, tip["low"], tip["high"], color=c, alpha=0.2, lw=0)
        ax_f.plot(x, tip["mean"], color=c, lw=1.6, label=label)
        area_m2 = p["diameter_mm"] * THICKNESS_MM * 1e-6
        ax_p.fill_between(x, np.asarray(tip["low"]) / area_m2 / 1e3, np.asarray(tip["high"]) / area_m2 / 1e3,
                          color=c, alpha=0.2, lw=0)
        ax_p.plot(x, np.asarray(tip["mean"]) / area_m2 / 1e3, color=c, lw=1.6, label=label)
        shaft = p["shaft"]
        if p["diameter_mm"] < 5 and shaft["depth_mm"]:
            ax_s.plot(shaft["depth_mm"], shaft["mean"], color=c, lw=1.2, ls="--", label=f'shaft, {p["label"]}')
            ax_s.plot(x, tip["mean"], color=c, lw=1.2, label=f'tip, {p["label"]}')
    roots = d.get("roots", [])
    for r in roots:
        ax_f.plot(r["tip_depth_mm"], running_mean(r["cap_reaction_N"]), color="0.55", lw=0.6, alpha=0.7)
    rx, ry = binned_mean(roots)
    if len(rx):
        ax_f.plot(rx, ry, color="k", lw=1.8, label=f"root cap reaction, uniform (n = {len(roots)})")
    fmax = d.get("growth_spring_max_force_N")
    fend = d.get("growth_spring_end_force_N")
    if fmax:
        ax_f.axhline(fmax, color="k", ls="--", lw=1, label=f"growth spring's largest push {fmax:.2f} N")
    if fend:
        ax_f.axhline(fend, color="k", ls=":", lw=1, label=f"push at a complete element {fend:.2f} N")
    sp = d.get("stall_prediction", {})
    for key, ls in (("earliest_depth_mm", ":"), ("latest_depth_mm", "--")):
        if sp.get(key) is not None:
            ax_f.axvline(sp[key], color="C3", ls=ls, lw=1)
    if sp.get("earliest_depth_mm") is not None:
        ax_f.text(sp["earliest_depth_mm"], ax_f.get_ylim()[1] * 0.95, " predicted stall", color="C3", fontsize=7, va="top")
    ax_f.set_xlabel("tip depth below surface (mm)")
    ax_f.set_ylabel("tip resistance / cap reaction (N)")
    ax_f.set_title(f'(a) resistance against depth, probes at {d.get("root_speed_mm_s", 0):.0f} mm/s', fontsize=9)
    ax_f.legend(fontsize=6)
    ax_p.set_xlabel("tip depth below surface (mm)")
    ax_p.set_ylabel("tip pressure F / (D x 10 mm) (kPa)")
    ax_p.set_title("(b) pressure", fontsize=9)
    ax_p.legend(fontsize=6)
    ax_s.set_xlabel("tip depth below surface (mm)")
    ax_s.set_ylabel("axial force (N)")
    ax_s.set_title("(c) 1 mm probes: tip (solid) and shaft friction (dashed)", fontsize=9)
    ax_s.legend(fontsize=6)
    fig.tight_layout()
    return fig


if __name__ == "__main__":
    sys.exit(rootdem_style.run(sys.argv[1:], __doc__, draw))
