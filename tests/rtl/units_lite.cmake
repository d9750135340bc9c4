# The reduced core of the iCE40 board (rtl/board/tvr_board_icebreaker.sv): tvr_top without
# shading, slices, space leaping, the bilinear warp, compositing and the event counters
# (HasShade = HasSlice = HasLeap = HasBilinear = HasComposite = HasEventCounters = 0), P = 1, base plane up to 32 x 32, dims up to 32. The model is tb/'s
# tvr_sim_lite (tb/CMakeLists.txt sets its parameters); tvr_lite_tests (test_top_lite.cpp)
# renders phantoms and the real volumes (downsampled to fit) through it against the
# reference. Included by tests/rtl/CMakeLists.txt after the testbench; ctest prefix "rtl/".
add_executable(tvr_lite_tests ${CMAKE_SOURCE_DIR}/tests/main.cpp ${CMAKE_CURRENT_LIST_DIR}/test_top_lite.cpp)
target_compile_definitions(tvr_lite_tests PRIVATE TVR_DATA_DIR="${TVR_DATA_DIR}")
target_link_libraries(tvr_lite_tests PRIVATE tvr_sim_lite Catch2::Catch2 tvr_warnings)
catch_discover_tests(tvr_lite_tests TEST_PREFIX "rtl/" PROPERTIES TIMEOUT 900 LABELS rtl)
