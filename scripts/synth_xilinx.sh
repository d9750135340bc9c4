#!/usr/bin/env bash
# synth_xilinx.sh: Xilinx 7-series resource estimate for the Arty A7-100T (XC7A100T):
# Debian yosys synth_xilinx -family xc7 of the Arty board top (rtl/board/tvr_board_arty.sv)
# around the unchanged core, and of the AXI4 read master alone. No place and route here (no
# open xc7 router is installed): fmax is not measured; scripts/vivado/arty.tcl does that.
#   scripts/synth_xilinx.sh [--lanes P] [--maxbp N] [--voldepth N] [--timeout S]
# Output: $SYN_OUT/xc7-a100t-p<P>-bp<N>/ and $SYN_OUT/xc7-axi-read-master/ (yosys.log,
# result.txt); default SYN_OUT=build/synth.
set -euo pipefail
source "$(dirname "$0")/synth_common.sh"

lanes=4 maxbp=128 voldepth=16384 tmo=3600
while [ $# -gt 0 ]; do
  case "$1" in
    --lanes) lanes="$2"; shift 2 ;;
    --maxbp) maxbp="$2"; shift 2 ;;
    --voldepth) voldepth="$2"; shift 2 ;;
    --timeout) tmo="$2"; shift 2 ;;
    -h|--help) sed -n '2,9p' "$0"; exit 0 ;;
    *) echo "synth_xilinx: unknown option '$1'" >&2; exit 2 ;;
  esac
done

# run_xc7 DIR TOP CHPARAM TARGET CONFIG LANES: one synth_xilinx run and its result.txt.
run_xc7() {
  local dir="$1" top="$2" chp="$3" target="$4" cfg="$5" p="$6" srcs="$7"
  mkdir -p "$dir"
  local res="$dir/result.txt"
  : > "$res"
  kv "$res" order 3
  kv "$res" target "$target"
  kv "$res" config "$cfg"
  kv "$res" lanes "$p"
  kv "$res" timing "not measured (no xc7 P&R; see scripts/vivado/arty.tcl)"
  echo "synth_xilinx: yosys synth_xilinx -family xc7 $top ($cfg) -> $dir/yosys.log"
  if ! timeout "$tmo" yosys -q -l "$dir/yosys.log" -p "
      read_verilog -sv $srcs
      $chp
      synth_xilinx -family xc7 -flatten -top $top
      tee -q -o $dir/stat.json stat -json" > /dev/null; then
    kv "$res" status "yosys failed (see yosys.log)"; return 1
  fi
  python3 "$REPORT" result "$dir" xc7 "$dir/stat.json"
  kv "$res" status "synthesised (estimate)"
}

axi_dir="$SYN_OUT/xc7-axi-read-master"
run_xc7 "$axi_dir" tvr_axi_read_master "" "XC7A100T" \
  "tvr_axi_read_master P=4 64-bit bursts of 4" 4 "$ROOT/rtl/board/tvr_axi_read_master.sv"

top=tvr_board_arty
dir="$SYN_OUT/xc7-a100t-p$lanes-bp$maxbp"
if ! synth_check_core; then
  mkdir -p "$dir"; : > "$dir/result.txt"
  kv "$dir/result.txt" target "XC7A100T (Arty A7)"; kv "$dir/result.txt" status "core RTL incomplete"
  exit 1
fi
run_xc7 "$dir" "$top" "chparam -set Lanes $lanes -set MaxBpW $maxbp -set MaxBpH $maxbp -set VolDepth $voldepth $top" \
  "XC7A100T (Arty A7)" "P=$lanes MaxBp=${maxbp}x$maxbp vol=$((lanes * voldepth))" "$lanes" \
  "$(synth_sources | tr '\n' ' ') $ROOT/rtl/board/$top.sv"
