# Benches of the board-level RTL (rtl/board/): the AXI4 read master against an AXI memory
# model, and (once the core is in) a whole frame loaded and read back over the modelled UART.
# Included by tests/rtl/CMakeLists.txt. Executable: tvr_board_tests (ctest prefix "rtl/").
set(TVR_BOARD_RTL ${CMAKE_SOURCE_DIR}/rtl/board)

add_executable(tvr_board_tests ${CMAKE_SOURCE_DIR}/tests/main.cpp
               ${CMAKE_CURRENT_LIST_DIR}/test_axi_read_master.cpp)
target_include_directories(tvr_board_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(tvr_board_tests PRIVATE Catch2::Catch2 tvr_warnings)

# One model per AXI configuration: PREFIX, then the parameters.
foreach(cfg "axi_p1_d32_b1;1;32;1;2" "axi_p4_d64_b4;4;64;4;4" "axi_p8_d128_b2;8;128;2;4")
  list(GET cfg 0 prefix)
  list(GET cfg 1 lanes)
  list(GET cfg 2 dataw)
  list(GET cfg 3 burst)
  list(GET cfg 4 maxb)
  verilate(tvr_board_tests PREFIX V${prefix} TOP_MODULE tvr_axi_read_master
    SOURCES ${TVR_BOARD_RTL}/tvr_axi_read_master.sv
    VERILATOR_ARGS -Wall -GLanes=${lanes} -GMemAddrW=16 -GDataW=${dataw} -GBurstLen=${burst}
                   -GMaxBursts=${maxb} -GQueueDepth=16)
endforeach()

# The UART bridge bench needs the whole core (rtl/rtl.f) and the reference library.
if(EXISTS ${CMAKE_SOURCE_DIR}/rtl/rtl.f AND EXISTS ${CMAKE_SOURCE_DIR}/rtl/tvr_top.sv
   AND TARGET tvr_ref)
  target_sources(tvr_board_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/test_uart_bridge.cpp)
  target_link_libraries(tvr_board_tests PRIVATE tvr_ref)
  target_compile_definitions(tvr_board_tests PRIVATE TVR_BOARD_UART_BENCH=1)
  verilate(tvr_board_tests PREFIX Vboard_core TOP_MODULE tvr_board_core
    INCLUDE_DIRS ${CMAKE_SOURCE_DIR}/rtl
    VERILATOR_ARGS -Wall -f ${CMAKE_SOURCE_DIR}/rtl/rtl.f -f ${TVR_BOARD_RTL}/board_core.f
                   -GLanes=4 -GMaxBpW=64 -GMaxBpH=64 -GVolDepth=2048 -GClksPerBit=4)
endif()

catch_discover_tests(tvr_board_tests TEST_PREFIX "rtl/" PROPERTIES TIMEOUT 900)
