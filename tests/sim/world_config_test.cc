// The scenario's plain configuration: planar poses and parameter validation.
#include "faultline/sim/world_config.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace faultline::sim {
namespace {

// Hand-computed: yaw 30 deg has cos = sqrt(3)/2, sin = 1/2, so the base's +x axis points
// along (sqrt(3)/2, 1/2, 0) of W and its +y along (-1/2, sqrt(3)/2, 0). Tolerance: sin,
// cos and each product and sum are within an ulp of the exact value, a few ulps of 1.
TEST(ToIsometry, RotatesAboutZByTheYawAndTranslatesToTheHeight) {
  const Eigen::Isometry3d X = ToIsometry(Pose2{1.0, -2.0, std::numbers::pi / 6.0}, 0.3);
  constexpr double kTol = 4.0 * std::numeric_limits<double>::epsilon();
  const double c = std::sqrt(3.0) / 2.0;
  Eigen::Matrix3d R;
  R << c, -0.5, 0.0,  //
      0.5, c, 0.0,    //
      0.0, 0.0, 1.0;
  EXPECT_TRUE(X.linear().isApprox(R, kTol)) << X.linear();
  EXPECT_TRUE(X.translation().isApprox(Eigen::Vector3d(1.0, -2.0, 0.3), kTol)) << X.translation();
  // A point 1 m ahead of the base and 2 m to its left.
  const Eigen::Vector3d p_W = X * Eigen::Vector3d(1.0, 2.0, 0.0);
  EXPECT_NEAR(p_W.x(), 1.0 + c - 1.0, kTol);
  EXPECT_NEAR(p_W.y(), -2.0 + 0.5 + 2.0 * c, kTol);
  EXPECT_NEAR(p_W.z(), 0.3, kTol);
}

TEST(ToIsometry, DefaultsToTheGroundPlane) {
  const Eigen::Isometry3d X = ToIsometry(Pose2{0.5, 0.25, 0.0});
  EXPECT_TRUE(X.linear().isIdentity());
  EXPECT_EQ(X.translation(), Eigen::Vector3d(0.5, 0.25, 0.0));
}

// --- Parameter validation ------------------------------------------------------

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The impossible values of each validation rule (world_config.h), and the boundary
// values the rule still accepts.
enum class Rule { kPositive, kNonNegative, kFinite, kGain, kAngleTolerance };

std::vector<double> ImpossibleValues(Rule rule) {
  switch (rule) {
    case Rule::kPositive: return {0.0, -1.0, kNaN, kInf};
    case Rule::kNonNegative: return {-1e-3, kNaN, kInf};
    case Rule::kFinite: return {kNaN, kInf, -kInf};
    case Rule::kGain: return {0.0, -0.2, 1.5, kNaN};
    case Rule::kAngleTolerance: return {0.0, -0.1, 4.0, kNaN};
  }
  return {};
}

std::vector<double> BoundaryValues(Rule rule) {
  switch (rule) {
    case Rule::kPositive: return {1e-9};
    case Rule::kNonNegative: return {0.0};
    case Rule::kFinite: return {-1.0, 0.0};
    case Rule::kGain: return {1.0, 1e-9};
    case Rule::kAngleTolerance: return {std::numbers::pi, 1e-9};
  }
  return {};
}

template <typename Params>
struct Field {
  const char* name;
  double Params::*member;
  Rule rule;
};

// Every field of `fields`: each impossible value alone (the rest at the defaults) throws
// std::invalid_argument whose message names the struct and the field; the boundary
// values pass.
template <typename Params>
void ExpectEachFieldChecked(const char* struct_name, const std::vector<Field<Params>>& fields,
                            void (*validate)(const Params&)) {
  EXPECT_NO_THROW(validate(Params{})) << struct_name << " defaults";
  for (const Field<Params>& f : fields) {
    for (const double bad : ImpossibleValues(f.rule)) {
      Params p;
      p.*f.member = bad;
      try {
        validate(p);
        ADD_FAILURE() << struct_name << "." << f.name << " = " << bad << " was accepted";
      } catch (const std::invalid_argument& e) {
        EXPECT_THAT(e.what(), ::testing::HasSubstr(std::string(struct_name) + ": " + f.name + " must be"))
            << f.name << " = " << bad;
      }
    }
    for (const double ok : BoundaryValues(f.rule)) {
      Params p;
      p.*f.member = ok;
      EXPECT_NO_THROW(validate(p)) << struct_name << "." << f.name << " = " << ok;
    }
  }
}

TEST(ValidateParams, EveryImpossibleServoGainIsRejectedByName) {
  using P = JointServoParams;
  ExpectEachFieldChecked<P>("servo",
                            {{"arm_position_gain", &P::arm_position_gain, Rule::kGain},
                             {"finger_position_gain", &P::finger_position_gain, Rule::kGain},
                             {"mimic_erp", &P::mimic_erp, Rule::kGain}},
                            &ValidateJointServoParams);
}

TEST(ValidateParams, EveryImpossibleNavigationValueIsRejectedByName) {
  using P = NavigationParams;
  ExpectEachFieldChecked<P>("navigation",
                            {{"gain_per_s", &P::gain_per_s, Rule::kPositive},
                             {"max_speed_mps", &P::max_speed_mps, Rule::kPositive},
                             {"max_yaw_rate_radps", &P::max_yaw_rate_radps, Rule::kPositive},
                             {"max_accel_mps2", &P::max_accel_mps2, Rule::kPositive},
                             {"arrive_position_m", &P::arrive_position_m, Rule::kPositive},
                             {"arrive_yaw_rad", &P::arrive_yaw_rad, Rule::kPositive},
                             {"arrive_speed_mps", &P::arrive_speed_mps, Rule::kPositive},
                             {"retarget_m", &P::retarget_m, Rule::kPositive}},
                            &ValidateNavigationParams);
}

TEST(ValidateParams, EveryImpossibleManipulationValueIsRejectedByName) {
  using P = ManipulationParams;
  ExpectEachFieldChecked<P>("manipulation",
                            {{"reach_m", &P::reach_m, Rule::kPositive},
                             {"approach_height_m", &P::approach_height_m, Rule::kNonNegative},
                             {"max_grasp_depth_m", &P::max_grasp_depth_m, Rule::kNonNegative},
                             {"grasp_settle_s", &P::grasp_settle_s, Rule::kNonNegative},
                             {"lift_m", &P::lift_m, Rule::kNonNegative},
                             {"place_clearance_m", &P::place_clearance_m, Rule::kNonNegative},
                             {"carry_x_m", &P::carry_x_m, Rule::kFinite},
                             {"carry_y_m", &P::carry_y_m, Rule::kFinite},
                             {"present_x_m", &P::present_x_m, Rule::kFinite},
                             {"present_y_m", &P::present_y_m, Rule::kFinite},
                             {"min_carry_height_m", &P::min_carry_height_m, Rule::kNonNegative},
                             {"carry_above_table_m", &P::carry_above_table_m, Rule::kNonNegative},
                             {"hand_speed_mps", &P::hand_speed_mps, Rule::kPositive},
                             {"hand_turn_radps", &P::hand_turn_radps, Rule::kPositive},
                             {"min_hand_move_s", &P::min_hand_move_s, Rule::kPositive},
                             {"max_ik_step_rad", &P::max_ik_step_rad, Rule::kPositive},
                             {"hand_settle_tolerance_rad", &P::hand_settle_tolerance_rad, Rule::kPositive},
                             {"hand_settle_timeout_s", &P::hand_settle_timeout_s, Rule::kNonNegative},
                             {"gripper_open_margin_m", &P::gripper_open_margin_m, Rule::kNonNegative},
                             {"gripper_open_tolerance_m", &P::gripper_open_tolerance_m, Rule::kPositive},
                             {"gripper_open_timeout_s", &P::gripper_open_timeout_s, Rule::kNonNegative},
                             {"gripper_stopped_mps", &P::gripper_stopped_mps, Rule::kPositive},
                             {"gripper_close_min_s", &P::gripper_close_min_s, Rule::kNonNegative},
                             {"gripper_close_timeout_s", &P::gripper_close_timeout_s, Rule::kNonNegative}},
                            &ValidateManipulationParams);
}

TEST(ValidateParams, EveryImpossibleSuccessCheckValueIsRejectedByName) {
  using P = SuccessCheckParams;
  ExpectEachFieldChecked<P>("success_checks",
                            {{"in_hand_distance_m", &P::in_hand_distance_m, Rule::kPositive},
                             {"rest_height_tolerance_m", &P::rest_height_tolerance_m, Rule::kPositive},
                             {"stack_offset_tolerance_m", &P::stack_offset_tolerance_m, Rule::kPositive},
                             {"upright_tolerance_rad", &P::upright_tolerance_rad, Rule::kAngleTolerance},
                             {"position_tolerance_m", &P::position_tolerance_m, Rule::kPositive},
                             {"heading_tolerance_rad", &P::heading_tolerance_rad, Rule::kAngleTolerance}},
                            &ValidateSuccessCheckParams);
}

TEST(ValidateParams, MessageCarriesTheBadValue) {
  ManipulationParams p;
  p.reach_m = -0.25;
  try {
    ValidateManipulationParams(p);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "manipulation: reach_m must be finite and > 0, got -0.25");
  }
}

}  // namespace
// StandsUpright against the cases worked by hand: which face is down and how far off
// vertical, for a cube, a tall box and a cylinder (10 degrees of tolerance by default).
TEST(StandsUpright, AnyFaceAsTallAsTheBaseFaceEitherWayUp) {
  const SuccessCheckParams checks;
  const auto about = [](const Eigen::Vector3d& axis, double deg) {
    return Eigen::AngleAxisd(deg * std::numbers::pi / 180.0, axis.normalized()).toRotationMatrix();
  };
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY();
  ObjectSpec cube;
  cube.size_m = Eigen::Vector3d(0.05, 0.05, 0.05);
  ObjectSpec tall = cube;
  tall.size_m.z() = 0.1;
  ObjectSpec cylinder = cube;
  cylinder.shape = ObjectShape::kCylinder;
  struct Case {
    const ObjectSpec* spec;
    Eigen::Matrix3d R_WO;
    bool upright;
    const char* what;
  };
  const Case cases[] = {
      {&cube, Eigen::Matrix3d::Identity(), true, "cube as placed"},
      {&cube, about(x, 90.0), true, "cube on a side face"},
      {&cube, about(y, -90.0) * about(x, 180.0), true, "cube on another side, upside down"},
      {&cube, about(x, 9.0), true, "cube within the tolerance"},
      {&cube, about(x, 45.0), false, "cube on an edge"},
      {&cube, about(x, 75.0), false, "cube 15 degrees short of its side"},
      {&tall, Eigen::Matrix3d::Identity(), true, "tall box standing"},
      {&tall, about(x, 180.0), true, "tall box upside down"},
      {&tall, about(x, 90.0), false, "tall box on its side"},
      {&tall, about(y, 90.0), false, "tall box on its other side"},
      {&cylinder, about(x, 180.0), true, "cylinder on its other end"},
      {&cylinder, about(x, 90.0), false, "cylinder on its side (its x and y extents match its height)"},
  };
  for (const Case& c : cases) EXPECT_EQ(StandsUpright(*c.spec, c.R_WO, checks), c.upright) << c.what;
  // A box whose sides differ from its height by less than the rest-height tolerance is a cube.
  ObjectSpec near_cube = cube;
  near_cube.size_m.z() = 0.05 + 0.5 * checks.rest_height_tolerance_m;
  EXPECT_TRUE(StandsUpright(near_cube, about(x, 90.0), checks));
}

}  // namespace faultline::sim
