# sim: the Bullet world, the robot instance, action controllers, pressure sensors, fault
# injection, and the OSMesa RGB-D camera with its depth noise model.
set(SUBSYS_DEPS faultline::robots Eigen3::Eigen)
set(SUBSYS_PRIVATE_DEPS PkgConfig::bullet PkgConfig::OSMesa)
faultline_module(sim
  SOURCES
    src/random.cc
    src/world_config.cc
    src/world.cc
    src/controllers.cc
    src/episode.cc
    src/faults.cc
    src/render/camera.cc
    src/render/depth_noise.cc
  PUBLIC_DEPS ${SUBSYS_DEPS}
  PRIVATE_DEPS ${SUBSYS_PRIVATE_DEPS})
