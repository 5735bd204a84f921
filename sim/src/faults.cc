#include "faultline/sim/faults.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <utility>

#include "faultline/sim/camera.h"
#include "faultline/sim/world.h"

namespace faultline::sim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// Manifestation thresholds (faults.h).
constexpr double kManifestOffset_m = 0.01;
constexpr double kManifestYaw_rad = 1.0 * kDegToRad;
// One level of an 8-bit colour channel: a smaller change of o's colour changes no pixel.
constexpr float kOneLevel = 1.0f / 255.0f;
// An object centred this close to the grasp frame is between the open pads (10 cm apart).
constexpr double kBetweenPads_m = 0.05;

// The external agent, a hand that moves objects at a person's pace. Its set point
// walks the path at a fixed speed; a PD force law (natural frequency 10 rad/s,
// critically damped) tracks it, with gravity and sliding friction fed forward, and
// its force is bounded like a hand's so that a stuck object cannot blow up the
// physics.
constexpr double kPushSpeed_mps = 0.25;
constexpr double kCarrySpeed_mps = 0.5;
constexpr double kKp_per_s2 = 100.0;
constexpr double kKd_per_s = 20.0;
constexpr double kMaxForce_N = 30.0;
// After the set point arrives the agent keeps pushing for at most this long.
constexpr double kSettle_s = 3.0;
// Below this set-point speed plus 2/s times the position error [m/s], the friction
// feed-forward fades out, so the object stops near the goal instead of overshooting.
constexpr double kFrictionFade_mps = 0.02;
// remove: held above the camera (1.2 m on the bundled robot) and out of the arm's reach.
constexpr double kRemoveHeight_m = 2.0;
// knock: the agent turns the object about its bottom edge at this rate until it is
// 15 degrees past its balance angle (at most 80 degrees, short of lying on its side,
// where gravity finishes the fall), for at most kKnockMax_s.
constexpr double kKnockRate_radps = 4.0;
constexpr double kKnockPastBalance_rad = 15.0 * kDegToRad;
constexpr double kKnockMax_s = 3.0;

// Friction coefficient of the object on the static surface under it, as Bullet combines
// them (the product). Objects standing on other objects are not distinguished.
double SupportFriction(const World& world, int object, const Eigen::Vector3d& p_WO) {
  const WorldConfig& c = world.config();
  const double surface =
      c.table && world.SupportHeight_m(p_WO.head<2>()) > 0.0 ? c.table->friction : c.physics.ground_friction;
  return world.object_spec(object).friction * surface;
}

// The set point after walking `distance_m` along `path` (piecewise linear), and its
// velocity at `speed_mps` (zero once the end is reached).
std::pair<Eigen::Vector3d, Eigen::Vector3d> SetPoint(const std::vector<Eigen::Vector3d>& path, double distance_m,
                                                     double speed_mps) {
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector3d d = path[i] - path[i - 1];
    const double length = d.norm();
    if (distance_m < length) return {path[i - 1] + d * (distance_m / length), d * (speed_mps / length)};
    distance_m -= length;
  }
  return {path.back(), Eigen::Vector3d::Zero()};
}

double PathLength(const std::vector<Eigen::Vector3d>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

Eigen::Vector3d Bounded(const Eigen::Vector3d& v, double max_norm) {
  const double n = v.norm();
  return n > max_norm ? Eigen::Vector3d(v * (max_norm / n)) : v;
}

bool AnyPadTouches(const World& world) {
  for (int i = 0; i < world.num_objects(); ++i) {
    if (world.PadTouches(Finger::kLeft, i) || world.PadTouches(Finger::kRight, i)) return true;
  }
  return false;
}

bool ObjectBetweenPads(const World& world) {
  const Eigen::Isometry3d X_GW = world.X_WG().inverse();
  if (AnyPadTouches(world)) return true;
  for (int i = 0; i < world.num_objects(); ++i) {
    if ((X_GW * world.X_WO(i).translation()).norm() < kBetweenPads_m) return true;
  }
  return false;
}

}  // namespace

FaultInjector::FaultInjector(std::vector<FaultSpec> faults, std::uint64_t seed)
    : states_(faults.size()), flicker_(seed, StreamId::kFaultFlicker) {
  for (FaultSpec& f : faults) {
    FaultRecord r;
    r.spec = std::move(f);
    records_.push_back(std::move(r));
  }
}

const std::vector<FaultRecord>& FaultInjector::records() const { return records_; }

bool FaultInjector::Active(std::size_t k, double time_s) const {
  const FaultRecord& r = records_[k];
  if (!r.started) return false;
  if (r.spec.type == FaultType::kExternal && states_[k].agent_done) return false;
  return r.spec.persistent || time_s < r.start_s + r.spec.duration_s;
}

void FaultInjector::BeforeStep(World* world, int action_index, double action_start_s) {
  const double t = world->time_s();
  double grip_scale = 1.0;
  Pose2 odometry_error;
  Eigen::Vector3d odometry_rate = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < records_.size(); ++k) {
    FaultRecord& r = records_[k];
    State& s = states_[k];
    const FaultSpec& f = r.spec;
    if (!s.anchored && action_index >= f.onset.action) {
      s.anchored = true;
      s.onset_s = action_start_s + f.onset.time_s;
    }
    // Time is steps x dt; the tolerance keeps an onset on a step boundary on that step.
    if (!r.started && s.anchored && t >= s.onset_s - 1e-9) {
      r.started = true;
      r.start_s = t;
      if (f.type == FaultType::kExternal) StartExternal(k, *world);
    }
    s.applied = Active(k, t);
    if (!s.applied) continue;
    const Eigen::Vector2d dir(std::cos(f.direction_deg * kDegToRad), std::sin(f.direction_deg * kDegToRad));
    switch (f.type) {
      case FaultType::kVision: break;  // acts on camera frames (PerturbScene)
      case FaultType::kGripper: grip_scale *= f.mode == "weak" ? f.intensity : 0.0; break;
      case FaultType::kLocalization: {
        const double length_m = f.mode == "drift" ? f.intensity * (t - r.start_s) : f.intensity;
        odometry_error.x_m += length_m * dir.x();
        odometry_error.y_m += length_m * dir.y();
        if (f.mode == "jump") odometry_error.yaw_rad += f.yaw_deg * kDegToRad;
        if (f.mode == "drift") odometry_rate.head<2>() += f.intensity * dir;
        break;
      }
      case FaultType::kExternal: ActExternal(k, world); break;
    }
  }
  world->SetGripForceScale(grip_scale);
  world->SetOdometryError(odometry_error, odometry_rate);
}

void FaultInjector::StartExternal(std::size_t k, const World& world) {
  State& s = states_[k];
  const FaultSpec& f = records_[k].spec;
  const Eigen::Isometry3d X_WO = world.X_WO(f.target);
  s.p_onset_W = X_WO.translation();
  s.R_onset_W = X_WO.linear();
  s.R_onset_W.row(2).cwiseAbs().maxCoeff(&s.up_axis);
  const Eigen::Vector3d offset(f.offset_m.x(), f.offset_m.y(), 0.0);
  if (f.mode == "move") {
    s.path_W = {s.p_onset_W, s.p_onset_W + offset};
  } else if (f.mode == "remove") {
    const Eigen::Vector3d up(0.0, 0.0, kRemoveHeight_m - s.p_onset_W.z());
    s.path_W = {s.p_onset_W, s.p_onset_W + up, s.p_onset_W + up + offset};
  }
}

void FaultInjector::ActExternal(std::size_t k, World* world) {
  State& s = states_[k];
  const FaultRecord& r = records_[k];
  const FaultSpec& f = r.spec;
  const int o = f.target;
  const ObjectSpec& spec = world->object_spec(o);
  const double m = spec.mass_kg;
  const double elapsed_s = world->time_s() - r.start_s;
  const Eigen::Isometry3d X_WO = world->X_WO(o);
  const Eigen::Vector3d p = X_WO.translation();
  const Eigen::Vector3d v = world->object_velocity_mps(o);
  const Eigen::Vector3d w = world->object_angular_velocity_radps(o);
  const Eigen::Vector3d g_W = world->config().physics.gravity_W_mps2;
  const Eigen::Vector3d& extents = spec.size_m;  // full sides; cylinders (d, d, h)
  const double height_m = extents(s.up_axis);
  const double width_m = std::max(extents((s.up_axis + 1) % 3), extents((s.up_axis + 2) % 3));
  const Eigen::Vector3d up_W = X_WO.linear().col(s.up_axis) * (s.R_onset_W(2, s.up_axis) > 0.0 ? 1.0 : -1.0);

  if (f.mode == "move") {
    // Slide on the support: horizontal force at the bottom face's centre, where the
    // support's friction acts, so that pushing does not tip the object.
    const auto [p_sp, v_sp] = SetPoint(s.path_W, kPushSpeed_mps * elapsed_s, kPushSpeed_mps);
    Eigen::Vector3d e = p_sp - p;
    Eigen::Vector3d ev = v_sp - v;
    e.z() = 0.0;
    ev.z() = 0.0;
    const Eigen::Vector3d u = v_sp + 2.0 * e;
    const double friction_N = SupportFriction(*world, o, p) * m * std::abs(g_W.z());
    const Eigen::Vector3d feed_forward = friction_N * u / std::max(u.norm(), kFrictionFade_mps);
    const Eigen::Vector3d force = Bounded(m * (kKp_per_s2 * e + kKd_per_s * ev) + feed_forward, kMaxForce_N);
    world->ApplyObjectForce(o, force, p - 0.5 * height_m * up_W);
    const double arrive_s = PathLength(s.path_W) / kPushSpeed_mps;
    const bool settled = e.norm() < kManifestOffset_m && v.norm() < 0.02;
    if (elapsed_s >= arrive_s && (settled || elapsed_s > arrive_s + kSettle_s)) s.agent_done = true;
  } else if (f.mode == "remove") {
    // Carry: track the set point in 3D against gravity and hold the onset attitude,
    // as a hand gripping the object would.
    const auto [p_sp, v_sp] = SetPoint(s.path_W, kCarrySpeed_mps * elapsed_s, kCarrySpeed_mps);
    const Eigen::Vector3d force = Bounded(m * (kKp_per_s2 * (p_sp - p) + kKd_per_s * (v_sp - v) - g_W), kMaxForce_N);
    world->ApplyObjectForce(o, force, p);
    // Rotational inertia of a cube of the largest side, m s^2 / 6: close enough for a
    // stiff attitude hold.
    const double inertia = m * extents.maxCoeff() * extents.maxCoeff() / 6.0;
    const Eigen::AngleAxisd error(s.R_onset_W * X_WO.linear().transpose());
    const Eigen::Vector3d torque = inertia * (kKp_per_s2 * error.angle() * error.axis() - kKd_per_s * w);
    world->ApplyObjectTorque(o, Bounded(torque, kMaxForce_N * extents.maxCoeff()));
  } else {  // knock
    // Turn it about the bottom edge that faces `offset`: a torque about the horizontal
    // axis a = z x d, rate-controlled, with the gravity torque about the edge fed
    // forward; the support's contact makes the edge the pivot.
    const Eigen::Vector3d d = Eigen::Vector3d(f.offset_m.x(), f.offset_m.y(), 0.0).normalized();
    const Eigen::Vector3d a = Eigen::Vector3d::UnitZ().cross(d);
    const double inertia_edge = m * (width_m * width_m + height_m * height_m) / 3.0;
    const double gravity_Nm = m * std::abs(g_W.z()) * width_m / 2.0;
    const double torque = inertia_edge * kKd_per_s * (kKnockRate_radps - w.dot(a)) + gravity_Nm;
    world->ApplyObjectTorque(o, Bounded(torque * a, kMaxForce_N * extents.maxCoeff()));
    const double tilt = std::acos(std::clamp(up_W.z(), -1.0, 1.0));
    const double release = std::min(std::atan2(width_m, height_m) + kKnockPastBalance_rad, 80.0 * kDegToRad);
    if (tilt > release || elapsed_s > kKnockMax_s) s.agent_done = true;
  }
}

void FaultInjector::AfterStep(const World& world) {
  for (std::size_t k = 0; k < records_.size(); ++k) {
    FaultRecord& r = records_[k];
    if (!states_[k].applied || r.manifested) continue;
    switch (r.spec.type) {
      case FaultType::kVision: break;  // judged on camera frames
      case FaultType::kGripper: {
        // The force bound it takes from the fingers, against what the pads can resolve.
        const GripperParams& g = world.config().gripper;
        const double scale = r.spec.mode == "weak" ? r.spec.intensity : 0.0;
        r.manifested = (1.0 - scale) * g.grip_force_N > g.pressure_noise_N &&
                       (AnyPadTouches(world) || (world.gripper_closing() && ObjectBetweenPads(world)));
        break;
      }
      case FaultType::kLocalization: {
        const Pose2 b = world.base_pose();
        const Pose2 t = world.true_base_pose();
        r.manifested = std::hypot(b.x_m - t.x_m, b.y_m - t.y_m) > kManifestOffset_m ||
                       std::abs(std::remainder(b.yaw_rad - t.yaw_rad, 2.0 * std::numbers::pi)) > kManifestYaw_rad;
        break;
      }
      case FaultType::kExternal:
        r.manifested = (world.X_WO(r.spec.target).translation() - states_[k].p_onset_W).norm() > kManifestOffset_m;
        break;
    }
    if (r.manifested) r.manifested_s = world.time_s();
  }
}

void FaultInjector::PerturbScene(const World& world, RenderScene* scene) {
  const double t = world.time_s();
  std::optional<Eigen::Vector3f> ground_rgb;
  for (const RenderPrimitive& p : scene->primitives) {
    if (p.shape == PrimitiveShape::kPlane && p.object < 0) ground_rgb = p.rgb;
  }
  for (std::size_t k = 0; k < records_.size(); ++k) {
    states_[k].changed_frame = false;
    const FaultSpec& f = records_[k].spec;
    if (f.type != FaultType::kVision || !Active(k, t)) continue;
    // One draw per frame while active, whatever the outcome, so the sequence depends
    // on the seed and the frame times alone.
    if (f.mode == "flicker" && !(flicker_.Uniform() < f.intensity)) continue;
    if (!ground_rgb) throw std::invalid_argument("PerturbScene: the scene has no ground plane to blend toward");
    const Eigen::Vector3f toward = f.mode == "misidentify" ? world.object_spec(f.as_object).rgb : *ground_rgb;
    const float mix = f.mode == "flicker" ? 1.0f : static_cast<float>(f.intensity);
    for (RenderPrimitive& p : scene->primitives) {
      if (p.object != f.target) continue;
      const Eigen::Vector3f blended = (1.0f - mix) * p.rgb + mix * toward;
      if ((blended - p.rgb).cwiseAbs().maxCoeff() >= kOneLevel) states_[k].changed_frame = true;
      p.rgb = blended;
    }
  }
}

void FaultInjector::ObserveFrame(const CameraFrame& frame, const ConsumedPixels& consumed, double time_s) {
  for (std::size_t k = 0; k < records_.size(); ++k) {
    FaultRecord& r = records_[k];
    if (!states_[k].changed_frame || r.manifested) continue;
    const std::uint8_t label = ObjectLabel(r.spec.target);
    const auto max_range = static_cast<float>(consumed.max_range_m);
    int shown = 0;
    for (int v = 0; v < frame.height && shown < consumed.min_pixels; v += consumed.stride) {
      for (int u = 0; u < frame.width; u += consumed.stride) {
        const std::size_t i = static_cast<std::size_t>(v) * frame.width + u;
        const float z = frame.depth_m[i];
        shown += frame.labels[i] == label && z > 0.f && z <= max_range;
      }
    }
    if (shown >= consumed.min_pixels) {
      r.manifested = true;
      r.manifested_s = time_s;
    }
  }
}

}  // namespace faultline::sim
