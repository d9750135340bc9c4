#!/usr/bin/env bash
# make demo: renders the engine CT (first-hit + Phong, composite, at an oblique angle, upright)
# and the MRI head (MIP, first hit + Phong, composite) with the reference renderer, then runs
# the engine frame through the RTL (Verilator) and checks it against the reference pixel for pixel. It builds what each step
# runs, in that order (configure if needed, tvr, the pictures, tvr-sim, the RTL check), and
# prints the time of each step, so the software pictures come before the Verilator build.
#   scripts/demo.sh BUILD_DIR OUT_DIR       (CMAKE_FLAGS, JOBS: as the Makefile's)
set -euo pipefail
build=${1:-build}
out=${2:-out}
root=$(cd "$(dirname "$0")/.." && pwd)
tvr="$build/ref/tvr"
sim="$build/tb/tvr-sim"
engine="$root/data/engine.256x256x110"
brain="$root/data/brain.256x256x109"
jobs=${JOBS:-$(nproc)}
mkdir -p "$out"

for f in "$engine" "$brain"; do
  [ -f "$f" ] || { echo "demo: $f is missing; run scripts/fetch-data.sh" >&2; exit 1; }
done

t_start=$(date +%s)
t_step=$t_start
step_done() {  # what
  local now; now=$(date +%s)
  echo "demo: $1: $((now - t_step)) s (since the start: $((now - t_start)) s)"
  t_step=$now
}
if [ ! -f "$build/CMakeCache.txt" ]; then
  mkdir -p "$build"
  # shellcheck disable=SC2086  # CMAKE_FLAGS is a list of flags
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release ${CMAKE_FLAGS:-} > "$build/configure.log" 2>&1 ||
    { cat "$build/configure.log"; exit 1; }
  step_done "configured $build (log $build/configure.log)"
fi
cmake --build "$build" -j "$jobs" --target tvr
step_done "built tvr"

# The engine CT's y axis points down: VUP = -y shows it as it stands, seen from above (VPN y < 0,
# azimuth 40 and elevation 25 with y mirrored), lit from above.
engine_view=(--vpn 0.58,-0.42,0.69 --vup 0,-1,0)
brain_view=(--vpn 0.3,0,1 --vup 0,-1,0)
run() { echo "+ ${*#$root/}"; "$@"; }

phong=(--shading phong --light 0.3,-0.8,1 --ka 0.25 --kd 0.9 --ks 0.4)
run "$tvr" render "$engine" "${engine_view[@]}" --viewport 512x512 --mode firsthit --threshold 80 \
  "${phong[@]}" --normals gradient --out "$out/engine-phong.png" --stats
run "$tvr" render "$engine" "${engine_view[@]}" --viewport 512x512 --mode composite --tf ct-bone \
  "${phong[@]}" --smooth 3,30 --out "$out/engine-composite.png" --stats
run "$tvr" render "$brain" "${brain_view[@]}" --viewport 512x512 --mode mip --out "$out/brain-mip.png" --stats
run "$tvr" render "$brain" "${brain_view[@]}" --viewport 512x512 --mode firsthit --threshold 30 \
  "${phong[@]}" --normals gradient --out "$out/brain-phong.png" --stats
run "$tvr" render "$brain" "${brain_view[@]}" --viewport 512x512 --mode composite --tf mri \
  "${phong[@]}" --smooth 3,30 --out "$out/brain-composite.png" --stats

# Options of the reference the core does not have yet: the sub-voxel hit, 3x3x3 Sobel normals,
# the white material.
best=(--hit subvoxel --normals sobel --material white)
run "$tvr" render "$engine" "${engine_view[@]}" --viewport 512x512 --mode firsthit --threshold 80 \
  "${phong[@]}" "${best[@]}" --out "$out/engine-phong-subvoxel.png" --stats
run "$tvr" render "$brain" "${brain_view[@]}" --viewport 512x512 --mode firsthit --threshold 30 \
  "${phong[@]}" "${best[@]}" --out "$out/brain-phong-subvoxel.png" --stats

step_done "software pictures"

echo "demo: RTL run of the engine CT (tvr-sim, Verilator)"
cmake --build "$build" -j "$jobs" --target tvr-sim
step_done "built tvr-sim"
run "$sim" render "$engine" "${engine_view[@]}" --viewport 256x256 --mode firsthit \
  --threshold 80 "${phong[@]}" --smooth 3,30 --out "$out/engine-rtl.png"

step_done "RTL check"
echo
echo "demo: images written:"
for f in engine-phong engine-composite brain-mip brain-phong brain-composite engine-phong-subvoxel \
  brain-phong-subvoxel engine-rtl; do echo "  $out/$f.png"; done
