# The testbed: scenario files, bundled scenarios end to end, fault injection on scenarios,
# the perception-driven monitor, the episode loop with the isolator in the loop, and the
# fault regression scenarios against golden records.
faultline_test(testbed_scenario_loader_test SOURCES scenario_loader_test.cc LIBS faultline::scenario faultline::isolation_yaml)
faultline_test(testbed_episode_test SOURCES episode_test.cc LIBS faultline::testbed faultline::robots)
faultline_test(testbed_faults_test SOURCES faults_test.cc LIBS faultline::testbed faultline::robots)
faultline_test(testbed_monitor_test SOURCES monitor_test.cc LIBS faultline::testbed)
faultline_test(testbed_episode_loop_test SOURCES episode_loop_test.cc
  LIBS faultline::testbed faultline::learned faultline::scoring faultline::isolation_yaml faultline::common)
faultline_test(testbed_regression_test SOURCES regression_test.cc
  LIBS faultline::testbed faultline::isolation_yaml faultline::common)
faultline_test(testbed_object_tracker_test SOURCES object_tracker_test.cc LIBS faultline::testbed)
faultline_test(testbed_closed_loop_test SOURCES closed_loop_test.cc
  LIBS faultline::testbed faultline::isolation_yaml faultline::common)
