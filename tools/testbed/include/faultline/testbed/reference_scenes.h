#pragma once
/// @file
/// Hand-built reference scenes for the camera and perception tests and benchmarks: the bundled
/// object set on the ground (or a table) in front of a robot's camera, rendered with the
/// real OSMesa camera and handed to perception as a sensor driver would.

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "faultline/perception/perception.h"
#include "faultline/sim/camera.h"
#include "faultline/sim/render_scene.h"
#include "faultline/sim/world_config.h"
#include "faultline/testbed/senses.h"

namespace faultline::testbed {

/// One object of the bundled set (the scenarios' blocks-world and transport objects).
struct BundledObject {
  std::string name;
  sim::PrimitiveShape shape;
  Eigen::Vector3d size_m;  ///< as sim::RenderPrimitive::size_m
  Eigen::Vector3f rgb;
};

/// red, green and blue 5 cm cubes and a yellow cylinder (radius 3 cm, 10 cm tall).
const std::vector<BundledObject>& BundledObjects();

/// Height of a bundled object standing upright [m].
double ObjectHeight(const BundledObject& object);

/// An object standing upright on a support at height support_z_m.
struct Placement {
  int object = 0;  ///< index into BundledObjects()
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
  double support_z_m = 0.0;
  /// Centre of the object in the world [m].
  Eigen::Vector3d Centre() const;
};

/// The robot camera: 640x480, 58 deg vertical field of view.
sim::CameraParams CameraParamsVga();
/// Camera C on the robot base R: 1.0 m up, 0.1 m forward, looking along the base's +x and
/// pitched 45 deg down.
Eigen::Isometry3d X_RC();

/// Ground plane (grey, z = 0), an optional table (brown, top at `kTableTopZ`) and the
/// placed objects. Primitives carry the object index for debugging.
inline constexpr double kTableTopZ = 0.40;
sim::RenderScene MakeScene(const std::vector<Placement>& placements, bool with_table = false);

/// Table centre (x, y) [m]; the table is 0.5 x 0.8 m.
inline constexpr double kTableX = 1.3;
inline constexpr double kTableY = 0.0;

/// A random layout on the ground: each bundled object present with probability 3/4,
/// placed without overlap in the region the camera sees (x in [0.65, 1.45] m, |y| <= 0.3 m
/// in the robot frame at the origin), random yaw.
std::vector<Placement> RandomLayout(std::mt19937_64* rng);

/// Object models of the bundled set with templates rendered by `camera` from the robot's
/// viewpoint (object alone at 0.9 m in front, yaw 0).
std::vector<perception::ObjectModel> BundledObjectModels(sim::Camera* camera);

/// A reference marker as the robot's map holds it: its map position and diameter, and its
/// appearance rendered by `camera` from the camera mount X_RC with the disc alone on
/// nothing, 0.9 m in front of the base (as the object templates).
perception::MarkerModel MapMarkerModel(const sim::MarkerSpec& spec, sim::Camera* camera,
                                       const Eigen::Isometry3d& X_RC);

}  // namespace faultline::testbed
