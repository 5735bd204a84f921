#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "faultline/robots/robot_model.h"
#include "test_paths.h"

namespace faultline::robots {
namespace {

using ::testing::HasSubstr;
using faultline::testing::SourcePath;

const std::string kBundled = SourcePath("robots/urdf/faultline_mm.urdf");

TEST(UrdfLoader, BundledRobotIsATreeWithPhysicalLinks) {
  const RobotModel m = LoadRobotModel(kBundled);
  ASSERT_EQ(m.joints.size() + 1, m.links.size());
  for (std::size_t i = 0; i < m.joints.size(); ++i) {
    EXPECT_EQ(m.joints[i].child_link, static_cast<int>(i) + 1);
    EXPECT_LT(m.joints[i].parent_link, m.joints[i].child_link) << "parents precede children";
  }
  for (std::size_t i = 1; i < m.links.size(); ++i) {
    EXPECT_GT(m.links[i].mass_kg, 0.0) << m.links[i].name;
    EXPECT_TRUE((m.links[i].inertia_diag_kgm2.array() > 0.0).all()) << m.links[i].name;
  }
  EXPECT_DOUBLE_EQ(m.links[m.LinkIndex("left_pad")].lateral_friction, 1.5);
  EXPECT_DOUBLE_EQ(m.links[m.LinkIndex("base_link")].lateral_friction, 0.8) << "default";
  const Joint& right = m.joints[m.JointIndex("right_finger_joint")];
  EXPECT_EQ(right.mimic_joint, "left_finger_joint");
  EXPECT_EQ(m.joints[m.JointIndex("elbow")].type, JointType::kRevolute);
  EXPECT_DOUBLE_EQ(m.joints[m.JointIndex("elbow")].upper, 2.6);
}

TEST(UrdfLoader, MeshesResolveThroughPackageDirsAndRelativePaths) {
  LoadOptions options;
  options.package_dirs = {SourcePath("tests/data/robots")};
  const RobotModel m = LoadRobotModel(SourcePath("tests/data/robots/mesh_robot.urdf"), options);
  const Link& base = m.links.at(0);
  ASSERT_EQ(base.visuals.size(), 1u);
  ASSERT_EQ(base.collisions.size(), 1u);
  // A cube is 6 faces of 2 triangles of 3 vertices.
  EXPECT_EQ(base.visuals[0].mesh_vertices.size(), 36u);
  EXPECT_EQ(base.collisions[0].mesh_vertices.size(), 36u);
  EXPECT_EQ(base.visuals[0].size_m, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_THAT(base.visuals[0].mesh_path, HasSubstr("faultline_test/meshes/cube.obj"));
  EXPECT_THAT(base.collisions[0].mesh_path, HasSubstr("tests/data/robots/cube.stl"));
}

TEST(UrdfLoader, PackageMeshWithoutSearchPathIsAnError) {
  try {
    LoadRobotModel(SourcePath("tests/data/robots/mesh_robot.urdf"));
    FAIL() << "expected UrdfError";
  } catch (const UrdfError& e) {
    EXPECT_THAT(e.what(), HasSubstr("mesh_robot.urdf: link 'base': mesh 'package://faultline_test/meshes/cube.obj' not found"));
  }
}

struct BadUrdf {
  const char* name;
  std::string xml;
  const char* expected;  // substring of the message, after "bad.urdf"
};

// A valid two-link skeleton with a hole for one joint's details.
std::string Robot(const std::string& body) { return "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n" + body + "</robot>\n"; }
const std::string kLinks = "<link name=\"a\"/>\n<link name=\"b\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n";
std::string JointAB(const std::string& extra) {
  return "<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>" + extra + "</joint>\n";
}

class UrdfErrors : public ::testing::TestWithParam<BadUrdf> {};

TEST_P(UrdfErrors, NameTheFileAndElement) {
  const BadUrdf& c = GetParam();
  try {
    LoadRobotModelFromString(c.xml, "bad.urdf", SourcePath("tests/data/robots"));
    FAIL() << "expected UrdfError for " << c.name;
  } catch (const UrdfError& e) {
    EXPECT_THAT(e.what(), HasSubstr("bad.urdf"));
    EXPECT_THAT(e.what(), HasSubstr(c.expected));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Table, UrdfErrors,
    ::testing::Values(
        BadUrdf{"BadXml", "<robot name=\"r\"><link name=\"a\"></robot>", "bad.urdf:1: XML syntax error"},
        BadUrdf{"NoRobot", "<?xml version=\"1.0\"?>\n<thing/>", "no <robot> root element"},
        BadUrdf{"MissingLink",
                Robot("<link name=\"a\"/>\n<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"ghost\"/></joint>\n"),
                "bad.urdf:4: joint 'j' refers to missing link 'ghost'"},
        BadUrdf{"TwoParents",
                Robot(kLinks + "<link name=\"c\"/>\n" +
                      "<joint name=\"j1\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"
                      "<joint name=\"j2\" type=\"fixed\"><parent link=\"c\"/><child link=\"b\"/></joint>\n"),
                "joint 'j2': link 'b' already has parent joint 'j1'"},
        BadUrdf{"Loop",
                Robot(kLinks + "<link name=\"c\"/>\n" +
                      "<joint name=\"j1\" type=\"fixed\"><parent link=\"b\"/><child link=\"c\"/></joint>\n"
                      "<joint name=\"j2\" type=\"fixed\"><parent link=\"c\"/><child link=\"b\"/></joint>\n"),
                "its joints form a loop"},
        BadUrdf{"NanLimit", Robot(kLinks + JointAB("<limit lower=\"nan\" upper=\"1\" effort=\"1\" velocity=\"1\"/>")),
                "joint 'j': <limit> attribute 'lower' = 'nan' is not a finite number"},
        BadUrdf{"InfiniteOrigin", Robot(kLinks + JointAB("<origin xyz=\"0 inf 0\"/><limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/>")),
                "joint 'j': <origin> attribute 'xyz'"},
        BadUrdf{"MissingLimit", Robot(kLinks + JointAB("")), "joint 'j': a revolute joint needs <limit>"},
        BadUrdf{"InvertedLimit", Robot(kLinks + JointAB("<limit lower=\"1\" upper=\"0\" effort=\"1\" velocity=\"1\"/>")),
                "joint 'j': limit lower > upper"},
        BadUrdf{"FloatingJoint",
                Robot(kLinks + "<joint name=\"j\" type=\"floating\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"),
                "joint 'j': type 'floating' is not supported"},
        BadUrdf{"MissingMesh",
                Robot("<link name=\"a\"><visual><geometry><mesh filename=\"nowhere.stl\"/></geometry></visual></link>\n"),
                "link 'a': mesh 'nowhere.stl' not found"},
        BadUrdf{"UnreadableMesh",
                Robot("<link name=\"a\"><visual><geometry><mesh filename=\"mesh_robot.urdf\"/></geometry></visual></link>\n"),
                "link 'a': cannot read mesh"},
        BadUrdf{"NegativeMass",
                Robot("<link name=\"a\"><inertial><mass value=\"-1\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n"),
                "link 'a': negative mass"},
        BadUrdf{"UnphysicalInertia",
                Robot("<link name=\"a\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"5\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n"),
                "link 'a': inertia tensor is not physical"},
        BadUrdf{"MovedLinkWithoutMass",
                Robot("<link name=\"a\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n"
                      "<link name=\"b\"/>\n" +
                      JointAB("<limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/>")),
                "joint 'j' moves link 'b', which has no mass"},
        BadUrdf{"NoMassAnywhere", Robot("<link name=\"a\"/>\n<link name=\"b\"/>\n<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"),
                "no link has a mass"},
        BadUrdf{"DuplicateLink", Robot("<link name=\"a\"/>\n<link name=\"a\"/>\n"), "bad.urdf:4: link 'a' is defined twice"},
        // Found by the urdf_model fuzz target: tinyxml2 (the loader's checks) keeps the
        // unknown entity in "&a", urdfdom's TinyXML does not, and the loader once
        // dereferenced urdfdom's missing link.
        BadUrdf{"NameTheXmlParsersReadDifferently",
                Robot("<link name=\"&a\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n"),
                "bad.urdf:3: link '&a': urdfdom's XML parser reads this name differently"}),
    [](const ::testing::TestParamInfo<BadUrdf>& param_info) { return std::string(param_info.param.name); });

TEST(UrdfLoader, MissingFileIsAnError) {
  EXPECT_THROW(LoadRobotModel(SourcePath("tests/data/robots/no_such.urdf")), UrdfError);
}

}  // namespace
}  // namespace faultline::robots
