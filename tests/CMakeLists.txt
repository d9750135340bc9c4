# Catch2 tests, tagged [ref] [rtl] [image] [slow]; ctest runs each test case on its own.
file(GLOB TVR_REF_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ref/*.cpp)
add_executable(tvr_ref_tests main.cpp ${TVR_REF_TESTS})
target_link_libraries(tvr_ref_tests PRIVATE tvr_ref Catch2::Catch2 tvr_warnings)
# Debian's python3 (python3-nibabel, python3-numpy) writes the NIfTI/DICOM fixtures.
find_program(TVR_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
target_compile_definitions(tvr_ref_tests PRIVATE TVR_DATA_DIR="${TVR_DATA_DIR}"
                           TVR_SOURCE_DIR="${CMAKE_SOURCE_DIR}" TVR_TVR_EXE="$<TARGET_FILE:tvr>"
                           TVR_PYTHON3="${TVR_PYTHON3}")
# The [slow] cases get the ctest label "slow" (make test-fast leaves them out).
catch_discover_tests(tvr_ref_tests TEST_SPEC "~[slow]" TEST_PREFIX "ref/" PROPERTIES TIMEOUT 600)
catch_discover_tests(tvr_ref_tests TEST_SPEC "[slow]" TEST_PREFIX "ref/" PROPERTIES TIMEOUT 1200 LABELS slow)

if(TVR_BUILD_RTL AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/rtl/CMakeLists.txt)
  add_subdirectory(rtl)
endif()

# tvr.core under FuseSoC 2.4 / edalize 0.6 in a new virtual environment (wheels cached by
# scripts/setup-deps.sh): file lists, the lint target (and that it fails on a bad core), the
# board targets' projects.
add_test(NAME fusesoc/lint COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fusesoc/fusesoc_check.sh ${CMAKE_SOURCE_DIR}
         ${CMAKE_BINARY_DIR}/fusesoc-check)
set_tests_properties(fusesoc/lint PROPERTIES TIMEOUT 600)

# tvr view under Xvfb: the window's pixels against tvr's image of the same view.
add_test(NAME viewer/screenshot COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/viewer/view_screenshot.sh $<TARGET_FILE:tvr>
         $<TARGET_FILE:tvr-view> ${TVR_DATA_DIR} ${CMAKE_BINARY_DIR}/view-test)
set_tests_properties(viewer/screenshot PROPERTIES TIMEOUT 900)
if(TVR_BUILD_RTL)
  add_test(NAME viewer/screenshot-rtl COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/viewer/view_screenshot.sh $<TARGET_FILE:tvr>
           $<TARGET_FILE:tvr-view> ${TVR_DATA_DIR} ${CMAKE_BINARY_DIR}/view-test-rtl --rtl)
  set_tests_properties(viewer/screenshot-rtl PROPERTIES LABELS rtl TIMEOUT 900)
endif()

# Every command shown in a README runs (examples), names only real flags (synopses) or real
# make targets, and the README's help block is `tvr --help` (tests/docs/readme_commands.py).
set(_readme_bins --bin tvr=$<TARGET_FILE:tvr>)
foreach(_prog tvr-sim tvr-soak tvr-sim-ulx3s)
  if(TARGET ${_prog})
    list(APPEND _readme_bins --bin ${_prog}=$<TARGET_FILE:${_prog}>)
  endif()
endforeach()
add_test(NAME docs/readme-commands
         COMMAND ${TVR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/docs/readme_commands.py --top ${CMAKE_SOURCE_DIR}
                 --data ${TVR_DATA_DIR} --scratch ${CMAKE_CURRENT_BINARY_DIR}/readme-commands ${_readme_bins})
set_tests_properties(docs/readme-commands PROPERTIES TIMEOUT 900)
