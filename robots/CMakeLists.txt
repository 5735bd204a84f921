# robots: URDF models and the loader/kinematics. urdfdom (+ tinyxml2, its XML parser, for
# line-numbered validation), orocos KDL + kdl_parser and assimp stay PRIVATE: none of their
# types appear in the public headers, which use Eigen only.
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
