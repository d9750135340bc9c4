#!/usr/bin/env bash
# synth.sh (`make synth`): every synthesis flow, one after the other (place and route is CPU
# heavy), then ONE table: target, configuration, LUTs, FFs, BRAMs, DSPs, fmax vs the clock
# constraint, the critical path's start and end module (and below the table every module it
# passes), and frames/s of the engine CT at that fmax from the cycle counts the benchmark
# writes (build/bench/cycles.txt, lines "engine ... P=<p> ... cycles=<n>"; if absent the
# table says so). Environment: SYN_OUT (default build/synth), CYCLES (the cycles file),
# SYN_TIMEOUT (seconds per tool run, default 7200: ECP5 placement alone took 52 min),
# SYN_QUICK=1 (skip the larger ECP5 runs).
#   iCE40 UP5K (iCEBreaker) P=1 MaxBp 32 asked for 30 MHz, iCE40 HX8K P=1 MaxBp 32 (Yosys
#   estimate), ECP5 85F (ULX3S) P=4 MaxBp 128 and P=8 MaxBp 128 (the largest P the core
#   supports) asked for 100 MHz,
#   XC7A100T (Arty A7) P=4 MaxBp 128 (Yosys estimate) and the AXI4 read master alone.
set -uo pipefail
source "$(dirname "$0")/synth_common.sh"
export SYN_OUT
tmo="${SYN_TIMEOUT:-7200}"
cycles="${CYCLES:-$ROOT/build/bench/cycles.txt}"
mkdir -p "$SYN_OUT"
log="$SYN_OUT/synth.log"
: > "$log"

source "$ROOT/scripts/progress.sh"
# One flow; on a terminal a status line shows its time and current step.
run() {
  echo "synth: $*" | tee -a "$log"
  with_progress "$log" "$@" --timeout "$tmo" || echo "synth:   (failed or did not fit: see its result.txt)" | tee -a "$log"
}

run "$ROOT/scripts/synth_ice40.sh" --device up5k --lanes 1 --maxbp 32 --voldepth 32768 --freq 30
run "$ROOT/scripts/synth_ice40.sh" --device hx8k --lanes 1 --maxbp 32 --voldepth 4096
run "$ROOT/scripts/synth_ecp5.sh" --lanes 4 --maxbp 128 --voldepth 16384 --freq 100
# The ULX3S DVI system (volume in SDRAM, frame buffer, DVI): tvr_board_ulx3s_dvi.bit
run "$ROOT/scripts/synth_ecp5.sh" --system dvi --lanes 4 --maxbp 128 --fb 128 --freq 20.833
if [ "${SYN_QUICK:-0}" != 1 ]; then
  run "$ROOT/scripts/synth_ecp5.sh" --lanes 8 --maxbp 128 --voldepth 8192 --freq 100
fi
run "$ROOT/scripts/synth_xilinx.sh" --lanes 4 --maxbp 128 --voldepth 16384

echo
echo "synth: results in $SYN_OUT (per run: yosys.log, nextpnr.log, critical_path.txt, bitstream)"
python3 "$REPORT" table "$SYN_OUT" "$cycles"
