#pragma once
/// @file
/// Plain configuration of a simulated world and an episode (Drake-style *Params
/// structs with defaults). The scenario loader in tools/ fills them from YAML;
/// nothing here knows YAML. Units are in the names; angles in radians.

#include <cstdint>
#include <map>
#include <numbers>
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

/// A reference marker of the robot's map: a flat coloured disc on the floor, as a fiducial
/// taped to a lab floor. Drawn by the camera, not part of the physics (a robot drives over
/// it, an object can stand on it). Where the robot sees one against where its map has it
/// says whether it is where it believes (testbed::Monitor's "pose" check).
struct MarkerSpec {
  std::string name;
  Eigen::Vector2d center_xy_m = Eigen::Vector2d::Zero();
  double diameter_m = 0.2;
  Eigen::Vector3f rgb = Eigen::Vector3f(0.8f, 0.1f, 0.8f);
};

/// Thickness of a marker's disc: it rises this far above the floor [m], far less than the
/// support-plane band of perception, so the floor plane keeps it.
inline constexpr double kMarkerThickness_m = 0.002;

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

/// Gains of the robot's joint motors (Bullet's multibody motor constraints). A motor
/// aims each step at the velocity target plus `position_gain` x (position error) / dt, so
/// a position error decays with a time constant of dt / position_gain (21 ms for 0.2 at
/// 240 Hz), within the force bound. Each gain must be in (0, 1]: more than 1 overshoots
/// every step.
struct JointServoParams {
  double arm_position_gain = 0.2;     ///< arm joints (World::CommandArm)
  double finger_position_gain = 0.2;  ///< fingers under position control (CommandGripperPosition)
  /// Error reduction of the gear constraints that enforce URDF <mimic> joints: the
  /// fraction of the mimic error corrected per step.
  double mimic_erp = 0.2;
};

/// Validates `params` (every gain in (0, 1]); throws std::invalid_argument naming the bad
/// field and value.
void ValidateJointServoParams(const JointServoParams& params);

/// Half the side of the square floor the world stands on, centred at the origin of W [m]:
/// the robot, objects, table, markers and locations of a scenario lie within it.
inline constexpr double kFloorHalfSize_m = 20.0;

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
  std::vector<MarkerSpec> markers;  ///< the map's reference markers
  PhysicsParams physics;
  GripperParams gripper;
  JointServoParams servo;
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

/// How the base drives to a target pose (move-to-obj, move-to-loc, and stack's approach
/// to its base object): proportional control on the believed pose, saturated in speed and
/// rate-limited in acceleration so a carried object is not flung; the planar joints'
/// motors track the commanded velocity with bounded force.
struct NavigationParams {
  double gain_per_s = 1.5;        ///< commanded velocity per unit of pose error [1/s]
  double max_speed_mps = 0.4;     ///< bound on the commanded planar speed
  double max_yaw_rate_radps = 0.8;
  /// Bound on the change of each commanded velocity component per second [m/s^2 for x
  /// and y, rad/s^2 for yaw].
  double max_accel_mps2 = 0.6;
  /// Arrival: the believed position error below arrive_position_m, the heading error
  /// below arrive_yaw_rad, and the norm of the believed (vx, vy, yaw rate) below
  /// arrive_speed_mps (m/s and rad/s taken alike).
  double arrive_position_m = 0.003;
  double arrive_yaw_rad = 0.003;
  double arrive_speed_mps = 0.01;
  /// With perception in the loop (Episode::SetObjectBeliefs), a drive to an object re-aims
  /// when the pose it would now aim for is this far from the one it is driving to [m]:
  /// above the tracked position's frame-to-frame spread (a few mm), well below the
  /// 0.10 m lateral grasp range, so noise does not make the base hunt.
  double retarget_m = 0.02;
};

/// Where and how fast the arm and gripper move in pick-up, unstack, put-down and stack.
/// Heights and positions are of the grasp frame G (world z up; the base frame's origin is
/// on the ground, so base-frame and world heights agree).
struct ManipulationParams {
  /// Base centre to object centre when the base faces an object (move-to-obj, stack's
  /// approach) and to the put-down spot straight ahead of the base [m].
  double reach_m = 0.55;
  /// Pre-grasp and pre-place pose this high above the grasp or place pose; the hand
  /// descends, and after placing retreats, by this much [m].
  double approach_height_m = 0.10;
  /// The grasp frame goes at most this far below the object's top (the pads' reach below
  /// the grasp frame), and never below the object's centre [m].
  double max_grasp_depth_m = 0.025;
  double grasp_settle_s = 0.2;       ///< wait after the gripper closed, before lifting
  double lift_m = 0.12;              ///< straight up after the grasp
  double place_clearance_m = 0.003;  ///< height of the held object's bottom above its support at release
  /// Carry pose: the grasp frame at (carry_x_m, carry_y_m) in the base frame (the home
  /// pose's hand, beside the base's front-left corner and out of the camera's view of the
  /// workspace ahead), at the higher of min_carry_height_m and carry_above_table_m above
  /// the table top (above the ground when there is no table).
  double carry_x_m = 0.18;
  double carry_y_m = 0.50;
  double min_carry_height_m = 0.45;
  double carry_above_table_m = 0.15;
  /// Present pose (the diagnostic look shows the camera what the hand holds): the grasp
  /// frame at (present_x_m, present_y_m) in the base frame, at the carry pose's height, the
  /// pads closing across the camera's line of sight, so the held object's near face, free
  /// of them, faces the camera. Ahead and to the left, so the mast camera (on the base's
  /// centre line) sees that face beside the forearm: straight ahead, the upper arm and
  /// forearm lie on the camera's line of sight to the hand.
  double present_x_m = 0.45;
  double present_y_m = 0.25;
  /// A straight-line hand move lasts the longest of min_hand_move_s, its distance at
  /// hand_speed_mps and its rotation at hand_turn_radps.
  double hand_speed_mps = 0.3;
  double hand_turn_radps = 1.2;
  double min_hand_move_s = 0.3;
  /// Largest change of any arm joint between successive IK targets [rad]; successive
  /// targets are a few milliradians apart, so a larger jump means the solver switched
  /// branches near a singularity, and the action fails rather than whip the arm.
  double max_ik_step_rad = 0.1;
  /// A hand move ends once every arm joint is within hand_settle_tolerance_rad of its
  /// final target, or hand_settle_timeout_s after the path's end.
  double hand_settle_tolerance_rad = 2e-3;
  double hand_settle_timeout_s = 1.0;
  /// Opening: a position target gripper_open_margin_m inside the fingers' upper limit
  /// (Bullet's multibody joint limits are soft against a motor pushing into them), done
  /// when both fingers are within gripper_open_tolerance_m of the limit or after
  /// gripper_open_timeout_s.
  double gripper_open_margin_m = 0.002;
  double gripper_open_tolerance_m = 0.005;
  double gripper_open_timeout_s = 1.5;
  /// Closing (at GripperParams::close_speed_mps): done when both fingers move slower than
  /// gripper_stopped_mps (on the object or at the limit), but not before
  /// gripper_close_min_s, or after gripper_close_timeout_s.
  double gripper_stopped_mps = 2e-3;
  double gripper_close_min_s = 0.15;
  double gripper_close_timeout_s = 2.0;
};

/// The ground-truth checks (true poses) that decide whether an action succeeded, run
/// when its last phase ends.
struct SuccessCheckParams {
  /// pick-up, unstack: the object's centre within this of the grasp frame (and touching
  /// both pads) [m].
  double in_hand_distance_m = 0.03;
  /// put-down, stack: the object's centre within this of its resting height on the
  /// surface or on its base object [m].
  double rest_height_tolerance_m = 0.01;
  /// stack: horizontal offset of the top object's centre from its base's [m].
  double stack_offset_tolerance_m = 0.025;
  /// put-down, stack: not tipped over (StandsUpright): a body axis along which the object
  /// is as tall as along its z axis (within rest_height_tolerance_m; a cylinder's z axis
  /// only) within this of vertical, either way up. Objects are one colour all over, so a
  /// cube on any face, or a box upside down, is the same object standing as it should:
  /// nothing the robot senses or does next can tell it from upright.
  double upright_tolerance_rad = 10.0 * std::numbers::pi / 180.0;
  /// move-to-loc: the base's distance from the location; move-to-obj: the error of its
  /// distance to the object from ManipulationParams::reach_m [m].
  double position_tolerance_m = 0.03;
  /// move-to-loc: the base's heading error; move-to-obj: the object's bearing off the
  /// base's heading.
  double heading_tolerance_rad = 3.0 * std::numbers::pi / 180.0;
};

/// Validate the controllers' parameters: gains, speeds, rates, reach, tolerances,
/// min_hand_move_s and max_ik_step_rad finite and > 0 (they divide or are limits that a
/// zero would make unreachable); heights, depths, clearances, waits and timeouts finite
/// and >= 0; the carry position finite; the success checks' angle tolerances at most pi.
/// Each throws std::invalid_argument naming the struct, the bad field and its value.
void ValidateNavigationParams(const NavigationParams& params);
void ValidateManipulationParams(const ManipulationParams& params);
void ValidateSuccessCheckParams(const SuccessCheckParams& params);

/// Whether an object of `spec` with attitude R_WO stands as it should for put-down and
/// stack (SuccessCheckParams::upright_tolerance_rad): a box on a face as tall as its base
/// face (a cube on any face), either way up; a cylinder on an end.
bool StandsUpright(const ObjectSpec& spec, const Eigen::Matrix3d& R_WO, const SuccessCheckParams& checks);

struct Scenario {
  std::string name;
  std::string source;  ///< the file it came from
  std::uint64_t seed = 0;
  WorldConfig world;
  std::map<std::string, Pose2> locations;  ///< robot base poses for move-to-loc
  std::vector<ActionCall> plan;
  JitterParams jitter;
  ActionTimeLimits time_limits;
  NavigationParams navigation;
  ManipulationParams manipulation;
  SuccessCheckParams success_checks;
  std::vector<FaultSpec> faults;  ///< injected in this order (DESIGN.md section 5)
};

/// "pick-up(red_box)" etc., with the scenario's object names.
std::string ActionText(const Scenario& scenario, const ActionCall& call);
/// "move-to-obj" etc. (the scenario loader parses these names).
const char* ActionName(ActionType type);

}  // namespace faultline::sim
