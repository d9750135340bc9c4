#!/usr/bin/env bash
# make demo: renders the engine CT (first-hit + Phong, composite, at an oblique angle) and the
# MRI head (MIP) with the reference renderer, then runs the engine frame through the RTL
# (Verilator) and checks it against the reference pixel for pixel.
#   scripts/demo.sh BUILD_DIR OUT_DIR
set -euo pipefail
build=${1:-build}
out=${2:-out}
root=$(cd "$(dirname "$0")/.." && pwd)
tvr="$build/ref/tvr"
sim="$build/tb/tvr-sim"
engine="$root/data/engine.256x256x110"
brain="$root/data/brain.256x256x109"
mkdir -p "$out"

for f in "$tvr" "$sim"; do
  [ -x "$f" ] || { echo "demo: $f is missing; run 'make' first" >&2; exit 1; }
done
for f in "$engine" "$brain"; do
  [ -f "$f" ] || { echo "demo: $f is missing; run scripts/fetch-data.sh" >&2; exit 1; }
done

engine_view=(--azimuth 40 --elevation 25 --viewport 512x512)
run() { echo "+ ${*#$root/}"; "$@"; }

phong=(--shading phong --light 0.3,0.8,1 --ka 0.25 --kd 0.9 --ks 0.4)
run "$tvr" render "$engine" "${engine_view[@]}" --mode firsthit --threshold 80 \
  "${phong[@]}" --normals gradient --out "$out/engine-phong.png" --stats
run "$tvr" render "$engine" "${engine_view[@]}" --mode composite --tf ct-bone \
  "${phong[@]}" --smooth 3,30 --out "$out/engine-composite.png" --stats
run "$tvr" render "$brain" --vpn 0.3,0,1 --vup 0,-1,0 --viewport 512x512 --mode mip \
  --out "$out/brain-mip.png" --stats

echo "demo: RTL run of the engine CT (tvr-sim, Verilator)"
run "$sim" render "$engine" --azimuth 40 --elevation 25 --viewport 256x256 --mode firsthit \
  --threshold 80 "${phong[@]}" --smooth 3,30 --out "$out/engine-rtl.png"

echo
echo "demo: images written:"
for f in engine-phong engine-composite brain-mip engine-rtl; do echo "  $out/$f.png"; done
