# tvr-view: the interactive window (SDL2, OpenGL 3.2, Dear ImGui from Debian's libimgui-dev with
# its SDL2 and OpenGL3 backends). Links the reference and, with TVR_BUILD_RTL, the Verilated
# core of tb/ for --rtl. Its own target: building tvr or tvr-sim does not build it.
pkg_check_modules(SDL2 REQUIRED IMPORTED_TARGET sdl2)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(OpenGL REQUIRED)

add_library(tvr_view_core STATIC viewer_state.cpp frame_source.cpp)
target_include_directories(tvr_view_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tvr_view_core PUBLIC tvr_ref PRIVATE tvr_warnings)
get_property(_tvr_sim_available GLOBAL PROPERTY TVR_SIM_AVAILABLE)
if(TVR_BUILD_RTL AND _tvr_sim_available)
  target_link_libraries(tvr_view_core PUBLIC tvr_sim)
  target_compile_definitions(tvr_view_core PRIVATE TVR_VIEW_HAVE_RTL)
endif()

add_executable(tvr-view tvr_view.cpp)
target_link_libraries(tvr-view PRIVATE tvr_view_core PkgConfig::SDL2 PkgConfig::IMGUI OpenGL::GL ${CMAKE_DL_LIBS}
                      tvr_warnings)
