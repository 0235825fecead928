#!/usr/bin/env python3
"""Plot falling-block runs' centre height against Qiu (2017).

usage: plot_falling_block.py [OUT_DIR[=LABEL] ...] [--model CD ...] [--png FILE]
       (default FILE: falling_block.png)
Reads each OUT_DIR/bodies.csv (columns time, y, ...) written by `sisph run` on
inputs/falling_block_2d.yaml; prints the difference from the data at its times up to 0.3211 s.
A missing bodies.csv or column is an error naming it (exit status 1).
--model CD adds the 2D quasi-steady model with drag coefficient CD (quasi_steady below), the
same comparison printed.
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from sisph_csv import csv_path, read_columns  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "tests", "validation", "data", "qiu_2017_falling_block.csv")
T_COMPARE = 0.33  # the data's block reaches the bottom after its point at 0.3211 s


def read_data():
    rows = []
    with open(DATA) as f:
        for line in f:
            if line[0].isdigit():
                rows.append([float(v) for v in line.split(",")])
    return np.array(rows)


def quasi_steady(cd, a=0.02, rho=1000.0, rho_b=2120.0, surface=0.131, g=9.81, t_end=T_COMPARE,
                 dt=1e-5):
    """The block of inputs/falling_block_2d.yaml as a 2D quasi-steady model: per unit length,
    (m + m_a) dv/dt = (m - rho a^2 s) g - rho cd a v |v| / 2 - v^2 (dm_a/ds) / a, with s the
    submerged fraction of its height (the surface held at its start), the potential-flow added
    mass m_a = 1.19 rho a^2 min(max(s, 1/2), 1) (half the mirrored square's when half submerged,
    the square's in unbounded fluid once under) and its growth's momentum (the last term, while
    the block goes under). Returns the rows (t, centre height)."""
    m, ma_full = rho_b * a * a, 1.19 * rho * a * a
    y, v, t, rows = surface, 0.0, 0.0, [(0.0, surface)]
    while t < t_end:
        s = min(max((surface - (y - a / 2)) / a, 0.0), 1.0)
        ma = ma_full * min(max(s, 0.5), 1.0)
        dma_ds = ma_full if 0.5 <= s < 1.0 else 0.0
        force = (m - rho * a * a * s) * g - 0.5 * rho * cd * a * v * abs(v) - v * v * dma_ds / a
        v += dt * force / (m + ma)
        y -= dt * v
        t += dt
        rows.append((t, y))
    return np.array(rows)


def read_run(out_dir):
    cols = read_columns(csv_path(out_dir, "bodies.csv"), ["time", "y"])
    return np.column_stack([cols["time"], cols["y"]])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("runs", nargs="*", help="OUT_DIR or OUT_DIR=LABEL")
    ap.add_argument("--model", type=float, nargs="*", default=[], metavar="CD",
                    help="add the 2D quasi-steady model with these drag coefficients")
    ap.add_argument("--png", default="falling_block.png")
    args = ap.parse_args()
    data = read_data()
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(data[:, 0], data[:, 1], "ko", label="Qiu (2017)")
    compare = data[data[:, 0] <= T_COMPARE]
    curves = [(label or out_dir, read_run(out_dir), "-")
              for out_dir, _, label in (run.partition("=") for run in args.runs)]
    curves += [(f"2D quasi-steady model, Cd = {cd:g}", quasi_steady(cd), "--") for cd in args.model]
    for label, r, style in curves:
        ax.plot(r[:, 0], r[:, 1], style, label=label)
        diff = np.interp(compare[:, 0], r[:, 0], r[:, 1]) - compare[:, 1]
        print(f"{label}: centre - data [mm] at t = "
              + " ".join(f"{t:.3f}: {1000 * d:+.1f}" for t, d in zip(compare[:, 0], diff))
              + f"; largest {1000 * np.abs(diff).max():.1f} mm")
    ax.axvline(T_COMPARE, color="0.7", lw=0.8)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("centre height above the bottom [m]")
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.png, dpi=120)


if __name__ == "__main__":
    main()
