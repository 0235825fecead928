#!/usr/bin/env python3
"""Plot the rigid bodies of one or several runs against time: angle, position, velocity,
hydrodynamic force and torque of each body, from each run's bodies.csv.

usage: plot_bodies.py RUN[=LABEL] ... [--body B ...] [--png FILE]
RUN is an output folder of `sisph run` (its bodies.csv is read) or a bodies.csv itself; LABEL
names the run in the legend (default: RUN). --body keeps only those body indices (default:
every body of each run). Writes FILE (default: bodies.png in the first RUN's folder).
The panels: angle_deg; the centre of mass x, y (z); its velocity vx, vy (vz); the force fx, fy
(fz); the torque tz (2D) or tx, ty, tz (3D) (docs/output-format.md, "bodies.csv"). A missing
file or column is an error naming it (exit status 1).
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from sisph_csv import csv_path, fail, read_columns  # noqa: E402

# (title, unit, columns in 2D, columns in 3D)
PANELS = [
    ("angle", "deg", ["angle_deg"], ["angle_deg"]),
    ("position", "m", ["x", "y"], ["x", "y", "z"]),
    ("velocity", "m/s", ["vx", "vy"], ["vx", "vy", "vz"]),
    ("force", "N", ["fx", "fy"], ["fx", "fy", "fz"]),
    ("torque", "N m", ["tz"], ["tx", "ty", "tz"]),
]


def read_run(run):
    path, _, label = run.partition("=")
    file = csv_path(path, "bodies.csv")
    with open(file) as f:
        header = f.readline().strip().split(",")
    three_d = "z" in header
    required = ["time", "body"] + [c for _, _, c2, c3 in PANELS for c in (c3 if three_d else c2)]
    return label or path, file, three_d, read_columns(file, required)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+", help="RUN or RUN=LABEL: an output folder or a bodies.csv")
    ap.add_argument("--body", type=int, nargs="+", help="body indices to plot (default: all)")
    ap.add_argument("--png", help="output file (default: bodies.png beside the first run's csv)")
    args = ap.parse_args()
    runs = [read_run(r) for r in args.runs]
    if len({three_d for _, _, three_d, _ in runs}) > 1:
        fail("the runs mix 2D and 3D bodies.csv files")
    three_d = runs[0][2]
    ncols = 3 if three_d else 2
    fig, axes = plt.subplots(len(PANELS), ncols, figsize=(4.2 * ncols, 2.3 * len(PANELS)),
                             sharex=True, squeeze=False)
    curve = 0
    for label, file, _, cols in runs:
        bodies = sorted({int(b) for b in cols["body"]})
        chosen = [b for b in bodies if args.body is None or b in args.body]
        if not chosen:
            fail(f"{file} has no body {', '.join(map(str, args.body))} (its bodies: "
                 f"{', '.join(map(str, bodies))})")
        for b in chosen:
            sel = cols["body"] == b
            name = label if len(bodies) == 1 else f"{label}, body {b}"
            for row, (title, unit, c2, c3) in enumerate(PANELS):
                for k, c in enumerate(c3 if three_d else c2):
                    axes[row][k].plot(cols["time"][sel], cols[c][sel], color=f"C{curve % 10}",
                                      label=name)
                    axes[row][k].set_ylabel(f"{c} [{unit}]")
            curve += 1
    lowest = [0] * ncols  # the lowest panel of each column carries the time axis
    for row, (title, unit, c2, c3) in enumerate(PANELS):
        used = len(c3 if three_d else c2)
        for k in range(ncols):
            if k >= used:
                axes[row][k].set_visible(False)
                continue
            axes[row][k].ticklabel_format(axis="y", useOffset=False)
            lowest[k] = row
        axes[row][0].set_title(title, loc="left", fontsize=9)
    for k in range(ncols):
        axes[lowest[k]][k].tick_params(labelbottom=True)
        axes[lowest[k]][k].set_xlabel("t [s]")
    axes[0][0].legend(fontsize=8)
    fig.tight_layout()
    out = args.png or os.path.join(os.path.dirname(runs[0][1]), "bodies.png")
    fig.savefig(out, dpi=110)
    print("wrote", out)


if __name__ == "__main__":
    main()
