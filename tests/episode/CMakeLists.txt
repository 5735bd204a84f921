# The episode loop in tools/: perception-driven monitor, isolator in the loop, fault
# regression scenarios against golden records.
faultline_test(episode_loop_test SOURCES episode_loop_test.cc LIBS faultline_tools)
faultline_test(episode_regression_test SOURCES regression_test.cc LIBS faultline_tools)
faultline_test(episode_monitor_test SOURCES monitor_test.cc LIBS faultline_tools)
faultline_test(episode_calibrate_test SOURCES calibrate_test.cc LIBS faultline_tools)
