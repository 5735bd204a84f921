# Every third-party package faultline uses, found once, here, for the parts being built.
# Modules link the imported targets this file makes available; none calls find_package.
#
#   always        Eigen3                                 (isolation)
#                 yaml-cpp                               (isolation_yaml)
#   tools         nlohmann_json, CLI11, fmt              (common, record, scoring, results, cli)
#                 OpenCV core/imgproc/imgcodecs          (scoring's figures; perception)
#                 OpenCV ml                              (learned: the forest baseline)
#   readers       urdfdom, orocos-kdl, kdl_parser,       (robots: with the simulator, or
#                 tinyxml/tinyxml2, assimp                for the fuzz targets without it)
#   sim           Bullet (double precision), OSMesa      (sim)
#                 PCL common..io                         (perception)
#                 OpenCV videoio (FFmpeg backend)        (video: the episode video)
#   tests         GTest/GMock
#   benchmarks    Google Benchmark
#
# Bullet, OSMesa, urdfdom, KDL, assimp and tinyxml2 ship pkg-config files, not CMake
# packages; with FAULTLINE_BUILD_SIM=OFF Bullet, OSMesa and PCL are never searched, and
# the URDF loader's libraries only for the fuzz targets (FAULTLINE_BUILD_READERS).

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)

if(FAULTLINE_BUILD_TOOLS OR FAULTLINE_BUILD_TESTS)
  find_package(nlohmann_json 3 REQUIRED)  # the record's JSON; the tests' golden files
endif()
if(FAULTLINE_BUILD_TOOLS)
  find_package(CLI11 REQUIRED)
  find_package(fmt REQUIRED)
endif()

if(FAULTLINE_BUILD_TOOLS OR FAULTLINE_BUILD_SIM)
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs ml)
endif()

if(FAULTLINE_BUILD_READERS)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(urdfdom REQUIRED IMPORTED_TARGET urdfdom)
  pkg_check_modules(orocos_kdl REQUIRED IMPORTED_TARGET orocos-kdl)
  pkg_check_modules(assimp REQUIRED IMPORTED_TARGET assimp)
  pkg_check_modules(tinyxml2 REQUIRED IMPORTED_TARGET tinyxml2)
  # kdl_parser's pkg-config file requires ROS packages Debian does not ship, and its
  # CMake config is catkin's; find the library and header directly.
  find_library(KDL_PARSER_LIBRARY kdl_parser REQUIRED)
  find_path(KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp REQUIRED)
  find_library(TINYXML_LIBRARY tinyxml REQUIRED)  # kdl_parser.hpp includes the old tinyxml too
endif()

if(FAULTLINE_BUILD_SIM)
  # The double-precision build: steadier contacts for friction grasps. Its Cflags carry
  # -DBT_USE_DOUBLE_PRECISION, which must reach every file that includes Bullet; the
  # imported target's include directories are SYSTEM, so -Wconversion stays quiet.
  pkg_check_modules(bullet REQUIRED IMPORTED_TARGET bullet-float64)
  # OSMesa provides the GL entry points too (Mesa's OSMesa exports them): no libGL.
  pkg_check_modules(OSMesa REQUIRED IMPORTED_TARGET osmesa)
  # Only the PCL components used: the full package drags in VTK and its include paths.
  find_package(PCL 1.13 REQUIRED COMPONENTS common search kdtree sample_consensus segmentation io)
  find_package(OpenCV 4 REQUIRED COMPONENTS videoio)
endif()

if(FAULTLINE_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(FAULTLINE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
