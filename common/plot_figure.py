#!/usr/bin/env python3
"""Draws a FLAM-DDS figure with matplotlib: plot_figure.py SPEC.json OUT.png

SPEC is what common::FigureJson writes (common/plot.h): a grid of panels with line series, shaded
bands and horizontal reference lines, every colour already chosen, missing values as null, and the
legend's entries in order. The processes call this through common::SavePng; it can be run by hand
on a spec as well. Exit status 3 means matplotlib is not installed (python3-matplotlib).
"""

import json
import math
import sys
import textwrap


def main(argv):
    if len(argv) != 3:
        print("usage: plot_figure.py SPEC.json OUT.png", file=sys.stderr)
        return 2
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib.lines import Line2D
        from matplotlib.patches import Patch
    except ImportError as e:
        print(f"matplotlib is not installed ({e})", file=sys.stderr)
        return 3
    with open(argv[1], encoding="utf-8") as f:
        spec = json.load(f)
    if spec.get("format") != "flam-figure" or spec.get("version") != 1:
        print(f"{argv[1]}: not a flam-figure version 1 spec", file=sys.stderr)
        return 2

    def values(v):
        return [math.nan if x is None else float(x) for x in v]

    dpi = 100
    rows, cols = spec["rows"], spec["cols"]
    fig, axes = plt.subplots(
        rows, cols, squeeze=False, figsize=(spec["width"] / dpi, spec["height"] / dpi), dpi=dpi
    )
    for p in spec["panels"]:
        ax = axes[p["row"]][p["col"]]
        for b in p["bands"]:
            ax.fill_between(
                values(b["x"]), values(b["lo"]), values(b["hi"]),
                color=b["color"], alpha=b["opacity"], linewidth=0,
            )
        for s in p["series"]:
            x, y = values(s["x"]), values(s["y"])
            ax.plot(x, y, color=s["color"], linewidth=s["width"] / 2)
            # A point with no present neighbour draws no line: mark it.
            for i, (xi, yi) in enumerate(zip(x, y)):
                present = lambda k: 0 <= k < len(x) and not (math.isnan(x[k]) or math.isnan(y[k]))
                if present(i) and not present(i - 1) and not present(i + 1):
                    ax.plot([xi], [yi], "o", color=s["color"], markersize=s["width"] + 1)
        for line in p["ref_lines"]:
            ax.axhline(
                line["y"], color=line["color"], linewidth=line["width"] / 2,
                linestyle="--" if line["dashed"] else "-",
            )
            if line["label"]:
                ax.annotate(
                    line["label"], xy=(1, line["y"]), xycoords=("axes fraction", "data"),
                    xytext=(-4, 3), textcoords="offset points", ha="right", va="bottom",
                    fontsize="small", color=line["color"],
                )
        for axis, key in ((ax.set_xlim, "x_range"), (ax.set_ylim, "y_range")):
            lo, hi = p[key]["min"], p[key]["max"]
            if lo is not None or hi is not None:
                axis(left=lo, right=hi) if key == "x_range" else axis(bottom=lo, top=hi)
        ax.set_title(p["title"], fontsize="medium")
        ax.set_xlabel(p["x_label"])
        ax.set_ylabel(p["y_label"])
        ax.grid(True, color="#e1e1e1", linewidth=0.8)
        ax.set_axisbelow(True)
    if spec["title"]:
        # Wrapped to the figure's width (about 8 px per character at the default size); a
        # newline in the title starts a line of its own.
        width = max(20, int(spec["width"] / 8))
        lines = spec["title"].split("\n")
        fig.suptitle("\n".join(textwrap.fill(line, width=width) for line in lines))
    handles = [
        Line2D([], [], color=e["color"], linewidth=e["width"] / 2)
        if e["width"] > 0
        else Patch(color=e["color"], alpha=e["opacity"])
        for e in spec["legend"]
    ]
    # As many columns (at most 4) as the longest label lets fit across the figure: about 7 px per
    # character at the default font size, plus the line sample and the gap.
    longest = max((len(e["label"]) for e in spec["legend"]), default=0)
    ncol = max(1, min(len(handles), 4, int(spec["width"] / (7 * (longest + 6)))))
    if handles:
        fig.legend(
            handles, [e["label"] for e in spec["legend"]], loc="lower center",
            ncol=ncol, frameon=False,
        )
    legend_rows = (len(handles) + ncol - 1) // ncol
    fig.tight_layout(rect=(0, min(0.4, 0.05 * legend_rows), 1, 1))
    fig.savefig(argv[2], format="png", dpi=dpi)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
