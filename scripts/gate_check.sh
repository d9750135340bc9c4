#!/usr/bin/env bash
# gate_check.sh: gate-level check. Yosys synthesises a small build of tvr_board_core (UART
# bridge, on-chip volume, tvr_top; P = 4, MaxBp 64x64, 2048 words per bank, 4 clocks per UART
# bit: the build of tests/rtl/test_uart_bridge.cpp) to generic gates, writes the netlist as
# Verilog, and the bench simulates netlist and RTL with Verilator on small phantom frames
# (firsthit + Phong, MIP, an oblique trilinear slice): the pixels must be identical, and
# equal to the reference.
#   scripts/gate_check.sh [BUILD_DIR]      default build/gate
set -euo pipefail
source "$(dirname "$0")/synth_common.sh"
bdir="${1:-$ROOT/build/gate}"
mkdir -p "$bdir"
synth_check_core || exit 1

net="$bdir/tvr_board_core_gate.v"
echo "gate_check: yosys synth -flatten (generic gates) -> $net (log $bdir/yosys.log)"
yosys -q -l "$bdir/yosys.log" -p "
  read_verilog -sv $(synth_sources | tr '\n' ' ')
  chparam -set Lanes 4 -set MaxBpW 64 -set MaxBpH 64 -set VolDepth 2048 -set ClksPerBit 4 tvr_board_core
  synth -flatten -top tvr_board_core
  opt_clean -purge
  write_verilog -noattr $net" > /dev/null
grep -c '\$_' "$net" > /dev/null || true

echo "gate_check: building the bench with the netlist in $bdir/cmake"
cmake -S "$ROOT" -B "$bdir/cmake" -DCMAKE_BUILD_TYPE=Release -DTVR_BOARD_TESTS=ON -DTVR_BOARD_GATE_NETLIST="$net" > "$bdir/cmake.log"
cmake --build "$bdir/cmake" -j "${JOBS:-2}" --target tvr_board_tests > "$bdir/build.log"
echo "gate_check: netlist vs RTL vs reference"
"$bdir/cmake/tests/rtl/tvr_board_tests" "[gate]"
