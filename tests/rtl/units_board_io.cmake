# Benches of the board's I/O blocks (rtl/board/): TMDS / DVI out and the SDRAM controller
# with its data-sheet model (tb/tmds.h, tb/sdram_model.h), the brick cache. None needs the core.
# Included by tests/rtl/units_board.cmake. Executable: tvr_board_io_tests (ctest prefix "rtl/").
set(_io_root ${CMAKE_CURRENT_LIST_DIR}/../..)
set(_io_rtl ${_io_root}/rtl/board)

add_executable(tvr_board_io_tests ${_io_root}/tests/main.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_tmds.cpp ${CMAKE_CURRENT_LIST_DIR}/test_dvi_out.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_sdram.cpp ${CMAKE_CURRENT_LIST_DIR}/test_brick_cache.cpp)
target_include_directories(tvr_board_io_tests PRIVATE ${_io_root}/tb ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(tvr_board_io_tests PRIVATE Catch2::Catch2 tvr_warnings)
target_compile_definitions(tvr_board_io_tests PRIVATE TVR_SOURCE_DIR="${_io_root}")
# Verilator's own headers trip -Wextra.
target_compile_options(tvr_board_io_tests PRIVATE -Wno-unused-parameter)

verilate(tvr_board_io_tests PREFIX Vtmds_encoder TOP_MODULE tvr_tmds_encoder
  SOURCES ${_io_rtl}/tvr_tmds_encoder.sv VERILATOR_ARGS -Wall)
# The whole transmitter with the serializer's simulation model (Ecp5 = 0).
verilate(tvr_board_io_tests PREFIX Vdvi_out TOP_MODULE tvr_dvi_out
  SOURCES ${_io_rtl}/tvr_video_timing.sv ${_io_rtl}/tvr_tmds_encoder.sv
          ${_io_rtl}/tvr_tmds_serializer.sv ${_io_rtl}/tvr_dvi_out.sv
  VERILATOR_ARGS -Wall -GPixelLatency=1 OPT_FAST -O2)

# The SDRAM controller at 100 MHz / CAS latency 2 and 133 MHz / 3, and one built with tRCD and
# tRP too short (10 ns for 21 ns) that the model must catch.
foreach(cfg "cl2;10000;2;21000;21000" "cl3;7500;3;21000;21000" "bad;10000;2;10000;10000")
  list(GET cfg 0 name)
  list(GET cfg 1 clk)
  list(GET cfg 2 cl)
  list(GET cfg 3 trcd)
  list(GET cfg 4 trp)
  verilate(tvr_board_io_tests PREFIX Vsdram_ctrl_${name} TOP_MODULE tvr_sdram_ctrl
    SOURCES ${_io_rtl}/tvr_sdram_ctrl.sv
    VERILATOR_ARGS -Wall -GClkPeriodPs=${clk} -GCasLatency=${cl} -GTrcdPs=${trcd} -GTrpPs=${trp}
    OPT_FAST -O2)
endforeach()

# The brick cache for P = 2, 4, 8: 16 lines, 512 bricks.
foreach(_p 2 4 8)
  verilate(tvr_board_io_tests PREFIX Vbrick_cache_p${_p} TOP_MODULE tvr_brick_cache
    SOURCES ${_io_rtl}/tvr_brick_cache.sv
    VERILATOR_ARGS -Wall -GLanes=${_p} -GIndexW=4 -GBrickW=9 OPT_FAST -O2)
endforeach()

# The cache filled through the SDRAM controller (a bench top in tests/rtl/).
verilate(tvr_board_io_tests PREFIX Vbrick_sdram TOP_MODULE tb_brick_sdram
  SOURCES ${_io_rtl}/tvr_brick_cache.sv ${_io_rtl}/tvr_sdram_ctrl.sv
          ${CMAKE_CURRENT_LIST_DIR}/tb_brick_sdram.sv
  VERILATOR_ARGS -Wall OPT_FAST -O2)

# Three clients through the arbiter onto the controller (a bench top in tests/rtl/).
verilate(tvr_board_io_tests PREFIX Vsdram_arbiter TOP_MODULE tb_sdram_arbiter
  SOURCES ${_io_rtl}/tvr_sdram_arbiter.sv ${_io_rtl}/tvr_sdram_ctrl.sv
          ${CMAKE_CURRENT_LIST_DIR}/tb_sdram_arbiter.sv
  VERILATOR_ARGS -Wall OPT_FAST -O2)

catch_discover_tests(tvr_board_io_tests TEST_PREFIX "rtl/" PROPERTIES TIMEOUT 300 LABELS rtl)
