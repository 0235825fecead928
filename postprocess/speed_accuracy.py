#!/usr/bin/env python3
"""The speed-accuracy study of issue 5 (docs/performance.md, "Speed against accuracy").

Runs the 2D dam break (inputs/dambreak_2d.yaml to t = 0.7 s) and the 2D hydrostatic tank
(inputs/hydrostatic_2d.yaml to t = 2 s) over resolution, PPE tolerance, relaxation coefficient
alpha, time step and kernel, one parameter at a time from the scene's defaults, and measures

  dam break:   the largest relative error of the surge front against Martin & Moyce (1952),
               martin_moyce_1952_front_n2.csv, for T = t sqrt(2 g / a) in [1, 3], after the best
               shift in T in [0, 0.5] (the release; the same measure as tests/validation's
               DamBreak test);
  hydrostatic: the largest error of the time-averaged probe pressures (t in [1, 2] s) against
               rho g (H_s - z), H_s the averaged height probe, relative to rho g H;

against the wall time of the run (summary.json). It writes OUT/speed_accuracy.csv, OUT/table.md
(one row per run, the Pareto-optimal runs marked) and OUT/speed_accuracy.png.

usage: speed_accuracy.py [--ranks P] [--out DIR] [--only REGEX] [--rerun] [--build DIR]
A case that has run (OUT/<case>.status holds its exit status) is not run again unless --rerun is
given; a run that stops (a guard, a PPE that diverges) is reported as stopped, with when.
"""
import argparse
import csv
import json
import math
import os
import re
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_dambreak import read_table  # noqa: E402
from sisph_csv import csv_path, read_columns  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, ".."))
DATA = os.path.join(ROOT, "tests", "validation", "data")

DAMBREAK = "inputs/dambreak_2d.yaml"
HYDROSTATIC = "inputs/hydrostatic_2d.yaml"
COMMON = ["output.particles=false", "output.progress_interval=1e9"]
DB_END = 0.7
HS_END, HS_AVERAGE_FROM = 2.0, 1.0

# (study, case name, parameter, value shown, overrides). The first case of each study is the
# scene as shipped; every other case changes one thing.
CASES = [
    ("dambreak", "db_default", "default", "d0 2 cm", []),
    ("dambreak", "db_d0_4cm", "resolution", "d0 4 cm", ["particles.spacing=0.04"]),
    ("dambreak", "db_d0_1cm", "resolution", "d0 1 cm", ["particles.spacing=0.01"]),
    ("dambreak", "db_rtol_1e-8", "PPE rtol", "1e-8", ["pressure.rtol=1e-8"]),
    ("dambreak", "db_rtol_1e-5", "PPE rtol", "1e-5", ["pressure.rtol=1e-5"]),
    ("dambreak", "db_rtol_1e-4", "PPE rtol", "1e-4", ["pressure.rtol=1e-4"]),
    ("dambreak", "db_alpha_0", "alpha", "0", ["pressure.alpha=0"]),
    ("dambreak", "db_alpha_0.1", "alpha", "0.1", ["pressure.alpha=0.1"]),
    ("dambreak", "db_cfl_0.1", "CFL", "0.1", ["time.cfl=0.1"]),
    ("dambreak", "db_cfl_0.4", "CFL", "0.4", ["time.cfl=0.4"]),
    ("dambreak", "db_cfl_0.5", "CFL", "0.5", ["time.cfl=0.5"]),
    ("dambreak", "db_cubic", "kernel", "cubic spline", ["particles.kernel=cubic_spline"]),
    ("dambreak", "db_gmres", "Krylov method", "GMRES", ["pressure.ksp_type=gmres"]),
    ("dambreak", "db_fb", "AMG smoother", "forward-backward", ["pressure.smoother=forward_backward"]),
    ("dambreak", "db_reuse_5", "AMG kept", "5 steps, GMRES, f-b", ["pressure.ksp_type=gmres",
                                                                  "pressure.smoother=forward_backward",
                                                                  "pressure.amg_reuse_steps=5"]),
    ("dambreak", "db_reuse_5_rtol_1e-5", "AMG kept", "5 steps, GMRES, f-b, rtol 1e-5",
     ["pressure.ksp_type=gmres", "pressure.smoother=forward_backward",
      "pressure.amg_reuse_steps=5", "pressure.rtol=1e-5"]),
    ("hydrostatic", "hs_default", "default", "d0 1 cm", []),
    ("hydrostatic", "hs_d0_2cm", "resolution", "d0 2 cm", ["particles.spacing=0.02",
                                                           "domain.min=[-0.1,-0.1]", "domain.max=[0.5,0.6]"]),
    ("hydrostatic", "hs_d0_5mm", "resolution", "d0 5 mm", ["particles.spacing=0.005",
                                                           "time.dt=2.5e-4"]),
    ("hydrostatic", "hs_rtol_1e-6", "PPE rtol", "1e-6", ["pressure.rtol=1e-6"]),
    ("hydrostatic", "hs_rtol_1e-5", "PPE rtol", "1e-5", ["pressure.rtol=1e-5"]),
    ("hydrostatic", "hs_rtol_1e-4", "PPE rtol", "1e-4", ["pressure.rtol=1e-4"]),
    ("hydrostatic", "hs_alpha_0", "alpha", "0", ["pressure.alpha=0"]),
    ("hydrostatic", "hs_alpha_0.1", "alpha", "0.1", ["pressure.alpha=0.1"]),
    ("hydrostatic", "hs_dt_1e-3", "dt", "1 ms", ["time.dt=1e-3"]),
    ("hydrostatic", "hs_dt_2.5e-4", "dt", "0.25 ms", ["time.dt=2.5e-4"]),
    ("hydrostatic", "hs_cubic", "kernel", "cubic spline", ["particles.kernel=cubic_spline"]),
    ("hydrostatic", "hs_gmres", "Krylov method", "GMRES", ["pressure.ksp_type=gmres"]),
    ("hydrostatic", "hs_fb", "AMG smoother", "forward-backward", ["pressure.smoother=forward_backward"]),
    ("hydrostatic", "hs_reuse_5", "AMG kept", "5 steps, GMRES, f-b", ["pressure.ksp_type=gmres",
                                                                     "pressure.smoother=forward_backward",
                                                                     "pressure.amg_reuse_steps=5"]),
    ("hydrostatic", "hs_reuse_5_rtol_1e-5", "AMG kept", "5 steps, GMRES, f-b, rtol 1e-5",
     ["pressure.ksp_type=gmres", "pressure.smoother=forward_backward",
      "pressure.amg_reuse_steps=5", "pressure.rtol=1e-5"]),
]


def read_probes(run_dir, required):
    return read_columns(csv_path(run_dir, "probes.csv"), required)


def dambreak_error(run_dir, a=1.0, g=9.81):
    """Largest relative front error against Martin & Moyce for T in [1, 3], best shift."""
    pr = read_probes(run_dir, ["time", "front"])
    t, front = pr["time"], pr["front"]
    mm = read_table(os.path.join(DATA, "martin_moyce_1952_front_n2.csv"))
    mm = mm[(mm[:, 0] >= 1.0) & (mm[:, 0] <= 3.0)]
    tscale = math.sqrt(2 * g / a)
    best = math.inf
    for s in np.arange(0.0, 0.5 + 1e-9, 0.01):
        z = np.interp((mm[:, 0] - s) / tscale, t, front) / a
        best = min(best, float(np.max(np.abs(z - mm[:, 1]) / mm[:, 1])))
    return best, float(np.interp(0.3, t, front) - a)


def hydrostatic_error(run_dir, rho=1000.0, g=9.81, depth=0.4):
    """Largest |<p> - rho g (H_s - z)| / (rho g H) over the probes, averaged over t >= 1 s."""
    pr = read_probes(run_dir, ["time", "surface"])
    sel = pr["time"] >= HS_AVERAGE_FROM - 1e-12
    hs = float(np.mean(pr["surface"][sel]))
    worst = 0.0
    for name, col in pr.items():
        m = re.fullmatch(r"p_z([0-9.]+)", name)
        if not m:
            continue
        z = float(m.group(1))
        err = abs(float(np.mean(col[sel])) - rho * g * (hs - z)) / (rho * g * depth)
        worst = max(worst, err)
    return worst, hs


def run_case(args, name, scene, overrides):
    out = os.path.join(args.out, name)
    status = os.path.join(args.out, name + ".status")
    if os.path.exists(status) and not args.rerun:
        return out
    end = DB_END if scene == DAMBREAK else HS_END
    cmd = ["mpiexec", "-n", str(args.ranks), os.path.join(args.build, "bin", "sisph"), "run",
           scene, "--out", out]
    for o in COMMON + [f"time.end={end}"] + overrides:
        cmd += ["--set", o]
    print("speed_accuracy.py: " + " ".join(cmd), file=sys.stderr, flush=True)
    env = dict(os.environ, OMPI_MCA_rmaps_base_oversubscribe="1")
    if os.geteuid() == 0:
        env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    with open(os.path.join(args.out, name + ".log"), "w") as log:
        rc = subprocess.call(cmd, cwd=ROOT, stdout=log, stderr=subprocess.STDOUT, env=env)
    with open(status, "w") as f:
        f.write(f"{rc}\n")
    if rc != 0:
        print(f"speed_accuracy.py: {name} stopped with exit status {rc} (see {name}.log)",
              file=sys.stderr)
    return out


def pareto(points):
    """Indices of the points (cost, error) that no other point beats in both."""
    keep = []
    for i, (c, e) in enumerate(points):
        if not any((c2 <= c and e2 <= e) and (c2 < c or e2 < e)
                   for j, (c2, e2) in enumerate(points) if j != i):
            keep.append(i)
    return keep


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--ranks", type=int, default=1)
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "speed_accuracy"))
    ap.add_argument("--only", default="", help="run only the cases whose name matches")
    ap.add_argument("--rerun", action="store_true")
    ap.add_argument("--build", default=os.path.join(ROOT, os.environ.get("BUILD_DIR", "build")))
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    rows = []
    for study, name, param, shown, ov in CASES:
        if args.only and not re.search(args.only, name):
            continue
        scene = DAMBREAK if study == "dambreak" else HYDROSTATIC
        out = run_case(args, name, scene, ov)
        summary = os.path.join(out, "summary.json")
        if not os.path.exists(summary):
            # A run that stops (a guard, a PPE that diverges) writes no summary; its log says when.
            when = ""
            log = os.path.join(args.out, name + ".log")
            if os.path.exists(log):
                m = re.search(r"run stopped.*?in step (\d+) \(t = ([0-9.e+-]+) s",
                              open(log).read())
                if m:
                    when = f"step {m.group(1)}, t = {float(m.group(2)):.3f} s"
            rows.append(dict(study=study, case=name, parameter=param, value=shown, stopped=1,
                             extra=when))
            continue
        s = json.load(open(summary))
        if study == "dambreak":
            err, extra = dambreak_error(out)
        else:
            err, extra = hydrostatic_error(out)
        rows.append(dict(study=study, case=name, parameter=param, value=shown, stopped=0,
                         particles=s["particles"]["total"], steps=s["steps"],
                         wall_s=s["wall_time"], ppe_its=s["ppe"]["iterations_mean"],
                         error=err, extra=extra))
    fields = ["study", "case", "parameter", "value", "stopped", "particles", "steps", "wall_s",
              "ppe_its", "error", "extra", "pareto"]
    for study in ("dambreak", "hydrostatic"):
        done = [r for r in rows if r["study"] == study and not r["stopped"]]
        # Errors equal to 0.01 % are a tie: the cheaper run is the better one.
        for i in pareto([(r["wall_s"], round(r["error"], 4)) for r in done]):
            done[i]["pareto"] = 1
    with open(os.path.join(args.out, "speed_accuracy.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in fields})
    lines = []
    for study, what, extra in (("dambreak", "front error vs Martin & Moyce, T in [1, 3]",
                                "front - a at 0.3 s (m)"),
                               ("hydrostatic", "probe error / (rho g H)", "H_s (m)")):
        lines += [f"### {study}: {what}", "",
                  f"| parameter | value | particles | steps | wall s | PPE its | error | {extra} "
                  "| Pareto |", "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
        for r in rows:
            if r["study"] != study:
                continue
            if r["stopped"]:
                lines.append(f"| {r['parameter']} | {r['value']} | | | | | stopped "
                             f"({r.get('extra', '')}) | | |")
                continue
            lines.append(f"| {r['parameter']} | {r['value']} | {r['particles']} | {r['steps']} "
                         f"| {r['wall_s']:.1f} | {r['ppe_its']:.1f} | {100 * r['error']:.2f} % "
                         f"| {r['extra']:.4f} | {'yes' if r.get('pareto') else ''} |")
        lines.append("")
    with open(os.path.join(args.out, "table.md"), "w") as f:
        f.write("\n".join(lines))
    print("\n".join(lines))

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    for ax, study, ylabel in ((axes[0], "dambreak", "front error vs Martin & Moyce (%)"),
                              (axes[1], "hydrostatic", "probe pressure error / rho g H (%)")):
        done = [r for r in rows if r["study"] == study and not r["stopped"]]
        if not done:
            continue
        for r in done:
            ax.plot(r["wall_s"], 100 * r["error"], "o",
                    color="C3" if r.get("pareto") else "C0")
            ax.annotate(f"{r['parameter']} {r['value']}", (r["wall_s"], 100 * r["error"]),
                        fontsize=7, xytext=(3, 3), textcoords="offset points")
        front = sorted((r for r in done if r.get("pareto")), key=lambda r: r["wall_s"])
        ax.plot([r["wall_s"] for r in front], [100 * r["error"] for r in front], "-",
                color="C3", label="Pareto front")
        ax.set_xscale("log")
        ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        ax.set_xlabel("wall time (s)")
        ax.set_ylabel(ylabel)
        ax.set_title(study)
        ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "speed_accuracy.png"), dpi=120)


if __name__ == "__main__":
    main()
