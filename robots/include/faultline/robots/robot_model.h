#pragma once
/// @file
/// A validated, library-neutral description of a robot loaded from URDF: links
/// with inertias and geometry, joints with limits. The simulator builds its Bullet
/// multibody from this; no urdfdom, KDL or assimp type appears here.
///
/// Mesh search path: a `package://pkg/rest` filename resolves to `<dir>/pkg/rest`
/// for the first `dir` of LoadOptions::package_dirs, then of the colon-separated
/// environment variable FAULTLINE_ROBOT_PATH, that holds the file; a relative
/// filename resolves against the URDF file's directory; an absolute one is used
/// as is. Meshes (STL, OBJ, DAE and whatever else assimp reads) become triangle
/// soups in the geometry's frame, scaled by the URDF `scale`.

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace faultline::robots {

/// Bad URDF input (syntax, structure, missing mesh, invalid value). The message
/// names the file and the offending element, e.g.
///   "robots/x.urdf:42: joint 'elbow': limit 'lower' is not finite".
/// Derives from std::invalid_argument so command-line programs map it to an
/// input error.
class UrdfError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

enum class GeometryShape { kBox, kCylinder, kSphere, kMesh };

/// One visual or collision element, posed in its link's frame L by X_LG.
struct Geometry {
  GeometryShape shape = GeometryShape::kBox;
  Eigen::Isometry3d X_LG = Eigen::Isometry3d::Identity();
  /// kBox: full side lengths; kCylinder: (radius, radius, length along G's z);
  /// kSphere: (radius, radius, radius); kMesh: per-axis scale.  [m]
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();
  /// kMesh: triangle soup in G before scaling, 3 vertices per triangle [m].
  std::vector<Eigen::Vector3f> mesh_vertices;
  std::string mesh_path;  ///< kMesh: the resolved file the vertices came from
  Eigen::Vector3f rgb = Eigen::Vector3f(0.7f, 0.7f, 0.7f);  ///< visuals only
};

struct Link {
  std::string name;
  double mass_kg = 0.0;
  /// Principal inertial frame I in L: origin at the centre of mass, axes along the
  /// principal axes of inertia (the loader diagonalises a full URDF tensor).
  Eigen::Isometry3d X_LI = Eigen::Isometry3d::Identity();
  Eigen::Vector3d inertia_diag_kgm2 = Eigen::Vector3d::Zero();  ///< about I's axes
  std::vector<Geometry> visuals;
  std::vector<Geometry> collisions;
  /// Coulomb coefficient of the link's collision geometry (URDF
  /// <contact><lateral_friction value=".."/></contact>, PyBullet's convention).
  double lateral_friction = 0.8;
  int parent_joint = -1;  ///< index into RobotModel::joints, -1 for the root
};

enum class JointType { kFixed, kRevolute, kContinuous, kPrismatic };

struct Joint {
  std::string name;
  JointType type = JointType::kFixed;
  int parent_link = -1;  ///< index into RobotModel::links
  int child_link = -1;
  /// Joint frame J (= child link frame at q = 0) in the parent link frame P.
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit vector in J
  double lower = 0.0;     ///< [rad] or [m]; -inf/inf for continuous joints
  double upper = 0.0;
  double effort = 0.0;    ///< bound on the motor's force [N] or torque [N m]
  double velocity = 0.0;  ///< speed limit [rad/s] or [m/s]
  /// URDF <mimic>: q = mimic_multiplier * q(mimic_joint) + mimic_offset; empty if none.
  std::string mimic_joint;
  double mimic_multiplier = 1.0;
  double mimic_offset = 0.0;
};

/// A tree of links. links[0] is the root; every other link appears after its
/// parent (breadth-first order from the root, children in document order), and
/// joints[i] is in the same order as its child link (joints[i].child_link == i + 1).
struct RobotModel {
  std::string name;
  std::string source;  ///< the URDF file it was loaded from
  std::string urdf_xml;  ///< the document text, for KDL (which parses it again)
  std::vector<Link> links;
  std::vector<Joint> joints;

  /// Index of the named link or joint; throws std::out_of_range naming it.
  int LinkIndex(const std::string& name) const;
  int JointIndex(const std::string& name) const;
};

struct LoadOptions {
  /// Directories searched for `package://` meshes before FAULTLINE_ROBOT_PATH.
  std::vector<std::string> package_dirs;
};

/// Loads and validates a URDF file. Throws UrdfError naming the file and element.
RobotModel LoadRobotModel(const std::string& urdf_path, const LoadOptions& options = {});

/// Same for URDF text; `source_name` is used in messages, relative meshes resolve
/// against `base_dir`.
RobotModel LoadRobotModelFromString(const std::string& urdf_xml, const std::string& source_name,
                                    const std::string& base_dir, const LoadOptions& options = {});

/// Resolves a mesh filename as described in the file comment; nullopt if no
/// candidate exists.
std::optional<std::string> ResolveMeshPath(const std::string& filename, const std::string& base_dir,
                                           const LoadOptions& options);

}  // namespace faultline::robots
