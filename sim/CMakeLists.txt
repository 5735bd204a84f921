# sim_base: the parts of sim that need neither Bullet nor OSMesa: the world and scenario
# description with its validation (world_config), fault specifications (fault_spec), the
# seeded random streams and the depth-noise model. The scenario reader builds on it
# alone, so it is built for the fuzz targets without the simulator too.
faultline_module(sim_base
  SOURCES
    src/world_config.cc
    src/fault_spec.cc
    src/random.cc
    src/render/depth_noise.cc
  PUBLIC_DEPS Eigen3::Eigen)

if(FAULTLINE_BUILD_SIM)
  # sim: the Bullet world, the robot instance, action controllers, pressure sensors, fault
  # injection, and the OSMesa RGB-D camera.
  set(SUBSYS_DEPS faultline::sim_base faultline::robots Eigen3::Eigen)
  set(SUBSYS_PRIVATE_DEPS PkgConfig::bullet PkgConfig::OSMesa)
  faultline_module(sim
    SOURCES
      src/world.cc
      src/controllers.cc
      src/episode.cc
      src/faults.cc
      src/render/camera.cc
    PUBLIC_DEPS ${SUBSYS_DEPS}
    PRIVATE_DEPS ${SUBSYS_PRIVATE_DEPS})
endif()
