#!/bin/sh
# postprocess/render.py under pvpython (xvfb-run when there is no display) on a short run of the
# floating box with particle files: the last output, one PNG per output with --every, fluid and
# body only; a missing field or index is an error naming it (status 1). Skipped (status 77) when
# pvpython is absent (scripts/setup.sh --with-paraview installs it) or there is no display and
# no xvfb-run.
# usage: check_render.sh SISPH SOURCE_DIR DIR
set -u
sisph=$1 src=$2 dir=$3
fail() {
  echo "FAIL: $*" >&2
  exit 1
}
if ! command -v pvpython >/dev/null 2>&1; then
  echo "SKIP: no pvpython (scripts/setup.sh --with-paraview installs ParaView)"
  exit 77
fi
if [ -n "${DISPLAY:-}" ]; then
  pv="pvpython"
elif command -v xvfb-run >/dev/null 2>&1; then
  pv="xvfb-run -a pvpython"
else
  echo "SKIP: no display and no xvfb-run for pvpython"
  exit 77
fi
render="$src/postprocess/render.py"
rm -rf "$dir"
mkdir -p "$dir"
cd "$dir" || exit 1
"$sisph" run "$src/inputs/floating_box_2d.yaml" --out run --set time.end=0.01 \
  --set particles.spacing=0.015 --set output.interval=0.005 >run.log 2>&1 ||
  fail "sisph run: $(cat run.log)"
png() {  # png FILE: a non-empty PNG
  [ -s "$1" ] || fail "no $1: $(cat out.txt err.txt)"
  head -c 8 "$1" | grep -q PNG || fail "$1 is no PNG"
}
$pv "$render" run >out.txt 2>err.txt || fail "render.py run exited $?: $(cat err.txt)"
png run/render.png
grep -q "t = 0.01 s" out.txt || fail "not the last output: $(cat out.txt)"
$pv "$render" run --field velocity --kind fluid body --every --png v.png >out.txt 2>err.txt ||
  fail "render.py --every exited $?: $(cat err.txt)"
for i in 0000 0001 0002; do png "v_$i.png"; done
[ -e v_0003.png ] && fail "more PNGs than outputs"
$pv "$render" run --time 0.004 --png near.png >out.txt 2>err.txt || fail "render.py --time: $(cat err.txt)"
png near.png
grep -q "t = 0.005 s" out.txt || fail "--time 0.004 did not take the output at 0.005 s: $(cat out.txt)"
# bad MESSAGE ARGS...: status 1 and MESSAGE on stderr
bad() {
  message=$1
  shift
  $pv "$render" "$@" >out.txt 2>err.txt
  status=$?
  [ "$status" -eq 1 ] || fail "render.py $* exited $status, not 1: $(cat err.txt)"
  grep -qF -e "$message" err.txt || fail "render.py $* did not say \"$message\": $(cat err.txt)"
  return 0
}
bad "has no field 'nosuch'" run --field nosuch
bad "nowhere/particles.xmf does not exist" nowhere
echo PASS
