faultline_test(isolation_yaml_test SOURCES params_yaml_test.cc params_writer_test.cc strict_yaml_test.cc
  LIBS faultline::isolation_yaml)
