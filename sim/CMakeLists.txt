# sim: the Bullet world, the robot instance, action controllers, pressure sensors.
# The OSMesa camera's sources and dependencies are declared by the senses work in
# render.cmake, which sets FAULTLINE_SIM_RENDER_SOURCES and FAULTLINE_SIM_RENDER_DEPS.
include(${CMAKE_CURRENT_SOURCE_DIR}/render.cmake OPTIONAL)

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# The double-precision build: steadier contacts for friction grasps. Its Cflags carry
# -DBT_USE_DOUBLE_PRECISION, which must reach every file that includes Bullet; the
# imported target's include directories are SYSTEM, so -Wconversion stays quiet.
pkg_check_modules(bullet REQUIRED IMPORTED_TARGET bullet-float64)

set(SUBSYS_DEPS faultline::robots Eigen3::Eigen)
set(SUBSYS_PRIVATE_DEPS PkgConfig::bullet ${FAULTLINE_SIM_RENDER_DEPS})

faultline_module(sim
  SOURCES
    src/random.cc
    src/world_config.cc
    src/world.cc
    src/controllers.cc
    src/episode.cc
    src/faults.cc
    ${FAULTLINE_SIM_RENDER_SOURCES}
  PUBLIC_DEPS ${SUBSYS_DEPS}
  PRIVATE_DEPS ${SUBSYS_PRIVATE_DEPS})
