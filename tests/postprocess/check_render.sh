#!/bin/sh
# postprocess/render.py under pvpython (xvfb-run when there is no display) on a short run of the
# floating box with particle files: the last output, one PNG per output with --every, fluid and
# body only; ParaView's three XDMF readers load the same fields (xdmf_readers.py); a missing
# field or index is an error naming it (status 1). Skipped (status 77) when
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
if [ -z "${DISPLAY:-}" ]; then
  # One X server for the whole script: xvfb-run calls in quick succession can reach a server
  # that is still shutting down ("bad X server connection").
  command -v xvfb-run >/dev/null 2>&1 || { echo "SKIP: no display and no xvfb-run for pvpython"; exit 77; }
  exec xvfb-run -a -s "-screen 0 1280x1024x24" sh "$0" "$@"
fi
# pvpython aborts now and then with "bad X server connection" when its XOpenDisplay gets no answer
# (seen under load with Xvfb); such a run is tried again, twice at most.
pv() {
  for try in 1 2 3; do
    pvpython "$@" && return 0
    status=$?
    grep -q "bad X server connection" err.txt || return $status
    echo "check_render: pvpython found no X server (try $try), again" >&2
  done
  return $status
}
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
pv "$render" run >out.txt 2>err.txt || fail "render.py run exited $?: $(cat err.txt)"
png run/render.png
grep -q "t = 0.01 s" out.txt || fail "not the last output: $(cat out.txt)"
pv "$render" run --field velocity --kind fluid body --every --png v.png >out.txt 2>err.txt ||
  fail "render.py --every exited $?: $(cat err.txt)"
for i in 0000 0001 0002; do png "v_$i.png"; done
[ -e v_0003.png ] && fail "more PNGs than outputs"
pv "$render" run --time 0.004 --png near.png >out.txt 2>err.txt || fail "render.py --time: $(cat err.txt)"
png near.png
grep -q "t = 0.005 s" out.txt || fail "--time 0.004 did not take the output at 0.005 s: $(cat out.txt)"
# Every XDMF reader of ParaView sees the same particles and fields.
pv "$src/tests/postprocess/xdmf_readers.py" "$dir/run/particles.xmf" >out.txt 2>err.txt ||
  fail "the XDMF readers differ: $(cat out.txt err.txt)"
# bad MESSAGE ARGS...: status 1 and MESSAGE on stderr
bad() {
  message=$1
  shift
  pv "$render" "$@" >out.txt 2>err.txt
  status=$?
  [ "$status" -eq 1 ] || fail "render.py $* exited $status, not 1: $(cat err.txt)"
  grep -qF -e "$message" err.txt || fail "render.py $* did not say \"$message\": $(cat err.txt)"
  return 0
}
bad "has no field 'nosuch'" run --field nosuch
bad "nowhere/particles.xmf does not exist" nowhere
echo PASS
