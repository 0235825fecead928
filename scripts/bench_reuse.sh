#!/usr/bin/env bash
# The cost and gain of reusing the PPE preconditioner (pressure.amg_reuse_steps,
# docs/performance.md): the default 2D dam break run to its end at reuse 1, 5 and 20, then a table
# of the front at 0.1 s intervals, PPE iterations, preconditioner setups and the PPE wall times.
#
#   bash scripts/bench_reuse.sh [--ranks P] [--reuse "1 5 20"] [--out DIR] [-- --set KEY=VALUE...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
ranks=1 reuse="1 5 20" out=out/bench_reuse
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --ranks) ranks=$2; shift 2 ;;
    --reuse) reuse=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    *) echo "bench_reuse.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
build=${BUILD_DIR:-build}
if [ "$(id -u)" -eq 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
export OMPI_MCA_rmaps_base_oversubscribe=1
dirs=()
for k in $reuse; do
  echo "bench_reuse.sh: reuse $k, $(uptime)" >&2
  mpiexec -n "$ranks" "$build/bin/sisph" run inputs/dambreak_2d.yaml --out "$out/reuse_$k" \
    --set output.particles=false --set output.progress_interval=1e9 \
    --set pressure.amg_reuse_steps="$k" "${extra[@]}" >/dev/null
  echo "load after: $(uptime)" >"$out/reuse_$k/load.txt"
  dirs+=("$out/reuse_$k")
done
python=${PYTHON:-}
if [ -z "$python" ]; then
  if [ -x .venv/bin/python ]; then python=.venv/bin/python; else python=python3; fi
fi
"$python" - "${dirs[@]}" <<'EOF'
import csv, json, sys

rows = []
for d in sys.argv[1:]:
    s = json.load(open(f"{d}/summary.json"))
    with open(f"{d}/probes.csv") as f:
        pr = list(csv.DictReader(f))
    front = []
    for t in (0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8):
        r = min(pr, key=lambda r: abs(float(r["time"]) - t))
        front.append(float(r["front"]))
    ph = s["seconds_per_phase"]
    rows.append((d.rsplit("_", 1)[1], s["steps"], s["ppe"]["iterations_mean"],
                 s["ppe"]["iterations_max"], s["ppe"]["preconditioner_setups"],
                 ph["ppe_setup"], ph["ppe_solve"], s["wall_time"], front,
                 open(f"{d}/load.txt").read().split("average:")[1].strip()))
print("| reuse | steps | PPE its mean / max | setups | PPE setup s | PPE solve s | wall s "
      "| front at 0.1, 0.2, ..., 0.8 s (m) | load avg after |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
for k, n, im, ix, su, ps, pv, w, fr, ld in rows:
    print(f"| {k} | {n} | {im:.1f} / {ix} | {su} | {ps:.1f} | {pv:.1f} | {w:.1f} | "
          + ", ".join(f"{x:.3f}" for x in fr) + f" | {ld} |")
EOF
