# The gate-level checks (scripts/gate_check.sh). Two benches:
# - gate/top (units_gate_top.cmake, TVR_GATE_CHECK, ON by default, so `make test` runs it):
#   the netlist of tvr_top alone, P = 1, against its RTL on five small frames;
# - gate/board (below, TVR_GATE_BOARD, OFF by default: its -O0 netlist model takes ~35 min to
#   build and its UART frames ~20 min to run): tvr_board_core of the build below is
#   synthesised by Yosys (a custom command), the netlist verilated by a second custom command
#   into a static library (verilator --build: its file list is known only after Yosys ran), and
#   the bench tvr_gate_tests (test_uart_bridge.cpp with TVR_BOARD_GATE) runs RTL and netlist
#   side by side over the modelled UART (`scripts/gate_check.sh --board`).
# Included by units_board.cmake, which has read _board_core_sources and _board_sources.

option(TVR_GATE_CHECK "Build and test the gate netlist of tvr_top (gate/top)" ON)
option(TVR_GATE_BOARD "Build and test the gate netlist of tvr_board_core (gate/board)" OFF)
if(TVR_GATE_BOARD)
  set(_gate_in_all "")
else()
  set(_gate_in_all EXCLUDE_FROM_ALL)
endif()

# The one place the gate build's parameters are set.
set(TVR_GATE_LANES 2)
set(TVR_GATE_MAX_BP 32)
set(TVR_GATE_MAX_DIM_LOG2 5)
set(TVR_GATE_VOL_DEPTH 2048)
set(TVR_GATE_CLKS_PER_BIT 4)
set(_gate_params Lanes=${TVR_GATE_LANES} MaxBpW=${TVR_GATE_MAX_BP} MaxBpH=${TVR_GATE_MAX_BP}
                 MaxDimLog2=${TVR_GATE_MAX_DIM_LOG2}
                 VolDepth=${TVR_GATE_VOL_DEPTH} ClksPerBit=${TVR_GATE_CLKS_PER_BIT})
set(_gate_gparams "")
foreach(_kv IN LISTS _gate_params)
  list(APPEND _gate_gparams -G${_kv})
endforeach()

set(_gate_dir ${CMAKE_BINARY_DIR}/gate)
set(_gate_net ${_gate_dir}/tvr_board_core_gate.v)
set(_gate_mdir ${_gate_dir}/vboard_gate)
set(_gate_lib ${_gate_mdir}/Vboard_gate__ALL.a)

add_custom_command(OUTPUT ${_gate_net}
  COMMAND ${CMAKE_SOURCE_DIR}/scripts/gate_check.sh --netlist ${_gate_net} --noshare ${_gate_params}
  DEPENDS ${_board_core_sources} ${_board_sources} ${CMAKE_SOURCE_DIR}/scripts/gate_check.sh
          ${CMAKE_SOURCE_DIR}/scripts/synth_common.sh
  COMMENT "Yosys: generic-gate netlist of tvr_board_core (${_gate_params})" VERBATIM)

# The model library only: the Verilator runtime comes from the RTL model's verilate() below.
# Yosys names every net; the lint and style warnings say nothing about the design, and
# UNOPTFLAT only that a bus of the netlist feeds back into itself bit by bit. -O0: Verilator
# 5.006's own optimisations miscompile the gate netlist. With DFG on, an XOR of two settled
# nets in tvr_addr_unit came out wrong (address bit 23 stuck at 1, reads outside the volume);
# with -fno-dfg, bit 31 of tvr_shade_normal's polygon sum (sum_q + cr, an ABC adder whose bus
# reads its own bit 0, scheduled as a loop) came out flipped: 52 of 256 pixels of first hit +
# Phong wrong. Yosys `sat` on the same netlist gives the RTL's values, and so does Verilator
# with -O0 (all of gate/top). Its own make -j 2 (the jobserver of the outer make does not
# reach a custom command).
get_filename_component(_gate_vbin_dir ${VERILATOR_BIN} DIRECTORY)
find_program(TVR_VERILATOR verilator HINTS ${_gate_vbin_dir} REQUIRED)
add_custom_command(OUTPUT ${_gate_lib} ${_gate_mdir}/Vboard_gate.h
  COMMAND ${CMAKE_COMMAND} -E env --unset=MAKEFLAGS --unset=MFLAGS --unset=MAKELEVEL
          ${TVR_VERILATOR} --cc --build -j 2 --prefix Vboard_gate --top-module tvr_board_core
          --Mdir ${_gate_mdir} --compiler gcc -Wno-fatal -Wno-lint -Wno-style -Wno-UNOPTFLAT -O0
          --output-split 20000 --output-split-cfuncs 2000
          -MAKEFLAGS CXX=${CMAKE_CXX_COMPILER} -MAKEFLAGS OPT_FAST=-O1 -MAKEFLAGS OPT_SLOW=-O1
          -MAKEFLAGS OPT_GLOBAL=-O1 ${_gate_net}
  DEPENDS ${_gate_net}
  COMMENT "Verilator: the gate netlist as a model library" VERBATIM)
add_custom_target(tvr_gate_model DEPENDS ${_gate_lib})
add_library(tvr_gate_netlist STATIC IMPORTED)
set_target_properties(tvr_gate_netlist PROPERTIES IMPORTED_LOCATION ${_gate_lib})

add_executable(tvr_gate_tests ${_gate_in_all} ${CMAKE_SOURCE_DIR}/tests/main.cpp
               ${CMAKE_CURRENT_LIST_DIR}/test_uart_bridge.cpp)
add_dependencies(tvr_gate_tests tvr_gate_model)
target_include_directories(tvr_gate_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR} ${_gate_mdir})
target_compile_definitions(tvr_gate_tests PRIVATE TVR_BOARD_GATE=1
  TVR_GATE_LANES=${TVR_GATE_LANES} TVR_GATE_VOL_DEPTH=${TVR_GATE_VOL_DEPTH}
  TVR_GATE_MAX_BP=${TVR_GATE_MAX_BP} TVR_GATE_MAX_DIM_LOG2=${TVR_GATE_MAX_DIM_LOG2}
  TVR_GATE_CLKS_PER_BIT=${TVR_GATE_CLKS_PER_BIT})
target_link_libraries(tvr_gate_tests PRIVATE tvr_gate_netlist tvr_ref Catch2::Catch2 tvr_warnings)
target_compile_options(tvr_gate_tests PRIVATE -Wno-unused-parameter)
# The RTL of the same build, the reference the netlist is held to.
verilate(tvr_gate_tests PREFIX Vboard_rtl TOP_MODULE tvr_board_core
  SOURCES ${CMAKE_SOURCE_DIR}/rtl/tvr.vlt ${_board_core_sources} ${_board_sources}
  VERILATOR_ARGS -Wall --assert ${_gate_gparams}
  OPT_FAST -O2 OPT_SLOW -O1 OPT_GLOBAL -O2)

# ctest gate/board (only with TVR_GATE_BOARD=ON) runs the bench built above.
if(TVR_GATE_BOARD)
  add_test(NAME gate/board COMMAND tvr_gate_tests --durations yes)
  set_tests_properties(gate/board PROPERTIES LABELS "rtl;gate;slow" TIMEOUT 1500)
endif()

# The bench of tvr_top alone (no UART): units_gate_top.cmake.
if(TVR_GATE_CHECK)
  include(${CMAKE_CURRENT_LIST_DIR}/units_gate_top.cmake)
endif()
