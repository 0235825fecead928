#!/bin/sh
# A shipped scene runs to its end: `sisph run` exits 0 and summary.json's simulated time reaches
# the end time asked for.
# usage: run_scene.sh SISPH "MPIEXEC ARGS" NP SCENE OUT [END]   (END: time.end, else the scene's)
set -eu
sisph=$1 mpiexec=$2 np=$3 scene=$4 out=$5 end=${6:-}
rm -rf "$out"
mkdir -p "$(dirname "$out")"
set -- --out "$out" --set output.particles=false
[ -n "$end" ] && set -- "$@" --set "time.end=$end"
# shellcheck disable=SC2086
if ! $mpiexec -n "$np" "$sisph" run "$scene" "$@" > "$out.log" 2>&1; then
  tail -20 "$out.log"
  echo "run_scene: $(basename "$scene") at $np ranks failed"
  exit 1
fi
reached=$(sed -n 's/.*"simulated_time": *\([-0-9.eE+]*\).*/\1/p' "$out/summary.json")
want=${end:-$(sed -n 's/^ *end: *\([-0-9.eE+]*\).*/\1/p; s/.*time: *{[^}]*end: *\([-0-9.eE+]*\).*/\1/p' "$out/scene.resolved.yaml" | head -1)}
if ! awk -v r="$reached" -v w="$want" 'BEGIN { exit !(r >= w * (1 - 1e-9)) }'; then
  echo "run_scene: $(basename "$scene") at $np ranks stopped at t = $reached s of $want s"
  exit 1
fi
echo "run_scene: $(basename "$scene") at $np ranks reached t = $reached s"
