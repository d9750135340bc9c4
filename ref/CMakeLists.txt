# tvr_ref: the golden model as a library; tvr: its command line.
# Sources by layer: io/ (volume and image files), host/ (view and frame set-up), model/ (the
# stage classes), fast/ (the fast path), oracle/ (the float ideal), cli/ (the command-line
# options).
file(GLOB_RECURSE TVR_REF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# The OpenImageIO side of image I/O is a plugin, loaded only when an image is read or written
# in a format other than PNG (src/io/image_io_plugin.h): OpenImageIO's libraries cost a
# process more than a render.
set(TVR_IMAGE_IO_PLUGIN_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/io/image_io_oiio.cpp)
list(REMOVE_ITEM TVR_REF_SOURCES ${TVR_IMAGE_IO_PLUGIN_SOURCES})
add_library(tvr_image_io MODULE ${TVR_IMAGE_IO_PLUGIN_SOURCES})
target_include_directories(tvr_image_io PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tvr_image_io PRIVATE PkgConfig::OIIO tvr_warnings)
set_target_properties(tvr_image_io PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden)

add_library(tvr_ref STATIC ${TVR_REF_SOURCES})
target_include_directories(tvr_ref PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${GLM_INCLUDE_DIR})
# DICOM through GDCM, NIfTI through libnifti2 (Debian libgdcm-dev, libnifti2-dev).
find_package(GDCM REQUIRED)
# Debian 12's NIFTIConfig.cmake points at /usr/lib (the libraries are in the multiarch folder):
# find the header and libraries directly.
find_path(NIFTI_INCLUDE_DIR nifti2_io.h PATH_SUFFIXES nifti REQUIRED)
find_library(NIFTI2_LIBRARY nifti2 REQUIRED)
find_library(ZNZ_LIBRARY znz REQUIRED)
target_include_directories(tvr_ref PRIVATE ${GDCM_INCLUDE_DIRS} ${NIFTI_INCLUDE_DIR})
target_link_libraries(tvr_ref PUBLIC ZLIB::ZLIB Threads::Threads ${CMAKE_DL_LIBS}
                      PRIVATE tvr_warnings gdcmMSFF ${NIFTI2_LIBRARY} ${ZNZ_LIBRARY} m)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/io/image_io_loader.cpp PROPERTIES COMPILE_DEFINITIONS
  "TVR_IMAGE_IO_PLUGIN_PATH=\"$<TARGET_FILE:tvr_image_io>\";TVR_IMAGE_IO_PLUGIN_NAME=\"$<TARGET_FILE_NAME:tvr_image_io>\"")
add_dependencies(tvr_ref tvr_image_io)

add_executable(tvr cli/tvr.cpp)
target_link_libraries(tvr PRIVATE tvr_ref tvr_warnings)
# `tvr view` runs tvr-view (viewer/); the path only, no build dependency.
target_compile_definitions(tvr PRIVATE TVR_VIEW_EXE="${CMAKE_BINARY_DIR}/viewer/tvr-view")
