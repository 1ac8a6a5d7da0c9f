"""Shared matplotlib set-up for rootdem's figures: headless backend, one style, one save call, one
command line for the scripts that turn a JSON file into figures."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STYLE = {
    "figure.dpi": 110,
    "savefig.dpi": 110,
    "font.size": 9,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.spines.top": False,
    "axes.spines.right": False,
}


def setup():
    plt.rcParams.update(STYLE)
    return plt


def start(argv, count, doc):
    """The scripts' common opening: `count` arguments, the first a JSON file of the figure's data.
    Returns (pyplot, data), or None after printing the usage (the caller exits with 2)."""
    import json
    import sys

    if len(argv) != count:
        print(doc, file=sys.stderr)
        return None
    with open(argv[0], encoding="utf-8") as f:
        return setup(), json.load(f)


def save(fig, path):
    """Writes to a temporary name and renames, so a failed plot never leaves half a PNG."""
    import os

    tmp = f"{path}.tmp{os.getpid()}.png"
    fig.savefig(tmp, bbox_inches="tight")
    plt.close(fig)
    os.replace(tmp, path)


def run(argv, doc, draw, outputs=1):
    """The whole command line of a figure script: DATA.json then `outputs` PNG paths. `draw(plt, data)`
    returns the figure (a tuple of figures, one per PNG in order, when outputs > 1). Returns the exit
    status: 2 after printing the usage `doc`, else 0."""
    started = start(argv, 1 + outputs, doc)
    if started is None:
        return 2
    figures = draw(*started)
    for fig, path in zip(figures if outputs > 1 else (figures,), argv[1:]):
        save(fig, path)
    return 0


def report_cases(rows):
    """The soil cases of the validation report's rows, uniform first, the others by name."""
    return sorted({r["case"] for r in rows}, key=lambda c: (c != "uniform", c))


def case_panels(plt, cases, title, xlabel, ylabel):
    """One 5 x 4 in panel per case, side by side, on the same axes: `title` is formatted with the
    case. Returns (figure, list of axes)."""
    fig, axes = plt.subplots(1, len(cases), figsize=(5 * len(cases), 4), squeeze=False)
    for ax, case in zip(axes[0], cases):
        ax.set_title(title.format(case=case), fontsize=9)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
    return fig, list(axes[0])
