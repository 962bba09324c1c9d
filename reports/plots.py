#!/usr/bin/env python3
"""The plots of `pbrcheck report`, drawn by matplotlib from the plot list the report writes.

    python3 plots.py PLOTS.json OUT_DIR

PLOTS.json is {"plots": [PLOT, ...]}; each PLOT has "file" (an .svg under OUT_DIR), "kind",
"title", "xlabel", "ylabel" and, by kind:
  lines    "series": [{"label", "x": [...], "y": [...], "style": "-" | "--" | ":", "color"}],
           optional "logx", "logy", "hline": {"y", "label"},
           "bands": [{"label", "x": [...], "low": [...], "high": [...]}] (shaded between low and high),
           "vlines": [{"x", "label"}] (a dotted vertical line, its label at the top),
           "xticks": {"at": [...], "labels": [...]} (labels may hold newlines)
  bars     "categories": [...], "series": [{"label", "y": [...]}], optional "hline"
  heatmap  "x": [...], "y": [...] (cell centres), "z": [[row for y[0]], ...], "zlabel",
           optional "annotate" (print each cell's value), "diverging" (centre the colours on 0)
Null values are left out of lines and shown as empty cells. The files are written as SVG with
matplotlib's SVG backend (no display needed), with a fixed hash salt and no date, so that the
same list gives the same files. The plots are drawn by as many forked workers as there are cores
(each figure is independent, so the files are the same). Exit code 2 on a malformed list.
"""
import concurrent.futures
import json
import math
import multiprocessing
import os
import sys

import matplotlib

matplotlib.use("svg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import LogNorm, TwoSlopeNorm  # noqa: E402

plt.rcParams.update({
    "svg.fonttype": "none",  # text stays text (searchable, small)
    "font.family": "DejaVu Sans",
    "font.size": 9,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "figure.dpi": 100,
    "svg.hashsalt": "pbrcheck",
})


def finite(v):
    return v is not None and isinstance(v, (int, float)) and math.isfinite(v)


def lines(ax, p):
    for s in p["series"]:
        pts = [(x, y) for x, y in zip(s["x"], s["y"]) if finite(x) and finite(y)
               and (not p.get("logy") or y > 0)]
        if not pts:
            continue
        pts.sort()
        ax.plot([a for a, _ in pts], [b for _, b in pts], s.get("style", "-"), marker=s.get("marker", "o"),
                markersize=3, linewidth=1.4, label=s["label"], color=s.get("color"))
    for b in p.get("bands", []):
        pts = sorted((x, lo, hi) for x, lo, hi in zip(b["x"], b["low"], b["high"])
                     if finite(x) and finite(lo) and finite(hi))
        if pts:
            ax.fill_between([x for x, _, _ in pts], [lo for _, lo, _ in pts], [hi for _, _, hi in pts],
                            alpha=0.25, linewidth=0, label=b["label"], color=b.get("color"))
    for v in p.get("vlines", []):
        ax.axvline(v["x"], color="crimson", linestyle=":", linewidth=1.2)
        ax.annotate(v["label"], xy=(v["x"], 1.0), xycoords=("data", "axes fraction"),
                    xytext=(3, -3), textcoords="offset points", ha="left", va="top", fontsize=7,
                    color="crimson")
    if "xticks" in p:
        ax.set_xticks(p["xticks"]["at"])
        ax.set_xticklabels(p["xticks"]["labels"], fontsize=7)
    if p.get("logy"):
        ax.set_yscale("log")
    if p.get("logx"):
        ax.set_xscale("log")


def bars(ax, p):
    cats = p["categories"]
    n = max(1, len(p["series"]))
    width = 0.8 / n
    for k, s in enumerate(p["series"]):
        xs = [i + (k - (n - 1) / 2) * width for i in range(len(cats))]
        ys = [y if finite(y) else 0.0 for y in s["y"]]
        ax.bar(xs, ys, width=width, label=s["label"])
    ax.set_xticks(range(len(cats)))
    ax.set_xticklabels(cats, rotation=30, ha="right")


def heatmap(fig, ax, p):
    z = [[v if finite(v) else float("nan") for v in row] for row in p["z"]]
    values = [v for row in z for v in row if not math.isnan(v)]
    norm = None
    cmap = "viridis"
    if p.get("diverging") and values:
        m = max(abs(v) for v in values) or 1.0
        norm = TwoSlopeNorm(vcenter=0.0, vmin=-m, vmax=m)
        cmap = "RdBu_r"
    elif p.get("logz") and values and min(values) > 0:
        norm = LogNorm(vmin=min(values), vmax=max(values))
    mesh = ax.imshow(z, origin="lower", aspect="auto", cmap=cmap, norm=norm,
                     extent=edges(p["x"]) + edges(p["y"]))
    fig.colorbar(mesh, ax=ax, label=p.get("zlabel", ""))
    if p.get("annotate"):
        for j, y in enumerate(p["y"]):
            for i, x in enumerate(p["x"]):
                v = z[j][i]
                if not math.isnan(v):
                    ax.text(x, y, p.get("format", "{:.3f}").format(v), ha="center", va="center",
                            fontsize=7, color="black",
                            bbox={"boxstyle": "round,pad=0.1", "fc": "white", "alpha": 0.6, "lw": 0})
    ax.grid(False)


def edges(c):
    """The extent [first edge, last edge] of cells centred on c (evenly spaced)."""
    if len(c) == 1:
        return [c[0] - 0.5, c[0] + 0.5]
    h = (c[-1] - c[0]) / (len(c) - 1) / 2
    return [c[0] - h, c[-1] + h]


def draw(p, out_dir):
    fig, ax = plt.subplots(figsize=tuple(p.get("size", [6.4, 3.6])))
    kind = p["kind"]
    if kind == "lines":
        lines(ax, p)
    elif kind == "bars":
        bars(ax, p)
    elif kind == "heatmap":
        heatmap(fig, ax, p)
    else:
        raise ValueError("unknown kind " + repr(kind))
    if "hline" in p:
        ax.axhline(p["hline"]["y"], color="crimson", linestyle="--", linewidth=1,
                   label=p["hline"].get("label"))
    ax.set_title(p.get("title", ""))
    ax.set_xlabel(p.get("xlabel", ""))
    ax.set_ylabel(p.get("ylabel", ""))
    if kind != "heatmap" and ax.get_legend_handles_labels()[0]:
        if p.get("legend_below"):  # many series: the legend under the axes, not over the lines
            ax.legend(fontsize=7, ncol=p.get("legend_columns", 1), loc="upper center",
                      bbox_to_anchor=(0.5, -0.16))
        else:
            ax.legend(fontsize=7, ncol=p.get("legend_columns", 1))
    fig.tight_layout()
    path = os.path.join(out_dir, p["file"])
    os.makedirs(os.path.dirname(path), exist_ok=True)
    fig.savefig(path, format="svg", metadata={"Date": None})  # no date: the same file every run
    plt.close(fig)


def main(argv):
    if len(argv) != 3:
        print("usage: plots.py PLOTS.json OUT_DIR", file=sys.stderr)
        return 2
    try:
        with open(argv[1], encoding="utf-8") as f:
            spec = json.load(f)
        plots = spec["plots"]
        workers = min(len(plots), os.cpu_count() or 1)
        if workers <= 1:
            for p in plots:
                draw(p, argv[2])
        else:  # forked after matplotlib's import, which is a third of the time
            with concurrent.futures.ProcessPoolExecutor(
                    workers, mp_context=multiprocessing.get_context("fork")) as pool:
                for done in [pool.submit(draw, p, argv[2]) for p in plots]:
                    done.result()  # the first failure, re-raised here
    except (OSError, ValueError, KeyError, TypeError) as e:
        print(f"{argv[1]}: cannot draw the plots: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
