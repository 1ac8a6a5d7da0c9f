"""Root-cap reaction beside the normalised load of the chain the cap pushes.

Usage: report_chain_load.py FORCE_CHAINS.json OUT.png

FORCE_CHAINS.json: {title, band_half_height_mm, timeseries: [{t_exp_h, cap_reaction_N}],
chain_load: [{t_exp_h, valid, cap_max_normal_N, band_mean_normal_N, normalised_load}]}.
Top: the cap reaction of timeseries.csv (mean over each sampling interval) and, at the snapshot
times, the largest normal force of the cap's contacts. Bottom: that force over the mean soil–soil
contact force at the cap's depth (Fakih et al. 2019's normalisation); 1 is an average contact.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import rootdem_style  # noqa: E402


def draw(plt, s):
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(6.5, 5), sharex=True)
    ts = s.get("timeseries", [])
    if ts:
        top.plot([r["t_exp_h"] for r in ts], [r["cap_reaction_N"] * 1e3 for r in ts], color="C0", lw=0.8,
                 label="cap reaction (timeseries.csv)")
    rows = [r for r in s["chain_load"] if r["valid"]]
    if rows:
        t = [r["t_exp_h"] for r in rows]
        top.plot(t, [r["cap_max_normal_N"] * 1e3 for r in rows], "o", color="C1", ms=4,
                 label="largest cap contact force (snapshot)")
        top.plot(t, [r["band_mean_normal_N"] * 1e3 for r in rows], "s", color="0.5", ms=3,
                 label=f"mean soil contact force at the cap's depth (±{s['band_half_height_mm']:g} mm)")
        bottom.plot(t, [r["normalised_load"] for r in rows], "o-", color="C1", ms=4, lw=0.8)
    bottom.axhline(1.0, color="0.5", lw=0.8, ls="--")
    top.set_ylabel("force (mN)")
    top.legend(fontsize=7)
    bottom.set_ylabel("normalised chain load\n(cap max / band mean)")
    bottom.set_xlabel("experiment time (h)  [905 h per simulated s]")
    fig.suptitle(s["title"] + " — cap reaction and the load of the chain it pushes", fontsize=9)
    fig.tight_layout()
    return fig


if __name__ == "__main__":
    sys.exit(rootdem_style.run(sys.argv[1:], __doc__, draw))
