#pragma once
/// @file
/// Plain configuration of a simulated world and an episode (Drake-style *Params
/// structs with defaults). The scenario loader in tools/ fills them from YAML;
/// nothing here knows YAML. Units are in the names; angles in radians.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "faultline/sim/camera_params.h"
#include "faultline/sim/fault_spec.h"

namespace faultline::sim {

/// A planar pose: position in the world's xy plane and heading about +z.
struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

/// The 3D pose of planar pose `p` at height `z_m`: a rotation of p.yaw_rad about +z and
/// the translation (p.x_m, p.y_m, z_m). For a base pose of the robot (R in W) this is X_WR.
Eigen::Isometry3d ToIsometry(const Pose2& p, double z_m = 0.0);

enum class ObjectShape { kBox, kCylinder };

struct ObjectSpec {
  std::string name;
  ObjectShape shape = ObjectShape::kBox;
  /// kBox: full side lengths; kCylinder: (diameter, diameter, height).  [m]
  Eigen::Vector3d size_m = Eigen::Vector3d::Constant(0.05);
  double mass_kg = 0.1;
  Eigen::Vector3f rgb = Eigen::Vector3f(0.8f, 0.2f, 0.2f);
  /// Coulomb coefficient; Bullet multiplies the two bodies' coefficients.
  double friction = 0.8;
  /// Initial pose (upright, yaw about +z); z is the centre's height.
  Eigen::Vector3d p_WO = Eigen::Vector3d(0.0, 0.0, 0.025);
  double yaw_rad = 0.0;
};

/// A static table: a solid box from the floor to `size_m.z()`.
struct TableSpec {
  Eigen::Vector2d center_xy_m = Eigen::Vector2d(1.0, 0.0);
  double yaw_rad = 0.0;
  Eigen::Vector3d size_m = Eigen::Vector3d(0.6, 1.0, 0.4);
  Eigen::Vector3f rgb = Eigen::Vector3f(0.55f, 0.4f, 0.25f);
  double friction = 1.0;
};

struct PhysicsParams {
  double dt_s = 1.0 / 240.0;
  int solver_iterations = 50;     ///< PyBullet's robotics default at 240 Hz
  /// Gravity in W. Tilting it is equivalent to tilting the ground (used by the slope tests).
  Eigen::Vector3d gravity_W_mps2 = Eigen::Vector3d(0.0, 0.0, -9.81);
  double ground_friction = 1.0;
  /// A body faster than this (or any non-finite state) ends the episode as invalid.
  double max_speed_mps = 20.0;
};

struct GripperParams {
  double grip_force_N = 15.0;       ///< bound on each finger motor's closing force
  double close_speed_mps = 0.05;    ///< finger speed while closing
  double open_force_N = 20.0;
  double pressure_noise_N = 0.05;   ///< standard deviation of each pad reading
};

/// Names of the robot's parts in its URDF (defaults: robots/urdf/faultline_mm.urdf).
struct RobotParams {
  /// The URDF the caller loads the robots::RobotModel from (World takes the model).
  std::string urdf_path;
  Pose2 initial_pose;
  std::string base_x_joint = "base_x";
  std::string base_y_joint = "base_y";
  std::string base_yaw_joint = "base_yaw";
  std::string arm_root_link = "base_link";
  std::string grasp_link = "grasp_frame";
  std::string left_finger_joint = "left_finger_joint";
  std::string right_finger_joint = "right_finger_joint";
  std::string left_pad_link = "left_pad";
  std::string right_pad_link = "right_pad";
  std::string camera_link = "camera_optical";
  /// Arm joint positions at the start of an episode, in the arm chain's joint order:
  /// tucked to the left (pan 90 deg, upper arm leaning out, hand pointing down about
  /// 0.5 m left of the base centre line), so the mast camera's view of the workspace
  /// ahead is not blocked by the arm. The controllers' carry pose is the same place.
  std::vector<double> home_arm_q = {1.5708, -0.9, 1.2, 1.2708, 0.0};
};

struct WorldConfig {
  RobotParams robot;
  std::vector<ObjectSpec> objects;  ///< added to Bullet in this order
  std::optional<TableSpec> table;
  PhysicsParams physics;
  GripperParams gripper;
  CameraParams camera;
  std::uint64_t seed = 0;  ///< for the world's noise streams (pressure)
};

enum class ActionType { kMoveToObj, kPickUp, kMoveToLoc, kPutDown, kStack, kUnstack };

/// One plan step: `stack(a, b)` is {kStack, {a, b}}; `move-to-loc(l)` has `location`.
struct ActionCall {
  ActionType type = ActionType::kMoveToObj;
  std::vector<int> objects;  ///< indices into WorldConfig::objects
  std::string location;      ///< key of Scenario::locations
};

/// Random pose perturbation of every object at episode start (uniform in
/// [-position_m, position_m] on x and y and [-yaw_rad, yaw_rad] on yaw).
struct JitterParams {
  double position_m = 0.0;
  double yaw_rad = 0.0;
};

/// Upper bounds on each action's duration [s] of simulated time.
struct ActionTimeLimits {
  double move_s = 30.0;
  double manipulate_s = 25.0;
};

struct Scenario {
  std::string name;
  std::string source;  ///< the file it came from
  std::uint64_t seed = 0;
  WorldConfig world;
  std::map<std::string, Pose2> locations;  ///< robot base poses for move-to-loc
  std::vector<ActionCall> plan;
  JitterParams jitter;
  ActionTimeLimits time_limits;
  std::vector<FaultSpec> faults;  ///< injected in this order (DESIGN.md section 5)
};

/// "pick-up(red_box)" etc., with the scenario's object names.
std::string ActionText(const Scenario& scenario, const ActionCall& call);
/// "move-to-obj" etc. (the scenario loader parses these names).
const char* ActionName(ActionType type);

}  // namespace faultline::sim
