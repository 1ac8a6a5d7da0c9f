"""Log-log box counts of the simulated roots (validation report).

Usage: report_loglog.py LOGLOG.json OUT.png

LOGLOG.json: [{case, seed, measurement}] where measurement is the analysis JSON of the final root's
thinned mask (`rootdem analyze` format). One panel per case; each seed's counts (points), fitted
range (filled) and fit line, labelled with D ± half the 95 % interval.
"""
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import rootdem_style  # noqa: E402


def draw(plt, entries):
    cases = rootdem_style.report_cases(entries)
    fig, axes = rootdem_style.case_panels(plt, cases, "{case} soil: box counts of the thinned root mask",
                                          "box size (px)", "boxes holding the skeleton")
    for ax, c in zip(axes, cases):
        for i, e in enumerate(x for x in entries if x["case"] == c):
            with open(e["measurement"], encoding="utf-8") as f:
                m = json.load(f)
            colour = f"C{i % 10}"
            sizes, counts = m["box_sizes_px"], m["box_counts"]
            ax.loglog(sizes, counts, "o", ms=3, mfc="none", color=colour)
            d = m.get("fractal_dimension")
            if d is None:
                continue
            lo, hi = m["fit_range_px"]
            used = [(s, n) for s, n in zip(sizes, counts) if lo * (1 - 1e-9) <= s <= hi * (1 + 1e-9)]
            ax.loglog([s for s, _ in used], [n for _, n in used], "o", ms=3, color=colour)
            ci = m["fractal_dimension_ci95"]
            ax.loglog([lo, hi], [math.exp(m["fit_intercept"]) * x ** (-d) for x in (lo, hi)], "-", color=colour, lw=1,
                      label=f"seed {e['seed']}: D = {d:.4f} ± {0.5 * (ci[1] - ci[0]):.4f}")
        ax.legend(fontsize=7)
    fig.tight_layout()
    return fig


if __name__ == "__main__":
    sys.exit(rootdem_style.run(sys.argv[1:], __doc__, draw))
