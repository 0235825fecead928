#!/usr/bin/env bash
# Benchmark (docs/performance.md): the 2D and 3D dam breaks (inputs/dambreak_2d.yaml,
# dambreak_3d.yaml) scaled to a series of particle counts, a fixed number of steps each, at
# several rank counts, every run repeated; one CSV row per run, then a table and a plot.
#
#   bash scripts/bench.sh [--max-particles N] [--min-particles N] [--ranks "1 2 4"] [--dims "2 3"]
#                         [--steps S] [--repeat R] [--out DIR] [-- extra sisph_bench arguments]
#
# Sizes: min-particles (10000) doubled up to max-particles (default 80000: the whole default
# bench took 13 minutes on 2 shared cores at load average 7-9; --max-particles 1300000 runs up
# to 1.28 million); the 3D series starts at 20000.
# Outputs in DIR (out/bench): bench.csv, machine.txt, bench.png, bench_table.md.
# Builds nothing: run scripts/setup.sh first (BUILD_DIR selects the build, default build).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

max=80000 min=10000 ranks="1 2 4" dims="2 3" steps=10 repeat=3 out=out/bench
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --max-particles) max=$2; shift 2 ;;
    --min-particles) min=$2; shift 2 ;;
    --ranks) ranks=$2; shift 2 ;;
    --dims) dims=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --repeat) repeat=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    *) echo "bench.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done

build=${BUILD_DIR:-build}
bench=$build/bin/sisph_bench
[ -x "$bench" ] || { echo "bench.sh: $bench not found (run scripts/setup.sh)" >&2; exit 2; }
if [ "$(id -u)" -eq 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
export OMPI_MCA_rmaps_base_oversubscribe=1

mkdir -p "$out"
csv=$out/bench.csv
{
  echo "date: $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo "git: $(git rev-parse --short HEAD 2>/dev/null || echo unknown)"
  echo "cpu: $(lscpu | sed -n 's/^Model name: *//p' | head -1)"
  echo "cores: $(nproc)"
  echo "memory: $(free -g | awk '/^Mem:/ {print $2 " GiB"}')"
  echo "uptime at start: $(uptime)"
  echo "steps: $steps, repeats: $repeat, ranks: $ranks, sizes: $min doubled up to $max"
} >"$out/machine.txt"

sizes=()
n=$min
while [ "$n" -le "$max" ]; do
  sizes+=("$n")
  n=$((n * 2))
done
# The 3D tank's three wall layers must fit in the domain's 0.2 m margin (d0 <= 0.066 m): below
# about 20 000 particles the 3D scene cannot be made.
min3d=20000

# Repeats are the outer loop, so a burst of load from elsewhere spreads over all sizes.
for r in $(seq 1 "$repeat"); do
  for d in $dims; do
    for n in "${sizes[@]}"; do
      [ "$d" = 3 ] && [ "$n" -lt "$min3d" ] && continue
      for p in $ranks; do
        mpiexec -n "$p" "$bench" "inputs/dambreak_${d}d.yaml" --particles "$n" --steps "$steps" \
          --csv "$csv" "${extra[@]}"
      done
    done
  done
  echo "bench.sh: repeat $r of $repeat done, $(uptime)" >&2
done
echo "uptime at end: $(uptime)" >>"$out/machine.txt"

python=${PYTHON:-}
if [ -z "$python" ]; then
  if [ -x .venv/bin/python ]; then python=.venv/bin/python; else python=python3; fi
fi
"$python" postprocess/plot_bench.py "$csv" --machine "$out/machine.txt" --out "$out/bench.png" \
  >"$out/bench_table.md" || echo "bench.sh: plotting failed (numpy and matplotlib needed)" >&2
echo "bench.sh: $csv, $out/bench_table.md, $out/bench.png"
