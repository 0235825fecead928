#!/usr/bin/env python3
"""Plot probe columns of one or several runs against time, from each run's probes.csv.

usage: plot_probes.py RUN[=LABEL] ... [--columns NAME ...] [--png FILE]
RUN is an output folder of `sisph run` (its probes.csv is read) or a probes.csv itself; LABEL
names the run in the legend (default: RUN). One panel per column, every run in each; the
columns are the scene's probe names (default: every column but time of the first run). Writes
FILE (default: probes.png in the first RUN's folder). A missing file or column is an error
naming it (exit status 1).
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from sisph_csv import csv_path, fail, read_columns, read_rows  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+", help="RUN or RUN=LABEL: an output folder or a probes.csv")
    ap.add_argument("--columns", nargs="+", help="probe columns to plot (default: all)")
    ap.add_argument("--png", help="output file (default: probes.png beside the first run's csv)")
    args = ap.parse_args()
    files = [(label or path, csv_path(path, "probes.csv"))
             for path, _, label in (r.partition("=") for r in args.runs)]
    columns = args.columns
    if not columns:
        header, _ = read_rows(files[0][1], ["time"])
        columns = [c for c in header if c != "time"]
        if not columns:
            fail(f"{files[0][1]} has no probe columns (the scene has no probes)")
    runs = [(label, read_columns(file, ["time"] + columns)) for label, file in files]
    fig, axes = plt.subplots(len(columns), 1, figsize=(7, 2.4 * len(columns)), sharex=True,
                             squeeze=False)
    for ax, c in zip(axes[:, 0], columns):
        for label, cols in runs:
            ax.plot(cols["time"], cols[c], label=label)
        ax.set_ylabel(c)
        ax.ticklabel_format(axis="y", useOffset=False)
    axes[-1][0].set_xlabel("t [s]")
    axes[0][0].legend(fontsize=8)
    fig.tight_layout()
    out = args.png or os.path.join(os.path.dirname(files[0][1]), "probes.png")
    fig.savefig(out, dpi=110)
    print("wrote", out)


if __name__ == "__main__":
    main()
