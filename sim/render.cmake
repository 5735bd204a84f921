# The OSMesa RGB-D camera (senses work), compiled into faultline_sim by sim/CMakeLists.txt.
# Sets FAULTLINE_SIM_RENDER_SOURCES (absolute paths) and FAULTLINE_SIM_RENDER_DEPS (targets).
# OSMesa has no CMake package; pkg-config gives it as the IMPORTED target PkgConfig::OSMesa,
# which provides the GL entry points too (Mesa's OSMesa exports them), so no libGL is linked.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMesa REQUIRED IMPORTED_TARGET osmesa)

set(FAULTLINE_SIM_RENDER_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/src/render/camera.cc
  ${CMAKE_CURRENT_LIST_DIR}/src/render/depth_noise.cc)
set(FAULTLINE_SIM_RENDER_DEPS PkgConfig::OSMesa)
