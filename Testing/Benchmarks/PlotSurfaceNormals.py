#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Time against angular error of point normals, from BenchSurfaceNormals' CSV.

Usage: PlotSurfaceNormals.py SurfaceNormals.csv SurfaceNormals.png

One panel per sphere mesh family, mean error (top) and max error (bottom);
log-log; one marker per method and mesh size (marker shape = size), each
method's sizes joined by a thin line. Needs Debian's python3-matplotlib.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

FAMILIES = ["UV sphere", "icosphere", "jittered icosphere"]
SIZE_MARKERS = ["o", "s", "^", "D", "P"]
WEIGHT_COLORS = {"uniform": "#1f77b4", "area": "#ff7f0e", "angle": "#2ca02c", "max": "#d62728"}
# ours: line style by accumulation and threads
OUR_STYLES = {
    ("double", "2"): "-",
    ("double", "1"): "--",
    ("float", "2"): ":",
    ("float", "1"): "-.",
}
PEER_COLORS = ["#7f7f7f", "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#9467bd", "#000000"]


def label(row):
    threads = row["threads"]
    return f"{row['method']} ({threads} thr)"


def main(csv_path, png_path):
    with open(csv_path, newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["family"] in FAMILIES]
    rows = [r for r in rows
            if r["mean_err_deg"] and r["median_ms"] and not r["status"].startswith("failed")]
    # Sizes differ a little between families (4R^2 vs 20F^2): rank them per family.
    rank = {}
    for fam in FAMILIES:
        fam_sizes = sorted({int(r["triangles"]) for r in rows if r["family"] == fam})
        for i, s in enumerate(fam_sizes):
            rank[(fam, s)] = i
    nsizes = max((v for v in rank.values()), default=0) + 1

    methods = []
    for r in rows:
        key = label(r)
        if key not in methods:
            methods.append(key)
    peer_color = {}
    style = {}
    for r in rows:
        key = label(r)
        if key in style:
            continue
        if r["method"].startswith("li::"):
            w = r["weighting"].lower()
            style[key] = dict(color=WEIGHT_COLORS.get(w, "k"),
                              linestyle=OUR_STYLES.get((r["accumulation"], r["threads"]), "-"))
        else:
            c = PEER_COLORS[len(peer_color) % len(PEER_COLORS)]
            peer_color[key] = c
            style[key] = dict(color=c, linestyle=(0, (1, 1)) if "VTK" in r["build"] else "-")

    fig, axes = plt.subplots(2, len(FAMILIES), figsize=(19, 10.5), squeeze=False)
    for col, fam in enumerate(FAMILIES):
        for row_i, (field, name) in enumerate([("mean_err_deg", "mean"), ("max_err_deg", "max")]):
            ax = axes[row_i][col]
            for key in methods:
                pts = sorted(
                    (int(r["triangles"]), float(r[field]), float(r["median_ms"]))
                    for r in rows if r["family"] == fam and label(r) == key)
                if not pts:
                    continue
                st = style[key]
                ax.plot([p[1] for p in pts], [p[2] for p in pts], color=st["color"],
                        linestyle=st["linestyle"], linewidth=0.9, alpha=0.8)
                for tri, err, ms in pts:
                    ax.plot([err], [ms], marker=SIZE_MARKERS[rank[(fam, tri)] % len(SIZE_MARKERS)],
                            color=st["color"], markersize=5.5, linestyle="none",
                            markerfacecolor=st["color"] if "2 thr" in key else "white")
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.grid(True, which="major", alpha=0.4)
            ax.grid(True, which="minor", alpha=0.1)
            ax.set_xlabel(f"{name} angular error vs analytic normal (degrees)")
            ax.set_ylabel("median wall time (ms)")
            ax.set_title(f"{fam}: time vs {name} error")

    handles = [Line2D([], [], label=k, **style[k]) for k in methods]
    size_labels = []
    for i in range(nsizes):
        tris = sorted({t for (fam, t), k in rank.items() if k == i})
        size_labels.append(Line2D([], [], marker=SIZE_MARKERS[i % len(SIZE_MARKERS)], color="k",
                                  linestyle="none",
                                  label=f"{tris[0]:,}-{tris[-1]:,} triangles"))
    size_labels.append(Line2D([], [], marker="o", color="k", markerfacecolor="white",
                              linestyle="none", label="hollow: 1 thread, filled: 2 threads"))
    fig.legend(handles=handles + size_labels, loc="lower center", ncol=4, fontsize=8,
               frameon=False)
    fig.suptitle("Point normals: time vs angular error (ours -O3; VTK/VTK-m peers: ParaView's "
                 "VTK 9.2, Debian -O0 build, dotted)", fontsize=12)
    fig.tight_layout(rect=(0, 0.16, 1, 0.97))
    fig.savefig(png_path, dpi=100)
    print(f"wrote {png_path}")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
