cmake_minimum_required(VERSION 3.25)
project(faultline VERSION 0.1.0 DESCRIPTION "Testbed for robot failure isolation" LANGUAGES C CXX)

# Build options (MuJoCo style). With FAULTLINE_BUILD_SIM=OFF only the isolation
# core, its YAML parameter loader, the `faultline hmm|isolate` commands and their
# tests are built; Bullet, PCL, OpenCV, OSMesa, urdfdom and KDL are never searched.
option(FAULTLINE_BUILD_SIM "Build robots/, sim/ and perception/ (needs Bullet, PCL, OpenCV, OSMesa)" ON)
option(FAULTLINE_BUILD_TOOLS "Build the faultline command-line program" ON)
option(FAULTLINE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(FAULTLINE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(FAULTLINE_WERROR "Treat compiler warnings as errors (CI)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(FaultlineTargets)

set(FAULTLINE_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# Dependency rule (DESIGN.md section 1), bottom to top:
#   isolation -> Eigen, std          (isolation/yaml adds yaml-cpp, privately)
#   robots    -> urdfdom, KDL, assimp
#   sim       -> robots, Bullet, OSMesa
#   perception-> isolation (types), PCL, OpenCV
#   tools     -> everything
add_subdirectory(isolation)
if(FAULTLINE_BUILD_SIM)
  add_subdirectory(robots)
  add_subdirectory(sim)
  add_subdirectory(perception)
endif()
if(FAULTLINE_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(FAULTLINE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Exported package: find_package(faultline COMPONENTS isolation) in a user's project.
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/faultlineConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/faultlineConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/faultline)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/faultlineConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/faultlineConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/faultlineConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/faultline)
