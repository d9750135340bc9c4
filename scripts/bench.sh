#!/usr/bin/env bash
# make bench: the numbers behind the README's performance tables.
#   1. software renderer: ms per 512x512 frame, 1 and 2 threads, every mode (tvr --stats over
#      --frames), the fast path and the stage model; a whole tvr process's wall time (--help, a
#      small render with and without --stats); then tvr beside VolPack (bench/volpack_bench),
#      BENCH_REPS rounds (default 5) of both interleaved, as a Markdown table of medians;
#   2. RTL: cycles per frame and samples per cycle from simulation (tvr-sim, tvr-sim-p1,
#      tvr-sim-p8), engine and brain, P = 1, 4 and 8, leaping on and off; simulation speed in
#      cycles/s;
#   3. RTL samples per cycle against memory latency (engine, P = 4, first hit and MIP);
#   4. the engine's three benchmark frames at 512x512 (F1 composite + Phong, F2 first hit +
#      Phong + smoothing, F3 MIP) at P = 4 with memory latency 0 and 200 and at P = 8 with
#      latency 0, and the bound of each (the stall counters);
#   5. the iCE40 board's reduced core (tvr-sim-lite): the engine CT downsampled by 12, every
#      projection it has (no compositing), 32x32, nearest warp, no leaping (it has no sample
#      counter: cycles only);
#   6. the charts (scripts/bench_plots.py, Debian's matplotlib): BUILD/bench/*.png.
# Writes BUILD/bench/software.txt, BUILD/bench/volpack.txt, BUILD/bench/rtl.txt (and rtl.csv,
# every counter), BUILD/bench/latency.txt, BUILD/bench/frames.txt, BUILD/bench/lite.txt and
# BUILD/bench/cycles.txt (the engine frames' cycles, read by make synth for frames per second:
# "engine" for the full core, "engine/12" for the reduced one).
#   scripts/bench.sh [BUILD_DIR]      BENCH_QUICK=1: the RTL table for the engine only;
#                                     BENCH_SOFTWARE_ONLY=1: the software tables only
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
    F1) echo "--mode composite --tf ct-bone --shading phong" ;;
    F2) echo "--mode firsthit --threshold 80 --shading phong --smooth 3,30" ;;
    F3) echo "--mode mip" ;;
  esac
}

# ms per frame of one tvr process rendering FRAMES views of one frame (azimuth step 0): the
# best and the median over the frames after the first (the volume prepared); "first" is the
# first frame's time, preparation included; "cpu" the median CPU time (every thread) of the
# frames after the first. Prints "best median first cpu".
FRAMES=${BENCH_FRAMES:-8}
tvr_ms() {  # tvr render flags...
  local times first rest cpu
  times=$("$tvr" render "$engine" "${view_engine[@]}" --viewport 512x512 --frames "$FRAMES" --azimuth-step 0 \
            --out "$tmp/f-%03d.png" --stats "$@" | awk '$1 == "time" {gsub(/\)/, "", $5); print $2, $5}')
  first=$(head -n 1 <<<"$times" | cut -d' ' -f1)
  rest=$(tail -n +2 <<<"$times" | cut -d' ' -f1 | sort -g)
  cpu=$(tail -n +2 <<<"$times" | cut -d' ' -f2 | median)
  awk -v first="$first" -v cpu="$cpu" '{v[NR] = $1} END {printf "%s %s %s %s\n", v[1], v[int((NR + 1) / 2)], first, cpu}' <<<"$rest"
}
median() { sort -g | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}'; }

echo "== software renderer (tvr), 512x512, engine CT, ms per frame (best of $((FRAMES - 1)) frames after the first) =="
{
  printf "%-16s %12s %12s %12s\n" mode "1 thread" "2 threads" "model, 1 thr"
  for m in firsthit firsthit-phong average mip minip composite; do
    # shellcheck disable=SC2046
    read -r b1 _ _ <<<"$(tvr_ms $(mode_args "$m") --threads 1)"
    # shellcheck disable=SC2046
    read -r b2 _ _ <<<"$(tvr_ms $(mode_args "$m") --threads 2)"
    # shellcheck disable=SC2046
    read -r bm _ _ <<<"$(tvr_ms $(mode_args "$m") --threads 1 --engine model)"
    printf "%-16s %12s %12s %12s\n" "$m" "$b1" "$b2" "$bm"
  done
} | tee "$dir/software.txt"

echo
echo "== a whole tvr process, wall ms (median of 5) =="
proc_ms() {  # tvr args...
  for _ in 1 2 3 4 5; do
    local t0 t1
    t0=$(date +%s%N)
    "$tvr" "$@" > /dev/null
    t1=$(date +%s%N)
    echo $(((t1 - t0) / 1000000))
  done | median
}
{
  echo "tvr --help                                             $(proc_ms --help)"
  small=(render --phantom sphere:32 --viewport 64x64)
  echo "tvr render --phantom sphere:32 --viewport 64x64 --out   $(proc_ms "${small[@]}" --out "$tmp/small.png")"
  echo "  the same with --stats                                $(proc_ms "${small[@]}" --out "$tmp/small.png" --stats)"
  echo "  --stats and no image file                            $(proc_ms "${small[@]}" --stats)"
} | tee -a "$dir/software.txt"

echo
vp="$build/bench/volpack_bench"
REPS=${BENCH_REPS:-5}
echo "== tvr and VolPack in the same run: engine CT, azimuth 40, elevation 25, 512x512, ms per frame =="
if [ -x "$vp" ]; then
  {
    # REPS rounds, each VolPack then tvr in every mode and thread count, so that a change in
    # the machine's load falls on all of them; each cell the median of the rounds.
    raw="$dir/volpack-raw.txt"
    : > "$raw"
    for rep in $(seq "$REPS"); do
      vp_log=$("$vp" "$engine" 256 256 110 --size 512 --azimuth 40 --elevation 25 --frames 10 --out-prefix "$tmp/vp")
      awk '{print "vp-" $2, $5, $10, $7}' <<<"$vp_log" >> "$raw"
      for m in composite-phong firsthit-phong mip; do
        case "$m" in
          composite-phong) flags="--mode composite --tf ct-bone --shading phong" ;;
          firsthit-phong) flags="--mode firsthit --threshold 80 --shading phong" ;;
          mip) flags="--mode mip" ;;
        esac
        for t in 1 2; do
          # shellcheck disable=SC2086
          read -r _ med first cpu <<<"$(tvr_ms $flags --threads $t)"
          echo "$m-t$t $med $cpu $first" >> "$raw"
        done
      done
    done
    cell() {  # key -> "wall (cpu)", medians over the rounds
      printf "%s (%s)" "$(awk -v k="$1" '$1 == k {print $2}' "$raw" | median)" "$(awk -v k="$1" '$1 == k {print $3}' "$raw" | median)"
    }
    echo "median over $REPS rounds of the median frame; each cell wall ms (CPU ms of the process, every"
    echo "thread). tvr: $FRAMES frames of one process, the prepared volume reused, the frames after the"
    echo "first; first frame: wall ms with the preparation. VolPack: 10 frames after a warm-up, its"
    echo "preparation (normals, octree or classification) not counted; VolPack renders on one core."
    echo
    echo "| frame | tvr, 1 thread | tvr, 2 threads | tvr first frame, 1 thread | VolPack octree, 1 core | VolPack pre-classified |"
    echo "|---|---|---|---|---|---|"
    for m in composite-phong firsthit-phong mip; do
      case "$m" in
        composite-phong) label="composite \`--tf ct-bone --shading phong\`" ;;
        firsthit-phong) label="first hit \`--threshold 80 --shading phong\`" ;;
        mip) label="MIP" ;;
      esac
      first=$(awk -v k="$m-t1" '$1 == k {print $4}' "$raw" | median)
      v1=""; v2=""
      if [ "$m" = composite-phong ]; then v1=$(cell vp-octree); v2=$(cell vp-classified); fi
      echo "| $label | $(cell "$m-t1") | $(cell "$m-t2") | $first | $v1 | $v2 |"
    done
    echo
    echo "VolPack preparation: octree $(awk '$1 == "vp-octree" {print $4}' "$raw" | median) ms, classified $(awk '$1 == "vp-classified" {print $4}' "$raw" | median) ms; load average $(cut -d' ' -f1-3 /proc/loadavg)"
  } | tee "$dir/volpack.txt"
else
  echo "(volpack_bench not built: scripts/setup-deps.sh installs libvolpack1-dev; then re-run cmake)" | tee "$dir/volpack.txt"
fi

if [ "${BENCH_SOFTWARE_ONLY:-0}" = 1 ]; then
  echo "bench: tables in $dir/software.txt and $dir/volpack.txt"
  exit 0
fi
echo
echo "== RTL (tvr-sim), 256x256 viewport, memory latency 0 =="
sim_row() {  # dataset file view-array-name mode P leap
  local name=$1 file=$2 mode=$4 p=$5 leap=$6
  local -n view=$3
  local exe="$build/tb/tvr-sim"; [ "$p" != 4 ] && exe="$build/tb/tvr-sim-p$p"
  local extra=(); [ "$leap" = off ] && extra=(--no-leap)
  local t0 t1 log
  t0=$(date +%s.%N)
  # shellcheck disable=SC2046
  log=$("$exe" render "$file" "${view[@]}" --viewport 256x256 $(mode_args "$mode") --lanes "$p" \
          "${extra[@]}" --out "$tmp/s.png") || { echo "bench: tvr-sim failed:"; echo "$log"; exit 1; } >&2
  t1=$(date +%s.%N)
  local cycles samples spc status
  counter_csv "$name,$mode,$p,$leap,0" "$log" >> "$dir/rtl.csv.new"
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
# One CSV row of a tvr-sim log: KEY_FIELDS, then the rtl column of every counter and the scan.
counter_csv() {  # key-fields log
  awk -v key="$1" '
    $1 ~ /^(cycles|samples|leaps|leap_steps|early_term|bundles|stall_req|stall_rsp|stall_out|pixels)$/ { v[$1] = $2 }
    $1 == "brick" && $2 == "scan" { scan = $3 }
    END { printf "%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s\n", key, v["cycles"], v["samples"], v["leaps"], v["leap_steps"],
          v["early_term"], v["bundles"], v["stall_req"], v["stall_rsp"], v["stall_out"], v["pixels"], scan + 0 }' <<<"$2"
}
csv_head="volume,mode,P,leap,mem_latency,cycles,samples,leaps,leap_steps,early_term,bundles,stall_req,stall_rsp,stall_out,pixels,scan_cycles"
echo "$csv_head" > "$dir/rtl.csv.new"
: >"$dir/cycles.txt.new"
{
  printf "%-7s %-15s %2s %-4s %10s %10s %8s %10s  %s\n" volume mode P leap cycles samples "smp/cyc" "cyc/s sim" check
  sets=(engine); [ "${BENCH_QUICK:-0}" = 1 ] || sets=(engine brain)
  for set in "${sets[@]}"; do
    if [ "$set" = engine ]; then f=$engine; v=view_engine; else f=$brain; v=view_brain; fi
    for m in firsthit-phong composite mip; do
      for p in 4 8 1; do
        for leap in on off; do sim_row "$set" "$f" "$v" "$m" "$p" "$leap"; done
      done
    done
  done
} | tee "$dir/rtl.txt"
mv "$dir/rtl.csv.new" "$dir/rtl.csv"

echo
echo "== RTL (tvr-sim), samples per cycle against memory latency: engine CT, P = 4, 256x256 =="
lats=(0 2 4 8 16 32); [ "${BENCH_QUICK:-0}" = 1 ] && lats=(0 8 32)
echo "$csv_head" > "$dir/latency.csv.new"
{
  printf "%-15s %8s %10s %10s %8s  %s\n" mode latency cycles samples "smp/cyc" check
  for m in firsthit-phong mip; do
    for lat in "${lats[@]}"; do
      # shellcheck disable=SC2046
      log=$("$build/tb/tvr-sim" render "$engine" "${view_engine[@]}" --viewport 256x256 $(mode_args "$m") \
              --mem-latency "$lat" --out "$tmp/m.png") || { echo "bench: tvr-sim failed:"; echo "$log"; exit 1; } >&2
      counter_csv "engine,$m,4,on,$lat" "$log" >> "$dir/latency.csv.new"
      printf "%-15s %8s %10s %10s %8s  %s\n" "$m" "$lat" "$(awk '$1 == "cycles" {print $2}' <<<"$log")" \
        "$(awk '$1 == "samples" {print $2}' <<<"$log")" "$(awk '$1 == "samples/cycle" {print $2}' <<<"$log")" \
        "$(grep -q PASS <<<"$log" && echo PASS || echo FAIL)"
    done
  done
} | tee "$dir/latency.txt"
mv "$dir/latency.csv.new" "$dir/latency.csv"

echo
echo "== RTL (tvr-sim, tvr-sim-p8), engine CT, 512x512, the benchmark frames F1-F3: cycles START to last pixel =="
frame_row() {  # frame P latency
  local f=$1 p=$2 lat=$3
  local exe="$build/tb/tvr-sim"; [ "$p" != 4 ] && exe="$build/tb/tvr-sim-p$p"
  local log
  # shellcheck disable=SC2046
  log=$("$exe" render "$engine" "${view_engine[@]}" --viewport 512x512 $(mode_args "$f") --lanes "$p" \
          --mem-latency "$lat" --out "$tmp/f.png") || { echo "bench: tvr-sim failed:"; echo "$log"; exit 1; } >&2
  field() { awk -v k="$1" '$1 == k {print $2}' <<<"$log"; }
  printf "%-3s %2s %4s %10s %10s %8s %10s %10s %10s  %s\n" "$f" "$p" "$lat" "$(field cycles)" "$(field samples)" \
    "$(field samples/cycle)" "$(field stall_req)" "$(field stall_rsp)" "$(field stall_out)" \
    "$(grep -q PASS <<<"$log" && echo PASS || echo FAIL)"
}
{
  printf "%-3s %2s %4s %10s %10s %8s %10s %10s %10s  %s\n" frame P lat cycles samples "smp/cyc" stall_req \
    stall_rsp stall_out check
  for f in F1 F2 F3; do
    frame_row "$f" 4 0
    frame_row "$f" 4 200
    frame_row "$f" 8 0
  done
} | tee "$dir/frames.txt"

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
echo "== charts =="
/usr/bin/python3 "$root/scripts/bench_plots.py" "$dir" || echo "bench: no charts (scripts/setup-deps.sh installs python3-matplotlib)" >&2
echo
echo "bench: tables in $dir/software.txt, $dir/volpack.txt, $dir/rtl.txt, $dir/latency.txt, $dir/frames.txt and $dir/lite.txt (counters: rtl.csv, latency.csv); charts $dir/*.png; engine cycles for make synth in $dir/cycles.txt"
