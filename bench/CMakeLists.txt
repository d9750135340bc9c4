# volpack_bench: VolPack (Debian libvolpack1-dev) on the same volume and view, for make bench.
# Built only when VolPack is installed (scripts/setup-deps.sh installs it).
find_path(VOLPACK_INCLUDE_DIR volpack.h)
find_library(VOLPACK_LIBRARY volpack)
if(VOLPACK_INCLUDE_DIR AND VOLPACK_LIBRARY)
  add_executable(volpack_bench volpack_bench.c)
  set_target_properties(volpack_bench PROPERTIES C_STANDARD 11)
  target_compile_definitions(volpack_bench PRIVATE _POSIX_C_SOURCE=200809L)
  target_include_directories(volpack_bench PRIVATE ${VOLPACK_INCLUDE_DIR})
  target_link_libraries(volpack_bench PRIVATE ${VOLPACK_LIBRARY} m tvr_warnings)
else()
  message(STATUS "VolPack not found: make bench runs without its comparison (scripts/setup-deps.sh installs it)")
endif()
