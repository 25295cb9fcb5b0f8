#!/usr/bin/env bash
# The drawing module (docs/architecture.md, "The drawing module"): the poplar executable loads no OpenCV library
# (the module next to it does), the commands that draw still write their files through the module, and without
# the module poplar still plans but a command that draws fails with exit code 3, naming the module's path.
# Usage: drawing_module.sh POPLAR_BINARY DRAWING_MODULE SOURCE_DIR
set -u
poplar=$1
module=$2
src=$3
. "$(dirname "$0")/script_lib.sh"
# The garden with a battery of 5: a small MDP on which the objectives differ.
sed 's/battery: 12/battery: 5/' "$src/scenarios/garden.yaml" >"$work/small.yaml"
cp "$src/scenarios/garden.pdfa.yaml" "$work/"
scenario=$work/small.yaml

# The loader's view (ldd: every library loaded, not only the NEEDED entries); the module's own list shows that
# OpenCV would be seen.
ldd "$poplar" | grep -q libopencv && fail "poplar loads OpenCV: $(ldd "$poplar" | grep libopencv | head -3)"
ldd "$module" | grep -q libopencv_core || fail "the drawing module does not load libopencv_core"
readelf -d "$poplar" | grep NEEDED | grep -q opencv && fail "poplar has an OpenCV NEEDED entry"

# is_png FILE: the file starts with the PNG signature.
is_png() { [ "$(head -c 8 "$1" 2>/dev/null | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ]; }

"$poplar" -q plan "$scenario" --random 4 --out "$work/plan" --plot "$work/plan/front.png" >/dev/null ||
    fail "plan --plot exited with $?"
is_png "$work/plan/front.png" || fail "plan --plot wrote no PNG"
"$poplar" -q validate "$scenario" --rollouts 200 --out "$work/validation" >/dev/null || fail "validate exited with $?"
is_png "$work/validation/charts/weights-1.png" || fail "validate wrote no chart: $(ls "$work/validation/charts")"
"$poplar" -q render "$scenario" --grid 2 --size 320x180 --out "$work/sheet.png" >/dev/null ||
    fail "render --grid exited with $?"
is_png "$work/sheet.png" || fail "render --grid wrote no PNG"
"$poplar" -q render "$scenario" --size 320x180 --fps 10 --hold 0.2 --out "$work/movie.avi" --frames "$work/frames" \
    >"$work/render.txt" || fail "render exited with $?"
[ -s "$work/movie.avi" ] || fail "render wrote no video: $(cat "$work/render.txt")"
is_png "$work/frames/frame_000000.png" || fail "render --frames wrote no PNG frame"

# A copy of the executable without the module beside it.
mkdir "$work/alone"
cp "$poplar" "$work/alone/poplar"
"$work/alone/poplar" -q plan "$scenario" --out "$work/alone/plan" >/dev/null || fail "plan without the module exited with $?"
code=0
"$work/alone/poplar" -q plan "$scenario" --out "$work/alone/plan2" --plot "$work/alone/front.png" >/dev/null \
    2>"$work/alone/stderr" || code=$?
[ "$code" -eq 3 ] || fail "plan --plot without the module: exit code $code, expected 3"
grep -qF "cannot load the drawing module $work/alone/$(basename "$module")" "$work/alone/stderr" ||
    fail "the error does not name the module's path: $(cat "$work/alone/stderr")"
[ -e "$work/alone/front.png" ] || [ -e "$work/alone/plan2" ] && fail "plan --plot without the module wrote files"

[ "$failures" -eq 0 ] && echo "drawing module: all checks passed"
exit $((failures > 0))
