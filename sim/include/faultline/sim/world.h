#pragma once
/// @file
/// The physics world of one episode: a Bullet btMultiBodyDynamicsWorld with the
/// robot as a Featherstone multibody built from its URDF model, the objects as
/// rigid bodies, a ground plane and an optional table, stepped at a fixed rate.
///
/// A World is built from scratch for every episode and never reset in place:
/// Bullet is bit-for-bit deterministic only for identically constructed worlds
/// (bullet3 #2442). Bodies are added in a fixed order: ground, table, robot links
/// (model order), objects (scenario order).
///
/// Frames: W is the world (z up, ground at z = 0). Robot link poses are URDF link
/// frames. The camera frame C (X_WC) is the URDF's optical frame: +Z along the
/// optical axis, +X to the right of the image, +Y down the image.
///
/// Bullet types stay in the implementation.

#include <array>
#include <memory>
#include <optional>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "faultline/robots/kinematics.h"
#include "faultline/robots/robot_model.h"
#include "faultline/sim/render_scene.h"
#include "faultline/sim/world_config.h"

namespace faultline::sim {

enum class Finger { kLeft = 0, kRight = 1 };

/// Whether the simulation is still meaningful. An invalid world stays invalid.
struct PhysicsHealth {
  bool valid = true;
  std::string reason;  ///< e.g. "non-finite state of object 'red_box' at t = 3.2 s"
};

/// How an object is drawn: its shape, size (a cylinder's as (radius, radius, length)) and
/// colour at pose X_WO, tagged with its scenario index.
RenderPrimitive ObjectPrimitive(const ObjectSpec& spec, const Eigen::Isometry3d& X_WO, int index);

/// How a reference marker is drawn: a disc kMarkerThickness_m thick lying on the floor at its
/// map position.
RenderPrimitive MarkerPrimitive(const MarkerSpec& spec);

class World {
 public:
  /// Builds the world. `robot` must outlive the World. Throws std::invalid_argument
  /// when the configuration names robot parts the model does not have or its servo gains
  /// are invalid (ValidateJointServoParams).
  World(const WorldConfig& config, const robots::RobotModel& robot);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  World(World&&) = delete;
  World& operator=(World&&) = delete;

  /// Advances one fixed step of config.physics.dt_s, then checks health.
  void Step();
  double time_s() const;
  double dt_s() const;
  const PhysicsHealth& health() const;
  const WorldConfig& config() const;

  // --- Robot commands (held until changed) ---------------------------------
  /// Base velocity in the world frame (vx, vy [m/s], yaw rate [rad/s]) for the
  /// planar joints' motors, whose force is bounded by the URDF effort.
  void CommandBaseVelocity(const Eigen::Vector3d& v_W);
  /// Arm joint position and velocity targets, in arm().joint_names() order.
  void CommandArm(const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
  /// Both fingers at `speed_mps` (> 0 opens), each motor's force bounded by `max_force_N`.
  void CommandGripper(double speed_mps, double max_force_N);
  /// Both fingers to position `q_m` (see finger_q_m), force bounded by `max_force_N`.
  void CommandGripperPosition(double q_m, double max_force_N);
  /// Whether the last gripper command closes the fingers (a closing speed).
  bool gripper_closing() const;
  /// The finger position the last gripper command holds them at (CommandGripperPosition's
  /// q_m), or nullopt when it drives them at a speed or no command was given [m].
  std::optional<double> gripper_hold_m() const;

  // --- Fault hooks (sim/faults.h) -------------------------------------------
  /// Multiplies the force bound of every gripper command, the current one included
  /// (1 nominal, 0: the fingers exert no force, so they neither close nor hold).
  void SetGripForceScale(double scale);
  /// Odometry error, a world-frame offset added to the true planar pose by
  /// base_pose() (x, y and yaw component-wise), and its rate of change (vx, vy, yaw
  /// rate), added to base_velocity() as the encoders of a drifting base would report.
  void SetOdometryError(const Pose2& error, const Eigen::Vector3d& error_rate_W = Eigen::Vector3d::Zero());
  /// Adds a force [N] at world point p_WP to object `index` for the coming step
  /// (Bullet clears applied forces after every step).
  void ApplyObjectForce(int index, const Eigen::Vector3d& f_W_N, const Eigen::Vector3d& p_WP);
  /// Adds a torque [N m] to object `index` for the coming step.
  void ApplyObjectTorque(int index, const Eigen::Vector3d& tau_W_Nm);

  // --- Robot state ---------------------------------------------------------
  /// Odometry, what the robot believes: the true pose plus the odometry error (see
  /// SetOdometryError; zero unless a localization fault is injected).
  Pose2 base_pose() const;
  /// Ground truth: the base pose from the planar joints. Only for scoring and success
  /// checks, never for what the robot decides.
  Pose2 true_base_pose() const;
  Eigen::Vector3d base_velocity() const;  ///< believed (vx, vy, yaw rate) in W
  Eigen::VectorXd arm_q() const;
  Eigen::VectorXd arm_qd() const;
  double finger_q_m(Finger finger) const;  ///< pad face distance from the palm centre line
  double finger_qd_mps(Finger finger) const;
  double finger_open_m() const;  ///< the fingers' upper joint limit
  /// Kinematics from the arm root link (base) to the grasp link.
  const robots::ChainKinematics& arm() const;

  // --- Sensors and ground truth --------------------------------------------
  /// Normal force on a finger pad from contacts with objects, from the last step's
  /// contact impulses [N], without noise.
  double pad_force_N(Finger finger) const;
  /// Pad force with additive Gaussian noise (GripperParams::pressure_noise_N),
  /// clipped at 0; draws from the world's pressure stream.
  double MeasurePadForce_N(Finger finger);
  /// Whether object `index` touches the finger's pad (a contact point within 1 mm).
  bool PadTouches(Finger finger, int index) const;

  int num_objects() const;
  const ObjectSpec& object_spec(int index) const;
  Eigen::Isometry3d X_WO(int index) const;  ///< ground truth
  /// Where the robot believes object `index` is: the true object as seen from the
  /// true base, placed at the believed base,
  ///   X_W(believed base) * X_W(true base)^-1 * X_WO(true),
  /// so an odometry error shifts every object with the robot, as on a real robot
  /// whose perception runs in its believed frame.
  Eigen::Isometry3d BelievedX_WO(int index) const;
  Eigen::Vector3d object_velocity_mps(int index) const;
  Eigen::Vector3d object_angular_velocity_radps(int index) const;  ///< in W
  /// Pose of a robot link frame by URDF link name; throws std::out_of_range.
  Eigen::Isometry3d X_WL(const std::string& link) const;
  Eigen::Isometry3d X_WL(int link_index) const;
  Eigen::Isometry3d X_WG() const;  ///< grasp frame
  Eigen::Isometry3d X_WC() const;  ///< camera optical frame (see the file comment)
  /// Height of the static surface (table top or ground) under a world xy point [m].
  double SupportHeight_m(const Eigen::Vector2d& p_xy) const;

  /// Every visual: robot link visuals, objects, ground, table, with world poses.
  void FillRenderScene(RenderScene* scene) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace faultline::sim
