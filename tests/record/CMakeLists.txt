# The typed episode record and the trace format: round trips, schema versions, errors.
faultline_test(record_test SOURCES episode_record_test.cc trace_file_test.cc LIBS faultline::record faultline::common)
