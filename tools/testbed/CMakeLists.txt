# testbed: the simulator in the loop: scenario files, the sim -> perception sensor bridge,
# the observer-based monitor, the episode loop producing typed records, and the reference
# scenes the senses' tests and benchmarks render.
set(SUBSYS_DEPS faultline::sim faultline::perception faultline::isolation faultline::record faultline::learned)
faultline_module(testbed
  SOURCES
    src/scenario_loader.cc
    src/monitor.cc
    src/object_tracker.cc
    src/episode_loop.cc
    src/reference_scenes.cc
    src/scenario_runs.cc
  PUBLIC_DEPS ${SUBSYS_DEPS}
  PRIVATE_DEPS faultline::common faultline::robots faultline::isolation_yaml faultline::version fmt::fmt)
