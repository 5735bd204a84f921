# isolation_yaml: the versioned YAML parameter file loader and writer, and the strict
# YAML reader (file:line:col errors) every faultline loader shares.
set(SUBSYS_DEPS faultline::isolation yaml-cpp)
faultline_module(isolation_yaml EXPORT
  SOURCES
    src/strict_yaml.cc
    src/params_yaml.cc
    src/params_writer.cc
  PUBLIC_DEPS ${SUBSYS_DEPS})
