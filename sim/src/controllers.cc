#include "controllers.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>

namespace faultline::sim {
namespace {

constexpr double kPi = std::numbers::pi;
// The arm's natural closing direction in the base frame, with the wrist not rolled: the
// fingers close along the base's +y.
constexpr double kArmClosingYaw_rad = kPi / 2.0;

// The arm is out of the camera's view, for the diagnostic look, with every joint this near
// its home position or the hand this near the carry pose: a few degrees, a few centimetres.
constexpr double kArmClearTolerance_rad = 0.05;
constexpr double kArmClearTolerance_m = 0.03;

double WrapAngle(double a) { return std::remainder(a, 2.0 * kPi); }

double ObjectHeight(const ObjectSpec& spec) { return spec.size_m.z(); }

// Yaw of an upright object's x axis.
double ObjectYaw(const Eigen::Isometry3d& X_WO) {
  const Eigen::Vector3d x = X_WO.linear().col(0);
  return std::atan2(x.y(), x.x());
}

std::string Format(const char* what, double value, const char* unit) {
  std::ostringstream out;
  out.precision(3);
  out << what << " " << value << " " << unit;
  return out.str();
}

}  // namespace

ActionController::ActionController(World* world, const Scenario& scenario, const ActionCall& call,
                                   const ObjectBeliefs* beliefs)
    : world_(world),
      beliefs_(beliefs),
      navigation_(scenario.navigation),
      manipulation_(scenario.manipulation),
      checks_(scenario.success_checks) {
  const int o = call.objects.empty() ? -1 : call.objects[0];
  const int b = call.objects.size() > 1 ? call.objects[1] : -1;
  const ActionTimeLimits& limits = scenario.time_limits;
  double limit_s = limits.manipulate_s;
  switch (call.type) {
    case ActionType::kMoveToObj:
      limit_s = limits.move_s;
      PlanMoveToObject(o);
      break;
    case ActionType::kMoveToLoc:
      limit_s = limits.move_s;
      PlanMoveToLocation(scenario.locations.at(call.location));
      break;
    case ActionType::kPickUp:
    case ActionType::kUnstack: PlanPickUp(o); break;
    case ActionType::kPutDown: PlanPutDown(o); break;
    case ActionType::kStack: PlanStack(o, b); break;
  }
  deadline_s_ = world_->time_s() + limit_s;
  q_command_ = world_->arm_q();
}

ActionController::ActionController(World* world, const Scenario& scenario, const LookCommand& look)
    : world_(world),
      beliefs_(nullptr),
      navigation_(scenario.navigation),
      manipulation_(scenario.manipulation),
      checks_(scenario.success_checks) {
  phases_.push_back(Stop());
  const Eigen::VectorXd& q = world_->arm_q();
  const Eigen::Map<const Eigen::VectorXd> home(world_->config().robot.home_arm_q.data(), q.size());
  const bool arm_clear = (q - home).cwiseAbs().maxCoeff() < kArmClearTolerance_rad ||
                         ((X_WB() * world_->arm().Forward(q)).translation() - CarryPose().translation()).norm() <
                             kArmClearTolerance_m;
  if (look.present_held || !arm_clear) {
    phases_.push_back(MoveHand("lift", [this] {
      Eigen::Isometry3d X = X_WB() * world_->arm().Forward(world_->arm_q());
      const double z = X.translation().z();
      X.translation().z() = std::max(z, std::min(z + manipulation_.approach_height_m, CarryPose().translation().z()));
      return X;
    }));
    if (look.present_held) {
      phases_.push_back(MoveHand("present", [this] { return PresentPose(); }));
    } else {
      phases_.push_back(MoveHand("carry", [this] { return CarryPose(); }));
    }
  }
  phases_.push_back(Navigate(
      [this, look] {
        Pose2 p = world_->base_pose();
        if (look.stand_xy_m) p = {look.stand_xy_m->x(), look.stand_xy_m->y(), p.yaw_rad};
        p.yaw_rad = look.yaw_rad;
        return p;
      },
      false, true));
  phases_.push_back(Wait(look.dwell_s));
  success_check_ = [] { return std::string(); };
  deadline_s_ = world_->time_s() + scenario.time_limits.manipulate_s + scenario.time_limits.move_s;
  q_command_ = world_->arm_q();
}

void ActionController::PlanMoveToObject(int object) {
  phases_ = {Navigate([this, object] { return PreGraspPose(object); }, true)};
  success_check_ = [this, object] { return CheckAtObject(object); };
}

void ActionController::PlanMoveToLocation(const Pose2& target) {
  phases_ = {Navigate([target] { return target; }, false)};
  success_check_ = [this, target] { return CheckAtPose(target); };
}

void ActionController::PlanPickUp(int object) {
  phases_ = {
      Grip(false),
      MoveHand("approach", [this, object] { return ApproachPose(object); }),
      MoveHand("descend",
               [this] {
                 Eigen::Isometry3d X = hand_to_;
                 X.translation().z() -= manipulation_.approach_height_m;
                 return X_WB() * X;
               }),
      Grip(true),
      Wait(manipulation_.grasp_settle_s),
      MoveHand("lift",
               [this] {
                 Eigen::Isometry3d X = X_WB() * hand_to_;
                 X.translation().z() += manipulation_.lift_m;
                 return X;
               }),
      MoveHand("carry", [this] { return CarryPose(); }),
  };
  success_check_ = [this, object] { return CheckInHand(object); };
}

void ActionController::PlanPutDown(int held) {
  phases_ = {MoveHand("pre-place", [this, held] { return PrePlaceOnSurfacePose(held); })};
  AppendPlaceAndRetreat();
  success_check_ = [this, held] { return CheckResting(held); };
}

void ActionController::PlanStack(int held, int base) {
  phases_ = {
      Navigate([this, base] { return PreGraspPose(base); }, true),
      MoveHand("pre-place", [this, held, base] { return PrePlaceOnObjectPose(held, base); }),
  };
  AppendPlaceAndRetreat();
  success_check_ = [this, held, base] { return CheckOn(held, base); };
}

Eigen::Isometry3d ActionController::ApproachPose(int object) {
  closing_yaw_ = ClosingYaw(object);
  const Eigen::Isometry3d X_WO = BelievedX_WO(object);
  const double top = X_WO.translation().z() + ObjectHeight(world_->object_spec(object)) / 2.0;
  // No deeper below the top than the pads reach below the grasp frame, and not below the
  // object's centre.
  const double grasp_z = std::max(X_WO.translation().z(), top - manipulation_.max_grasp_depth_m);
  Eigen::Vector3d p = X_WO.translation();
  p.z() = grasp_z + manipulation_.approach_height_m;
  return TopDown(p, closing_yaw_);
}

Eigen::Isometry3d ActionController::PrePlaceOnSurfacePose(int held) {
  const Eigen::Isometry3d X_WB0 = X_WB();
  const Eigen::Vector3d p_front = X_WB0 * Eigen::Vector3d(manipulation_.reach_m, 0.0, 0.0);
  Eigen::Vector3d p_WO = p_front;
  p_WO.z() = world_->SupportHeight_m(p_front.head<2>()) + ObjectHeight(world_->object_spec(held)) / 2.0 +
             manipulation_.place_clearance_m;
  closing_yaw_ = world_->base_pose().yaw_rad + kArmClosingYaw_rad;
  Eigen::Isometry3d X = PlaceHand(held, p_WO, closing_yaw_);
  X.translation().z() += manipulation_.approach_height_m;
  return X;
}

Eigen::Isometry3d ActionController::PrePlaceOnObjectPose(int held, int base) {
  const Eigen::Isometry3d X_WBase = BelievedX_WO(base);
  Eigen::Vector3d p_WO = X_WBase.translation();
  p_WO.z() += ObjectHeight(world_->object_spec(base)) / 2.0 + ObjectHeight(world_->object_spec(held)) / 2.0 +
              manipulation_.place_clearance_m;
  closing_yaw_ = ClosingYaw(base);
  Eigen::Isometry3d X = PlaceHand(held, p_WO, closing_yaw_);
  X.translation().z() += manipulation_.approach_height_m;
  return X;
}

ActionStatus ActionController::Tick() {
  if (!reason_.empty()) return ActionStatus::kFailure;
  if (world_->time_s() > deadline_s_) {
    reason_ = "time limit exceeded in phase '" + phases_[std::min(phase_, phases_.size() - 1)].name + "'";
    return ActionStatus::kFailure;
  }
  while (phase_ < phases_.size()) {
    Phase& phase = phases_[phase_];
    if (!phase_started_) {
      phase_started_ = true;
      phase_start_s_ = world_->time_s();
      phase.start();
      if (!reason_.empty()) return ActionStatus::kFailure;
    }
    const PhaseResult r = phase.tick();
    if (r == PhaseResult::kFailed) return ActionStatus::kFailure;
    if (r == PhaseResult::kRunning) return ActionStatus::kInExecution;
    ++phase_;
    phase_started_ = false;
  }
  reason_ = success_check_();
  return reason_.empty() ? ActionStatus::kSuccess : ActionStatus::kFailure;
}

ActionController::Phase ActionController::Navigate(std::function<Pose2()> target, bool track, bool coarse) {
  Phase p;
  p.name = "navigate";
  p.start = [this, target] {
    nav_target_ = target();
    nav_velocity_ = world_->base_velocity();
  };
  p.tick = [this, target, track, coarse] {
    if (track && beliefs_ != nullptr) {
      // Re-aim at the object as perception now places it.
      const Pose2 now = target();
      if (!reason_.empty()) return PhaseResult::kFailed;
      if (std::hypot(now.x_m - nav_target_.x_m, now.y_m - nav_target_.y_m) > navigation_.retarget_m) nav_target_ = now;
    }
    // Proportional control on the believed pose, saturated in speed and rate-limited
    // in acceleration so a carried object is not flung; the planar motors then
    // track this velocity with bounded force.
    const Pose2 pose = world_->base_pose();
    const Eigen::Vector2d e(nav_target_.x_m - pose.x_m, nav_target_.y_m - pose.y_m);
    const double e_yaw = WrapAngle(nav_target_.yaw_rad - pose.yaw_rad);
    const NavigationParams& n = navigation_;
    Eigen::Vector2d v = n.gain_per_s * e;
    if (v.norm() > n.max_speed_mps) v *= n.max_speed_mps / v.norm();
    const double w = std::clamp(n.gain_per_s * e_yaw, -n.max_yaw_rate_radps, n.max_yaw_rate_radps);
    const Eigen::Vector3d desired(v.x(), v.y(), w);
    const double dv_max = n.max_accel_mps2 * world_->dt_s();
    nav_velocity_ += (desired - nav_velocity_).cwiseMax(-dv_max).cwiseMin(dv_max);
    world_->CommandBaseVelocity(nav_velocity_);
    const bool arrived = e.norm() < (coarse ? checks_.position_tolerance_m : n.arrive_position_m) &&
                         std::abs(e_yaw) < (coarse ? checks_.heading_tolerance_rad : n.arrive_yaw_rad) &&
                         world_->base_velocity().norm() < n.arrive_speed_mps;
    if (arrived) {
      nav_velocity_.setZero();
      world_->CommandBaseVelocity(nav_velocity_);
      return PhaseResult::kDone;
    }
    return PhaseResult::kRunning;
  };
  return p;
}

ActionController::Phase ActionController::MoveHand(std::string name, std::function<Eigen::Isometry3d()> X_WG_target) {
  Phase p;
  p.name = std::move(name);
  p.start = [this, X_WG_target] {
    const Eigen::Isometry3d X_BW = X_WB().inverse();
    q_command_ = world_->arm_q();
    hand_from_ = world_->arm().Forward(q_command_);
    hand_to_ = X_BW * X_WG_target();
    if (!reason_.empty()) return;  // the target was never perceived
    const double distance_m = (hand_to_.translation() - hand_from_.translation()).norm();
    const double angle_rad = Eigen::AngleAxisd(hand_from_.linear().transpose() * hand_to_.linear()).angle();
    const ManipulationParams& m = manipulation_;
    hand_duration_s_ = std::max({m.min_hand_move_s, distance_m / m.hand_speed_mps, angle_rad / m.hand_turn_radps});
    joint_space_ = false;
    if (const auto q_to = world_->arm().Inverse(hand_to_, q_command_)) {
      q_to_ = *q_to;
    } else {
      std::ostringstream out;
      out << "hand target (" << hand_to_.translation().transpose() << ") in the base frame is out of reach";
      reason_ = out.str();
    }
  };
  p.tick = [this] {
    const double t = world_->time_s() - phase_start_s_ + world_->dt_s();
    const double u = std::min(1.0, t / hand_duration_s_);
    const double s = u * u * (3.0 - 2.0 * u);  // smoothstep: zero velocity at both ends
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = hand_from_.translation() + s * (hand_to_.translation() - hand_from_.translation());
    X.linear() = Eigen::Quaterniond(hand_from_.linear())
                     .slerp(s, Eigen::Quaterniond(hand_to_.linear()))
                     .toRotationMatrix();
    std::optional<Eigen::VectorXd> q;
    if (!joint_space_) q = world_->arm().Inverse(X, q_command_);
    if (!q) {
      // The straight line leaves the arm's workspace (a 5-DoF arm cannot hold every
      // top-down yaw everywhere): finish the move in joint space between the two
      // solutions, as an industrial MoveJ would; both ends are reachable.
      if (!joint_space_) {
        joint_space_ = true;
        q_from_ = q_command_;  // from where the line was left, over the rest of the move
        s_from_ = s;
      }
      const double r = s_from_ < 1.0 ? (s - s_from_) / (1.0 - s_from_) : 1.0;
      q = Eigen::VectorXd(q_from_ + r * (q_to_ - q_from_));
    }
    // Successive targets are a few milliradians apart; a jump means the solver switched
    // branches near a singularity, and tracking it would whip the arm.
    if ((*q - q_command_).cwiseAbs().maxCoeff() > manipulation_.max_ik_step_rad) {
      std::ostringstream out;
      out << "arm IK jumped between solutions in phase '" << phases_[phase_].name << "' (q from "
          << q_command_.transpose() << " to " << q->transpose() << ")";
      reason_ = out.str();
      return PhaseResult::kFailed;
    }
    const Eigen::VectorXd qd = u < 1.0 ? Eigen::VectorXd((*q - q_command_) / world_->dt_s())
                                       : Eigen::VectorXd::Zero(q->size());
    q_command_ = *q;
    world_->CommandArm(q_command_, qd);
    if (u < 1.0) return PhaseResult::kRunning;
    // Let the joints settle on the final target (bounded by a short wait).
    const double error = (world_->arm_q() - q_command_).cwiseAbs().maxCoeff();
    return error < manipulation_.hand_settle_tolerance_rad || t > hand_duration_s_ + manipulation_.hand_settle_timeout_s
               ? PhaseResult::kDone
               : PhaseResult::kRunning;
  };
  return p;
}

ActionController::Phase ActionController::Grip(bool close) {
  Phase p;
  p.name = close ? "close gripper" : "open gripper";
  p.start = [this, close] {
    const GripperParams& g = world_->config().gripper;
    if (close) {
      world_->CommandGripper(-g.close_speed_mps, g.grip_force_N);
    } else {
      // A position target just inside the limit: Bullet's multibody joint limits are
      // soft against a motor pushing into them.
      world_->CommandGripperPosition(world_->finger_open_m() - manipulation_.gripper_open_margin_m, g.open_force_N);
    }
  };
  p.tick = [this, close] {
    const ManipulationParams& m = manipulation_;
    const double t = world_->time_s() - phase_start_s_;
    const double speed = std::max(std::abs(world_->finger_qd_mps(Finger::kLeft)),
                                  std::abs(world_->finger_qd_mps(Finger::kRight)));
    if (close) {
      // Closed when both fingers have stopped (on the object or at the limit).
      return (t > m.gripper_close_min_s && speed < m.gripper_stopped_mps) || t > m.gripper_close_timeout_s
                 ? PhaseResult::kDone
                 : PhaseResult::kRunning;
    }
    const double opening = std::min(world_->finger_q_m(Finger::kLeft), world_->finger_q_m(Finger::kRight));
    return opening > world_->finger_open_m() - m.gripper_open_tolerance_m || t > m.gripper_open_timeout_s
               ? PhaseResult::kDone
               : PhaseResult::kRunning;
  };
  return p;
}

ActionController::Phase ActionController::Wait(double duration_s) {
  Phase p;
  p.name = "wait";
  p.start = [] {};
  p.tick = [this, duration_s] {
    return world_->time_s() - phase_start_s_ >= duration_s ? PhaseResult::kDone : PhaseResult::kRunning;
  };
  return p;
}

ActionController::Phase ActionController::Stop() {
  Phase p;
  p.name = "stop";
  p.start = [this] { nav_velocity_ = world_->base_velocity(); };
  p.tick = [this] {
    const double dv_max = navigation_.max_accel_mps2 * world_->dt_s();
    nav_velocity_ -= nav_velocity_.cwiseMax(-dv_max).cwiseMin(dv_max);
    world_->CommandBaseVelocity(nav_velocity_);
    const bool at_rest = nav_velocity_.isZero() && world_->base_velocity().norm() < navigation_.arrive_speed_mps;
    return at_rest ? PhaseResult::kDone : PhaseResult::kRunning;
  };
  return p;
}

Eigen::Isometry3d ActionController::X_WB() const { return ToIsometry(world_->base_pose()); }

Eigen::Isometry3d ActionController::BelievedX_WO(int object, bool to_touch) {
  if (beliefs_ == nullptr) return world_->BelievedX_WO(object);
  const ObjectBelief belief = beliefs_->Belief(object);
  if (to_touch && !belief.perceived && reason_.empty()) {
    reason_ = "object(" + world_->object_spec(object).name + ") was never perceived";
  }
  if (belief.X_GO) return X_WB() * world_->arm().Forward(world_->arm_q()) * *belief.X_GO;
  return belief.X_WO;
}

Pose2 ActionController::PreGraspPose(int object) {
  // Face the object from where the robot is, at the arm's reach.
  const Pose2 pose = world_->base_pose();
  const Eigen::Vector3d p = BelievedX_WO(object, false).translation();
  const double heading = std::atan2(p.y() - pose.y_m, p.x() - pose.x_m);
  const double reach_m = manipulation_.reach_m;
  return {p.x() - reach_m * std::cos(heading), p.y() - reach_m * std::sin(heading), heading};
}

Eigen::Isometry3d ActionController::TopDown(const Eigen::Vector3d& p_W, double closing_yaw) {
  // Grasp frame G: +x (approach) down, +y along the closing direction.
  const Eigen::Vector3d x = -Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d y(std::cos(closing_yaw), std::sin(closing_yaw), 0.0);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = x;
  X.linear().col(1) = y;
  X.linear().col(2) = x.cross(y);
  X.translation() = p_W;
  return X;
}

double ActionController::ClosingYaw(int object) {
  // Close across a pair of faces of the object (any yaw for a cylinder), choosing the
  // one nearest the arm's natural closing direction, the base's +y, so the wrist
  // rolls as little as possible.
  const double natural = world_->base_pose().yaw_rad + kArmClosingYaw_rad;
  if (world_->object_spec(object).shape == ObjectShape::kCylinder) return natural;
  const double yaw = ObjectYaw(BelievedX_WO(object));
  double best = yaw;
  for (int k = 0; k < 4; ++k) {  // a box's face pairs repeat every quarter turn
    const double candidate = yaw + k * kPi / 2.0;
    if (std::abs(WrapAngle(candidate - natural)) < std::abs(WrapAngle(best - natural))) best = candidate;
  }
  return natural + WrapAngle(best - natural);
}

void ActionController::AppendPlaceAndRetreat() {
  // From the pre-place pose (the last MoveHand's target, hand_to_): straight down by
  // the approach height, open, straight up, back to the carry pose.
  phases_.push_back(MoveHand("place", [this] {
    Eigen::Isometry3d X = X_WB() * hand_to_;
    X.translation().z() -= manipulation_.approach_height_m;
    return X;
  }));
  phases_.push_back(Grip(false));
  phases_.push_back(MoveHand("retreat", [this] {
    Eigen::Isometry3d X = X_WB() * hand_to_;
    X.translation().z() += manipulation_.approach_height_m;
    return X;
  }));
  phases_.push_back(MoveHand("carry", [this] { return CarryPose(); }));
}

double ActionController::CarryHeight() const {
  double table_top = 0.0;
  if (world_->config().table) table_top = world_->config().table->size_m.z();
  return std::max(manipulation_.min_carry_height_m, table_top + manipulation_.carry_above_table_m);
}

Eigen::Isometry3d ActionController::CarryPose() const {
  const double z = CarryHeight();
  // Beside the base's front-left corner, out of the camera's view of the workspace
  // ahead (the mast camera looks over the arm's home), so the robot sees what it
  // just set down or is driving to.
  return X_WB() * TopDown(Eigen::Vector3d(manipulation_.carry_x_m, manipulation_.carry_y_m, z), kArmClosingYaw_rad);
}

Eigen::Isometry3d ActionController::PresentPose() const {
  // In the base frame: the camera's mount (fixed on the mast) and the hand's place.
  const Eigen::Vector3d p_BC = (ToIsometry(world_->true_base_pose()).inverse() * world_->X_WC()).translation();
  const Eigen::Vector2d p_BG(manipulation_.present_x_m, manipulation_.present_y_m);
  const Eigen::Vector2d sight = p_BG - p_BC.head<2>();
  // The pads close across the line of sight: the held object's near face, free of them,
  // faces the camera, and the pads show edge-on either side of it.
  const double closing_yaw = std::atan2(sight.y(), sight.x()) + kPi / 2.0;
  return X_WB() * TopDown(Eigen::Vector3d(p_BG.x(), p_BG.y(), CarryHeight()), closing_yaw);
}

Eigen::Isometry3d ActionController::PlaceHand(int held, const Eigen::Vector3d& p_WO, double closing_yaw) {
  // The object may sit a little off the grasp frame; carry that offset over. Both
  // poses as the robot believes them: the hand from the arm's encoders on the believed
  // base, the object from perception.
  const Eigen::Vector3d p_WG = (X_WB() * world_->arm().Forward(world_->arm_q())).translation();
  const Eigen::Vector3d offset = p_WG - BelievedX_WO(held).translation();
  return TopDown(p_WO + offset, closing_yaw);
}

std::string ActionController::CheckInHand(int object) const {
  const Eigen::Vector3d p_GO = world_->X_WG().inverse() * world_->X_WO(object).translation();
  if (p_GO.norm() > checks_.in_hand_distance_m) {
    return Format("object is not in the hand: it is", p_GO.norm(), "m from the grasp frame");
  }
  if (!world_->PadTouches(Finger::kLeft, object) || !world_->PadTouches(Finger::kRight, object)) {
    return "object is not held between both pads";
  }
  return "";
}

std::string ActionController::CheckResting(int object) const {
  const Eigen::Isometry3d X = world_->X_WO(object);
  const ObjectSpec& spec = world_->object_spec(object);
  const double support = world_->SupportHeight_m(X.translation().head<2>());
  const double dz = X.translation().z() - (support + spec.size_m.z() / 2.0);
  if (std::abs(dz) > checks_.rest_height_tolerance_m) {
    return Format("object does not rest on the surface: height error", dz, "m");
  }
  if (!StandsUpright(spec, X.linear(), checks_)) return "object is tipped over";
  if (world_->PadTouches(Finger::kLeft, object) || world_->PadTouches(Finger::kRight, object)) {
    return "object is still in the gripper";
  }
  return "";
}

std::string ActionController::CheckOn(int top, int base) const {
  const Eigen::Isometry3d X_top = world_->X_WO(top);
  const Eigen::Isometry3d X_base = world_->X_WO(base);
  const double dxy = (X_top.translation() - X_base.translation()).head<2>().norm();
  if (dxy > checks_.stack_offset_tolerance_m) return Format("object is off its base by", dxy, "m");
  const double expected =
      (world_->object_spec(top).size_m.z() + world_->object_spec(base).size_m.z()) / 2.0;
  const double dz = X_top.translation().z() - X_base.translation().z() - expected;
  if (std::abs(dz) > checks_.rest_height_tolerance_m) return Format("object is not on its base: height error", dz, "m");
  if (!StandsUpright(world_->object_spec(top), X_top.linear(), checks_)) return "object is tipped over";
  if (world_->PadTouches(Finger::kLeft, top) || world_->PadTouches(Finger::kRight, top)) {
    return "object is still in the gripper";
  }
  return "";
}

std::string ActionController::CheckAtPose(const Pose2& target) const {
  const Pose2 p = world_->true_base_pose();
  const double d = std::hypot(p.x_m - target.x_m, p.y_m - target.y_m);
  if (d > checks_.position_tolerance_m) return Format("base is off the location by", d, "m");
  if (std::abs(WrapAngle(p.yaw_rad - target.yaw_rad)) > checks_.heading_tolerance_rad) return "base heading is off";
  return "";
}

std::string ActionController::CheckAtObject(int object) const {
  const Pose2 p = world_->true_base_pose();
  const Eigen::Vector3d o = world_->X_WO(object).translation();
  const double d = std::hypot(o.x() - p.x_m, o.y() - p.y_m);
  if (std::abs(d - manipulation_.reach_m) > checks_.position_tolerance_m) {
    return Format("object is not at reach: distance", d, "m");
  }
  const double bearing = WrapAngle(std::atan2(o.y() - p.y_m, o.x() - p.x_m) - p.yaw_rad);
  if (std::abs(bearing) > checks_.heading_tolerance_rad) return "base does not face the object";
  return "";
}

}  // namespace faultline::sim
