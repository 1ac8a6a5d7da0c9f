"""Force chains around the root tip at several output times (the report's Fig. 9-style strip).

Usage: report_force_strip.py FORCE_CHAINS.json OUT.png

FORCE_CHAINS.json: {title, force_scale_N, max_width_mm, colour_map, panels: [{png, t_sim_s, t_exp_h,
x0_mm, x1_mm, y0_mm, y1_mm, surface_y_mm, cap_x_mm, cap_y_mm}], ...}. Each panel's PNG is the
force view (render/force_view.hpp) cropped to its window; axes in mm from the left wall and below
the soil surface; one colour bar for all panels, in newtons, from 0 to the run's force scale.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import rootdem_style  # noqa: E402


def draw(plt, s):
    import matplotlib as mpl

    panels = s["panels"]
    fig, axes = plt.subplots(1, len(panels), figsize=(2.6 * len(panels) + 1.2, 3.4), squeeze=False)
    for ax, p in zip(axes[0], panels):
        img = plt.imread(p["png"])
        surface = p["surface_y_mm"]
        ax.imshow(img, extent=[p["x0_mm"], p["x1_mm"], surface - p["y0_mm"], surface - p["y1_mm"]],
                  interpolation="antialiased")
        ax.set_title(f"{p['t_sim_s']:.3f} s / {p['t_exp_h']:.0f} h\ncap {surface - p['cap_y_mm']:.0f} mm deep",
                     fontsize=7)
        ax.set_xlabel("x (mm)", fontsize=7)
        ax.tick_params(labelsize=6)
        ax.grid(False)
    axes[0][0].set_ylabel("depth below surface (mm)", fontsize=7)
    norm = mpl.colors.Normalize(vmin=0, vmax=s["force_scale_N"])
    bar = fig.colorbar(mpl.cm.ScalarMappable(norm=norm, cmap=s.get("colour_map", "viridis")), ax=axes[0].tolist(),
                       fraction=0.025, pad=0.02)
    bar.set_label(f"contact normal force (N); line width {s['max_width_mm']} mm at the top", fontsize=7)
    bar.ax.tick_params(labelsize=6)
    fig.suptitle(s["title"] + " — force chains around the root tip", fontsize=9)
    return fig


if __name__ == "__main__":
    sys.exit(rootdem_style.run(sys.argv[1:], __doc__, draw))
