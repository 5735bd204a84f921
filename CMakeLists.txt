cmake_minimum_required(VERSION 3.25)
project(faultline VERSION 0.1.0 DESCRIPTION "Testbed for robot failure isolation" LANGUAGES C CXX)

# Build options (MuJoCo style). With FAULTLINE_BUILD_SIM=OFF only the isolation core,
# its YAML loader, the tools that need no simulator (faultline hmm, isolate, report,
# calibrate, merge) and their tests are built; Bullet, PCL, OSMesa, urdfdom and KDL are
# never searched.
option(FAULTLINE_BUILD_SIM "Build robots/, sim/, perception/ and the testbed (needs Bullet, PCL, OSMesa)" ON)
option(FAULTLINE_BUILD_TOOLS "Build the tools libraries and the faultline program" ON)
option(FAULTLINE_BUILD_TESTS "Build the GoogleTest suites" ON)
# The simulator's own suites (robots, sim, render, perception, testbed, campaign, slurm and
# the isolation-only consumer check). The `asan` preset builds the simulator without them:
# it runs the program's episodes and a campaign (tests/cli) under the sanitizers instead.
option(FAULTLINE_SIM_SUITES "With FAULTLINE_BUILD_SIM, build the simulator's own test suites" ON)
option(FAULTLINE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(FAULTLINE_WERROR "Treat compiler warnings as errors (CI)" OFF)
# Sanitizers for every target (the `asan` and `fuzz` presets): a -fsanitize= list such as
# "address,undefined". Any report aborts (-fno-sanitize-recover), so a test fails on it.
set(FAULTLINE_SANITIZERS "" CACHE STRING "Comma-separated -fsanitize= list for every target (empty: none)")
# libFuzzer programs for the strict readers (tests/fuzz); clang only. Every library is
# instrumented for coverage (fuzzer-no-link); only the fuzz programs link libFuzzer.
option(FAULTLINE_FUZZ "Build the libFuzzer targets in tests/fuzz (clang)" OFF)
# The scenario, campaign and URDF readers need neither Bullet, OSMesa nor PCL: robots/,
# sim's specifications (sim_base), the perception parameters (perception_params) and the
# readers' libraries (tools' scenario and campaign_spec). They are built with the
# simulator, and without it for their fuzz targets (the `fuzz` preset).
if(FAULTLINE_BUILD_SIM OR (FAULTLINE_FUZZ AND FAULTLINE_BUILD_TOOLS))
  set(FAULTLINE_BUILD_READERS ON)
else()
  set(FAULTLINE_BUILD_READERS OFF)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

if(FAULTLINE_SANITIZERS)
  add_compile_options(-fsanitize=${FAULTLINE_SANITIZERS} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${FAULTLINE_SANITIZERS})
endif()
if(FAULTLINE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FAULTLINE_FUZZ needs clang (libFuzzer); use the `fuzz` preset")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(FaultlineDependencies)
include(FaultlineTargets)

set(FAULTLINE_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
# Bundled data (scenarios, parameters, robot models) in an installed tree, relative to the
# prefix; the program looks there first and falls back to the source tree.
set(FAULTLINE_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/faultline)

# The generated version header (faultline/version.h), shared by every library.
configure_file(cmake/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/faultline/version.h @ONLY)
add_library(faultline_version INTERFACE)
add_library(faultline::version ALIAS faultline_version)
set_target_properties(faultline_version PROPERTIES EXPORT_NAME version)
target_include_directories(faultline_version INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
install(TARGETS faultline_version EXPORT faultlineTargets)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/faultline/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/faultline)

# Dependency rule (README "Layout and the dependency rule"), bottom to top:
#   isolation  -> Eigen, std            (isolation/yaml adds yaml-cpp)
#   robots     -> urdfdom, KDL, assimp
#   sim        -> robots, Bullet, OSMesa     (sim_base: Eigen only)
#   perception -> isolation (types), PCL, OpenCV    (perception_params: isolation only)
#   tools      -> common < record < learned < scoring < results   (no simulator)
#                 scenario (sim_base, perception_params, robots) < campaign_spec (readers)
#                 testbed (sim, perception) < campaign      (simulator)
#                 cli: the faultline program over all of them
add_subdirectory(isolation)
if(FAULTLINE_BUILD_READERS)
  add_subdirectory(robots)
  add_subdirectory(sim)         # without the simulator: sim_base only
  add_subdirectory(perception)  # without the simulator: perception_params only
endif()
if(FAULTLINE_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(FAULTLINE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Bundled data for an installed faultline program.
if(FAULTLINE_BUILD_TOOLS)
  install(DIRECTORY scenarios/ DESTINATION ${FAULTLINE_INSTALL_DATADIR}/scenarios)
  if(FAULTLINE_BUILD_SIM)
    install(DIRECTORY robots/urdf/ DESTINATION ${FAULTLINE_INSTALL_DATADIR}/robots/urdf)
  endif()
endif()

# One exported package with components: find_package(faultline COMPONENTS isolation
# isolation_yaml) in a user's project.
include(CMakePackageConfigHelpers)
install(EXPORT faultlineTargets NAMESPACE faultline::
        FILE faultlineTargets.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/faultline)
configure_package_config_file(cmake/faultlineConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/faultlineConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/faultline)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/faultlineConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/faultlineConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/faultlineConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/faultline)
