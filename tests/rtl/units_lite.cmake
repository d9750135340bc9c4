# The reduced core of the iCE40 board (rtl/board/tvr_board_icebreaker.sv): tvr_top without
# shading and slices (HasShade = HasSlice = 0), P = 1, base plane up to 32 x 32, dims up to 32.
# Verilated once; tvr_lite_tests (test_top_lite.cpp) renders phantoms and the real volumes
# (downsampled to fit) through the testbench's frame runner (tb/sim_run.h) against the
# reference. Included by tests/rtl/CMakeLists.txt after the testbench; ctest prefix "rtl/".
set(TVR_LITE_MEM_ADDR_W 24)   # as tb/ has it
set(TVR_LITE_MAX_BP 32)
set(TVR_LITE_MAX_DIM_LOG2 5)
get_property(_lite_rtl GLOBAL PROPERTY TVR_RTL_SOURCES)
add_executable(tvr_lite_tests ${CMAKE_SOURCE_DIR}/tests/main.cpp ${CMAKE_CURRENT_LIST_DIR}/test_top_lite.cpp
               ${CMAKE_SOURCE_DIR}/tb/sim.cpp ${CMAKE_SOURCE_DIR}/tb/mem_model.cpp)
target_include_directories(tvr_lite_tests PRIVATE ${CMAKE_SOURCE_DIR}/tb)
target_compile_definitions(tvr_lite_tests PRIVATE TVR_MEM_ADDR_W=${TVR_LITE_MEM_ADDR_W}
  TVR_LITE_MAX_BP=${TVR_LITE_MAX_BP} TVR_LITE_MAX_DIM_LOG2=${TVR_LITE_MAX_DIM_LOG2}
  TVR_DATA_DIR="${TVR_DATA_DIR}")
target_link_libraries(tvr_lite_tests PRIVATE tvr_ref Catch2::Catch2 tvr_warnings)
target_compile_options(tvr_lite_tests PRIVATE -Wno-unused-parameter)
verilate(tvr_lite_tests PREFIX Vtvr_top_lite TOP_MODULE tvr_top TRACE_FST
  SOURCES ${CMAKE_SOURCE_DIR}/rtl/tvr.vlt ${_lite_rtl}
  VERILATOR_ARGS -Wall -GLanes=1 -GMemAddrW=${TVR_LITE_MEM_ADDR_W} -GMaxBpW=${TVR_LITE_MAX_BP}
                 -GMaxBpH=${TVR_LITE_MAX_BP} -GMaxDimLog2=${TVR_LITE_MAX_DIM_LOG2} -GMaxOutstanding=4
                 -GHasShade=0 -GHasSlice=0 --x-assign unique --x-initial unique
  OPT_FAST -O2 OPT_SLOW -O1 OPT_GLOBAL -O2)
catch_discover_tests(tvr_lite_tests TEST_PREFIX "rtl/" PROPERTIES TIMEOUT 900 LABELS rtl)
