#!/usr/bin/env bash
# view_screenshot.sh: `tvr view --screenshot` under Xvfb shows what `tvr render` (or `tvr slice`)
# writes for the same view. For each case the viewer turns through --frames views by --turn
# degrees; this script works out the last view itself (start + (frames-1) * turn) and has `tvr`
# render it; the window's pixels at the image's place must equal that image (scaled by the
# window's --scale), the image must not be blank, the panel beside it must hold drawn text, and
# the first view's image must differ (the view did turn).
#   tests/viewer/view_screenshot.sh TVR TVR_VIEW DATA_DIR WORK_DIR [--rtl]
set -euo pipefail
tvr=$1 view=$2 data=$3 work=$4 rtl=${5:-}
mkdir -p "$work"
[ -x "$view" ] || { echo "view_screenshot: $view is not built"; exit 1; }   # `tvr view` runs it
command -v xvfb-run > /dev/null || { echo "view_screenshot: xvfb-run missing (scripts/setup-deps.sh installs xvfb)"; exit 1; }
engine="$data/engine.256x256x110"
brain="$data/brain.256x256x109"
for f in "$engine" "$brain"; do [ -f "$f" ] || { echo "view_screenshot: $f missing (scripts/fetch-data.sh)"; exit 1; }; done
py=/usr/bin/python3
[ -x "$py" ] || py=python3

check() {  # name scale az0 frames turn command-after-`tvr` (a render, or a slice with no turn)...
  local name=$1 scale=$2 az0=$3 frames=$4 turn=$5; shift 5
  local cmd=("$@")
  local last first
  last=$("$py" -c "print(repr($az0 + ($frames - 1) * $turn))")
  local shot="$work/$name-view.png" ref="$work/$name-tvr.png" first_ref="$work/$name-tvr-first.png"
  local view_args=("${cmd[@]:1}") angle=()
  if [ "${cmd[0]}" = render ]; then
    angle=(--azimuth "$az0")
    "$tvr" "${cmd[@]}" --azimuth "$last" --out "$ref" > /dev/null
    "$tvr" "${cmd[@]}" --azimuth "$az0" --out "$first_ref" > /dev/null
  else
    "$tvr" "${cmd[@]}" --out "$ref" > /dev/null
    first_ref=""
  fi
  local extra=()
  [ -n "$rtl" ] && extra=(--rtl)
  xvfb-run -a -s "-screen 0 1280x1024x24" "$tvr" view "${view_args[@]}" "${angle[@]}" "${extra[@]}" --scale "$scale" \
    --screenshot "$shot" --frames "$frames" --turn "$turn" > "$work/$name.log" 2>&1 ||
    { cat "$work/$name.log"; echo "view_screenshot: FAIL: $name: tvr view exited $?"; exit 1; }
  "$py" - "$shot" "$ref" "$scale" "$name" "$first_ref" <<'PY'
import sys
import numpy as np
from PIL import Image
shot_path, ref_path, scale, name, first_path = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4], sys.argv[5]
shot = np.asarray(Image.open(shot_path).convert("RGB")).astype(int)
def rgb(path):
    im = Image.open(path)
    if im.mode in ("L", "I;16"): im = im.convert("L").convert("RGB")
    else: im = im.convert("RGBA") if im.mode != "RGB" else im
    a = np.asarray(im)[..., :3]            # composite: its colour bytes, as the viewer shows them
    return a.astype(int)
ref = rgb(ref_path)
h, w = ref.shape[:2]
big = ref.repeat(scale, axis=0).repeat(scale, axis=1)
region = shot[: h * scale, : w * scale]
bad = np.argwhere((region != big).any(axis=2))
fail = []
if region.shape != big.shape: fail.append("window %s too small for the image %s" % (shot.shape, big.shape))
elif len(bad): fail.append("%d pixels differ from tvr's image, first at (x, y) = (%d, %d): %s vs %s"
                           % (len(bad), bad[0][1], bad[0][0], region[tuple(bad[0])], big[tuple(bad[0])]))
lit = (ref.max(axis=2) > 16).mean()
if lit < 0.05: fail.append("tvr's image is nearly blank (%.1f %% lit): not a useful case" % (100 * lit))
panel = shot[:, w * scale + 8:]
if panel.size == 0 or len(np.unique(panel.reshape(-1, 3), axis=0)) < 8: fail.append("no panel drawn beside the image")
if first_path:
    first = rgb(first_path)
    if (first == ref).all(): fail.append("the first and the last view are the same image: the case proves no turn")
print("view_screenshot: %s: %s (%dx%d image, scale %d, %.0f %% lit)" % (name, "FAIL: " + "; ".join(fail) if fail else "PASS", w, h, scale, 100 * lit))
sys.exit(1 if fail else 0)
PY
}

if [ -n "$rtl" ]; then
  # Through the Verilated core: a small volume and viewport, scaled 2x in the window.
  check engine-rtl 2 30 2 20 render "$engine" --downsample 2 --viewport 128x128 --elevation 20 --mode firsthit \
    --threshold 80 --shading phong
  grep -q 'RTL frame [0-9]* cycles, equal to the reference' "$work/engine-rtl.log" || { cat "$work/engine-rtl.log"; exit 1; }
  echo "view_screenshot: all passed (--rtl)"
  exit 0
fi
check engine-phong 1 30 3 15 render "$engine" --elevation 20 --mode firsthit --threshold 80 --shading phong
check engine-composite 1 -40 2 25 render "$engine" --elevation 10 --mode composite --tf ct-bone
# The quality options pass through (each mode's own, and a switch that takes no value).
check engine-subvoxel 1 30 2 15 render "$engine" --viewport 128x128 --elevation 20 --mode firsthit --threshold 80 \
  --hit subvoxel --shading phong --normals sobel --material white
check engine-uncorrected 1 -40 2 25 render "$engine" --viewport 128x128 --elevation 10 --mode composite --tf ct-bone \
  --no-opacity-correction
check brain-mip 2 60 4 10 render "$brain" --viewport 200x160 --elevation 0 --vup 0,-1,0 --mode mip
check brain-slice 1 0 1 0 slice "$brain" --preset sagittal --position 0.4
echo "view_screenshot: all passed"
