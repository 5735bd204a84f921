#include "faultline/sim/world_config.h"

namespace faultline::sim {

Eigen::Isometry3d ToIsometry(const Pose2& p, double z_m) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(p.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(p.x_m, p.y_m, z_m);
  return X;
}

}  // namespace faultline::sim
