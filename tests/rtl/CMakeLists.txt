# RTL tests: the unit benches of each part (units_*.cmake, when present), the core-level
# tests of tvr_top (registers, errors) and the whole-frame image tests (tests/image/) through
# the testbench library tvr_sim, and the lint checks of scripts/lint.sh.
option(TVR_BOARD_TESTS "Build the board-level benches (tests/rtl/units_board.cmake)" ON)
set(_tvr_units units_raycast units_shade)
if(TVR_BOARD_TESTS)
  list(APPEND _tvr_units units_board)
endif()
foreach(_units IN LISTS _tvr_units)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_units}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${_units}.cmake)
  endif()
endforeach()

# Lint as tests (the same script as `make lint`).
add_test(NAME lint/verilator COMMAND ${CMAKE_SOURCE_DIR}/scripts/lint.sh --verilator
         --log-dir ${CMAKE_BINARY_DIR}/lint)
# Yosys from a copy of the tree in the system's temporary folder (tests/lint_anywhere.sh): the
# yowasp (WASI) run must reach the files from wherever a clone lives.
add_test(NAME lint/yosys COMMAND ${CMAKE_SOURCE_DIR}/tests/lint_anywhere.sh ${CMAKE_SOURCE_DIR} --yosys
         --log-dir ${CMAKE_BINARY_DIR}/lint)
set_tests_properties(lint/verilator PROPERTIES LABELS "rtl;lint" TIMEOUT 1200)
# A generic synthesis of the whole core takes minutes: [slow].
set_tests_properties(lint/yosys PROPERTIES LABELS "rtl;lint;slow" TIMEOUT 3600)

get_property(_sim GLOBAL PROPERTY TVR_SIM_AVAILABLE)
if(NOT _sim)
  message(WARNING "the tvr_top and image tests are not built: the testbench is not (see tb/)")
  return()
endif()

add_executable(tvr_top_tests ${CMAKE_SOURCE_DIR}/tests/main.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_regmap.cpp ${CMAKE_CURRENT_SOURCE_DIR}/test_top.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_faults.cpp)
target_link_libraries(tvr_top_tests PRIVATE tvr_sim Catch2::Catch2 tvr_warnings)
target_compile_definitions(tvr_top_tests PRIVATE TVR_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# [slow] cases get the ctest label "slow" only (make test-fast leaves them out); the rest
# "rtl" or "image". (Catch2 v2 discovery cannot pass a list of labels.)
catch_discover_tests(tvr_top_tests TEST_PREFIX "rtl/" TEST_SPEC "~[slow]" PROPERTIES TIMEOUT 900 LABELS rtl)
catch_discover_tests(tvr_top_tests TEST_PREFIX "rtl/" TEST_SPEC "[slow]" PROPERTIES TIMEOUT 1800 LABELS slow)

file(GLOB _image_tests CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/image/*.cpp)
add_executable(tvr_image_tests ${CMAKE_SOURCE_DIR}/tests/main.cpp ${_image_tests})
target_include_directories(tvr_image_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/image)
target_link_libraries(tvr_image_tests PRIVATE tvr_sim Catch2::Catch2 tvr_warnings)
target_compile_definitions(tvr_image_tests PRIVATE TVR_DATA_DIR="${TVR_DATA_DIR}")
catch_discover_tests(tvr_image_tests TEST_PREFIX "image/" TEST_SPEC "~[slow]" PROPERTIES TIMEOUT 900 LABELS image)
catch_discover_tests(tvr_image_tests TEST_PREFIX "image/" TEST_SPEC "[slow]" PROPERTIES TIMEOUT 3600 LABELS slow)

# A fixed-seed slice of the random soak (make soak runs the long campaign with fresh seeds).
add_test(NAME soak/slice COMMAND tvr-soak --frames 400 --seed 1)
set_tests_properties(soak/slice PROPERTIES LABELS rtl TIMEOUT 900)

# The reduced core of the iCE40 board (no shading, no slices).
include(${CMAKE_CURRENT_SOURCE_DIR}/units_lite.cmake)
