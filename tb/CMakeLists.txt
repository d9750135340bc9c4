# The Verilator testbench: tvr_top verilated four times (P = 4, P = 1, P = 8 and the reduced
# core of the iCE40 board; FST tracing), the frame runner libraries tvr_sim (sim.h) and
# tvr_sim_lite, and the CLIs tvr-sim (P = 4), tvr-sim-p1 (P = 1), tvr-sim-p8 (P = 8) and
# tvr-sim-lite (the reduced core).
# The core's files come from rtl/rtl.f, the waivers from rtl/tvr.vlt.

file(STRINGS ${CMAKE_SOURCE_DIR}/rtl/rtl.f _tvr_rtl_lines)
set(TVR_RTL_SOURCES "")
set(_tvr_rtl_missing "")
foreach(_line IN LISTS _tvr_rtl_lines)
  string(STRIP "${_line}" _line)
  if(_line STREQUAL "" OR _line MATCHES "^//" OR _line MATCHES "^-")   # comments, options
    continue()
  endif()
  set(_file ${CMAKE_SOURCE_DIR}/rtl/${_line})
  list(APPEND TVR_RTL_SOURCES ${_file})
  if(NOT EXISTS ${_file})
    list(APPEND _tvr_rtl_missing ${_line})
  endif()
endforeach()
set_property(GLOBAL PROPERTY TVR_RTL_SOURCES ${TVR_RTL_SOURCES})
set_property(DIRECTORY ${CMAKE_SOURCE_DIR} APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/rtl/rtl.f)

if(_tvr_rtl_missing)
  message(WARNING "tvr-sim is not built: rtl/rtl.f names files that do not exist yet: ${_tvr_rtl_missing}")
  set_property(GLOBAL PROPERTY TVR_SIM_AVAILABLE OFF)
  return()
endif()
set_property(GLOBAL PROPERTY TVR_SIM_AVAILABLE ON)

set(TVR_MEM_ADDR_W 24)
set(TVR_MAX_BP 512)

add_library(tvr_sim STATIC sim.cpp sim_p4.cpp sim_p1.cpp sim_p8.cpp mem_model.cpp sim_flags.cpp)
target_include_directories(tvr_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tvr_sim PUBLIC tvr_ref)
target_compile_definitions(tvr_sim PUBLIC TVR_SIM_HAVE_P4 TVR_SIM_HAVE_P1 TVR_SIM_HAVE_P8 TVR_MEM_ADDR_W=${TVR_MEM_ADDR_W})
target_compile_options(tvr_sim PRIVATE -Wno-unused-parameter)

foreach(_p 4 1 8)
  verilate(tvr_sim
    PREFIX Vtvr_top_p${_p}
    TOP_MODULE tvr_top
    TRACE_FST
    SOURCES ${CMAKE_SOURCE_DIR}/rtl/tvr.vlt ${TVR_RTL_SOURCES}
    VERILATOR_ARGS -Wall --assert -GLanes=${_p} -GMemAddrW=${TVR_MEM_ADDR_W} -GMaxBpW=${TVR_MAX_BP} -GMaxBpH=${TVR_MAX_BP}
                   --x-assign unique --x-initial unique
    OPT_FAST -O2 OPT_SLOW -O1 OPT_GLOBAL -O2)
endforeach()

foreach(_p 4 1 8)
  if(_p EQUAL 4)
    set(_exe tvr-sim)
  else()
    set(_exe tvr-sim-p${_p})
  endif()
  add_executable(${_exe} tvr_sim.cpp)
  target_link_libraries(${_exe} PRIVATE tvr_sim tvr_warnings)
  target_compile_definitions(${_exe} PRIVATE TVR_SIM_LANES=${_p})
endforeach()

# The reduced core of the iCE40 board (rtl/board/tvr_board_icebreaker.sv): P = 1, base plane
# up to 32 x 32, dims up to 32, no shading, slices, leaping, bilinear warp, compositing or
# event counters. Its model is the library tvr_sim_lite (sim_frame_lite) behind tvr-sim-lite
# and tests/rtl/units_lite.cmake.
set(TVR_LITE_MAX_BP 32)
set(TVR_LITE_MAX_DIM_LOG2 5)
set_property(GLOBAL PROPERTY TVR_LITE_MAX_BP ${TVR_LITE_MAX_BP})
set_property(GLOBAL PROPERTY TVR_LITE_MAX_DIM_LOG2 ${TVR_LITE_MAX_DIM_LOG2})
add_library(tvr_sim_lite STATIC sim_lite.cpp)
target_link_libraries(tvr_sim_lite PUBLIC tvr_sim)
target_compile_definitions(tvr_sim_lite PUBLIC TVR_LITE_MAX_BP=${TVR_LITE_MAX_BP}
                           TVR_LITE_MAX_DIM_LOG2=${TVR_LITE_MAX_DIM_LOG2})
target_compile_options(tvr_sim_lite PRIVATE -Wno-unused-parameter)
verilate(tvr_sim_lite
  PREFIX Vtvr_top_lite
  TOP_MODULE tvr_top
  TRACE_FST
  SOURCES ${CMAKE_SOURCE_DIR}/rtl/tvr.vlt ${TVR_RTL_SOURCES}
  VERILATOR_ARGS -Wall --assert -GLanes=1 -GMemAddrW=${TVR_MEM_ADDR_W} -GMaxBpW=${TVR_LITE_MAX_BP}
                 -GMaxBpH=${TVR_LITE_MAX_BP} -GMaxDimLog2=${TVR_LITE_MAX_DIM_LOG2} -GMaxOutstanding=4 -GRayOutstanding=4
                 -GHasShade=0 -GHasSlice=0 -GHasLeap=0 -GHasBilinear=0
                 -GHasEventCounters=0 -GHasComposite=0
                 --x-assign unique --x-initial unique
  OPT_FAST -O2 OPT_SLOW -O1 OPT_GLOBAL -O2)
add_executable(tvr-sim-lite tvr_sim.cpp)
target_link_libraries(tvr-sim-lite PRIVATE tvr_sim_lite tvr_warnings)
target_compile_definitions(tvr-sim-lite PRIVATE TVR_SIM_LANES=1 TVR_SIM_LITE=1)

# The random soak (make soak): random frames through both builds, each against the reference.
add_executable(tvr-soak tvr_soak.cpp)
target_link_libraries(tvr-soak PRIVATE tvr_sim tvr_warnings)
target_compile_definitions(tvr-soak PRIVATE TVR_SOAK_DATA_DIR="${TVR_DATA_DIR}")
