#!/usr/bin/env python3
"""Plot the tangential restitution of an oblique sphere impact against Kharaz et al. (2001).

usage: SISPH_OBLIQUE_CSV=/tmp/oblique.csv build/tests/test_contact \\
           --gtest_filter='ContactOblique.*'
       plot_oblique_impact.py [MODEL_CSV] [--png FILE]
       (default MODEL_CSV: /tmp/oblique.csv; default FILE: oblique_impact.png)
MODEL_CSV has the columns angle_deg, et_model (the contact model's e_t = v_t,out / v_t,in of the
alumina sphere on the aluminium-alloy anvil, written by tests/contact/test_oblique.cpp when
SISPH_OBLIQUE_CSV names a file). The data are tests/validation/data/kharaz_2001_oblique_impact.csv.
Draws the data, the model, and the test's band of +-0.05 about the model over 30-60 degrees;
prints the model at the data's angles and the difference. A missing MODEL_CSV or column is an
error naming it (exit status 1).
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from sisph_csv import read_columns  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "tests", "validation", "data", "kharaz_2001_oblique_impact.csv")
BAND = (30.0, 60.0)  # angles the test checks
TOL = 0.05


def read_csv(path):
    """Rows of numbers of a CSV, skipping '#' comments and the header."""
    rows = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line and (line[0].isdigit() or line[0] in "-."):
                rows.append([float(v) for v in line.split(",")[:2]])
    return np.array(rows)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("model", nargs="?", default="/tmp/oblique.csv")
    ap.add_argument("--png", default="oblique_impact.png")
    args = ap.parse_args()
    data = read_csv(DATA)
    cols = read_columns(args.model, ["angle_deg", "et_model"])
    model = np.column_stack([cols["angle_deg"], cols["et_model"]])
    at_data = np.interp(data[:, 0], model[:, 0], model[:, 1])
    for (angle, et), m in zip(data, at_data):
        tag = " (checked)" if BAND[0] <= angle <= BAND[1] else ""
        print(f"{angle:5.1f} deg: data {et:.3f}, model {m:.3f}, diff {m - et:+.3f}{tag}")

    fig, ax = plt.subplots(figsize=(6.0, 4.0))
    inside = (model[:, 0] >= BAND[0]) & (model[:, 0] <= BAND[1])
    ax.fill_between(model[inside, 0], model[inside, 1] - TOL, model[inside, 1] + TOL,
                    color="C0", alpha=0.2, lw=0, label=f"model $\\pm${TOL} ({BAND[0]:.0f}-{BAND[1]:.0f} deg)")
    ax.plot(model[:, 0], model[:, 1], "C0-", label="sisph contact (Hertz-Mindlin, $\\mu$ = 0.092)")
    ax.plot(data[:, 0], data[:, 1], "ko", label="Kharaz, Gorham & Salman (2001)")
    ax.set_xlabel("incidence angle from the normal (deg)")
    ax.set_ylabel("tangential restitution $e_t = v_{t,out} / v_{t,in}$")
    ax.set_title("Al$_2$O$_3$ sphere (5 mm) on Al alloy at 3.9 m/s")
    ax.set_xlim(0, 90)
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(args.png, dpi=150)
    print(f"wrote {args.png}")


if __name__ == "__main__":
    main()
