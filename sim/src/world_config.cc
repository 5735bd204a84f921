#include "faultline/sim/world_config.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace faultline::sim {
namespace {

// Throws "<params>: <field> must be <rule>, got <value>" unless `ok`.
void Require(bool ok, const char* params, const char* field, double value, const char* rule) {
  if (ok) return;
  std::ostringstream out;
  out << params << ": " << field << " must be " << rule << ", got " << value;
  throw std::invalid_argument(out.str());
}

void RequirePositive(const char* params, const char* field, double value) {
  Require(std::isfinite(value) && value > 0.0, params, field, value, "finite and > 0");
}

void RequireNonNegative(const char* params, const char* field, double value) {
  Require(std::isfinite(value) && value >= 0.0, params, field, value, "finite and >= 0");
}

void RequireFinite(const char* params, const char* field, double value) {
  Require(std::isfinite(value), params, field, value, "finite");
}

void RequireGain(const char* params, const char* field, double value) {
  Require(value > 0.0 && value <= 1.0, params, field, value, "in (0, 1]");
}

void RequireAngleTolerance(const char* params, const char* field, double value) {
  Require(value > 0.0 && value <= std::numbers::pi, params, field, value, "in (0, pi]");
}

}  // namespace

Eigen::Isometry3d ToIsometry(const Pose2& p, double z_m) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(p.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(p.x_m, p.y_m, z_m);
  return X;
}

void ValidateJointServoParams(const JointServoParams& p) {
  constexpr const char* kName = "servo";
  RequireGain(kName, "arm_position_gain", p.arm_position_gain);
  RequireGain(kName, "finger_position_gain", p.finger_position_gain);
  RequireGain(kName, "mimic_erp", p.mimic_erp);
}

void ValidateNavigationParams(const NavigationParams& p) {
  constexpr const char* kName = "navigation";
  RequirePositive(kName, "gain_per_s", p.gain_per_s);
  RequirePositive(kName, "max_speed_mps", p.max_speed_mps);
  RequirePositive(kName, "max_yaw_rate_radps", p.max_yaw_rate_radps);
  RequirePositive(kName, "max_accel_mps2", p.max_accel_mps2);
  RequirePositive(kName, "arrive_position_m", p.arrive_position_m);
  RequirePositive(kName, "arrive_yaw_rad", p.arrive_yaw_rad);
  RequirePositive(kName, "arrive_speed_mps", p.arrive_speed_mps);
  RequirePositive(kName, "retarget_m", p.retarget_m);
}

void ValidateManipulationParams(const ManipulationParams& p) {
  constexpr const char* kName = "manipulation";
  RequirePositive(kName, "reach_m", p.reach_m);
  RequireNonNegative(kName, "approach_height_m", p.approach_height_m);
  RequireNonNegative(kName, "max_grasp_depth_m", p.max_grasp_depth_m);
  RequireNonNegative(kName, "grasp_settle_s", p.grasp_settle_s);
  RequireNonNegative(kName, "lift_m", p.lift_m);
  RequireNonNegative(kName, "place_clearance_m", p.place_clearance_m);
  RequireFinite(kName, "carry_x_m", p.carry_x_m);
  RequireFinite(kName, "carry_y_m", p.carry_y_m);
  RequireFinite(kName, "present_x_m", p.present_x_m);
  RequireFinite(kName, "present_y_m", p.present_y_m);
  RequireNonNegative(kName, "min_carry_height_m", p.min_carry_height_m);
  RequireNonNegative(kName, "carry_above_table_m", p.carry_above_table_m);
  RequirePositive(kName, "hand_speed_mps", p.hand_speed_mps);
  RequirePositive(kName, "hand_turn_radps", p.hand_turn_radps);
  RequirePositive(kName, "min_hand_move_s", p.min_hand_move_s);
  RequirePositive(kName, "max_ik_step_rad", p.max_ik_step_rad);
  RequirePositive(kName, "hand_settle_tolerance_rad", p.hand_settle_tolerance_rad);
  RequireNonNegative(kName, "hand_settle_timeout_s", p.hand_settle_timeout_s);
  RequireNonNegative(kName, "gripper_open_margin_m", p.gripper_open_margin_m);
  RequirePositive(kName, "gripper_open_tolerance_m", p.gripper_open_tolerance_m);
  RequireNonNegative(kName, "gripper_open_timeout_s", p.gripper_open_timeout_s);
  RequirePositive(kName, "gripper_stopped_mps", p.gripper_stopped_mps);
  RequireNonNegative(kName, "gripper_close_min_s", p.gripper_close_min_s);
  RequireNonNegative(kName, "gripper_close_timeout_s", p.gripper_close_timeout_s);
}

bool StandsUpright(const ObjectSpec& spec, const Eigen::Matrix3d& R_WO, const SuccessCheckParams& checks) {
  const double cos_tolerance = std::cos(checks.upright_tolerance_rad);
  // A cylinder stands on its z axis only; a box on any axis along which it is as tall.
  const int axes = spec.shape == ObjectShape::kBox ? 3 : 1;
  for (int i = 0; i < axes; ++i) {
    const int axis = 2 - i;
    if (std::abs(spec.size_m[axis] - spec.size_m.z()) > checks.rest_height_tolerance_m) continue;
    if (std::abs(R_WO.col(axis).z()) >= cos_tolerance) return true;
  }
  return false;
}

void ValidateSuccessCheckParams(const SuccessCheckParams& p) {
  constexpr const char* kName = "success_checks";
  RequirePositive(kName, "in_hand_distance_m", p.in_hand_distance_m);
  RequirePositive(kName, "rest_height_tolerance_m", p.rest_height_tolerance_m);
  RequirePositive(kName, "stack_offset_tolerance_m", p.stack_offset_tolerance_m);
  RequireAngleTolerance(kName, "upright_tolerance_rad", p.upright_tolerance_rad);
  RequirePositive(kName, "position_tolerance_m", p.position_tolerance_m);
  RequireAngleTolerance(kName, "heading_tolerance_rad", p.heading_tolerance_rad);
}

const char* ActionName(ActionType type) {
  switch (type) {
    case ActionType::kMoveToObj: return "move-to-obj";
    case ActionType::kPickUp: return "pick-up";
    case ActionType::kMoveToLoc: return "move-to-loc";
    case ActionType::kPutDown: return "put-down";
    case ActionType::kStack: return "stack";
    case ActionType::kUnstack: return "unstack";
  }
  return "?";
}

std::string ActionText(const Scenario& scenario, const ActionCall& call) {
  std::string out = std::string(ActionName(call.type)) + "(";
  if (call.type == ActionType::kMoveToLoc) {
    out += call.location;
  } else {
    for (std::size_t i = 0; i < call.objects.size(); ++i) {
      out += (i > 0 ? ", " : "") + scenario.world.objects.at(static_cast<std::size_t>(call.objects[i])).name;
    }
  }
  return out + ")";
}

}  // namespace faultline::sim
