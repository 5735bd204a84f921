#pragma once
/// @file
/// Forward and inverse kinematics of one serial chain of a URDF robot, through
/// orocos KDL (the tree comes from kdl_parser on the same URDF text the simulator
/// loads, so both agree on frames). KDL types stay inside the implementation.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "faultline/robots/robot_model.h"

namespace faultline::robots {

struct IkParams {
  int max_iterations = 200;
  double position_tolerance_m = 1e-4;    ///< accepted residual of the position
  double orientation_tolerance_rad = 1e-3;
};

/// Kinematics of the chain from link `root` to link `tip`. Not thread-safe:
/// Inverse() reuses one solver's scratch state (one instance per world/thread).
class ChainKinematics {
 public:
  /// Throws UrdfError when KDL cannot parse the model or the chain does not exist.
  ChainKinematics(const RobotModel& model, const std::string& root, const std::string& tip);
  ~ChainKinematics();
  ChainKinematics(const ChainKinematics&) = delete;
  ChainKinematics& operator=(const ChainKinematics&) = delete;
  ChainKinematics(ChainKinematics&&) = delete;
  ChainKinematics& operator=(ChainKinematics&&) = delete;

  /// Names of the chain's moving joints, root to tip; q vectors follow this order.
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  int num_joints() const { return static_cast<int>(joint_names_.size()); }
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }

  /// Pose of the tip in the root frame, X_RT(q).
  Eigen::Isometry3d Forward(const Eigen::VectorXd& q) const;

  /// A q within the joint limits with Forward(q) = X_RT (within IkParams'
  /// tolerances), starting the search from `q_seed`; nullopt when the target is
  /// out of reach or every solution violates a limit.
  std::optional<Eigen::VectorXd> Inverse(const Eigen::Isometry3d& X_RT, const Eigen::VectorXd& q_seed,
                                         const IkParams& params = {}) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<std::string> joint_names_;
  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
};

}  // namespace faultline::robots
