# The fuzz targets (make fuzz, scripts/fuzz.sh): a project of its own, built with clang and
# libFuzzer, ASan and UBSan, over a sanitized copy of the reference library's sources.
#   cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14
cmake_minimum_required(VERSION 3.16)
project(tvr_fuzz LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
endif()

find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
find_path(GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)
# As ref/CMakeLists.txt: DICOM through GDCM, NIfTI through libnifti2.
find_package(GDCM REQUIRED)
find_path(NIFTI_INCLUDE_DIR nifti2_io.h PATH_SUFFIXES nifti REQUIRED)
find_library(NIFTI2_LIBRARY nifti2 REQUIRED)
find_library(ZNZ_LIBRARY znz REQUIRED)

set(_ref ${CMAKE_CURRENT_SOURCE_DIR}/../ref)
set(_san -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1)
file(GLOB_RECURSE _ref_sources CONFIGURE_DEPENDS ${_ref}/src/*.cpp)
# Without the OpenImageIO plugin (PNG is written without it): no target reads an image (the loader would fail
# with a clear error if one did).
list(REMOVE_ITEM _ref_sources ${_ref}/src/io/image_io_oiio.cpp)
set_source_files_properties(${_ref}/src/io/image_io_loader.cpp PROPERTIES COMPILE_DEFINITIONS
  "TVR_IMAGE_IO_PLUGIN_PATH=\"libtvr_image_io.so\";TVR_IMAGE_IO_PLUGIN_NAME=\"libtvr_image_io.so\"")
add_library(tvr_ref_fuzz STATIC ${_ref_sources})
target_include_directories(tvr_ref_fuzz PUBLIC ${_ref}/include ${GLM_INCLUDE_DIR}
                           PRIVATE ${GDCM_INCLUDE_DIRS} ${NIFTI_INCLUDE_DIR})
target_link_libraries(tvr_ref_fuzz PUBLIC ZLIB::ZLIB Threads::Threads ${CMAKE_DL_LIBS}
                      gdcmMSFF ${NIFTI2_LIBRARY} ${ZNZ_LIBRARY} m)
target_compile_options(tvr_ref_fuzz PUBLIC ${_san} PRIVATE -fsanitize=fuzzer-no-link)

function(tvr_fuzz_target name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE tvr_ref_fuzz)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer -Wall -Wextra)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_compile_definitions(${name} PRIVATE ${ARGN})
endfunction()

tvr_fuzz_target(fuzz_nrrd fuzz_volume.cpp TVR_FUZZ_EXT=".nrrd")
tvr_fuzz_target(fuzz_nhdr fuzz_volume.cpp TVR_FUZZ_EXT=".nhdr")
tvr_fuzz_target(fuzz_mha fuzz_volume.cpp TVR_FUZZ_EXT=".mha")
tvr_fuzz_target(fuzz_mhd fuzz_volume.cpp TVR_FUZZ_EXT=".mhd")
tvr_fuzz_target(fuzz_den fuzz_volume.cpp TVR_FUZZ_EXT=".den")
tvr_fuzz_target(fuzz_raw fuzz_raw.cpp)
tvr_fuzz_target(fuzz_tf fuzz_tf.cpp)
tvr_fuzz_target(fuzz_cli fuzz_cli.cpp)
