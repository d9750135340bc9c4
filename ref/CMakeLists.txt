# tvr_ref: the golden model as a library; tvr: its command line.
# Sources by layer: io/ (volume and image files), host/ (view and frame set-up), model/ (the
# stage classes), oracle/ (the float ideal), cli/ (the command-line options).
file(GLOB_RECURSE TVR_REF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(tvr_ref STATIC ${TVR_REF_SOURCES})
target_include_directories(tvr_ref PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${GLM_INCLUDE_DIR})
target_link_libraries(tvr_ref PUBLIC PkgConfig::OIIO ZLIB::ZLIB Threads::Threads PRIVATE tvr_warnings)

add_executable(tvr cli/tvr.cpp)
target_link_libraries(tvr PRIVATE tvr_ref tvr_warnings)
