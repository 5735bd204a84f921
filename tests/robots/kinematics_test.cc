#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "faultline/robots/kinematics.h"
#include "test_paths.h"

namespace faultline::robots {
namespace {

class ArmKinematics : public ::testing::Test {
 protected:
  RobotModel model_ = LoadRobotModel(faultline::testing::SourcePath("robots/urdf/faultline_mm.urdf"));
  ChainKinematics arm_{model_, "base_link", "grasp_frame"};
};

TEST_F(ArmKinematics, ChainHasTheFiveArmJoints) {
  const std::vector<std::string> expected = {"shoulder_pan", "shoulder_lift", "elbow", "wrist_pitch", "wrist_roll"};
  EXPECT_EQ(arm_.joint_names(), expected);
}

TEST_F(ArmKinematics, ForwardAtZeroIsTheSumOfTheUrdfOffsets) {
  // At q = 0 every joint frame is aligned with base_link, so the grasp frame sits at the
  // sum of the URDF origins: x = 0.18 + 0.35 + 0.3 + 0.06 + 0.08, z = 0.27 + 0.18.
  const Eigen::Isometry3d X = arm_.Forward(Eigen::VectorXd::Zero(5));
  EXPECT_LT((X.translation() - Eigen::Vector3d(0.97, 0.0, 0.45)).norm(), 1e-12);
  EXPECT_LT((X.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
}

TEST_F(ArmKinematics, ElbowQuarterTurnPointsTheForearmDown) {
  // Rotating the elbow by +pi/2 about +y turns the 0.3 + 0.06 + 0.08 m forearm-to-grasp
  // segment from +x to -z.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(5);
  q(2) = M_PI / 2.0;
  const Eigen::Vector3d p = arm_.Forward(q).translation();
  EXPECT_LT((p - Eigen::Vector3d(0.18 + 0.35, 0.0, 0.45 - 0.44)).norm(), 1e-12);
}

TEST_F(ArmKinematics, InverseRecoversReachablePoses) {
  // Random configurations inside the limits (away from them by 0.2 rad so the solver's
  // wrapped solution stays inside); IK from a perturbed seed must reach the pose within
  // IkParams' tolerances.
  std::mt19937_64 rng(42);
  auto uniform = [&rng](double lo, double hi) { return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  const IkParams params;
  int solved = 0;
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd q(5);
    for (int k = 0; k < 5; ++k) q(k) = uniform(arm_.lower()(k) + 0.2, arm_.upper()(k) - 0.2);
    const Eigen::Isometry3d target = arm_.Forward(q);
    Eigen::VectorXd seed = q;
    for (int k = 0; k < 5; ++k) seed(k) += uniform(-0.1, 0.1);
    const auto solution = arm_.Inverse(target, seed, params);
    if (!solution) continue;
    ++solved;
    const Eigen::Isometry3d X = arm_.Forward(*solution);
    EXPECT_LT((X.translation() - target.translation()).norm(), params.position_tolerance_m);
    EXPECT_LT(Eigen::AngleAxisd(X.linear().transpose() * target.linear()).angle(), params.orientation_tolerance_rad);
    EXPECT_TRUE((solution->array() >= arm_.lower().array()).all() && (solution->array() <= arm_.upper().array()).all());
  }
  // From a seed within 0.1 rad a Levenberg-Marquardt solver converges essentially always.
  EXPECT_GE(solved, 48);
}

TEST_F(ArmKinematics, OutOfReachTargetHasNoSolution) {
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(3.0, 0.0, 0.4);  // the arm spans about 1 m
  EXPECT_FALSE(arm_.Inverse(far, Eigen::VectorXd::Zero(5)).has_value());
}

TEST_F(ArmKinematics, UnknownChainIsAnError) {
  EXPECT_THROW(ChainKinematics(model_, "base_link", "no_such_link"), UrdfError);
}

}  // namespace
}  // namespace faultline::robots
