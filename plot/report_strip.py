"""Frame strip of one run (Fig. 9 / Fig. 11 analogues of the validation report).

Usage: report_strip.py STRIP.json OUT.png

STRIP.json: {title, frames: [{png, t_sim_s, t_exp_h}], box_width_mm, box_height_mm, surface_y_mm,
interface_y_mm (layered soils)}. Each frame is the photo-like view of the whole box (row 0 = box
top); the strip shows at most 100 mm of width around the centre line, the whole height, with both
clocks in each panel's title and the layer interface as a dashed line.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import rootdem_style  # noqa: E402


def draw(plt, s):
    frames = s["frames"]
    cols = min(len(frames), 8)
    rows = math.ceil(len(frames) / cols)
    w_mm, h_mm = s["box_width_mm"], s["box_height_mm"]
    aspect = min(w_mm, 100.0) / h_mm
    fig, axes = plt.subplots(rows, cols, figsize=(0.4 + 3.0 * aspect * cols, 3.3 * rows), squeeze=False)
    top_mm = h_mm  # the whole box: a root that leaves the soil stays in view
    for ax in axes.flat:
        ax.axis("off")
    for ax, fr in zip(axes.flat, frames):
        img = plt.imread(fr["png"])
        px_per_mm = img.shape[1] / w_mm
        # x in mm from the left wall, depth in mm below the surface (extent keeps pixels square).
        # At most 100 mm of width around the centre line, where the root starts.
        half = min(0.5 * w_mm, 50.0)
        x0, x1 = 0.5 * w_mm - half, 0.5 * w_mm + half
        r0 = int((h_mm - top_mm) * px_per_mm)
        c0, c1 = int(x0 * px_per_mm), int(x1 * px_per_mm)
        crop = img[r0:, c0:c1]
        depth_top = s["surface_y_mm"] - top_mm
        depth_bottom = s["surface_y_mm"]
        ax.imshow(crop, extent=[x0, x1, depth_bottom, depth_top], interpolation="antialiased")
        if s.get("interface_y_mm") is not None:
            d = s["surface_y_mm"] - s["interface_y_mm"]
            ax.axhline(d, color="cyan", ls="--", lw=0.8)
        ax.set_title(f"{fr['t_sim_s']:.2f} s\n{fr['t_exp_h']:.0f} h", fontsize=7)
        ax.axis("on")
        ax.grid(False)
        ax.tick_params(labelsize=6)
        ax.set_xticks([])
    for r in range(rows):
        axes[r][0].set_ylabel("depth below surface (mm)", fontsize=7)
    fig.suptitle(s["title"] + " — simulated time (s) / experiment time (h)", fontsize=9)
    fig.tight_layout()
    return fig


if __name__ == "__main__":
    sys.exit(rootdem_style.run(sys.argv[1:], __doc__, draw))
