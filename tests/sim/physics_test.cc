// The world against analytic truth and its own contracts (no controllers).
#include <cmath>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "faultline/sim/world.h"
#include "test_paths.h"

namespace faultline::sim {
namespace {

using ::testing::HasSubstr;

constexpr double kG = 9.81;

class WorldPhysics : public ::testing::Test {
 protected:
  // A box far from the robot (which stands at the origin and holds still).
  WorldConfig BoxWorld(const Eigen::Vector3d& p_WO, double friction) const {
    WorldConfig c;
    ObjectSpec box;
    box.name = "box";
    box.p_WO = p_WO;
    box.friction = friction;
    c.objects.push_back(box);
    return c;
  }
  robots::RobotModel robot_ = robots::LoadRobotModel(faultline::testing::SourcePath("robots/urdf/faultline_mm.urdf"));
};

TEST_F(WorldPhysics, DroppedBoxFallsInFreeFallTimeAndRestsOnItsFace) {
  const double h = 1.0;  // drop height of the box's bottom face [m]
  World world(BoxWorld(Eigen::Vector3d(5.0, 0.0, h + 0.025), 0.8), robot_);
  // Impact: the first step on which the downward speed stops growing.
  double previous_vz = 0.0;
  double impact_s = -1.0;
  while (world.time_s() < 1.0 && impact_s < 0.0) {
    world.Step();
    const double vz = world.object_velocity_mps(0).z();
    if (vz > previous_vz) impact_s = world.time_s();
    previous_vz = vz;
  }
  // t = sqrt(2 h / g). Tolerance: the impact is seen on a step boundary (one dt) and
  // semi-implicit Euler gains half a step of speed per step (another dt at most).
  const double expected_s = std::sqrt(2.0 * h / kG);
  EXPECT_NEAR(impact_s, expected_s, 2.0 * world.dt_s());

  while (world.time_s() < 3.0) world.Step();
  const Eigen::Isometry3d X = world.X_WO(0);
  // Rests on a face at half its height. Tolerance 1 mm: Bullet keeps resting contacts
  // at a penetration of order g dt^2 / erp (0.85 mm at 240 Hz, erp 0.2).
  EXPECT_NEAR(X.translation().z(), 0.025, 1e-3);
  // On a face: one of its axes is vertical (a cube may land on any face).
  EXPECT_GT(X.linear().row(2).cwiseAbs().maxCoeff(), std::cos(1.0 * std::numbers::pi / 180.0));
  EXPECT_LT(world.object_velocity_mps(0).norm(), 1e-3);
}

// Set down from 1 cm. (Dropped from 25 cm, Bullet's cylinder-plane contact tips it
// over on impact; the scenarios' cylinders start at rest.)
TEST_F(WorldPhysics, CylinderSetDownRestsOnItsBase) {
  WorldConfig c = BoxWorld(Eigen::Vector3d(5.0, 0.0, 0.06), 0.8);
  c.objects[0].shape = ObjectShape::kCylinder;
  c.objects[0].size_m = Eigen::Vector3d(0.06, 0.06, 0.1);  // diameter, diameter, height
  World world(c, robot_);
  while (world.time_s() < 2.0) world.Step();
  // Upright at half its height; 1 mm as for the box.
  EXPECT_NEAR(world.X_WO(0).translation().z(), 0.05, 1e-3);
  EXPECT_GT(world.X_WO(0).linear()(2, 2), std::cos(1.0 * std::numbers::pi / 180.0));
}

// A slope of angle theta is gravity tilted by theta: g_W = g (sin theta, 0, -cos theta).
Eigen::Vector3d SlopeGravity(double theta_rad) {
  return kG * Eigen::Vector3d(std::sin(theta_rad), 0.0, -std::cos(theta_rad));
}

TEST_F(WorldPhysics, BoxOnSlopeBelowFrictionAngleStays) {
  // Bullet multiplies the coefficients: 0.5 (box) x 1.0 (ground) = 0.5; the friction
  // angle is atan(0.5) = 26.6 deg.
  WorldConfig c = BoxWorld(Eigen::Vector3d(5.0, 0.0, 0.025), 0.5);
  c.physics.gravity_W_mps2 = SlopeGravity(20.0 * std::numbers::pi / 180.0);
  World world(c, robot_);
  const Eigen::Vector3d p0 = world.X_WO(0).translation();
  while (world.time_s() < 2.0) world.Step();
  // Static friction holds exactly; 1 mm allows the initial contact settling.
  EXPECT_LT((world.X_WO(0).translation() - p0).head<2>().norm(), 1e-3);
}

TEST_F(WorldPhysics, BoxOnSlopeAboveFrictionAngleSlidesWithCoulombAcceleration) {
  const double theta = 35.0 * std::numbers::pi / 180.0;
  const double mu = 0.5;
  WorldConfig c = BoxWorld(Eigen::Vector3d(5.0, 0.0, 0.025), mu);
  c.physics.gravity_W_mps2 = SlopeGravity(theta);
  World world(c, robot_);
  // Acceleration from the speed gained between 0.25 s and 1.25 s, after the contact
  // has settled from its initial state.
  while (world.time_s() < 0.25 - 1e-9) world.Step();
  const double v0 = world.object_velocity_mps(0).x();
  while (world.time_s() < 1.25 - 1e-9) world.Step();
  const double measured = world.object_velocity_mps(0).x() - v0;
  // a = g (sin theta - mu cos theta) = 1.61 m/s^2. Tolerance 3%: Bullet resolves the
  // contact by penetration, and the sliding box pitches forward by about 0.01 rad
  // (measured), which shifts its normal load onto the front edge; Euler integration
  // itself is exact for constant acceleration.
  const double expected = kG * (std::sin(theta) - mu * std::cos(theta));
  EXPECT_NEAR(measured, expected, 0.03 * expected);
}

TEST_F(WorldPhysics, ExplodingVelocityMakesTheWorldInvalidWithAReason) {
  // A 1 m drop reaches 4.4 m/s; with a 2 m/s bound the check must fire.
  WorldConfig c = BoxWorld(Eigen::Vector3d(5.0, 0.0, 1.025), 0.8);
  c.physics.max_speed_mps = 2.0;
  World world(c, robot_);
  while (world.time_s() < 1.0 && world.health().valid) world.Step();
  ASSERT_FALSE(world.health().valid);
  EXPECT_THAT(world.health().reason, HasSubstr("object 'box' moves at"));
  const double t = world.time_s();
  world.Step();  // an invalid world no longer steps
  EXPECT_EQ(world.time_s(), t);
}

TEST_F(WorldPhysics, SameConfigurationGivesBitIdenticalTrajectories) {
  auto run = [this] {
    WorldConfig c = BoxWorld(Eigen::Vector3d(5.0, 0.0, 0.5), 0.8);
    c.objects[0].yaw_rad = 0.3;
    World world(c, robot_);
    world.CommandBaseVelocity(Eigen::Vector3d(0.2, 0.1, 0.3));
    std::vector<double> trace;
    while (world.time_s() < 1.0) {
      world.Step();
      const Eigen::Isometry3d X = world.X_WO(0);
      trace.insert(trace.end(), X.data(), X.data() + 16);
      const Pose2 p = world.base_pose();
      trace.insert(trace.end(), {p.x_m, p.y_m, p.yaw_rad});
    }
    return trace;
  };
  EXPECT_EQ(run(), run());
}

TEST_F(WorldPhysics, RenderSceneHasEveryVisualWithWorldPoses) {
  WorldConfig c = BoxWorld(Eigen::Vector3d(1.0, 0.0, 0.025), 0.8);
  c.table = TableSpec{};
  World world(c, robot_);
  RenderScene scene;
  world.FillRenderScene(&scene);
  std::size_t visuals = 0;
  for (const auto& l : robot_.links) visuals += l.visuals.size();
  // ground + table + robot visuals + one object
  ASSERT_EQ(scene.primitives.size(), 2 + visuals + 1);
  EXPECT_EQ(scene.primitives.front().shape, PrimitiveShape::kPlane);
  const RenderPrimitive& box = scene.primitives.back();
  EXPECT_EQ(box.object, 0);
  EXPECT_TRUE(box.X_WG.isApprox(world.X_WO(0)));
  // The base box's visual sits 0.145 m above base_link, which is at the origin.
  for (const auto& p : scene.primitives) {
    if (p.name == "base_link" && p.shape == PrimitiveShape::kBox && p.size_m.x() == 0.5) {
      EXPECT_LT((p.X_WG.translation() - Eigen::Vector3d(0.0, 0.0, 0.145)).norm(), 1e-9);
    }
  }
}

TEST_F(WorldPhysics, CameraFrameLooksForwardAndDownWithImageAxesRightAndDown) {
  World world(BoxWorld(Eigen::Vector3d(5.0, 0.0, 0.025), 0.8), robot_);
  const Eigen::Isometry3d X_WC = world.X_WC();
  // Mounted at (-0.17, 0, 1.2) on base_link, pitched down 0.8 rad about +y.
  EXPECT_LT((X_WC.translation() - Eigen::Vector3d(-0.17, 0.0, 1.2)).norm(), 1e-9);
  const Eigen::Vector3d z = X_WC.linear().col(2);  // optical axis
  EXPECT_LT((z - Eigen::Vector3d(std::cos(0.8), 0.0, -std::sin(0.8))).norm(), 1e-6);
  EXPECT_LT((X_WC.linear().col(0) - Eigen::Vector3d(0.0, -1.0, 0.0)).norm(), 1e-6) << "+x is the robot's right";
  EXPECT_LT(X_WC.linear().col(1).z(), 0.0) << "+y points down the image";
}

TEST_F(WorldPhysics, PressureNoiseHasTheConfiguredSpread) {
  // No contact: the true force is 0, readings are max(0, N(0, sigma)); their mean is
  // sigma / sqrt(2 pi). 4000 draws give a standard error of about 0.6% of sigma.
  WorldConfig c = BoxWorld(Eigen::Vector3d(5.0, 0.0, 0.025), 0.8);
  c.gripper.pressure_noise_N = 0.1;
  World world(c, robot_);
  EXPECT_EQ(world.pad_force_N(Finger::kLeft), 0.0);
  double sum = 0.0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) sum += world.MeasurePadForce_N(Finger::kLeft);
  EXPECT_NEAR(sum / n, 0.1 / std::sqrt(2.0 * std::numbers::pi), 0.004);
}

// The opening the last command holds the fingers at is the executor's to know (the isolator's
// Gripper symbols compare the encoders with it); a speed command holds none.
TEST_F(WorldPhysics, AHeldFingerPositionIsReachedAndKnownUntilTheNextCommand) {
  World world(BoxWorld(Eigen::Vector3d(5.0, 0.0, 0.025), 0.8), robot_);
  const double q_m = world.finger_open_m() - 0.002;
  world.CommandGripperPosition(q_m, 20.0);
  for (int i = 0; i < 480; ++i) world.Step();  // 2 s at 240 Hz
  ASSERT_TRUE(world.gripper_hold_m());
  EXPECT_EQ(*world.gripper_hold_m(), q_m);
  // Held within a millimetre, the scale of Expectation::finger_gap_m's 1 cm tolerance.
  EXPECT_NEAR(world.finger_q_m(Finger::kLeft), q_m, 1e-3);
  EXPECT_NEAR(world.finger_q_m(Finger::kRight), q_m, 1e-3);
  EXPECT_FALSE(world.gripper_closing());
  world.CommandGripper(-0.05, 20.0);
  EXPECT_FALSE(world.gripper_hold_m());
  EXPECT_TRUE(world.gripper_closing());
}

TEST_F(WorldPhysics, UnknownRobotPartIsAnError) {
  WorldConfig c = BoxWorld(Eigen::Vector3d(5.0, 0.0, 0.025), 0.8);
  c.robot.left_pad_link = "no_such_pad";
  try {
    World world(c, robot_);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("no_such_pad"));
  }
}

TEST_F(WorldPhysics, InvalidServoGainIsAnError) {
  WorldConfig c = BoxWorld(Eigen::Vector3d(5.0, 0.0, 0.025), 0.8);
  c.servo.arm_position_gain = 0.0;
  try {
    World world(c, robot_);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("servo: arm_position_gain"));
  }
}

}  // namespace
}  // namespace faultline::sim
