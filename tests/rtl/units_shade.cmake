# units_shade.cmake: the back-end unit benches (tvr_shade, tvr_warp, tvr_slice), verilated with
# small build parameters and compared pixel for pixel with the reference (tvr_ref).
# Included by tests/rtl/CMakeLists.txt; needs the targets tvr_ref, Catch2::Catch2, tvr_warnings.
get_filename_component(TVR_ROOT "${CMAKE_CURRENT_LIST_DIR}/../.." ABSOLUTE)
set(TVR_BACKEND_DIR ${CMAKE_CURRENT_LIST_DIR})
if(EXISTS ${TVR_ROOT}/rtl/tvr.vlt)
  set(TVR_BACKEND_VLT ${TVR_ROOT}/rtl/tvr.vlt)
else()
  set(TVR_BACKEND_VLT -Wno-UNUSEDPARAM)
endif()

if(NOT TVR_BACKEND_UNITS)
  set(TVR_BACKEND_UNITS warp slice shade)
endif()
set(TVR_BACKEND_TESTS)
foreach(unit ${TVR_BACKEND_UNITS})
  list(APPEND TVR_BACKEND_TESTS ${TVR_BACKEND_DIR}/test_tvr_${unit}.cpp)
endforeach()
add_executable(tvr_backend_tests ${TVR_ROOT}/tests/main.cpp ${TVR_BACKEND_TESTS})
target_include_directories(tvr_backend_tests PRIVATE ${TVR_BACKEND_DIR})
target_link_libraries(tvr_backend_tests PRIVATE tvr_ref Catch2::Catch2)

# One verilated model per module; the parameters are the benches' (see each test file).
if(warp IN_LIST TVR_BACKEND_UNITS)
verilate(tvr_backend_tests PREFIX Vtvr_warp TOP_MODULE tvr_warp
  VERILATOR_ARGS -Wall --assert ${TVR_BACKEND_VLT} -GMaxBpW=64 -GMaxBpH=64
  SOURCES ${TVR_ROOT}/rtl/tvr_assert.svh ${TVR_ROOT}/rtl/tvr_pkg.sv ${TVR_ROOT}/rtl/tvr_fifo.sv ${TVR_ROOT}/rtl/tvr_ram_1r1w.sv
          ${TVR_ROOT}/rtl/tvr_raster_walk.sv ${TVR_ROOT}/rtl/tvr_warp.sv)
# The nearest-only warp of the small boards (HasBilinear = 0).
verilate(tvr_backend_tests PREFIX Vtvr_warp_nearest TOP_MODULE tvr_warp
  VERILATOR_ARGS -Wall --assert ${TVR_BACKEND_VLT} -GMaxBpW=32 -GMaxBpH=32 -GHasBilinear=0
  SOURCES ${TVR_ROOT}/rtl/tvr_assert.svh ${TVR_ROOT}/rtl/tvr_pkg.sv ${TVR_ROOT}/rtl/tvr_fifo.sv ${TVR_ROOT}/rtl/tvr_ram_1r1w.sv
          ${TVR_ROOT}/rtl/tvr_raster_walk.sv ${TVR_ROOT}/rtl/tvr_warp.sv)
endif()
if(slice IN_LIST TVR_BACKEND_UNITS)
verilate(tvr_backend_tests PREFIX Vtvr_slice TOP_MODULE tvr_slice
  VERILATOR_ARGS -Wall --assert ${TVR_BACKEND_VLT} -GLanes=4 -GMemAddrW=24 -GMaxOutstanding=8
  SOURCES ${TVR_ROOT}/rtl/tvr_assert.svh ${TVR_ROOT}/rtl/tvr_pkg.sv ${TVR_ROOT}/rtl/tvr_fifo.sv ${TVR_ROOT}/rtl/tvr_raster_walk.sv
          ${TVR_ROOT}/rtl/tvr_slice.sv)
endif()
if(shade IN_LIST TVR_BACKEND_UNITS)
verilate(tvr_backend_tests PREFIX Vtvr_shade TOP_MODULE tvr_shade
  VERILATOR_ARGS -Wall --assert ${TVR_BACKEND_VLT} -GLanes=4 -GMemAddrW=24 -GMaxBpW=64 -GMaxOutstanding=8
  SOURCES ${TVR_ROOT}/rtl/tvr_assert.svh ${TVR_ROOT}/rtl/tvr_pkg.sv ${TVR_ROOT}/rtl/tvr_fifo.sv ${TVR_ROOT}/rtl/tvr_skid.sv
          ${TVR_ROOT}/rtl/tvr_ram_1r1w.sv ${TVR_ROOT}/rtl/tvr_line_ring.sv ${TVR_ROOT}/rtl/tvr_normalize.sv
          ${TVR_ROOT}/rtl/tvr_shade_gradient.sv ${TVR_ROOT}/rtl/tvr_shade_normal.sv ${TVR_ROOT}/rtl/tvr_shade_smooth.sv
          ${TVR_ROOT}/rtl/tvr_shade_phong.sv ${TVR_ROOT}/rtl/tvr_shade.sv)
endif()

catch_discover_tests(tvr_backend_tests TEST_PREFIX "rtl/" PROPERTIES TIMEOUT 600)
