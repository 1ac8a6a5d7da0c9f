"""Growth curves and the Fig. 10 analogue of the validation report.

Usage: report_timeseries.py TIMESERIES.json GROWTH.png CAP_REACTION.png

TIMESERIES.json: [{case, seed, t_sim_s, t_exp_h, root_length_mm, tip_depth_mm, cap_reaction_N}]
(every finished run's timeseries.csv). GROWTH.png: root length and tip depth against experiment
time, every seed thin, ensemble mean thick with its min-max band. CAP_REACTION.png: cap reaction
against tip depth, each seed's running mean (window of 9 rows) thin, the ensemble mean of those on
a common depth grid thick, min-max band shaded; raw rows as faint dots.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import rootdem_style  # noqa: E402

WINDOW = 9


def running_mean(y, n=WINDOW):
    y = np.asarray(y, float)
    if len(y) < n:
        return y
    k = np.ones(n) / n
    pad = n // 2
    yp = np.pad(y, pad, mode="edge")
    return np.convolve(yp, k, mode="valid")


def band(xs_list, ys_list, grid):
    curves = []
    for x, y in zip(xs_list, ys_list):
        x, y = np.asarray(x, float), np.asarray(y, float)
        order = np.argsort(x)
        x, y = x[order], y[order]
        c = np.interp(grid, x, y, left=np.nan, right=np.nan)
        curves.append(c)
    a = np.array(curves)
    # Only where every seed has a value: a mean over fewer seeds would jump where one run ends.
    a[:, np.isnan(a).any(0)] = np.nan
    with np.errstate(all="ignore"):
        import warnings
        warnings.simplefilter("ignore")
        return np.nanmean(a, 0), np.nanmin(a, 0), np.nanmax(a, 0)


def draw(plt, runs):
    cases = rootdem_style.report_cases(runs)
    colours = {c: f"C{i}" for i, c in enumerate(cases)}
    return growth_figure(plt, runs, cases, colours), cap_reaction_figure(plt, runs, cases, colours)


def growth_figure(plt, runs, cases, colours):
    fig, (ax_len, ax_tip) = plt.subplots(1, 2, figsize=(10, 4))
    for c in cases:
        rs = [r for r in runs if r["case"] == c and r["t_exp_h"]]
        if not rs:
            continue
        grid = np.linspace(0, max(max(r["t_exp_h"]) for r in rs), 200)
        for ax, key in ((ax_len, "root_length_mm"), (ax_tip, "tip_depth_mm")):
            for r in rs:
                ax.plot(r["t_exp_h"], r[key], color=colours[c], lw=0.6, alpha=0.5)
            mean, lo, hi = band([r["t_exp_h"] for r in rs], [r[key] for r in rs], grid)
            ax.fill_between(grid, lo, hi, color=colours[c], alpha=0.2, lw=0)
            ax.plot(grid, mean, color=colours[c], lw=2, label=f"{c} (n = {len(rs)})")
    ax_len.set_ylabel("root length (mm)")
    ax_tip.set_ylabel("tip depth below surface (mm)")
    ax_tip.axhspan(150, 200, xmin=0.97, xmax=1.0, color="0.5", alpha=0.5)
    for ax in (ax_len, ax_tip):
        ax.set_xlabel("experiment time (h)  [905 h per simulated s]")
        ax.legend(fontsize=8)
    ax_tip.text(0.99, 0.02, "grey: calibrated tip depth at 181 h", transform=ax_tip.transAxes, ha="right", fontsize=7)
    fig.tight_layout()
    return fig


def cap_reaction_figure(plt, runs, cases, colours):
    fig, axes = rootdem_style.case_panels(plt, cases, "{case} soil", "tip depth below surface (mm)",
                                          "root-cap reaction (mN)")
    for ax, c in zip(axes, cases):
        rs = [r for r in runs if r["case"] == c and len(r["tip_depth_mm"]) > 1]
        if not rs:
            continue
        xs, ys = [], []
        for r in rs:
            x = np.asarray(r["tip_depth_mm"], float)
            y = np.asarray(r["cap_reaction_N"], float) * 1e3
            ax.plot(x, y, ".", color="0.6", ms=1.5, alpha=0.5)
            rm = running_mean(y)
            ax.plot(x, rm, color=colours[c], lw=0.6, alpha=0.7)
            xs.append(x)
            ys.append(rm)
        grid = np.linspace(min(x.min() for x in xs), max(x.max() for x in xs), 200)
        mean, lo, hi = band(xs, ys, grid)
        ax.fill_between(grid, lo, hi, color=colours[c], alpha=0.2, lw=0, label="min–max of running means")
        ax.plot(grid, mean, color=colours[c], lw=2, label=f"ensemble mean (n = {len(rs)})")
        ax.legend(fontsize=7)
    fig.tight_layout()
    return fig


if __name__ == "__main__":
    sys.exit(rootdem_style.run(sys.argv[1:], __doc__, draw, outputs=2))
