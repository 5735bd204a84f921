# The typed episode record and the trace format: round trips, schema versions, errors;
# the episode summary.
faultline_test(record_test SOURCES episode_record_test.cc trace_file_test.cc summary_test.cc LIBS faultline::record faultline::common)
