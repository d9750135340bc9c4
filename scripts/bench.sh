#!/usr/bin/env bash
# make bench: the numbers behind the README's performance tables.
#   1. software renderer: ms per 512x512 frame, 1 and 2 threads, every mode (tvr --stats);
#   2. RTL: cycles per frame and samples per cycle from simulation (tvr-sim, tvr-sim-p1),
#      engine and brain, P = 1 and 4, leaping on and off; simulation speed in cycles/s;
#   3. the iCE40 board's reduced core (tvr-sim-lite): the engine CT downsampled by 12, every
#      projection it has (no compositing), 32x32, nearest warp, no leaping (it has no sample
#      counter: cycles only).
# Writes BUILD/bench/software.txt, BUILD/bench/rtl.txt, BUILD/bench/lite.txt and
# BUILD/bench/cycles.txt (the engine frames' cycles, read by make synth for frames per second:
# "engine" for the full core, "engine/12" for the reduced one).
#   scripts/bench.sh [BUILD_DIR]      BENCH_QUICK=1: the RTL table for the engine only
set -euo pipefail
build=${1:-build}
root=$(cd "$(dirname "$0")/.." && pwd)
tvr="$build/ref/tvr"
engine="$root/data/engine.256x256x110"
brain="$root/data/brain.256x256x109"
dir="$build/bench"
mkdir -p "$dir"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

view_engine=(--azimuth 40 --elevation 25)
view_brain=(--azimuth 90 --elevation 0 --vup 0,0,1)
mode_args() {  # name -> tvr flags
  case "$1" in
    firsthit) echo "--mode firsthit --threshold 80" ;;
    firsthit-phong) echo "--mode firsthit --threshold 80 --shading phong --smooth 3,30" ;;
    average) echo "--mode average" ;;
    mip) echo "--mode mip" ;;
    minip) echo "--mode minip" ;;
    composite) echo "--mode composite --tf ct-bone" ;;
  esac
}

echo "== software renderer (tvr), 512x512, engine CT, ms per frame (best of 3) =="
{
  printf "%-16s %12s %12s\n" mode "1 thread" "2 threads"
  for m in firsthit firsthit-phong average mip minip composite; do
    row=$(printf "%-16s" "$m")
    for t in 1 2; do
      best=""
      for rep in 1 2 3; do
        # shellcheck disable=SC2046
        ms=$("$tvr" render "$engine" "${view_engine[@]}" --viewport 512x512 $(mode_args "$m") \
               --threads "$t" --out "$tmp/x.png" --stats | awk '$1 == "time" {print $2}')
        if [ -z "$best" ] || awk "BEGIN{exit !($ms < $best)}"; then best=$ms; fi
      done
      row="$row $(printf "%12s" "$best")"
    done
    echo "$row"
  done
} | tee "$dir/software.txt"

echo
echo "== RTL (tvr-sim), 256x256 viewport, memory latency 0 =="
sim_row() {  # dataset file view-array-name mode P leap
  local name=$1 file=$2 mode=$4 p=$5 leap=$6
  local -n view=$3
  local exe="$build/tb/tvr-sim"; [ "$p" = 1 ] && exe="$build/tb/tvr-sim-p1"
  local extra=(); [ "$leap" = off ] && extra=(--no-leap)
  local t0 t1 log
  t0=$(date +%s.%N)
  # shellcheck disable=SC2046
  log=$("$exe" render "$file" "${view[@]}" --viewport 256x256 $(mode_args "$mode") --lanes "$p" \
          "${extra[@]}" --out "$tmp/s.png") || { echo "bench: tvr-sim failed:"; echo "$log"; exit 1; } >&2
  t1=$(date +%s.%N)
  local cycles samples spc status
  cycles=$(awk '$1 == "cycles" {print $2}' <<<"$log")
  samples=$(awk '$1 == "samples" {print $2}' <<<"$log")
  spc=$(awk '$1 == "samples/cycle" {print $2}' <<<"$log")
  status=$(grep -q "PASS" <<<"$log" && echo PASS || echo FAIL)
  local speed
  speed=$(awk -v c="$cycles" -v a="$t0" -v b="$t1" 'BEGIN{printf "%.0f", c / (b - a)}')
  printf "%-7s %-15s %2s %-4s %10s %10s %8s %10s  %s\n" "$name" "$mode" "$p" "$leap" "$cycles" \
    "$samples" "$spc" "$speed" "$status"
  if [ "$name" = engine ] && [ "$mode" = firsthit-phong ] && [ "$leap" = on ]; then
    echo "engine mode=firsthit-phong viewport=256x256 P=$p leap=on cycles=$cycles" >>"$dir/cycles.txt.new"
  fi
}
: >"$dir/cycles.txt.new"
{
  printf "%-7s %-15s %2s %-4s %10s %10s %8s %10s  %s\n" volume mode P leap cycles samples "smp/cyc" "cyc/s sim" check
  sets=(engine); [ "${BENCH_QUICK:-0}" = 1 ] || sets=(engine brain)
  for set in "${sets[@]}"; do
    if [ "$set" = engine ]; then f=$engine; v=view_engine; else f=$brain; v=view_brain; fi
    for m in firsthit-phong composite mip; do
      for p in 4 1; do
        for leap in on off; do sim_row "$set" "$f" "$v" "$m" "$p" "$leap"; done
      done
    done
  done
} | tee "$dir/rtl.txt"

echo
echo "== RTL, the iCE40 board's core (tvr-sim-lite): engine CT / 12 (22x22x10), 32x32, nearest warp, no leaping =="
{
  printf "%-10s %10s  %s\n" mode cycles check
  for m in firsthit average mip minip; do
    # shellcheck disable=SC2046
    log=$("$build/tb/tvr-sim-lite" render "$engine" --downsample 12 "${view_engine[@]}" --viewport 32x32 \
            --no-leap --warp nearest $(mode_args "$m") --lanes 1 --out "$tmp/l.png") \
      || { echo "bench: tvr-sim-lite failed:"; echo "$log"; exit 1; } >&2
    cycles=$(awk '$1 == "cycles" {print $2}' <<<"$log")
    status=$(grep -q "PASS" <<<"$log" && echo PASS || echo FAIL)
    printf "%-10s %10s  %s\n" "$m" "$cycles" "$status"
    if [ "$m" = firsthit ]; then
      echo "engine/12 mode=firsthit viewport=32x32 P=1 build=lite leap=off cycles=$cycles" >>"$dir/cycles.txt.new"
    fi
  done
} | tee "$dir/lite.txt"
mv "$dir/cycles.txt.new" "$dir/cycles.txt"
echo
echo "bench: tables in $dir/software.txt, $dir/rtl.txt and $dir/lite.txt; engine cycles for make synth in $dir/cycles.txt"
