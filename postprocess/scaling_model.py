#!/usr/bin/env python3
"""A simple cost model of one sisph step: work per particle fitted to the benchmark CSV, the
communication from a latency-bandwidth model with the counts of the code, and its prediction for
64 to 1024 ranks. docs/performance.md states the assumptions and their limits.

    scaling_model.py BENCH.csv [--cores 2] [--alpha 2e-6] [--beta 1e-10] [--out model.png]

Per step and rank, n = N / P particles per rank, D the dimension:

  compute   a_c n + e_c              every phase but the PPE setup and solve (fitted, 1 rank)
  amg       a_a n + e_a              BoomerAMG setup + BiCGStab solve, local work (fitted, 1 rank)
  ghosts    a_g g(n)                 packing, unpacking and sorting the ghosts, a_g the 1-rank
                                     halo-and-migration time per particle (the same operations)
  halo      k_x (m alpha + beta B g(n))           the step's neighbour exchanges
  reduce    k_r alpha log2 P                      the step's global reductions
  amg comm  its (k_i alpha log2 P + 2 L k_l m alpha) + L (k_s m alpha + 3 alpha log2 P)
                                     per BiCGStab iteration: reductions and the V-cycles'
                                     exchanges on L levels; the setup: exchanges per level

g(n): the ghosts of a square (cube) subdomain of n particles with a halo w = 7.8 d0 wide (three
support radii: walls, docs/method.md), (sqrt(n) + 2w)^2 - n in 2D, (n^(1/3) + 2w)^3 - n in 3D.
B: bytes per ghost per step (the halo build plus the step's gathers); m: neighbour ranks;
L: AMG levels; its: PPE iterations (the benchmark's mean). The 1-rank runs are the least disturbed
on a shared machine; runs on more ranks are compared with the model, not fitted to it.
A missing file or column of BENCH.csv is an error naming it (exit status 1).
"""
import argparse
import math
import os
import sys
from collections import defaultdict

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sisph_csv import read_rows  # noqa: E402

PPE = ["ppe_setup_s", "ppe_solve_s"]
NOT_COMPUTE = set(PPE) | {"bodies_s", "contact_s"}
PHASES = ["neighbours_s", "halo_migration_s", "predictor_s", "ppe_assembly_s", "ppe_setup_s",
          "ppe_solve_s", "corrector_s", "probes_s", "output_s", "other_s"]

# Counts read off the code (src/solver/simulation.cpp, src/domain): per step.
COUNTS = {
    2: dict(B=144.0, m=6.0, k_x=8.0, k_r=12.0),
    3: dict(B=168.0, m=14.0, k_x=8.0, k_r=12.0),
}
AMG = dict(k_i=5.0, k_l=4.0, k_s=10.0)  # reductions / iteration, exchanges / level / V-cycle, setup
HALO_WIDTH = 7.8  # d0


def ghosts(n, dim):
    side = n ** (1.0 / dim)
    return (side + 2 * HALO_WIDTH) ** dim - n


def levels(n_total):
    # BoomerAMG with HMIS and one level of aggressive coarsening: about 5x fewer rows a level.
    return max(1.0, math.log(max(n_total, 2.0)) / math.log(5.0))


def fastest_runs(path):
    best = {}
    _, rows = read_rows(path, ["dim", "ranks", "particles", "seconds_per_step", "ppe_its_mean"]
                        + PHASES)
    for r in rows:
        key = (int(r["dim"]), int(r["ranks"]), int(r["particles"]))
        if key not in best or float(r["seconds_per_step"]) < float(best[key]["seconds_per_step"]):
            best[key] = r
    if not best:
        sys.exit(f"scaling_model.py: {path} has no runs")
    return best


def fit_line(n, t):
    """t = a n + e by least squares on relative errors; e >= 0."""
    n, t = np.array(n, float), np.array(t, float)
    w = 1.0 / t
    A = np.stack([n, np.ones_like(n)], axis=1) * w[:, None]
    (a, e), *_ = np.linalg.lstsq(A, t * w, rcond=None)
    if e < 0:
        a, e = float(np.sum(n * t * w * w) / np.sum(n * n * w * w)), 0.0
    return float(a), float(e)


def fit(runs, dim):
    one = [(n, r) for (d, p, n), r in runs.items() if d == dim and p == 1]
    if len(one) < 2:
        sys.exit(f"scaling_model.py: fewer than two 1-rank sizes in {dim}D")
    ns = [n for n, _ in one]
    comp = [sum(float(r[c]) for c in PHASES if c not in NOT_COMPUTE) for _, r in one]
    amg = [sum(float(r[c]) for c in PPE) for _, r in one]
    halo = [float(r["halo_migration_s"]) for _, r in one]
    its = float(np.median([float(r["ppe_its_mean"]) for _, r in one]))
    a_c, e_c = fit_line(ns, comp)
    a_a, e_a = fit_line(ns, amg)
    a_g = float(np.median([h / n for h, n in zip(halo, ns)]))
    return dict(a_c=a_c, e_c=e_c, a_a=a_a, e_a=e_a, a_g=a_g, its=its)


def model(c, dim, n_total, p, alpha, beta):
    n = n_total / p
    k = COUNTS[dim]
    out = {"compute": c["a_c"] * n + c["e_c"], "amg": c["a_a"] * n + c["e_a"]}
    if p == 1:
        out.update(ghosts=0.0, halo=0.0, reduce=0.0, amg_comm=0.0)
        return out
    g = ghosts(n, dim)
    lg = math.log2(p)
    lv = levels(n_total)
    out["ghosts"] = c["a_g"] * g
    out["halo"] = k["k_x"] * (k["m"] * alpha + beta * k["B"] * g)
    out["reduce"] = k["k_r"] * alpha * lg
    out["amg_comm"] = (c["its"] * (AMG["k_i"] * alpha * lg + 2 * lv * AMG["k_l"] * k["m"] * alpha)
                       + lv * (AMG["k_s"] * k["m"] * alpha + 3 * alpha * lg))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv")
    ap.add_argument("--cores", type=int, default=2)
    ap.add_argument("--alpha", type=float, default=2e-6, help="latency per message [s]")
    ap.add_argument("--beta", type=float, default=1e-10, help="seconds per byte (1/bandwidth)")
    ap.add_argument("--out", default="scaling_model.png")
    a = ap.parse_args()
    runs = fastest_runs(a.csv)
    dims = sorted({d for d, _, _ in runs})
    consts = {d: fit(runs, d) for d in dims}

    print("## Fitted on the 1-rank runs (fastest of the repeats)\n")
    print("| D | a_c (us/particle) | e_c (ms) | a_a (us/particle) | e_a (ms) | a_g (us/ghost) "
          "| PPE its |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for d in dims:
        c = consts[d]
        print(f"| {d} | {1e6 * c['a_c']:.2f} | {1e3 * c['e_c']:.1f} | {1e6 * c['a_a']:.2f} | "
              f"{1e3 * c['e_a']:.1f} | {1e6 * c['a_g']:.2f} | {c['its']:.1f} |")

    print(f"\n## Measured against the model (alpha {a.alpha:g} s, beta {a.beta:g} s/byte; "
          f"more ranks than {a.cores} cores: model times P / {a.cores})\n")
    print("| D | ranks | particles | measured s/step | model s/step | measured / model |")
    print("| --- | --- | --- | --- | --- | --- |")
    for (d, p, n), r in sorted(runs.items()):
        t = sum(model(consts[d], d, n, p, a.alpha, a.beta).values()) * max(1.0, p / a.cores)
        m = float(r["seconds_per_step"])
        print(f"| {d} | {p} | {n} | {m:.4f} | {t:.4f} | {m / t:.2f} |")

    big_p = [64, 128, 256, 512, 1024]
    curves = defaultdict(list)
    for label, alpha in (("", a.alpha), (" (5x latency)", 5 * a.alpha)):
        print(f"\n## Predictions{label}: one core per rank, alpha {alpha:g} s\n")
        print("| D | scaling | particles | ranks | per rank | s/step | compute + AMG local "
              "| ghosts + halo | reductions + AMG comm | efficiency |")
        print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
        for d in dims:
            c = consts[d]
            cases = [("weak", q * p, p, q) for q in (1e5, 2e4) for p in big_p]
            cases += [("strong", n, p, n) for n in (1e6, 1e7) for p in big_p]
            for kind, n_total, p, size in cases:
                m = model(c, d, n_total, p, alpha, a.beta)
                t = sum(m.values())
                if kind == "weak":
                    eff = sum(model(c, d, size, 1, alpha, a.beta).values()) / t
                else:
                    t64 = sum(model(c, d, n_total, 64, alpha, a.beta).values())
                    eff = 64 * t64 / (p * t)
                curves[(d, kind, size, label)].append((p, eff))
                print(f"| {d} | {kind} | {n_total:.3g} | {p} | {n_total / p:.3g} | {t:.4g} | "
                      f"{m['compute'] + m['amg']:.3g} | {m['ghosts'] + m['halo']:.3g} | "
                      f"{m['reduce'] + m['amg_comm']:.3g} | {eff:.2f} |")
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    for (d, kind, size, label), pts in curves.items():
        axis = ax[0] if kind == "weak" else ax[1]
        lab = f"{d}D, {size:.0e} " + ("per rank" if kind == "weak" else "total") + label
        axis.plot([p for p, _ in pts], [e for _, e in pts], marker="o" if d == 2 else "s",
                  linestyle="-" if not label else ":", label=lab)
    ax[0].set_title("model: weak-scaling efficiency t(1) / t(P)")
    ax[1].set_title("model: strong-scaling efficiency against 64 ranks")
    for axis in ax:
        axis.set_xscale("log", base=2)
        axis.set_xlabel("ranks")
        axis.set_ylim(0, 1.1)
        axis.grid(True, alpha=0.3)
        axis.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)


if __name__ == "__main__":
    main()
