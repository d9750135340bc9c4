# The gate-level check of tvr_top alone (no UART; the board-level one is units_gate.cmake): Yosys makes a generic-gate netlist of tvr_top (scripts/gate_check.sh
# --netlist --top tvr_top), a custom command verilates it into a static library with FST
# tracing (Verilator -O0: see units_gate.cmake; C++ -O0: the frames are tiny, the compile is not),
# verilate() builds the RTL of the same parameters, and tvr_gate_top_tests (test_gate_top.cpp)
# renders frames on both through tb/sim_run.h. Included by units_gate.cmake when TVR_GATE_CHECK
# is ON (the default); ctest gate/top.

# The one place the parameters of this build are set (MemAddrW as tb/ has it).
set(TVR_GATE_TOP_MEM_ADDR_W 24)
set(_gtop_params Lanes=1 MaxBpW=16 MaxBpH=16 MaxDimLog2=5 MemAddrW=${TVR_GATE_TOP_MEM_ADDR_W} MaxOutstanding=4 RayOutstanding=4)
# Netlist options of gate_check.sh. --noshare: Yosys 0.23's `share` pass builds false logic
# loops in tvr_leap_traverser (scripts/lint.sh runs 0.23 with -noshare for the same reason).
set(TVR_GATE_TOP_FLOW "--noshare" CACHE STRING "gate_check.sh options for the tvr_top netlist")
separate_arguments(_gtop_flow UNIX_COMMAND "${TVR_GATE_TOP_FLOW}")
set(_gtop_gparams "")
foreach(_kv IN LISTS _gtop_params)
  list(APPEND _gtop_gparams -G${_kv})
endforeach()

set(_gtop_dir ${CMAKE_BINARY_DIR}/gate_top)
set(_gtop_net ${_gtop_dir}/tvr_top_gate.v)
set(_gtop_mdir ${_gtop_dir}/vnet)
set(_gtop_lib ${_gtop_mdir}/Vgate_top_net__ALL.a)
get_property(_gtop_rtl GLOBAL PROPERTY TVR_RTL_SOURCES)

add_custom_command(OUTPUT ${_gtop_net}
  COMMAND ${CMAKE_SOURCE_DIR}/scripts/gate_check.sh --netlist ${_gtop_net} --top tvr_top ${_gtop_flow} ${_gtop_params}
  DEPENDS ${_gtop_rtl} ${CMAKE_SOURCE_DIR}/scripts/gate_check.sh ${CMAKE_SOURCE_DIR}/scripts/synth_common.sh
  COMMENT "Yosys: generic-gate netlist of tvr_top (${_gtop_params} ${TVR_GATE_TOP_FLOW})" VERBATIM)
add_custom_command(OUTPUT ${_gtop_lib} ${_gtop_mdir}/Vgate_top_net.h
  COMMAND ${CMAKE_COMMAND} -E env --unset=MAKEFLAGS --unset=MFLAGS --unset=MAKELEVEL
          ${TVR_VERILATOR} --cc --build -j 2 --trace-fst --prefix Vgate_top_net --top-module tvr_top
          --Mdir ${_gtop_mdir} --compiler gcc -Wno-fatal -Wno-lint -Wno-style -Wno-UNOPTFLAT -O0
          --output-split 20000 --output-split-cfuncs 2000
          -MAKEFLAGS CXX=${CMAKE_CXX_COMPILER} -MAKEFLAGS OPT_FAST=-O0 -MAKEFLAGS OPT_SLOW=-O0
          -MAKEFLAGS OPT_GLOBAL=-O1 ${_gtop_net}
  DEPENDS ${_gtop_net}
  COMMENT "Verilator: the tvr_top netlist as a model library" VERBATIM)
add_custom_target(tvr_gate_top_model DEPENDS ${_gtop_lib})
add_library(tvr_gate_top_netlist STATIC IMPORTED)
set_target_properties(tvr_gate_top_netlist PROPERTIES IMPORTED_LOCATION ${_gtop_lib})

# The frame runner's pieces without tvr_sim (whose P = 4 / P = 1 models are not needed here).
add_executable(tvr_gate_top_tests ${CMAKE_SOURCE_DIR}/tests/main.cpp ${CMAKE_CURRENT_LIST_DIR}/test_gate_top.cpp
               ${CMAKE_SOURCE_DIR}/tb/sim.cpp ${CMAKE_SOURCE_DIR}/tb/mem_model.cpp)
add_dependencies(tvr_gate_top_tests tvr_gate_top_model)
target_include_directories(tvr_gate_top_tests PRIVATE ${CMAKE_SOURCE_DIR}/tb ${_gtop_mdir})
target_compile_definitions(tvr_gate_top_tests PRIVATE TVR_GATE_TOP_MEM_ADDR_W=${TVR_GATE_TOP_MEM_ADDR_W})
target_link_libraries(tvr_gate_top_tests PRIVATE tvr_gate_top_netlist tvr_ref Catch2::Catch2 tvr_warnings)
target_compile_options(tvr_gate_top_tests PRIVATE -Wno-unused-parameter)
verilate(tvr_gate_top_tests PREFIX Vgate_top_rtl TOP_MODULE tvr_top TRACE_FST
  SOURCES ${CMAKE_SOURCE_DIR}/rtl/tvr.vlt ${_gtop_rtl}
  VERILATOR_ARGS -Wall --assert ${_gtop_gparams} --x-assign unique --x-initial unique
  OPT_FAST -O2 OPT_SLOW -O1 OPT_GLOBAL -O2)

add_test(NAME gate/top COMMAND tvr_gate_top_tests)
set_tests_properties(gate/top PROPERTIES LABELS "rtl;gate;slow" TIMEOUT 1500)
