#include "faultline/testbed/object_tracker.h"

#include <cmath>
#include <complex>
#include <numbers>

namespace faultline::testbed {

using isolation::kNoObject;

namespace {

// The held object's pose in the grasp frame G at the moment the grip closed on it (see the
// header): the estimate's position with no offset along the closing axis, upright, its yaw
// squared with the pads.
Eigen::Isometry3d GraspedInHand(const Eigen::Isometry3d& X_WG, const Eigen::Isometry3d& X_WO) {
  Eigen::Vector3d p_GO = X_WG.inverse() * X_WO.translation();
  p_GO.y() = 0.0;
  const Eigen::Vector3d closing_W = X_WG.linear().col(1);
  const double closing_yaw = std::atan2(closing_W.y(), closing_W.x());
  const Eigen::Vector3d x_WO = X_WO.linear().col(0);
  const double yaw = std::atan2(x_WO.y(), x_WO.x());
  constexpr double kQuarter = std::numbers::pi / 2.0;
  const double squared = closing_yaw + kQuarter * std::round(std::remainder(yaw - closing_yaw, 2.0 * std::numbers::pi) / kQuarter);
  const Eigen::Isometry3d X_WO_held =
      Eigen::Translation3d(X_WG * p_GO) * Eigen::AngleAxisd(squared, Eigen::Vector3d::UnitZ());
  return X_WG.inverse() * X_WO_held;
}

}  // namespace

ObjectTracker::ObjectTracker(const sim::Scenario& scenario) {
  for (const sim::ObjectSpec& spec : scenario.world.objects) {
    sim::ObjectBelief t;
    t.X_WO = Eigen::Translation3d(spec.p_WO) * Eigen::AngleAxisd(spec.yaw_rad, Eigen::Vector3d::UnitZ());
    tracks_.push_back(t);
    size_m_.push_back(spec.size_m);
    yaw_sum_.emplace_back();
    yaw_weight_.push_back(0.0);
  }
}

double ObjectTracker::RestingHeight(int o, const Eigen::Vector3d& p_W) const {
  double z = p_W.z();
  double best_top = -1e30;
  for (int j = 0; j < static_cast<int>(tracks_.size()); ++j) {
    if (j == o || j == held_) continue;
    const Eigen::Vector3d& q = tracks_[static_cast<std::size_t>(j)].X_WO.translation();
    const Eigen::Vector3d& s = size_m_[static_cast<std::size_t>(j)];
    // Under o: lower, and their footprints (inscribed circles) overlap, which objects side
    // by side cannot do. Not "o's centre over j's": the estimate of a covered object is
    // itself biased towards the camera by up to half its width (its top face is hidden).
    const Eigen::Vector3d& s_o = size_m_[static_cast<std::size_t>(o)];
    const double reach = 0.5 * (std::min(s.x(), s.y()) + std::min(s_o.x(), s_o.y()));
    if ((p_W - q).head<2>().norm() >= reach || q.z() >= p_W.z()) continue;
    const double top = q.z() + 0.5 * s.z();
    if (top > best_top) {
      best_top = top;
      z = top + 0.5 * size_m_[static_cast<std::size_t>(o)].z();
    }
  }
  return z;
}

void ObjectTracker::Update(const isolation::Observation& obs, const Eigen::Isometry3d& X_WG, int grasping,
                           int holding) {
  // The grasp frame pose of an object is fixed once per grasp, when the hand first holds
  // it: the executor's `holding` flickers while the arm accelerates the fingers, and a pose
  // re-taken then would be taken from an estimate one tick of hand motion old.
  if (grasping != captured_) captured_ = kNoObject;
  if (holding != kNoObject && holding == grasping && captured_ == kNoObject) {
    captured_ = holding;
    X_GO_ = GraspedInHand(X_WG, tracks_.at(static_cast<std::size_t>(holding)).X_WO);
    yaw_sum_[static_cast<std::size_t>(holding)] = {};  // it turns with the hand from here
    yaw_weight_[static_cast<std::size_t>(holding)] = 0.0;
  }
  held_ = holding != kNoObject && holding == captured_ ? holding : kNoObject;
  if (held_ != kNoObject) tracks_[static_cast<std::size_t>(held_)].X_WO = X_WG * X_GO_;
  for (const isolation::ObjectPercept& d : obs.objects) {
    if (d.object == held_ || d.object == grasping || d.object < 0 || d.object >= static_cast<int>(tracks_.size())) continue;
    sim::ObjectBelief& t = tracks_[static_cast<std::size_t>(d.object)];
    if (d.yaw_rad) UpdateYaw(d.object, *d.yaw_rad);
    t.X_WO.translation() = d.p_W;
    if (!d.onground) t.X_WO.translation().z() = RestingHeight(d.object, d.p_W);
    t.perceived = true;
  }
}

void ObjectTracker::UpdateYaw(int o, double yaw_mod_quarter) {
  const auto i = static_cast<std::size_t>(o);
  // Angles modulo a quarter turn average as unit vectors of four times the angle.
  yaw_sum_[i] = kYawMemory * yaw_sum_[i] + std::polar(1.0, 4.0 * yaw_mod_quarter);
  yaw_weight_[i] = kYawMemory * yaw_weight_[i] + 1.0;
  if (std::abs(yaw_sum_[i]) < kYawMinAgreement * yaw_weight_[i]) return;
  constexpr double kQuarter = std::numbers::pi / 2.0;
  Eigen::Isometry3d& X_WO = tracks_[i].X_WO;
  const Eigen::Vector3d x_WO = X_WO.linear().col(0);
  const double now = std::atan2(x_WO.y(), x_WO.x());
  // The quarter turn nearest the present estimate (the task's yaw before any fit).
  const double yaw = now + std::remainder(std::arg(yaw_sum_[i]) / 4.0 - now, kQuarter);
  X_WO.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

sim::ObjectBelief ObjectTracker::Belief(int index) const {
  sim::ObjectBelief belief = tracks_.at(static_cast<std::size_t>(index));
  if (index == held_) belief.X_GO = X_GO_;
  return belief;
}

}  // namespace faultline::testbed
