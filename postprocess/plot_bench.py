#!/usr/bin/env python3
"""Plots and tabulates the benchmark CSV of scripts/bench.sh (one row per run of sisph_bench).

    plot_bench.py BENCH.csv [--machine machine.txt] [--out bench.png]

Runs of the same dimension, rank count and particle count are repeats: the table gives the
minimum and the median of their seconds per step (the machine is shared, so the minimum is the
least disturbed run), the phases of the run with the median time, and the load average. Writes a
Markdown table to stdout and the figure to --out: microseconds per particle-step against the
particle count, the phases per step, strong-scaling speed-up and weak-scaling efficiency.
A missing file or column is an error naming it (exit status 1).
"""
import argparse
import math
import os
import statistics
import sys
from collections import defaultdict

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sisph_csv import read_rows  # noqa: E402

PHASES = [
    ("neighbours_s", "neighbours"),
    ("halo_migration_s", "halo + migration"),
    ("predictor_s", "predictor"),
    ("ppe_assembly_s", "PPE assembly"),
    ("ppe_setup_s", "PPE setup"),
    ("ppe_solve_s", "PPE solve"),
    ("corrector_s", "corrector"),
    ("other_s", "other"),
]


COLUMNS = ["dim", "ranks", "particles", "seconds_per_step", "ppe_its_mean", "bytes_per_particle", "bytes_per_particle_above_start", "load1_start"]


def read_runs(path):
    _, rows = read_rows(path, COLUMNS + [k for k, _ in PHASES])
    if not rows:
        sys.exit(f"plot_bench.py: {path} has no runs")
    return rows


def group(rows):
    """(dim, ranks, target size) -> runs. The target is the row's particle count; repeats of one
    size have the same count because the spacing is a function of the target alone."""
    g = defaultdict(list)
    for r in rows:
        g[(int(r["dim"]), int(r["ranks"]), int(r["particles"]))].append(r)
    return g


def median_run(runs):
    s = sorted(runs, key=lambda r: float(r["seconds_per_step"]))
    return s[(len(s) - 1) // 2]


def summary(g):
    out = []
    for (dim, ranks, n), runs in sorted(g.items()):
        t = [float(r["seconds_per_step"]) for r in runs]
        m = median_run(runs)
        out.append(
            {
                "dim": dim,
                "ranks": ranks,
                "particles": n,
                "repeats": len(runs),
                "t_min": min(t),
                "t_med": statistics.median(t),
                "us_min": 1e6 * min(t) / n,
                "us_med": 1e6 * statistics.median(t) / n,
                "phases": {k: float(m[k]) for k, _ in PHASES},
                "its": statistics.median(float(r["ppe_its_mean"]) for r in runs),
                "bpp": max(float(r["bytes_per_particle"]) for r in runs),
                "bpp_above": max(float(r["bytes_per_particle_above_start"]) for r in runs),
                "load": [float(r["load1_start"]) for r in runs],
            }
        )
    return out


def table(s, machine):
    lines = []
    if machine:
        lines.append("Machine: " + "; ".join(machine) + "\n")
    lines.append(
        "| D | ranks | particles | runs | s/step min | s/step median | us/particle-step min "
        "| median | "
        + " | ".join(name for _, name in PHASES)
        + " | PPE its | bytes/particle (above start) | load avg (1 min) |"
    )
    lines.append("|" + " --- |" * (11 + len(PHASES)))
    for e in s:
        ph = " | ".join(f"{e['phases'][k]:.4f}" for k, _ in PHASES)
        load = ", ".join(f"{x:.1f}" for x in e["load"])
        lines.append(
            f"| {e['dim']} | {e['ranks']} | {e['particles']} | {e['repeats']} | {e['t_min']:.4f} "
            f"| {e['t_med']:.4f} | {e['us_min']:.2f} | {e['us_med']:.2f} | {ph} | {e['its']:.1f} "
            f"| {e['bpp']:.0f} ({e['bpp_above']:.0f}) | {load} |"
        )
    return "\n".join(lines)


def plot(s, path, machine):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    dims = sorted({e["dim"] for e in s})
    ranks = sorted({e["ranks"] for e in s})
    fig, ax = plt.subplots(2, 2, figsize=(12, 9))
    # (a) cost per particle-step
    a = ax[0][0]
    for d in dims:
        for p in ranks:
            pts = [e for e in s if e["dim"] == d and e["ranks"] == p]
            if not pts:
                continue
            a.plot(
                [e["particles"] for e in pts],
                [e["us_min"] for e in pts],
                marker="o" if d == 2 else "s",
                linestyle="-" if d == 2 else "--",
                label=f"{d}D, {p} rank{'s' if p > 1 else ''}"
                + (" (oversubscribed)" if p > 2 else ""),
            )
    a.set_xscale("log")
    a.set_xlabel("particles")
    a.set_ylabel("wall us per particle-step (min of repeats)")
    a.set_title("cost per particle-step")
    a.legend(fontsize=7)
    a.grid(True, which="both", alpha=0.3)
    # (b) phases of the largest size per dimension and rank count
    a = ax[0][1]
    labels, bottoms = [], []
    bars = []
    for d in dims:
        nmax = max(e["particles"] for e in s if e["dim"] == d)
        for p in ranks:
            e = next((e for e in s if e["dim"] == d and e["ranks"] == p and e["particles"] == nmax),
                     None)
            if e:
                labels.append(f"{d}D\n{nmax // 1000}k\n{p}r")
                bars.append(e)
    x = list(range(len(bars)))
    bottoms = [0.0] * len(bars)
    for k, name in PHASES:
        v = [max(0.0, e["phases"][k]) for e in bars]
        a.bar(x, v, bottom=bottoms, label=name)
        bottoms = [b + y for b, y in zip(bottoms, v)]
    a.set_xticks(x)
    a.set_xticklabels(labels, fontsize=7)
    a.set_ylabel("s per step (slowest rank, median run)")
    a.set_title("phases at the largest size")
    a.legend(fontsize=7)
    # (c) strong scaling: speed-up over 1 rank at each size
    a = ax[1][0]
    for d in dims:
        for n in sorted({e["particles"] for e in s if e["dim"] == d}):
            pts = {e["ranks"]: e["t_min"] for e in s if e["dim"] == d and e["particles"] == n}
            if 1 not in pts or len(pts) < 2:
                continue
            ps = sorted(pts)
            a.plot(ps, [pts[1] / pts[p] for p in ps], marker="o" if d == 2 else "s",
                   linestyle="-" if d == 2 else "--", label=f"{d}D {n}")
    a.plot(ranks, [min(p, 2) for p in ranks], "k:", label="ideal on 2 cores")
    a.set_xlabel("ranks (4 = oversubscribed on 2 cores)")
    a.set_ylabel("speed-up over 1 rank (min times)")
    a.set_title("strong scaling")
    if a.get_legend_handles_labels()[0]:
        a.legend(fontsize=6, ncol=2)
    a.grid(True, alpha=0.3)
    # (d) weak scaling: same particles per rank
    a = ax[1][1]
    for d in dims:
        # Same particles per rank to within a factor 2^(1/4) (the counts of a series are close to
        # but not exactly powers of two times each other).
        per_rank = defaultdict(dict)
        for e in s:
            if e["dim"] == d:
                q = round(4 * math.log2(e["particles"] / e["ranks"])) / 4
                per_rank[q][e["ranks"]] = e["t_min"]
        for key in sorted(per_rank):
            pts = per_rank[key]
            q = int(round(2**key, -3))
            if 1 not in pts or len(pts) < 2:
                continue
            ps = sorted(pts)
            a.plot(ps, [pts[1] / pts[p] for p in ps], marker="o" if d == 2 else "s",
                   linestyle="-" if d == 2 else "--", label=f"{d}D {q}/rank")
    a.set_xlabel("ranks (4 = oversubscribed on 2 cores)")
    a.set_ylabel("weak-scaling efficiency t(1) / t(P)")
    a.set_title("weak scaling")
    if a.get_legend_handles_labels()[0]:
        a.legend(fontsize=6, ncol=2)
    a.grid(True, alpha=0.3)
    if machine:
        fig.suptitle("; ".join(machine), fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv")
    ap.add_argument("--machine", help="machine.txt of scripts/bench.sh")
    ap.add_argument("--out", default="bench.png")
    a = ap.parse_args()
    machine = []
    if a.machine:
        with open(a.machine) as f:
            for line in f:
                if line.split(":")[0] in ("cpu", "cores", "memory"):
                    machine.append(line.strip())
    s = summary(group(read_runs(a.csv)))
    print(table(s, machine))
    plot(s, a.out, machine)


if __name__ == "__main__":
    main()
