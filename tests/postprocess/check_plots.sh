#!/bin/sh
# Every plotting script of postprocess/ on the outputs of short runs (a floating box twice, a dam
# break, two sisph_bench sizes): each writes its PNG. Then the clear-error case of every script:
# a missing column or file ends it with status 1 and a message naming it, without a traceback.
# Skipped (status 77) when PYTHON lacks numpy or matplotlib (scripts/setup.sh makes .venv).
# speed_accuracy.py, which runs its own study, is checked for its error only.
# usage: check_plots.sh SISPH SISPH_BENCH PYTHON SOURCE_DIR DIR
set -u
sisph=$1 bench=$2 py=$3 src=$4 dir=$5
pp=$src/postprocess
fail() {
  echo "FAIL: $*" >&2
  exit 1
}
if ! "$py" -c "import numpy, matplotlib" 2>/dev/null; then
  echo "SKIP: $py has no numpy or matplotlib (run scripts/setup.sh for .venv)"
  exit 77
fi
rm -rf "$dir"
mkdir -p "$dir"
cd "$dir" || exit 1
run() {  # run OUT SCENE OVERRIDES...
  out=$1 scene=$2
  shift 2
  sets=""
  for s in "$@"; do sets="$sets --set $s"; done
  # shellcheck disable=SC2086
  "$sisph" run "$src/inputs/$scene" --out "$out" --set output.particles=false $sets \
    >"$out.log" 2>&1 || fail "sisph run $scene: $(cat "$out.log")"
}
run box_a floating_box_2d.yaml time.end=0.01 particles.spacing=0.015
run box_b floating_box_2d.yaml time.end=0.005 particles.spacing=0.015
run dam dambreak_2d.yaml time.end=0.01 particles.spacing=0.05
for n in 1500 3000; do
  "$bench" "$src/inputs/dambreak_2d.yaml" --particles $n --steps 2 --csv bench.csv 2>bench.log ||
    fail "sisph_bench: $(cat bench.log)"
done
# ok NAME PNG COMMAND...: status 0 and a non-empty PNG
ok() {
  png=$1
  shift
  "$py" "$@" >out.txt 2>err.txt || fail "'$*' exited $?: $(cat err.txt)"
  [ -s "$png" ] || fail "'$*' wrote no $png: $(cat out.txt err.txt)"
  head -c 8 "$png" | grep -q PNG || fail "$png is no PNG"
}
ok box_a/bodies.png "$pp/plot_bodies.py" box_a
ok both_bodies.png "$pp/plot_bodies.py" box_a=coarse box_b/bodies.csv=short --body 0 --png both_bodies.png
ok box_a/probes.png "$pp/plot_probes.py" box_a
ok both_probes.png "$pp/plot_probes.py" box_a=a box_b=b --png both_probes.png
ok probes_left.png "$pp/plot_probes.py" box_a box_b --columns surface_left --png probes_left.png
ok dam/dambreak_front.png "$pp/plot_dambreak.py" dam
ok falling.png "$pp/plot_falling_block.py" box_a=box --png falling.png
ok bench.png "$pp/plot_bench.py" bench.csv --out bench.png
ok model.png "$pp/scaling_model.py" bench.csv --out model.png
printf 'angle_deg,et_model\n10,0.8\n40,0.5\n70,0.3\n' >model.csv
ok oblique.png "$pp/plot_oblique_impact.py" model.csv --png oblique.png

# bad MESSAGE COMMAND...: status 1, MESSAGE on stderr, no traceback
bad() {
  message=$1
  shift
  "$py" "$@" >out.txt 2>err.txt
  status=$?
  [ "$status" -eq 1 ] || fail "'$*' exited $status, not 1: $(cat err.txt)"
  grep -qF -e "$message" err.txt || fail "'$*' did not say \"$message\": $(cat err.txt)"
  grep -q Traceback err.txt && fail "'$*' ended in a traceback: $(cat err.txt)"
  return 0
}
mkdir -p empty
printf 'time,q\n0,1\n' >thin.csv
bad "has no column 'front'" "$pp/plot_dambreak.py" box_a
bad "has no column 'nosuch'" "$pp/plot_probes.py" box_a dam --columns nosuch
bad "has no column 'surface_left'" "$pp/plot_probes.py" box_a dam --columns surface_left
bad "empty/bodies.csv does not exist" "$pp/plot_bodies.py" empty
bad "has no column 'body', 'angle_deg'" "$pp/plot_bodies.py" thin.csv
bad "has no body 7" "$pp/plot_bodies.py" box_a --body 7
bad "has no column 'y'" "$pp/plot_falling_block.py" thin.csv
bad "has no column 'angle_deg', 'et_model'" "$pp/plot_oblique_impact.py" thin.csv
bad "has no column 'dim'" "$pp/plot_bench.py" thin.csv
bad "has no column 'dim'" "$pp/scaling_model.py" thin.csv
bad "has no column 'front'" -c "import sys; sys.path.insert(0, '$pp'); import speed_accuracy; speed_accuracy.dambreak_error('box_a')"
echo PASS
