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
