# units_raycast.cmake: benches of the ray-casting datapath (tvr_raycaster and its units),
# verilated here and compared with the reference stages (tvr_ref). Included by
# tests/rtl/CMakeLists.txt; needs the targets tvr_ref and Catch2::Catch2.
get_filename_component(TVR_ROOT "${CMAKE_CURRENT_LIST_DIR}/../.." ABSOLUTE)
set(TVR_RAYCAST_DIR ${CMAKE_CURRENT_LIST_DIR})
if(EXISTS ${TVR_ROOT}/rtl/tvr.vlt)
  set(TVR_RAYCAST_VLT ${TVR_ROOT}/rtl/tvr.vlt)
else()
  set(TVR_RAYCAST_VLT -Wno-UNUSEDPARAM)
endif()
set(TVR_RAYCAST_RTL
  ${TVR_ROOT}/rtl/tvr_assert.svh
  ${TVR_ROOT}/rtl/tvr_pkg.sv ${TVR_ROOT}/rtl/tvr_fifo.sv ${TVR_ROOT}/rtl/tvr_fifo_ram.sv ${TVR_ROOT}/rtl/tvr_skid.sv
  ${TVR_ROOT}/rtl/tvr_template_gen.sv ${TVR_ROOT}/rtl/tvr_ray_dispatch.sv
  ${TVR_ROOT}/rtl/tvr_leap_traverser.sv ${TVR_ROOT}/rtl/tvr_addr_unit.sv
  ${TVR_ROOT}/rtl/tvr_brick_scan.sv ${TVR_ROOT}/rtl/tvr_brick_build.sv ${TVR_ROOT}/rtl/tvr_div_pipe.sv ${TVR_ROOT}/rtl/tvr_compositor.sv ${TVR_ROOT}/rtl/tvr_raycaster.sv)

add_executable(tvr_raycast_tests ${TVR_ROOT}/tests/main.cpp
  ${TVR_RAYCAST_DIR}/test_tvr_raycaster.cpp ${TVR_RAYCAST_DIR}/test_tvr_raycast_units.cpp
  ${TVR_RAYCAST_DIR}/test_tvr_div_pipe.cpp)
target_include_directories(tvr_raycast_tests PRIVATE ${TVR_RAYCAST_DIR})
target_link_libraries(tvr_raycast_tests PRIVATE tvr_ref Catch2::Catch2)

# The whole datapath at P = 1 and P = 4 (MaxDimLog2 = 8: dims up to 256, as tvr_top).
foreach(p 1 4)
  verilate(tvr_raycast_tests PREFIX Vtvr_raycaster_p${p} TOP_MODULE tvr_raycaster
    VERILATOR_ARGS -Wall --assert ${TVR_RAYCAST_VLT} -GLanes=${p} -GMemAddrW=24 -GMaxOutstanding=16
                   -GMaxDimLog2=8
    SOURCES ${TVR_RAYCAST_RTL})
endforeach()
# A core built for 32^3 volumes (the small tables of an iCE40 build).
verilate(tvr_raycast_tests PREFIX Vtvr_raycaster_p4_d5 TOP_MODULE tvr_raycaster
  VERILATOR_ARGS -Wall --assert ${TVR_RAYCAST_VLT} -GLanes=4 -GMemAddrW=24 -GMaxOutstanding=16
                 -GMaxDimLog2=5
  SOURCES ${TVR_RAYCAST_RTL})
# Without space leaping (HasLeap = 0: no brick scan, no brick map), as the iCE40 build: P = 1 for
# 32^3 volumes, and P = 4 for dims up to 256.
verilate(tvr_raycast_tests PREFIX Vtvr_raycaster_p1_nl TOP_MODULE tvr_raycaster
  VERILATOR_ARGS -Wall --assert ${TVR_RAYCAST_VLT} -GLanes=1 -GHasLeap=0 -GMemAddrW=24 -GMaxOutstanding=4
                 -GMaxDimLog2=5
  SOURCES ${TVR_RAYCAST_RTL})
verilate(tvr_raycast_tests PREFIX Vtvr_raycaster_p4_nl TOP_MODULE tvr_raycaster
  VERILATOR_ARGS -Wall --assert ${TVR_RAYCAST_VLT} -GLanes=4 -GHasLeap=0 -GMemAddrW=24 -GMaxOutstanding=16
                 -GMaxDimLog2=8
  SOURCES ${TVR_RAYCAST_RTL})
# Units on their own.
verilate(tvr_raycast_tests PREFIX Vtvr_template_gen TOP_MODULE tvr_template_gen
  VERILATOR_ARGS -Wall --assert ${TVR_RAYCAST_VLT}
  SOURCES ${TVR_ROOT}/rtl/tvr_assert.svh ${TVR_ROOT}/rtl/tvr_pkg.sv ${TVR_ROOT}/rtl/tvr_template_gen.sv)
verilate(tvr_raycast_tests PREFIX Vtvr_ray_dispatch TOP_MODULE tvr_ray_dispatch
  VERILATOR_ARGS -Wall --assert ${TVR_RAYCAST_VLT} -GLanes=4
  SOURCES ${TVR_ROOT}/rtl/tvr_assert.svh ${TVR_ROOT}/rtl/tvr_pkg.sv ${TVR_ROOT}/rtl/tvr_ray_dispatch.sv)
verilate(tvr_raycast_tests PREFIX Vtvr_fifo TOP_MODULE tvr_fifo
  VERILATOR_ARGS -Wall --assert ${TVR_RAYCAST_VLT} -GDepth=5 -GWidth=16
  SOURCES ${TVR_ROOT}/rtl/tvr_assert.svh ${TVR_ROOT}/rtl/tvr_fifo.sv)
verilate(tvr_raycast_tests PREFIX Vtvr_fifo_ram TOP_MODULE tvr_fifo_ram
  VERILATOR_ARGS -Wall --assert ${TVR_RAYCAST_VLT} -GDepth=37 -GWidth=16
  SOURCES ${TVR_ROOT}/rtl/tvr_assert.svh ${TVR_ROOT}/rtl/tvr_fifo_ram.sv)
verilate(tvr_raycast_tests PREFIX Vtvr_fifo_ram_d2 TOP_MODULE tvr_fifo_ram
  VERILATOR_ARGS -Wall --assert ${TVR_RAYCAST_VLT} -GDepth=2 -GWidth=16
  SOURCES ${TVR_ROOT}/rtl/tvr_assert.svh ${TVR_ROOT}/rtl/tvr_fifo_ram.sv)
verilate(tvr_raycast_tests PREFIX Vtvr_skid TOP_MODULE tvr_skid
  VERILATOR_ARGS -Wall --assert ${TVR_RAYCAST_VLT} -GWidth=16
  SOURCES ${TVR_ROOT}/rtl/tvr_assert.svh ${TVR_ROOT}/rtl/tvr_skid.sv)
# The average mode's divider at 4 bits per stage (as the compositor) and 3 (uneven stages).
verilate(tvr_raycast_tests PREFIX Vtvr_div_pipe TOP_MODULE tvr_div_pipe
  VERILATOR_ARGS -Wall --assert ${TVR_RAYCAST_VLT} -GStageBits=4 -GTagW=32
  SOURCES ${TVR_ROOT}/rtl/tvr_assert.svh ${TVR_ROOT}/rtl/tvr_div_pipe.sv)
verilate(tvr_raycast_tests PREFIX Vtvr_div_pipe_s3 TOP_MODULE tvr_div_pipe
  VERILATOR_ARGS -Wall --assert ${TVR_RAYCAST_VLT} -GStageBits=3 -GTagW=32
  SOURCES ${TVR_ROOT}/rtl/tvr_assert.svh ${TVR_ROOT}/rtl/tvr_div_pipe.sv)

# [slow] cases get the ctest label "slow" only, the rest "rtl" (as tests/rtl/CMakeLists.txt).
catch_discover_tests(tvr_raycast_tests TEST_PREFIX "rtl/" TEST_SPEC "~[slow]" PROPERTIES TIMEOUT 900 LABELS rtl)
catch_discover_tests(tvr_raycast_tests TEST_PREFIX "rtl/" TEST_SPEC "[slow]" PROPERTIES TIMEOUT 1800 LABELS slow)
