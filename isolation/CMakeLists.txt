# isolation: the HHMM failure isolator. Depends on Eigen and the standard library
# only, so a real robot can link it without the simulator.
set(SUBSYS_DEPS Eigen3::Eigen)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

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
find_package(yaml-cpp REQUIRED)
faultline_module(isolation_yaml EXPORT
  SOURCES
    yaml/src/strict_yaml.cc
    yaml/src/params_yaml.cc
    yaml/src/params_writer.cc
  PUBLIC_DEPS faultline::isolation yaml-cpp)
target_include_directories(faultline_isolation_yaml PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/yaml/include>)
install(DIRECTORY yaml/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
