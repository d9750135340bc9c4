# Benches of the board-level RTL (rtl/board/): the AXI4 read master against an AXI memory
# model, and a whole frame loaded, rendered and read back over the modelled UART (tvr_board_core).
# Included by tests/rtl/CMakeLists.txt. Executables: tvr_board_tests and, for the iCEBreaker
# build, tvr_icebreaker_tests (ctest prefix "rtl/").
set(TVR_BOARD_RTL ${CMAKE_SOURCE_DIR}/rtl/board)

# The I/O blocks (DVI out, SDRAM): their own executable, tvr_board_io_tests.
include(${CMAKE_CURRENT_LIST_DIR}/units_board_io.cmake)

add_executable(tvr_board_tests ${CMAKE_SOURCE_DIR}/tests/main.cpp
               ${CMAKE_CURRENT_LIST_DIR}/test_axi_read_master.cpp)
target_include_directories(tvr_board_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(tvr_board_tests PRIVATE Catch2::Catch2 tvr_warnings)
# Verilator's own headers trip -Wextra.
target_compile_options(tvr_board_tests PRIVATE -Wno-unused-parameter)

# One model per AXI configuration: PREFIX, then the parameters.
foreach(cfg "axi_p1_d32_b1;1;32;1;2" "axi_p4_d64_b4;4;64;4;4" "axi_p8_d128_b2;8;128;2;4")
  list(GET cfg 0 prefix)
  list(GET cfg 1 lanes)
  list(GET cfg 2 dataw)
  list(GET cfg 3 burst)
  list(GET cfg 4 maxb)
  verilate(tvr_board_tests PREFIX V${prefix} TOP_MODULE tvr_axi_read_master
    SOURCES ${CMAKE_SOURCE_DIR}/rtl/tvr_assert.svh ${TVR_BOARD_RTL}/tvr_axi_read_master.sv
    VERILATOR_ARGS -Wall --assert -GLanes=${lanes} -GMemAddrW=16 -GDataW=${dataw} -GBurstLen=${burst}
                   -GMaxBursts=${maxb} -GQueueDepth=16)
endforeach()

# The UART bridge bench needs the whole core (tb/ says it is complete with TVR_SIM_AVAILABLE)
# and the reference library. Its files are read here from rtl/rtl.f and rtl/board/board.f
# (entries relative to their file), so the model never depends on another directory's state.
function(tvr_board_read_filelist _out _flist)
  get_filename_component(_dir ${_flist} DIRECTORY)
  file(STRINGS ${_flist} _lines)
  set(_files "")
  foreach(_line IN LISTS _lines)
    string(REGEX REPLACE "//.*" "" _line "${_line}")
    string(STRIP "${_line}" _line)
    if(NOT _line STREQUAL "" AND NOT _line MATCHES "^-")   # skip option lines (-y)
      list(APPEND _files ${_dir}/${_line})
    endif()
  endforeach()
  set(${_out} ${_files} PARENT_SCOPE)
endfunction()

get_property(_board_sim GLOBAL PROPERTY TVR_SIM_AVAILABLE)
if(_board_sim AND TARGET tvr_ref)
  tvr_board_read_filelist(_board_core_sources ${CMAKE_SOURCE_DIR}/rtl/rtl.f)
  tvr_board_read_filelist(_board_sources ${TVR_BOARD_RTL}/board.f)
  set_property(DIRECTORY ${CMAKE_SOURCE_DIR} APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
               ${TVR_BOARD_RTL}/board.f)
  target_sources(tvr_board_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/test_uart_bridge.cpp)
  target_link_libraries(tvr_board_tests PRIVATE tvr_ref)
  verilate(tvr_board_tests PREFIX Vboard_core TOP_MODULE tvr_board_core
    SOURCES ${CMAKE_SOURCE_DIR}/rtl/tvr.vlt ${_board_core_sources} ${_board_sources}
    VERILATOR_ARGS -Wall --assert -GLanes=4 -GMaxBpW=64 -GMaxBpH=64 -GVolDepth=2048 -GClksPerBit=4
    OPT_FAST -O2 OPT_SLOW -O1 OPT_GLOBAL -O2)
  # tvr-sim-ulx3s: the ULX3S system whole (tvr_board_sdram_system: core, SDRAM through the
  # brick cache, frame buffer, DVI) at the bitstream's parameters but the UART's clocks per
  # bit (7: 2.98 Mbaud at 20.833 MHz, as the bitstream), driven by scripts/tvr_host.py.
  set(TVR_ULX3S_FB 256)
  add_executable(tvr-sim-ulx3s ${CMAKE_SOURCE_DIR}/tb/tvr_sim_ulx3s.cpp)
  target_include_directories(tvr-sim-ulx3s PRIVATE ${CMAKE_SOURCE_DIR}/tb)
  target_link_libraries(tvr-sim-ulx3s PRIVATE tvr_ref tvr_warnings)
  target_compile_definitions(tvr-sim-ulx3s PRIVATE TVR_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                             TVR_ULX3S_CLKS_PER_BIT=7 TVR_ULX3S_FB=${TVR_ULX3S_FB})
  target_compile_options(tvr-sim-ulx3s PRIVATE -Wno-unused-parameter)
  verilate(tvr-sim-ulx3s PREFIX Vboard_ulx3s TOP_MODULE tvr_board_sdram_system
    SOURCES ${CMAKE_SOURCE_DIR}/rtl/tvr.vlt ${_board_core_sources} ${_board_sources}
    VERILATOR_ARGS -Wall --assert -GLanes=4 -GMaxBpW=256 -GMaxBpH=256 -GFbW=${TVR_ULX3S_FB}
                   -GFbH=${TVR_ULX3S_FB} -GClksPerBit=7 -GClkPeriodPs=48000
    OPT_FAST -O2 OPT_SLOW -O1 OPT_GLOBAL -O2)

  # One short frame of the whole board each way: the sphere loaded over the UART (first hit +
  # Phong), and the engine CT downsampled by 4 in the SDRAM model (composite + Phong: 2 000
  # brick fetches through the 32-line cache, 116 ms of SDRAM time with its refreshes).
  add_test(NAME rtl/ulx3s/sphere_uart_firsthit_phong
           COMMAND tvr-sim-ulx3s render --phantom sphere:16 --viewport 32x32 --shading phong
                   --out ${CMAKE_BINARY_DIR}/tests/ulx3s-sphere.png)
  add_test(NAME rtl/ulx3s/engine4_sdram_composite_phong
           COMMAND tvr-sim-ulx3s render ${TVR_DATA_DIR}/engine.256x256x110 --downsample 4 --viewport 64x64
                   --mode composite --tf ct-bone --shading phong --preload
                   --out ${CMAKE_BINARY_DIR}/tests/ulx3s-engine4.png)
  set_tests_properties(rtl/ulx3s/sphere_uart_firsthit_phong rtl/ulx3s/engine4_sdram_composite_phong PROPERTIES TIMEOUT 900 LABELS rtl)

  # The iCEBreaker build of the board (rtl/board/tvr_board_icebreaker.sv's parameters, the
  # UART at 4 clocks per bit): tvr_icebreaker_tests, test_uart_bridge.cpp with
  # TVR_BOARD_ICEBREAKER, renders the real CT downsampled to fit.
  set(TVR_ICE_VOL_DEPTH 32768)
  set(TVR_ICE_CLKS_PER_BIT 4)
  add_executable(tvr_icebreaker_tests ${CMAKE_SOURCE_DIR}/tests/main.cpp
                 ${CMAKE_CURRENT_LIST_DIR}/test_uart_bridge.cpp)
  target_include_directories(tvr_icebreaker_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR})
  target_compile_definitions(tvr_icebreaker_tests PRIVATE TVR_BOARD_ICEBREAKER=1
    TVR_ICE_VOL_DEPTH=${TVR_ICE_VOL_DEPTH} TVR_ICE_CLKS_PER_BIT=${TVR_ICE_CLKS_PER_BIT}
    TVR_DATA_DIR="${TVR_DATA_DIR}")
  target_link_libraries(tvr_icebreaker_tests PRIVATE tvr_ref Catch2::Catch2 tvr_warnings)
  target_compile_options(tvr_icebreaker_tests PRIVATE -Wno-unused-parameter)
  verilate(tvr_icebreaker_tests PREFIX Vboard_core TOP_MODULE tvr_board_core
    SOURCES ${CMAKE_SOURCE_DIR}/rtl/tvr.vlt ${_board_core_sources} ${_board_sources}
    VERILATOR_ARGS -Wall --assert -GLanes=1 -GMemAddrW=16 -GMaxBpW=32 -GMaxBpH=32 -GMaxDimLog2=5
                   -GMaxOutstanding=4 -GHasShade=0 -GHasSlice=0 -GHasLeap=0 -GHasBilinear=0
                   -GHasEventCounters=0 -GHasComposite=0
                   -GVolDepth=${TVR_ICE_VOL_DEPTH} -GVolSinglePort=1'b1
                   -GClksPerBit=${TVR_ICE_CLKS_PER_BIT}
    OPT_FAST -O2 OPT_SLOW -O1 OPT_GLOBAL -O2)
  catch_discover_tests(tvr_icebreaker_tests TEST_PREFIX "rtl/" PROPERTIES TIMEOUT 900 LABELS rtl)

  # The gate-level check (scripts/gate_check.sh, ctest gate/board): its own build and bench.
  include(${CMAKE_CURRENT_LIST_DIR}/units_gate.cmake)
endif()

catch_discover_tests(tvr_board_tests TEST_PREFIX "rtl/" PROPERTIES TIMEOUT 900 LABELS rtl)
