# robots: URDF models and the loader/kinematics. Depends on urdfdom (+ tinyxml2,
# its XML parser, for line-numbered validation), orocos KDL + kdl_parser, assimp
# and Eigen; none of their types appear in the public headers, so all are PRIVATE
# except Eigen.
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
pkg_check_modules(urdfdom REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(orocos_kdl REQUIRED IMPORTED_TARGET orocos-kdl)
pkg_check_modules(assimp REQUIRED IMPORTED_TARGET assimp)
pkg_check_modules(tinyxml2 REQUIRED IMPORTED_TARGET tinyxml2)
# kdl_parser's pkg-config file requires ROS packages Debian does not ship, and its
# CMake config is catkin's; find the library and header directly.
find_library(KDL_PARSER_LIBRARY kdl_parser REQUIRED)
find_path(KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp REQUIRED)
find_library(TINYXML_LIBRARY tinyxml REQUIRED)  # kdl_parser.hpp includes the old tinyxml too

set(SUBSYS_DEPS Eigen3::Eigen)
set(SUBSYS_PRIVATE_DEPS PkgConfig::urdfdom PkgConfig::orocos_kdl PkgConfig::assimp PkgConfig::tinyxml2
    ${KDL_PARSER_LIBRARY} ${TINYXML_LIBRARY})

faultline_module(robots
  SOURCES
    src/urdf_loader.cc
    src/mesh_loader.cc
    src/kinematics.cc
  PUBLIC_DEPS ${SUBSYS_DEPS}
  PRIVATE_DEPS ${SUBSYS_PRIVATE_DEPS})
target_include_directories(faultline_robots SYSTEM PRIVATE ${KDL_PARSER_INCLUDE_DIR})
