#!/usr/bin/env python3
"""Plot a dam-break run's surge front and column height against Martin & Moyce (1952).

usage: plot_dambreak.py OUT_DIR [--a 1.0]   (writes OUT_DIR/dambreak_front.png)
Reads OUT_DIR/probes.csv (columns time, front, column_height, ...) written by `sisph run`; a
missing file or column (time and front are required) is an error naming it (exit status 1).
"""
import argparse
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from sisph_csv import csv_path, read_columns  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "tests", "validation", "data")


def read_table(path):
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line[0].isdigit():
                continue
            rows.append([float(v) for v in line.split(",")])
    return np.array(rows)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out_dir")
    ap.add_argument("--a", type=float, default=1.0, help="column width [m]")
    ap.add_argument("--g", type=float, default=9.81)
    args = ap.parse_args()
    cols = read_columns(csv_path(args.out_dir, "probes.csv"), ["time", "front"])
    t = cols["time"]
    a, g = args.a, args.g
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    mm = read_table(os.path.join(DATA, "martin_moyce_1952_front_n2.csv"))
    ax[0].plot(t * math.sqrt(2 * g / a), cols["front"] / a, label="sisph")
    ax[0].plot(mm[:, 0], mm[:, 1], "o", label="Martin & Moyce (1952)")
    ax[0].set_xlabel("T = t sqrt(2g/a)")
    ax[0].set_ylabel("Z = front / a")
    ax[0].legend()
    if "column_height" in cols:
        hh = read_table(os.path.join(DATA, "martin_moyce_1952_height_n2.csv"))
        ax[1].plot(t * math.sqrt(g / a), cols["column_height"] / (2 * a), label="sisph")
        ax[1].plot(hh[:, 0], hh[:, 1], "o", label="Martin & Moyce (1952)")
        ax[1].set_xlabel("tau = t sqrt(g/a)")
        ax[1].set_ylabel("eta = h / H")
        ax[1].legend()
    fig.tight_layout()
    out = os.path.join(args.out_dir, "dambreak_front.png")
    fig.savefig(out, dpi=120)
    print("wrote", out)


if __name__ == "__main__":
    main()
