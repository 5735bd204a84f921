#include "faultline/testbed/monitor.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

namespace faultline::testbed {

using isolation::kNoObject;

// A task pose within this of resting on the floor or the table is on the ground [m]; above it
// the object rests on another.
constexpr double kRestingTolerance_m = 0.01;

namespace {

// The invariants of Monitor::Watch, in the order they are checked.
enum Check { kHeld, kGrip, kStill, kSeen, kPose, kNumChecks };
constexpr const char* kCheckNames[kNumChecks] = {"held", "grip", "still", "seen", "pose"};

}  // namespace

Monitor::Monitor(const sim::Scenario& scenario, const MonitorParams& params)
    : scenario_(scenario), params_(params) {
  ValidateMonitorParams(params_);
  for (int i = 0; i < static_cast<int>(scenario.world.objects.size()); ++i) {
    const sim::ObjectSpec& spec = scenario.world.objects[static_cast<std::size_t>(i)];
    isolation::ExpectedObject e;
    e.object = i;
    e.p_W = spec.p_WO;
    // An object whose task pose is above its support's top rests on another object.
    e.onground = true;
    map_.push_back(e);
  }
  anchored_.assign(map_.size(), 0);
  seen_in_action_.assign(map_.size(), 0);
  recent_.resize(static_cast<std::size_t>(params_.end_vote_frames));
  failing_.assign(kNumChecks * (map_.size() + 1), 0);
  // Stacked in the task: centre higher than its own half height above the floor or table.
  for (isolation::ExpectedObject& e : map_) {
    const sim::ObjectSpec& spec = scenario.world.objects[static_cast<std::size_t>(e.object)];
    const double support = scenario.world.table ? scenario.world.table->size_m.z() : 0.0;
    e.onground = spec.p_WO.z() <= spec.size_m.z() / 2.0 + kRestingTolerance_m ||
                 std::abs(spec.p_WO.z() - (support + spec.size_m.z() / 2.0)) <= kRestingTolerance_m;
  }
}

const isolation::ObjectPercept* Monitor::Find(const isolation::Observation& obs, int object) const {
  for (const isolation::ObjectPercept& p : obs.objects) {
    if (p.object == object) return &p;
  }
  return nullptr;
}

std::optional<double> Monitor::MarkerOffset(const isolation::Observation& obs) const {
  std::optional<double> nearest;
  for (const isolation::MarkerPercept& m : obs.markers) {
    const sim::MarkerSpec& spec = scenario_.world.markers.at(static_cast<std::size_t>(m.marker));
    const double d = (m.p_W.head<2>() - spec.center_xy_m).norm();
    nearest = std::min(nearest.value_or(d), d);
  }
  return nearest;
}

bool Monitor::Persists(int c, int o, bool failing) {
  const std::size_t slots = map_.size() + 1;
  int& n = failing_[static_cast<std::size_t>(c) * slots + static_cast<std::size_t>(o + 1)];
  n = failing ? n + 1 : 0;
  return n >= params_.debounce_ticks;
}

bool Monitor::Covered(int o) const {
  const isolation::ExpectedObject& a = map_[static_cast<std::size_t>(o)];
  for (const isolation::ExpectedObject& b : map_) {
    if (b.object != o && !b.onground && b.p_W.z() > a.p_W.z() &&
        (b.p_W - a.p_W).head<2>().norm() <= params_.stack_tolerance_m) {
      return true;
    }
  }
  return false;
}

bool Monitor::WhollyInView(int o, const sim::Pose2& base_believed, const sim::SceneRays& robot_rays) const {
  const Eigen::Isometry3d X_CW = (sim::ToIsometry(base_believed) * X_RC_).inverse();
  const Eigen::Vector3d p_C = X_CW * map_[static_cast<std::size_t>(o)].p_W;
  if (p_C.z() < params_.min_depth_m) return false;
  // The footprint's image: a disc of the object's half diagonal, at its centre's depth.
  const Eigen::Vector3d& size = scenario_.world.objects[static_cast<std::size_t>(o)].size_m;
  const double r = 0.5 * size.norm() * intrinsics_.fx / p_C.z();
  const Eigen::Vector2d uv = sim::Project(intrinsics_, p_C);
  const double m = params_.visible_margin_px + r;
  if (uv.x() < m || uv.x() > width_ - 1 - m || uv.y() < m || uv.y() > height_ - 1 - m) return false;
  const int u0 = static_cast<int>(uv.x() - r), u1 = static_cast<int>(uv.x() + r);
  const int v0 = static_cast<int>(uv.y() - r), v1 = static_cast<int>(uv.y() + r);
  for (int v = v0; v <= v1; v += 2) {
    for (int u = u0; u <= u1; u += 2) {
      if (robot_rays.DepthAt(u, v) > 0.0f) return false;  // the robot's links are in the way
    }
  }
  return true;
}

std::optional<Violation> Monitor::Watch(const isolation::Observation& obs, const isolation::Expectation& expect,
                                        const sim::Pose2& base_believed, const sim::SceneRays& robot_rays,
                                        bool close_commanded) {
  std::optional<Violation> out;
  auto report = [&](Check c, int o, bool failing, auto detail) {
    if (Persists(c, o, failing) && !out) out = Violation{kCheckNames[c], detail(), o};
  };
  const sim::ActionCall& call = scenario_.plan.at(static_cast<std::size_t>(action_));
  const int h = expect.holding;
  const std::string held = h == kNoObject ? "" : scenario_.world.objects[static_cast<std::size_t>(h)].name;
  report(kHeld, kNoObject, h != kNoObject && obs.handempty,
         [&] { return fmt::format("holding({}) expected, the pads read {:.1f} N", held, obs.grip_force_N); });
  const double commanded_N = CommandedGrip_N();
  const bool grip_off = h != kNoObject && !obs.handempty &&
                        (obs.grip_force_N < params_.min_grip_fraction * commanded_N ||
                         obs.grip_force_N > params_.max_grip_fraction * commanded_N);
  report(kGrip, kNoObject, grip_off, [&] {
    return fmt::format("holding({}): the pads read {:.1f} N, the grasp commanded {:.1f} N", held, obs.grip_force_N,
                       commanded_N);
  });
  const std::optional<double> pose_off = MarkerOffset(obs);
  report(kPose, kNoObject, pose_off && *pose_off > params_.pose_tolerance_m, [&] {
    return fmt::format("every reference marker in view is at least {:.2f} m from its place in the map", *pose_off);
  });
  // The one of the action's objects that lies where it is believed for now, like the target
  // of move-to-obj: a pick-up's target until the fingers are commanded closed on it, a stack's
  // support until they are commanded open over it.
  int resting = kNoObject;
  if ((call.type == sim::ActionType::kPickUp || call.type == sim::ActionType::kUnstack) && !close_commanded) {
    resting = call.objects.at(0);
  } else if (call.type == sim::ActionType::kStack && close_commanded) {
    resting = call.objects.at(1);
  }
  for (const isolation::ExpectedObject& e : expect.objects) {
    const int o = e.object;
    const bool manipulated = o != resting &&
                             (o == h || o == grasp_ ||
                              (call.type != sim::ActionType::kMoveToObj &&
                               std::find(call.objects.begin(), call.objects.end(), o) != call.objects.end()));
    const bool watched = e.visible && !manipulated;
    const isolation::ObjectPercept* d = watched ? Find(obs, o) : nullptr;
    const std::string& name = scenario_.world.objects[static_cast<std::size_t>(o)].name;
    isolation::ExpectedObject& m = map_[static_cast<std::size_t>(o)];
    if (d != nullptr && !anchored_[static_cast<std::size_t>(o)]) {
      anchored_[static_cast<std::size_t>(o)] = 1;  // first seen now: where the task put it?
      if ((d->p_W - m.p_W).head<2>().norm() <= params_.anchor_gate_m) m.p_W = d->p_W;
    }
    const double off = d == nullptr ? 0.0 : (d->p_W - m.p_W).head<2>().norm();
    // A covered object's top is hidden: its estimate comes from its sides, up to half its
    // footprint towards the camera.
    const Eigen::Vector3d& size = scenario_.world.objects[static_cast<std::size_t>(o)].size_m;
    const double tolerance = params_.moved_tolerance_m + (Covered(o) ? 0.5 * std::max(size.x(), size.y()) : 0.0);
    report(kStill, o, d != nullptr && off > tolerance,
           [&] { return fmt::format("object({}) seen {:.2f} m from where it is believed", name, off); });
    if (d != nullptr) seen_in_action_[static_cast<std::size_t>(o)] = 1;
    report(kSeen, o,
           watched && d == nullptr && seen_in_action_[static_cast<std::size_t>(o)] && !Covered(o) &&
               WhollyInView(o, base_believed, robot_rays),
           [&] { return fmt::format("object({}) expected in view, not perceived", name); });
  }
  return out;
}

void Monitor::Anchor(const isolation::Observation& first_look, const Eigen::Isometry3d& X_RC,
                     const sim::CameraIntrinsics& intrinsics,
                     const sim::CameraParams& camera) {
  X_RC_ = X_RC;
  intrinsics_ = intrinsics;
  width_ = camera.width;
  height_ = camera.height;
  for (isolation::ExpectedObject& e : map_) {
    const isolation::ObjectPercept* d = Find(first_look, e.object);
    if (d == nullptr) continue;
    anchored_[static_cast<std::size_t>(e.object)] = 1;
    if ((d->p_W - e.p_W).head<2>().norm() <= params_.anchor_gate_m) e.p_W = d->p_W;
  }
}

void Monitor::BeginAction(int action_index) {
  action_ = action_index;
  std::fill(failing_.begin(), failing_.end(), 0);
  std::fill(seen_in_action_.begin(), seen_in_action_.end(), 0);
  num_recent_ = 0;
  const sim::ActionCall& call = scenario_.plan.at(static_cast<std::size_t>(action_));
  if (call.type == sim::ActionType::kPickUp || call.type == sim::ActionType::kUnstack) grasp_ = call.objects.at(0);
}

isolation::Expectation Monitor::Expect(const sim::Pose2& base_believed, const sim::SceneRays& robot_rays,
                                       bool close_commanded, bool grasp_closed,
                                       const std::optional<Eigen::Vector3d>& in_hand_p_W) const {
  isolation::Expectation out;
  out.holding = presented_ != kNoObject ? presented_ : holding_;
  out.presented = presented_;
  out.dropped = dropped_;
  int manipulated = kNoObject;
  if (action_ >= 0 && !looking_) {
    const sim::ActionCall& call = scenario_.plan.at(static_cast<std::size_t>(action_));
    switch (call.type) {
      case sim::ActionType::kPickUp:
      case sim::ActionType::kUnstack:
        // Expected where it lies until the fingers close on it, in the hand after.
        out.holding = grasp_closed ? call.objects.at(0) : kNoObject;
        break;
      case sim::ActionType::kPutDown:
      case sim::ActionType::kStack:
        manipulated = call.objects.at(0);
        out.holding = close_commanded ? manipulated : kNoObject;
        break;
      case sim::ActionType::kMoveToObj:
      case sim::ActionType::kMoveToLoc: break;
    }
  }
  if (out.holding != kNoObject) out.grip_force_N = CommandedGrip_N();
  const Eigen::Isometry3d X_CW = (sim::ToIsometry(base_believed) * X_RC_).inverse();
  out.objects = map_;
  for (isolation::ExpectedObject& e : out.objects) {
    if (e.object == presented_) {
      e.onground = false;
      if (in_hand_p_W) e.p_W = *in_hand_p_W;
    }
    if (e.object == dropped_) {
      e.onground = true;
      e.p_W = drop_p_W_;
    }
    if (e.object == manipulated || (e.object == presented_ && !in_hand_p_W)) {
      e.visible = false;
      continue;
    }
    const Eigen::Vector3d p_C = X_CW * e.p_W;
    if (p_C.z() < params_.min_depth_m) {
      e.visible = false;
      continue;
    }
    const Eigen::Vector2d uv = sim::Project(intrinsics_, p_C);
    const double u = uv.x();
    const double v = uv.y();
    const double m = params_.visible_margin_px;
    e.visible = u >= m && u <= width_ - 1 - m && v >= m && v <= height_ - 1 - m;
    if (e.visible) {
      const float arm = robot_rays.DepthAt(static_cast<double>(std::lround(u)), static_cast<double>(std::lround(v)));
      if (arm > 0.0f && arm < p_C.z()) e.visible = false;  // the robot's own links are in front
    }
  }
  // The map's markers: in view when the whole disc projects inside the image with the margin
  // and its centre is not behind the robot's links.
  for (int m = 0; m < static_cast<int>(scenario_.world.markers.size()); ++m) {
    const sim::MarkerSpec& spec = scenario_.world.markers[static_cast<std::size_t>(m)];
    isolation::ExpectedMarker e{m, Eigen::Vector3d(spec.center_xy_m.x(), spec.center_xy_m.y(), 0.0), false};
    const Eigen::Vector3d p_C = X_CW * e.p_W;
    if (p_C.z() >= params_.min_depth_m) {
      const Eigen::Vector2d uv = sim::Project(intrinsics_, p_C);
      const double margin = params_.visible_margin_px + 0.5 * spec.diameter_m * intrinsics_.fx / p_C.z();
      e.visible = uv.x() >= margin && uv.x() <= width_ - 1 - margin && uv.y() >= margin && uv.y() <= height_ - 1 - margin;
      if (e.visible && robot_rays.DepthAt(static_cast<double>(std::lround(uv.x())),
                                          static_cast<double>(std::lround(uv.y()))) > 0.0f) {
        e.visible = false;
      }
    }
    out.markers.push_back(e);
  }
  return out;
}

Verdict Monitor::Judge(const isolation::Observation& obs, const sim::Pose2& base) const {
  const sim::ActionCall& call = scenario_.plan.at(static_cast<std::size_t>(action_));
  const int o = call.objects.empty() ? kNoObject : call.objects[0];
  const std::string name = o == kNoObject ? "" : scenario_.world.objects[static_cast<std::size_t>(o)].name;
  auto fail = [](std::string why) { return Verdict{false, std::move(why)}; };
  if (const std::optional<double> off = MarkerOffset(obs); off && *off > params_.pose_tolerance_m) {
    return Verdict{false,
                   fmt::format("every reference marker in view is at least {:.2f} m from its place in the map", *off),
                   "pose"};
  }
  switch (call.type) {
    case sim::ActionType::kMoveToObj: {
      const isolation::ObjectPercept* d = Find(obs, o);
      if (d == nullptr) return fail(fmt::format("object({}) not perceived", name));
      const Eigen::Vector3d p_B = sim::ToIsometry(base).inverse() * d->p_W;
      if (p_B.x() < params_.reach_min_m || p_B.x() > params_.reach_max_m ||
          std::abs(p_B.y()) > params_.reach_lateral_m) {
        return fail(fmt::format("object({}) at ({:.2f}, {:.2f}) m in the base frame, outside the grasp range", name,
                                p_B.x(), p_B.y()));
      }
      return {};
    }
    case sim::ActionType::kPickUp:
    case sim::ActionType::kUnstack:
      if (obs.handempty || obs.holding != o) return fail(fmt::format("not holding({})", name));
      return {};
    case sim::ActionType::kMoveToLoc: {
      const sim::Pose2& l = scenario_.locations.at(call.location);
      const double d = std::hypot(base.x_m - l.x_m, base.y_m - l.y_m);
      const double dyaw = std::abs(std::remainder(base.yaw_rad - l.yaw_rad, 2.0 * std::numbers::pi));
      if (d > params_.at_location_m || dyaw > params_.at_location_rad) {
        return fail(fmt::format("base {:.2f} m, {:.2f} rad from {}", d, dyaw, call.location));
      }
      if (holding_ != kNoObject && (obs.handempty || obs.holding != holding_)) {
        return fail(fmt::format("no longer holding({})",
                                scenario_.world.objects[static_cast<std::size_t>(holding_)].name));
      }
      return {};
    }
    case sim::ActionType::kPutDown: {
      if (!obs.handempty) return fail("hand not empty after put-down");
      const isolation::ObjectPercept* d = Find(obs, o);
      if (d == nullptr) return fail(fmt::format("object({}) not perceived after put-down", name));
      const Eigen::Vector3d spot = sim::ToIsometry(base) * Eigen::Vector3d(scenario_.manipulation.reach_m, 0.0, 0.0);
      const double e = (d->p_W - spot).head<2>().norm();
      if (!d->onground || e > params_.place_tolerance_m) {
        return fail(fmt::format("object({}) not onground at the put-down spot ({:.2f} m off)", name, e));
      }
      return {};
    }
    case sim::ActionType::kStack: {
      const int b = call.objects.at(1);
      if (!obs.handempty) return fail("hand not empty after stack");
      const isolation::ObjectPercept* d = Find(obs, o);
      if (d == nullptr) return fail(fmt::format("object({}) not perceived after stack", name));
      const double e = (d->p_W - map_[static_cast<std::size_t>(b)].p_W).head<2>().norm();
      if (d->onground || e > params_.stack_tolerance_m || d->p_W.z() <= map_[static_cast<std::size_t>(b)].p_W.z()) {
        return fail(fmt::format("object({}) not on({}) ({:.3f} m off)", name,
                                scenario_.world.objects[static_cast<std::size_t>(b)].name, e));
      }
      return {};
    }
  }
  return {};
}

void Monitor::Remember(const isolation::Observation& obs, const sim::Pose2& base_believed) {
  if (num_recent_ == static_cast<int>(recent_.size())) {
    std::rotate(recent_.begin(), recent_.begin() + 1, recent_.end());  // the oldest goes
    --num_recent_;
  }
  recent_[static_cast<std::size_t>(num_recent_++)] = {obs, base_believed};
}

Verdict Monitor::JudgeAtEnd() const {
  Verdict last_failure;
  int failures = 0;
  for (int i = 0; i < num_recent_; ++i) {
    const auto& [obs, base] = recent_[static_cast<std::size_t>(i)];
    Verdict v = Judge(obs, base);
    if (!v.success) ++failures, last_failure = std::move(v);
  }
  return 2 * failures > num_recent_ ? last_failure : Verdict{};
}

std::optional<Monitor::Look> Monitor::PlanLook(const sim::Pose2& base_believed, int named,
                                               const std::optional<LastHeld>& last_held) const {
  const sim::ActionCall& call = scenario_.plan.at(static_cast<std::size_t>(action_));
  const bool look_at_named = named != kNoObject && named != holding_;
  Look look;
  look.object = look_at_named ? named : call.objects.empty() ? holding_ : call.objects[0];
  if (look.object == kNoObject) return std::nullopt;
  look.present = num_recent_ > 0 && recent_[static_cast<std::size_t>(num_recent_ - 1)].first.holding == look.object;
  look.yaw_rad = base_believed.yaw_rad;
  const auto toward_point = [&](const Eigen::Vector3d& p) {
    look.yaw_rad = std::atan2(p.y() - base_believed.y_m, p.x() - base_believed.x_m);
  };
  const auto toward = [&](int o) { toward_point(map_[static_cast<std::size_t>(o)].p_W); };
  if (!look.present && last_held && last_held->object == look.object) {
    // It fell: from the hand's height to resting on the floor (its centre half its height
    // up), with the hand's velocity, in the time a free fall takes from rest vertically
    // (the hand moves nearly level while it carries).
    const double half_height = 0.5 * scenario_.world.objects[static_cast<std::size_t>(look.object)].size_m.z();
    const double g = -scenario_.world.physics.gravity_W_mps2.z();
    const double fall_s = g > 0.0 ? std::sqrt(2.0 * std::max(last_held->p_W.z() - half_height, 0.0) / g) : 0.0;
    const Eigen::Vector3d p = last_held->p_W + fall_s * last_held->v_W;
    look.dropped = true;
    look.drop_p_W = {p.x(), p.y(), half_height};
    toward_point(look.drop_p_W);
    // The optical axis (the camera frame's z) in the base frame, down to the landing height.
    const Eigen::Vector3d o = X_RC_.translation();
    const Eigen::Vector3d d = X_RC_.rotation().col(2);
    if (d.z() < 0.0) {
      const Eigen::Vector3d q = o + ((half_height - o.z()) / d.z()) * d;
      look.stand_xy_m = look.drop_p_W.head<2>() - Eigen::Rotation2Dd(look.yaw_rad) * q.head<2>();
    }
    return look;
  }
  if (look_at_named) {
    toward(named);
    return look;
  }
  for (const int o : call.objects) {
    if (o == holding_) continue;
    toward(o);
    break;
  }
  return look;
}

void Monitor::BeginLook(const Look& look) {
  looking_ = true;
  presented_ = look.present ? look.object : kNoObject;
  dropped_ = look.dropped ? look.object : kNoObject;
  drop_p_W_ = look.drop_p_W;
}

void Monitor::Commit() {
  const sim::ActionCall& call = scenario_.plan.at(static_cast<std::size_t>(action_));
  const int o = call.objects.empty() ? kNoObject : call.objects[0];
  switch (call.type) {
    case sim::ActionType::kMoveToObj:
    case sim::ActionType::kMoveToLoc: break;
    case sim::ActionType::kPickUp:
    case sim::ActionType::kUnstack: holding_ = o; break;
    case sim::ActionType::kPutDown:
    case sim::ActionType::kStack: {
      holding_ = kNoObject;
      grasp_ = kNoObject;
      isolation::ExpectedObject& e = map_[static_cast<std::size_t>(o)];
      for (int i = num_recent_ - 1; i >= 0; --i) {
        if (const isolation::ObjectPercept* d = Find(recent_[static_cast<std::size_t>(i)].first, o)) {
          e.p_W = d->p_W;
          break;
        }
      }
      e.onground = call.type == sim::ActionType::kPutDown;
      break;
    }
  }
}

}  // namespace faultline::testbed
