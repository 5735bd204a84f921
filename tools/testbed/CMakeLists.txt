# scenario: the scenario file reader and its checks (scenario_loader.h), on the simulator's
# specifications, the perception and monitor parameters and the URDF loader; no Bullet,
# OSMesa or PCL. Built with the simulator, and for the fuzz targets without it.
faultline_module(scenario
  SOURCES
    src/scenario_loader.cc
    src/monitor_params.cc
    src/params_fit.cc
  PUBLIC_DEPS faultline::sim_base faultline::perception_params faultline::isolation
  PRIVATE_DEPS faultline::common faultline::robots faultline::isolation_yaml fmt::fmt)

if(FAULTLINE_BUILD_SIM)
  # testbed: the simulator in the loop: the sim -> perception sensor bridge, the
  # observer-based monitor, the episode loop producing typed records, and the reference
  # scenes the senses' tests and benchmarks render.
  set(SUBSYS_DEPS faultline::scenario faultline::sim faultline::perception faultline::isolation faultline::record
      faultline::learned)
  faultline_module(testbed
    SOURCES
      src/monitor.cc
      src/object_tracker.cc
      src/episode_loop.cc
      src/reference_scenes.cc
      src/scenario_runs.cc
    PUBLIC_DEPS ${SUBSYS_DEPS}
    PRIVATE_DEPS faultline::common faultline::robots faultline::isolation_yaml faultline::version fmt::fmt)
endif()
