#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""PlotPhongMapper.py CSV PNG: plots BenchPhongMapper's CSV.

Left: median frame time against the number of lights (1M triangles,
1024x1024) for VTK's default mapper, vtkPhongMapper and vtkPhongMapper with
specialization off. Right: time against mean and max error (against the CPU twin) of
per-vertex and per-fragment shading at each tessellation of the sphere.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(path, out):
    frame, tess = {}, {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            if row["table"] == "frame":
                frame.setdefault(row["mapper"], []).append((int(row["lights"]), float(row["ms"])))
            elif row["table"] == "tessellation":
                tess.setdefault(row["interpolation"], []).append(
                    (int(row["theta"]), float(row["ms"]), float(row["max_error_255"]),
                     float(row["mean_error_255"])))
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    for name, points in frame.items():
        points.sort()
        a.plot([p[0] for p in points], [p[1] for p in points], marker="o", label=name)
    a.set_xscale("log", base=2)
    a.set_xlabel("lights")
    a.set_ylabel("median frame time (ms)")
    a.set_title("1M triangles, 1024x1024, llvmpipe")
    a.legend(fontsize=8)
    for name, points in tess.items():
        points.sort()
        times = [p[1] for p in points]
        line, = b.plot(times, [max(p[3], 1e-3) for p in points], marker="o",
                       label=f"{name}, mean error")
        b.plot(times, [max(p[2], 1e-3) for p in points], marker="x", linestyle="--",
               color=line.get_color(), alpha=0.6, label=f"{name}, max error")
        for theta, ms, _, mean in points:
            b.annotate(f"{theta}", (ms, max(mean, 1e-3)), fontsize=7, xytext=(3, 3),
                       textcoords="offset points")
    b.axhline(2.0, color="grey", linestyle="--", linewidth=0.8)
    b.set_xscale("log")
    b.set_yscale("log")
    b.set_xlabel("median frame time (ms), 512x512")
    b.set_ylabel("error vs CPU twin (1/255)")
    b.set_title("per-vertex vs per-fragment (labels: theta resolution)")
    b.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
