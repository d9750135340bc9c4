#!/usr/bin/env bash
# synth_ice40.sh: iCE40 flow. Debian yosys (synth_ice40) + nextpnr-ice40 + icepack, with the
# iCEBreaker board top (rtl/board/tvr_board_icebreaker.sv) around the unchanged core.
#   scripts/synth_ice40.sh [--device up5k|hx8k] [--lanes P] [--maxbp N] [--voldepth N]
#                          [--maxdimlog2 N] [--freq MHz] [--seed N] [--timeout S]
#   up5k: iCEBreaker (iCE40UP5K-SG48, constraints/icebreaker.pcf, DSPs used, the volume in
#   SPRAM; default volume 32768 voxels), placed and routed; hx8k: Yosys only, an estimate (no
#   HX8K board top: no DSPs or SPRAM, the volume in EBR; default 4096 voxels).
# Output: $SYN_OUT/ice40-<device>-p<P>-bp<N>/ (yosys.log, nextpnr.log, critical_path.txt,
# <top>.bin, result.txt); default SYN_OUT=build/synth.
set -euo pipefail
source "$(dirname "$0")/synth_common.sh"

device=up5k lanes=1 maxbp=32 voldepth= maxdim=5 freq=18 seed=1 tmo=1800
while [ $# -gt 0 ]; do
  case "$1" in
    --device) device="$2"; shift 2 ;;
    --lanes) lanes="$2"; shift 2 ;;
    --maxbp) maxbp="$2"; shift 2 ;;
    --voldepth) voldepth="$2"; shift 2 ;;
    --maxdimlog2) maxdim="$2"; shift 2 ;;
    --freq) freq="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --timeout) tmo="$2"; shift 2 ;;
    -h|--help) sed -n '2,10p' "$0"; exit 0 ;;
    *) echo "synth_ice40: unknown option '$1'" >&2; exit 2 ;;
  esac
done
case "$device" in
  up5k) pnr_dev=(--up5k --package sg48 --pcf "$ROOT/constraints/icebreaker.pcf"); dsp="-dsp -spram"
        voldepth="${voldepth:-32768}" ;;
  hx8k) pnr_dev=(--hx8k --package ct256); dsp= voldepth="${voldepth:-4096}" ;;
  *) echo "synth_ice40: --device must be up5k or hx8k, not '$device'" >&2; exit 2 ;;
esac

top=tvr_board_icebreaker
cfg="P=$lanes MaxBp=${maxbp}x$maxbp vol=$((lanes * voldepth)) dims<=$((1 << maxdim)); firsthit, average, MIP, MinIP, nearest warp"
dir="$SYN_OUT/ice40-$device-p$lanes-bp$maxbp"
mkdir -p "$dir"
res="$dir/result.txt"
: > "$res"
kv "$res" order 1
kv "$res" top "$top"
kv "$res" target "iCE40 ${device^^}"
kv "$res" config "$cfg"
kv "$res" lanes "$lanes"
kv "$res" frame "engine/12"   # the full engine CT exceeds dims <= 32: frames/s of it downsampled
synth_check_core || { kv "$res" status "core RTL incomplete"; exit 1; }

srcs="$(synth_sources | tr '\n' ' ') $ROOT/rtl/board/$top.sv"
echo "synth_ice40: yosys synth_ice40 $device ($cfg) -> $dir/yosys.log"
if ! timeout "$tmo" yosys -q -l "$dir/yosys.log" -p "
    read_verilog -sv $srcs
    chparam -set Lanes $lanes -set MaxBpW $maxbp -set MaxBpH $maxbp -set VolDepth $voldepth -set MaxDimLog2 $maxdim $top
    synth_ice40 $dsp -top $top -json $dir/$top.json
    tee -q -o $dir/stat.json stat -json" > /dev/null; then
  kv "$res" status "yosys failed (see yosys.log)"; exit 1
fi
python3 "$REPORT" result "$dir" ice40 "$dir/stat.json"
if [ "$device" = hx8k ]; then
  # The iCEBreaker top's SB_PLL40_PAD needs a PLL pad, which an HX8K board has elsewhere: no
  # HX8K board top, so the row is Yosys' count against the HX8K's 7 680 LCs (no DSPs).
  kv "$res" timing "not measured (no HX8K board top)"
  kv "$res" status "synthesised only (estimate; HX8K: 7680 LCs, 32 EBR, multipliers in LUTs)"
  echo "synth_ice40: $(grep '^status=' "$res" | tail -1 | cut -d= -f2-)"
  exit 0
fi

echo "synth_ice40: nextpnr-ice40 --$device --freq $freq -> $dir/nextpnr.log"
if timeout "$tmo" nextpnr-ice40 "${pnr_dev[@]}" --json "$dir/$top.json" --asc "$dir/$top.asc" \
     --freq "$freq" --seed "$seed" --timing-allow-fail --log "$dir/nextpnr.log" -q; then
  icepack "$dir/$top.asc" "$dir/$top.bin"
  python3 "$REPORT" result "$dir" ice40 "$dir/stat.json" "$dir/nextpnr.log"
  if grep -q "FAIL at" "$dir/nextpnr.log"; then st="placed and routed, misses $freq MHz"
  else st="ok, bitstream $top.bin"; fi
  kv "$res" status "$st"
else
  rc=$?
  if [ "$rc" = 124 ]; then kv "$res" status "nextpnr timed out after ${tmo}s"
  elif grep -qiE "no Bels remaining|Unable to place|too many|Failed to expand region|utilisation.*[0-9]{3}%" "$dir/nextpnr.log"; then
    kv "$res" status "does not fit $device ($(grep -m1 -E 'ICESTORM_LC:' "$dir/nextpnr.log" | sed 's/.*ICESTORM_LC: *//'))"
  else kv "$res" status "nextpnr failed (see nextpnr.log)"; fi
  exit 1
fi
echo "synth_ice40: $(grep '^status=' "$res" | tail -1 | cut -d= -f2-)"
