# isolation: the HHMM failure isolator. Depends on Eigen and the standard library
# only, so a real robot can link it without the simulator.
set(SUBSYS_DEPS Eigen3::Eigen)
faultline_module(isolation EXPORT
  SOURCES
    src/hmm.cc
    src/features.cc
    src/params.cc
    src/isolator.cc
    src/trace.cc
    src/calibration.cc
  PUBLIC_DEPS ${SUBSYS_DEPS})

# isolation_yaml: the versioned YAML parameter file loader (and the strict YAML
# reader every faultline loader shares). Separate so the core has no YAML dependency.
add_subdirectory(yaml)
