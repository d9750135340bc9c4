#!/usr/bin/env bash
# gate_check.sh: the gate-level check. Yosys 0.23 synthesises a small build to generic gates
# ($_AND_, $_XOR_, $_DFF_PN0_, ...; the RAMs stay memories, as block RAM would) and writes the
# netlist as Verilog; Verilator simulates it beside the RTL of the same build, frame by frame.
# Two builds: tvr_top alone (tests/rtl/units_gate_top.cmake: P = 1, MaxBp 16x16, MaxDimLog2 5;
# bench tvr_gate_top_tests, test_gate_top.cpp: MIP and first hit with and without leaping, first
# hit + Phong, an axial slice; part of `make test` as gate/top), and tvr_board_core
# (units_gate.cmake: UART bridge, on-chip volume, tvr_top, P = 2, MaxBp 32x32, 2048 words per
# bank, 4 clocks per UART bit; bench tvr_gate_tests, test_uart_bridge.cpp with TVR_BOARD_GATE:
# phantoms loaded and frames rendered over the modelled UART; gate/board, only with
# -DTVR_GATE_BOARD=ON). The netlist pixels must equal the RTL pixels, and those the reference.
# The sources are what rtl/rtl.f and rtl/board/board.f name when the build runs.
#   scripts/gate_check.sh [--board] [BUILD_DIR]
#                                       build the tvr_top netlist bench tvr_gate_top_tests in
#                                       BUILD_DIR (default build/, configured if needed) and run
#                                       it (ctest gate/top); --board: the tvr_board_core bench
#                                       tvr_gate_tests instead (gate/board; ~1 h)
#   scripts/gate_check.sh --netlist OUT.v [--top MODULE] [--noshare] Name=Value...
#                                       the synthesis only (the build's custom command);
#                                       top tvr_board_core unless --top (tvr_top alone:
#                                       tests/rtl/units_gate_top.cmake); --noshare: no
#                                       Yosys `share` pass; Yosys log OUT.log
set -euo pipefail
source "$(dirname "$0")/synth_common.sh"

# Generic synthesis as `synth` does it, except memory_map: memories stay $mem cells, which
# write_verilog prints as arrays (Verilator reads them; mapped to flip-flops the netlist is
# ten times larger and Yosys takes many minutes). The hierarchy is kept (each parameter set
# of a module is synthesised once), and ABC alone optimises the gates: the opt passes on the
# gate-level design cost more time than all the rest.
synth_netlist() {
  local out="$1" top="$2" synth_opts="$3"; shift 3
  local chparam="" kv
  for kv in "$@"; do chparam+=" -set ${kv%%=*} ${kv#*=}"; done
  mkdir -p "$(dirname "$out")"
  synth_check_core || exit 1
  local log="${out%.v}.log"
  echo "gate_check: yosys ($top$synth_opts, generic gates, $*) -> $out (log $log)"
  yosys -q -q -l "$log" -p "
    read_verilog -sv $(synth_sources | tr '\n' ' ')
    chparam$chparam $top
    synth -top $top $synth_opts -run :fine
    opt -fast -full
    techmap
    abc -fast
    opt_clean -purge
    check -assert
    stat
    write_verilog -noattr $out.tmp" > /dev/null
  mv "$out.tmp" "$out"
  if grep -qE '\$_DLATCH|\$dlatch' "$out"; then echo "gate_check: latches in $out" >&2; exit 1; fi
}

if [ "${1:-}" = "--netlist" ]; then
  [ $# -ge 2 ] || { echo "usage: gate_check.sh --netlist OUT.v Name=Value..." >&2; exit 2; }
  out="$2"; shift 2
  top=tvr_board_core synth_opts=""
  while [ $# -gt 0 ]; do
    case "$1" in
      --top) top="$2"; shift 2 ;;
      --noshare) synth_opts+=" -noshare"; shift ;;
      *) break ;;
    esac
  done
  synth_netlist "$out" "$top" "$synth_opts" "$@"
  exit 0
fi

bench=tvr_gate_top_tests
if [ "${1:-}" = "--board" ]; then bench=tvr_gate_tests; shift; fi
bdir="${1:-$ROOT/build}"
if [ ! -f "$bdir/CMakeCache.txt" ]; then
  cmake -S "$ROOT" -B "$bdir" -DCMAKE_BUILD_TYPE=Release > /dev/null
fi
echo "gate_check: building $bench in $bdir (netlist, two models, bench)"
cmake --build "$bdir" -j "${JOBS:-2}" --target "$bench"
echo "gate_check: netlist vs RTL vs reference"
"$bdir/tests/rtl/$bench" --durations yes
