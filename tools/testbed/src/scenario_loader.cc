#include "faultline/testbed/scenario_loader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <regex>
#include <system_error>

#include <fmt/format.h>

#include "faultline/isolation/isolator.h"
#include "faultline/isolation/strict_yaml.h"
#include "faultline/robots/robot_model.h"
#include "faultline/sim/camera.h"
#include "params_sections.h"

namespace faultline::testbed {
namespace {

using internal::ParamField;
using internal::ReadParamsSection;

const ParamField<sim::NavigationParams> kNavigationFields[] = {
    {"gain_per_s", &sim::NavigationParams::gain_per_s},
    {"max_speed_mps", &sim::NavigationParams::max_speed_mps},
    {"max_yaw_rate_radps", &sim::NavigationParams::max_yaw_rate_radps},
    {"max_accel_mps2", &sim::NavigationParams::max_accel_mps2},
    {"arrive_position_m", &sim::NavigationParams::arrive_position_m},
    {"arrive_yaw_rad", &sim::NavigationParams::arrive_yaw_rad},
    {"arrive_speed_mps", &sim::NavigationParams::arrive_speed_mps},
    {"retarget_m", &sim::NavigationParams::retarget_m},
};

const ParamField<sim::ManipulationParams> kManipulationFields[] = {
    {"reach_m", &sim::ManipulationParams::reach_m},
    {"approach_height_m", &sim::ManipulationParams::approach_height_m},
    {"max_grasp_depth_m", &sim::ManipulationParams::max_grasp_depth_m},
    {"grasp_settle_s", &sim::ManipulationParams::grasp_settle_s},
    {"lift_m", &sim::ManipulationParams::lift_m},
    {"place_clearance_m", &sim::ManipulationParams::place_clearance_m},
    {"carry_x_m", &sim::ManipulationParams::carry_x_m},
    {"carry_y_m", &sim::ManipulationParams::carry_y_m},
    {"present_x_m", &sim::ManipulationParams::present_x_m},
    {"present_y_m", &sim::ManipulationParams::present_y_m},
    {"min_carry_height_m", &sim::ManipulationParams::min_carry_height_m},
    {"carry_above_table_m", &sim::ManipulationParams::carry_above_table_m},
    {"hand_speed_mps", &sim::ManipulationParams::hand_speed_mps},
    {"hand_turn_radps", &sim::ManipulationParams::hand_turn_radps},
    {"min_hand_move_s", &sim::ManipulationParams::min_hand_move_s},
    {"max_ik_step_rad", &sim::ManipulationParams::max_ik_step_rad},
    {"hand_settle_tolerance_rad", &sim::ManipulationParams::hand_settle_tolerance_rad},
    {"hand_settle_timeout_s", &sim::ManipulationParams::hand_settle_timeout_s},
    {"gripper_open_margin_m", &sim::ManipulationParams::gripper_open_margin_m},
    {"gripper_open_tolerance_m", &sim::ManipulationParams::gripper_open_tolerance_m},
    {"gripper_open_timeout_s", &sim::ManipulationParams::gripper_open_timeout_s},
    {"gripper_stopped_mps", &sim::ManipulationParams::gripper_stopped_mps},
    {"gripper_close_min_s", &sim::ManipulationParams::gripper_close_min_s},
    {"gripper_close_timeout_s", &sim::ManipulationParams::gripper_close_timeout_s},
};

const ParamField<sim::SuccessCheckParams> kSuccessChecksFields[] = {
    {"in_hand_distance_m", &sim::SuccessCheckParams::in_hand_distance_m},
    {"rest_height_tolerance_m", &sim::SuccessCheckParams::rest_height_tolerance_m},
    {"stack_offset_tolerance_m", &sim::SuccessCheckParams::stack_offset_tolerance_m},
    {"upright_tolerance_rad", &sim::SuccessCheckParams::upright_tolerance_rad},
    {"position_tolerance_m", &sim::SuccessCheckParams::position_tolerance_m},
    {"heading_tolerance_rad", &sim::SuccessCheckParams::heading_tolerance_rad},
};

const ParamField<sim::JointServoParams> kServoFields[] = {
    {"arm_position_gain", &sim::JointServoParams::arm_position_gain},
    {"finger_position_gain", &sim::JointServoParams::finger_position_gain},
    {"mimic_erp", &sim::JointServoParams::mimic_erp},
};

const ParamField<sim::DepthNoiseParams> kDepthNoiseFields[] = {
    {"sigma_0_m", &sim::DepthNoiseParams::sigma_0_m},
    {"sigma_quad_per_m", &sim::DepthNoiseParams::sigma_quad_per_m},
    {"baseline_m", &sim::DepthNoiseParams::baseline_m},
    {"disparity_step_px", &sim::DepthNoiseParams::disparity_step_px},
    {"edge_jump_m", &sim::DepthNoiseParams::edge_jump_m},
    {"edge_dropout_prob", &sim::DepthNoiseParams::edge_dropout_prob},
    {"dropout_prob", &sim::DepthNoiseParams::dropout_prob},
};

const ParamField<perception::PerceptionParams> kPerceptionFields[] = {
    {"pixel_stride", &perception::PerceptionParams::pixel_stride},
    {"max_range_m", &perception::PerceptionParams::max_range_m},
    {"depth_sigma_0_m", &perception::PerceptionParams::depth_sigma_0_m},
    {"depth_sigma_quad_per_m", &perception::PerceptionParams::depth_sigma_quad_per_m},
    {"plane_distance_m", &perception::PerceptionParams::plane_distance_m},
    {"plane_band_sigmas", &perception::PerceptionParams::plane_band_sigmas},
    {"plane_max_tilt_deg", &perception::PerceptionParams::plane_max_tilt_deg},
    {"plane_iterations", &perception::PerceptionParams::plane_iterations},
    {"ransac_sample_points", &perception::PerceptionParams::ransac_sample_points},
    {"min_plane_fraction", &perception::PerceptionParams::min_plane_fraction},
    {"max_planes", &perception::PerceptionParams::max_planes},
    {"footprint_cell_m", &perception::PerceptionParams::footprint_cell_m},
    {"footprint_rim_cells", &perception::PerceptionParams::footprint_rim_cells},
    {"cluster_tolerance_m", &perception::PerceptionParams::cluster_tolerance_m},
    {"chroma_tolerance", &perception::PerceptionParams::chroma_tolerance},
    {"min_segment_points", &perception::PerceptionParams::min_segment_points},
    {"max_segment_points", &perception::PerceptionParams::max_segment_points},
    {"top_percentile", &perception::PerceptionParams::top_percentile},
    {"top_band_m", &perception::PerceptionParams::top_band_m},
    {"top_band_sigmas", &perception::PerceptionParams::top_band_sigmas},
    {"bottom_percentile", &perception::PerceptionParams::bottom_percentile},
    {"height_sigma_m", &perception::PerceptionParams::height_sigma_m},
    {"chroma_sigma", &perception::PerceptionParams::chroma_sigma},
    {"min_template_overlap", &perception::PerceptionParams::min_template_overlap},
    {"min_match_score", &perception::PerceptionParams::min_match_score},
    {"yaw_extent_quantile", &perception::PerceptionParams::yaw_extent_quantile},
    {"yaw_size_tolerance_m", &perception::PerceptionParams::yaw_size_tolerance_m},
    {"yaw_min_contrast", &perception::PerceptionParams::yaw_min_contrast},
    {"marker_chroma_tolerance", &perception::PerceptionParams::marker_chroma_tolerance},
    {"marker_size_tolerance_m", &perception::PerceptionParams::marker_size_tolerance_m},
    {"marker_cluster_m", &perception::PerceptionParams::marker_cluster_m},
    {"stack_contact_m", &perception::PerceptionParams::stack_contact_m},
    {"contact_force_N", &perception::PerceptionParams::contact_force_N},
};

const ParamField<MonitorParams> kMonitorFields[] = {
    {"reach_min_m", &MonitorParams::reach_min_m},
    {"reach_max_m", &MonitorParams::reach_max_m},
    {"reach_lateral_m", &MonitorParams::reach_lateral_m},
    {"place_tolerance_m", &MonitorParams::place_tolerance_m},
    {"stack_tolerance_m", &MonitorParams::stack_tolerance_m},
    {"at_location_m", &MonitorParams::at_location_m},
    {"at_location_rad", &MonitorParams::at_location_rad},
    {"anchor_gate_m", &MonitorParams::anchor_gate_m},
    {"visible_margin_px", &MonitorParams::visible_margin_px},
    {"min_depth_m", &MonitorParams::min_depth_m},
    {"debounce_ticks", &MonitorParams::debounce_ticks},
    {"end_vote_frames", &MonitorParams::end_vote_frames},
    {"moved_tolerance_m", &MonitorParams::moved_tolerance_m},
    {"min_grip_fraction", &MonitorParams::min_grip_fraction},
    {"max_grip_fraction", &MonitorParams::max_grip_fraction},
    {"pose_tolerance_m", &MonitorParams::pose_tolerance_m},
    {"look", &MonitorParams::look},
    {"look_dwell_s", &MonitorParams::look_dwell_s},
};


using yaml::MapReader;

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kHuge = 1e6;

Eigen::Vector3f Color(MapReader& r, const std::string& key, const Eigen::Vector3f& fallback) {
  if (!r.Has(key)) {
    r.OptionalNode(key);
    return fallback;
  }
  const std::vector<double> c = r.Doubles(key, 3);
  for (double v : c) {
    if (v < 0.0 || v > 1.0) r.Fail(key, "colour components must be in [0, 1]");
  }
  return Eigen::Vector3f(static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]));
}

// Positions on the floor (sim::kFloorHalfSize_m): beyond it there is nothing to stand on.
bool OnTheFloor(double x, double y) {
  return std::abs(x) <= sim::kFloorHalfSize_m && std::abs(y) <= sim::kFloorHalfSize_m;
}
const std::string kOffTheFloor = fmt::format("position off the floor (|x| and |y| at most {} m)", sim::kFloorHalfSize_m);

sim::ObjectSpec ReadObject(MapReader r) {
  sim::ObjectSpec o;
  o.name = r.String("name");
  if (o.name.empty()) r.Fail("name", "object name is empty");
  const std::string shape = r.String("shape", "box");
  if (shape == "box") {
    o.shape = sim::ObjectShape::kBox;
    const std::vector<double> s = r.Doubles("size", 3);
    o.size_m = Eigen::Vector3d(s[0], s[1], s[2]);
  } else if (shape == "cylinder") {
    o.shape = sim::ObjectShape::kCylinder;
    const std::vector<double> s = r.Doubles("size", 2);
    o.size_m = Eigen::Vector3d(s[0], s[0], s[1]);
  } else {
    r.Fail("shape", "unknown shape '" + shape + "' (expected box or cylinder)");
  }
  if ((o.size_m.array() <= 0.0).any() || (o.size_m.array() > 10.0).any()) {
    r.Fail("size", "sizes must be in (0, 10] m");
  }
  o.mass_kg = r.Double("mass");
  // Bullet needs a positive mass for a dynamic body; heavier than 50 kg is no
  // object this gripper could move and makes the mass ratio unstable.
  if (!(o.mass_kg > 0.0 && o.mass_kg <= 50.0)) r.Fail("mass", "mass must be in (0, 50] kg");
  o.rgb = Color(r, "color", o.rgb);
  o.friction = r.DoubleIn("friction", 0.0, 10.0, o.friction);
  const std::vector<double> pose = r.Doubles("pose", 4);
  if (!OnTheFloor(pose[0], pose[1])) r.Fail("pose", kOffTheFloor);
  if (pose[2] > 10.0) r.Fail("pose", "height above 10 m");
  o.p_WO = Eigen::Vector3d(pose[0], pose[1], pose[2]);
  o.yaw_rad = pose[3];
  r.Finish();
  return o;
}

// Footprint corners of an upright object or table (cylinders as their bounding square).
std::array<Eigen::Vector2d, 4> Footprint(const Eigen::Vector2d& c, const Eigen::Vector2d& size, double yaw) {
  const Eigen::Rotation2Dd R(yaw);
  std::array<Eigen::Vector2d, 4> out;
  int k = 0;
  for (double sx : {-0.5, 0.5}) {
    for (double sy : {-0.5, 0.5}) out[static_cast<std::size_t>(k++)] = c + R * Eigen::Vector2d(sx * size.x(), sy * size.y());
  }
  return out;
}

// Separating-axis test of two rectangles, shrunk by a tolerance so touching faces pass.
bool FootprintsOverlap(const std::array<Eigen::Vector2d, 4>& a, double yaw_a, const std::array<Eigen::Vector2d, 4>& b,
                       double yaw_b, double tolerance_m) {
  for (double yaw : {yaw_a, yaw_a + std::numbers::pi / 2.0, yaw_b, yaw_b + std::numbers::pi / 2.0}) {
    const Eigen::Vector2d axis(std::cos(yaw), std::sin(yaw));
    double a_lo = kHuge, a_hi = -kHuge, b_lo = kHuge, b_hi = -kHuge;
    for (const auto& p : a) {
      a_lo = std::min(a_lo, p.dot(axis));
      a_hi = std::max(a_hi, p.dot(axis));
    }
    for (const auto& p : b) {
      b_lo = std::min(b_lo, p.dot(axis));
      b_hi = std::max(b_hi, p.dot(axis));
    }
    if (a_hi - tolerance_m <= b_lo || b_hi - tolerance_m <= a_lo) return false;
  }
  return true;
}

int ObjectIndex(const sim::Scenario& s, const std::string& name) {
  for (std::size_t i = 0; i < s.world.objects.size(); ++i) {
    if (s.world.objects[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

sim::ActionCall ParsePlanStep(const MapReader& r, const YAML::Node& node, const std::string& key,
                              const sim::Scenario& s) {
  const std::string text = yaml::AsString(node, r.file(), r.Path(key));
  static const std::regex kCall(R"(^\s*([a-z-]+)\s*\(([^()]*)\)\s*$)");
  std::smatch m;
  if (!std::regex_match(text, m, kCall)) {
    r.FailAt(node, key,
             "'" + text + "' is not an action call like pick-up(red_box)" +
                 (text.find('(') != std::string::npos && text.find(')') == std::string::npos
                      ? " (quote actions with several arguments inside [...])"
                      : ""));
  }
  std::vector<std::string> args;
  {
    std::string rest = m[2].str();
    std::size_t start = 0;
    while (start <= rest.size()) {
      const std::size_t comma = rest.find(',', start);
      std::string arg = rest.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      arg.erase(0, arg.find_first_not_of(" \t"));
      arg.erase(arg.find_last_not_of(" \t") + 1);
      args.push_back(arg);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  const std::string name = m[1].str();
  struct Known {
    const char* name;
    sim::ActionType type;
    std::size_t arity;
  };
  static const Known kKnown[] = {
      {"move-to-obj", sim::ActionType::kMoveToObj, 1}, {"pick-up", sim::ActionType::kPickUp, 1},
      {"move-to-loc", sim::ActionType::kMoveToLoc, 1}, {"put-down", sim::ActionType::kPutDown, 1},
      {"stack", sim::ActionType::kStack, 2},           {"unstack", sim::ActionType::kUnstack, 2}};
  const Known* known = nullptr;
  for (const Known& k : kKnown) {
    if (name == k.name) known = &k;
  }
  if (known == nullptr) {
    r.FailAt(node, key,
             "unknown action '" + name + "' (expected move-to-obj, pick-up, move-to-loc, put-down, stack, unstack)");
  }
  if (args.size() != known->arity) {
    r.FailAt(node, key, name + " takes " + std::to_string(known->arity) + " argument(s), got " +
                            std::to_string(args.size()));
  }
  sim::ActionCall call;
  call.type = known->type;
  if (call.type == sim::ActionType::kMoveToLoc) {
    if (s.locations.count(args[0]) == 0) r.FailAt(node, key, "unknown location '" + args[0] + "'");
    call.location = args[0];
    return call;
  }
  for (const std::string& a : args) {
    const int index = ObjectIndex(s, a);
    if (index < 0) r.FailAt(node, key, "unknown object '" + a + "'");
    call.objects.push_back(index);
  }
  if (call.objects.size() == 2 && call.objects[0] == call.objects[1]) {
    r.FailAt(node, key, "an object cannot be stacked on itself");
  }
  return call;
}

// The keys a fault entry may have besides type, mode, onset and persistent: each mode
// reads only some of the spec's fields, and a key the mode ignores is an error rather
// than silently without effect.
bool FaultKeyMeaningful(const std::string& key, sim::FaultType type, const std::string& mode) {
  using sim::FaultType;
  if (key == "target") return type == FaultType::kVision || type == FaultType::kExternal;
  if (key == "as") return mode == "misidentify";
  if (key == "intensity") return type == FaultType::kVision || type == FaultType::kLocalization || mode == "weak";
  if (key == "direction_deg") return type == FaultType::kLocalization;
  if (key == "yaw_deg") return mode == "jump";
  if (key == "offset") return type == FaultType::kExternal;
  return true;
}

sim::FaultSpec ReadFault(MapReader r, const sim::Scenario& s) {
  sim::FaultSpec f;
  const std::string type = r.String("type");
  bool known_type = false;
  for (sim::FaultType t : {sim::FaultType::kVision, sim::FaultType::kGripper, sim::FaultType::kLocalization,
                           sim::FaultType::kExternal}) {
    if (type == sim::FaultTypeName(t)) {
      f.type = t;
      known_type = true;
    }
  }
  if (!known_type) {
    r.Fail("type", "unknown fault type '" + type + "' (expected vision, gripper, localization, external)");
  }
  const std::vector<std::string>& modes = sim::FaultModeNames(f.type);
  f.mode = r.String("mode", modes.front());
  if (std::find(modes.begin(), modes.end(), f.mode) == modes.end()) {
    std::string expected;
    for (const std::string& m : modes) expected += (expected.empty() ? "" : ", ") + m;
    r.Fail("mode", "unknown " + type + " mode '" + f.mode + "' (expected " + expected + ")");
  }
  for (const char* key : {"target", "as", "intensity", "direction_deg", "yaw_deg", "offset"}) {
    if (r.Has(key) && !FaultKeyMeaningful(key, f.type, f.mode)) {
      r.Fail(key, "has no meaning for " + type + " " + f.mode + " faults");
    }
  }
  auto object = [&](const char* key) {
    const std::string name = r.String(key);
    const int index = ObjectIndex(s, name);
    if (index < 0) r.Fail(key, "unknown object '" + name + "'");
    return index;
  };
  if (FaultKeyMeaningful("target", f.type, f.mode)) f.target = object("target");
  if (f.mode == "misidentify") f.as_object = object("as");
  MapReader onset = r.Map("onset");
  f.onset.action = onset.Int("action");
  f.onset.time_s = onset.Double("time_s", 0.0);
  onset.Finish();
  f.persistent = r.Bool("persistent", f.persistent);
  if (f.persistent && r.Has("duration_s")) {
    r.Fail("duration_s", "a persistent fault has no duration (set persistent: false)");
  }
  f.duration_s = r.Double("duration_s", f.duration_s);
  f.intensity = r.Double("intensity", f.intensity);
  f.direction_deg = r.Double("direction_deg", f.direction_deg);
  f.yaw_deg = r.Double("yaw_deg", f.yaw_deg);
  if (r.Has("offset")) {
    const std::vector<double> offset = r.Doubles("offset", 2);
    f.offset_m = Eigen::Vector2d(offset[0], offset[1]);
  } else {
    r.OptionalNode("offset");
  }
  r.Finish();
  // The ranges live in sim::ValidateFault, the one definition of what a fault may be;
  // its field names are the keys here.
  try {
    sim::ValidateFault(f, static_cast<int>(s.world.objects.size()), static_cast<int>(s.plan.size()));
  } catch (const sim::FaultSpecError& e) {
    // The field's own node if the file has it, else the fault's (a default was bad).
    // Nodes are copied, never assigned: assigning a yaml-cpp node rebinds the document.
    const std::string& field = e.field();
    const YAML::Node& fault = r.node();
    auto node_of = [&]() -> YAML::Node {
      if (field.rfind("onset.", 0) == 0) {
        if (const YAML::Node n = fault["onset"][field.substr(6)]) return n;
        return fault["onset"];
      }
      if (const YAML::Node n = fault[field]) return n;
      return fault;
    };
    r.FailAt(node_of(), field, e.message());
  }
  return f;
}

void CheckPlacement(const MapReader& r, const YAML::Node& objects, const sim::Scenario& s) {
  // Tolerance: 1 mm, well above the file's printed precision and below any real overlap.
  constexpr double kTolerance_m = 1e-3;
  const auto& obj = s.world.objects;
  for (std::size_t i = 0; i < obj.size(); ++i) {
    const std::string key = "objects[" + std::to_string(i) + "].pose";
    const double bottom = obj[i].p_WO.z() - obj[i].size_m.z() / 2.0;
    if (bottom < -kTolerance_m) r.FailAt(objects[i]["pose"], key, "object '" + obj[i].name + "' is below the floor");
    const auto fi = Footprint(obj[i].p_WO.head<2>(), obj[i].size_m.head<2>(), obj[i].yaw_rad);
    if (s.world.table) {
      const sim::TableSpec& t = *s.world.table;
      const auto ft = Footprint(t.center_xy_m, t.size_m.head<2>(), t.yaw_rad);
      if (FootprintsOverlap(fi, obj[i].yaw_rad, ft, t.yaw_rad, kTolerance_m) && bottom < t.size_m.z() - kTolerance_m) {
        r.FailAt(objects[i]["pose"], key, "object '" + obj[i].name + "' is inside the table");
      }
    }
    for (std::size_t j = 0; j < i; ++j) {
      const double lo_i = bottom, hi_i = obj[i].p_WO.z() + obj[i].size_m.z() / 2.0;
      const double lo_j = obj[j].p_WO.z() - obj[j].size_m.z() / 2.0, hi_j = obj[j].p_WO.z() + obj[j].size_m.z() / 2.0;
      if (hi_i - kTolerance_m <= lo_j || hi_j - kTolerance_m <= lo_i) continue;
      const auto fj = Footprint(obj[j].p_WO.head<2>(), obj[j].size_m.head<2>(), obj[j].yaw_rad);
      if (FootprintsOverlap(fi, obj[i].yaw_rad, fj, obj[j].yaw_rad, kTolerance_m)) {
        r.FailAt(objects[i]["pose"], key, "object '" + obj[i].name + "' overlaps object '" + obj[j].name + "'");
      }
    }
  }
}

// No object may start inside the robot's base: the base link's (RobotParams::arm_root_link)
// collision boxes, upright, at the robot's start pose. Physics would eject such an object at
// the first step and the episode would blame a fault for it. The URDF is loaded here for
// its geometry (a bad URDF is reported now, before any episode).
void CheckRobotClear(const MapReader& r, const YAML::Node& objects, const sim::Scenario& s) {
  constexpr double kTolerance_m = 1e-3;  // as CheckPlacement's
  const robots::RobotModel robot = robots::LoadRobotModel(s.world.robot.urdf_path);
  const int base = [&] {
    try {
      return robot.LinkIndex(s.world.robot.arm_root_link);
    } catch (const std::out_of_range& e) {
      r.Fail("robot", std::string("urdf: ") + e.what());
    }
  }();
  const sim::Pose2& pose = s.world.robot.initial_pose;
  const Eigen::Rotation2Dd R_WB(pose.yaw_rad);
  for (const robots::Geometry& g : robot.links[static_cast<std::size_t>(base)].collisions) {
    if (g.shape != robots::GeometryShape::kBox) continue;
    const Eigen::Vector3d c = g.X_LG.translation();
    const double yaw = pose.yaw_rad + std::atan2(g.X_LG.linear()(1, 0), g.X_LG.linear()(0, 0));
    const auto fb = Footprint(Eigen::Vector2d(pose.x_m, pose.y_m) + R_WB * c.head<2>(), g.size_m.head<2>(), yaw);
    const double lo_b = c.z() - g.size_m.z() / 2.0, hi_b = c.z() + g.size_m.z() / 2.0;
    for (std::size_t i = 0; i < s.world.objects.size(); ++i) {
      const sim::ObjectSpec& o = s.world.objects[i];
      const double lo = o.p_WO.z() - o.size_m.z() / 2.0, hi = o.p_WO.z() + o.size_m.z() / 2.0;
      if (hi - kTolerance_m <= lo_b || hi_b - kTolerance_m <= lo) continue;
      const auto fo = Footprint(o.p_WO.head<2>(), o.size_m.head<2>(), o.yaw_rad);
      if (FootprintsOverlap(fo, o.yaw_rad, fb, yaw, kTolerance_m)) {
        r.FailAt(objects[i]["pose"], "objects[" + std::to_string(i) + "].pose",
                 "object '" + o.name + "' starts inside the robot's base (robot.pose)");
      }
    }
  }
}

// Reads the optional section `key` of `r` with `read(MapReader&)`, then rejects unknown
// keys in it; an absent section keeps the defaults.
template <typename Read>
void OptionalSection(MapReader& r, const std::string& key, Read read) {
  if (!r.Has(key)) {
    r.OptionalNode(key);
    return;
  }
  MapReader section = r.Map(key);
  read(section);
  section.Finish();
}

void ReadRobot(MapReader& r, const std::string& base_dir, sim::Scenario* s) {
  MapReader robot = r.Map("robot");
  const std::string urdf = robot.String("urdf");
  s->world.robot.urdf_path = std::filesystem::path(urdf).is_absolute()
                                 ? urdf
                                 : (std::filesystem::path(base_dir) / urdf).lexically_normal().string();
  // The error_code overload: a path the system cannot look up at all (a name beyond
  // NAME_MAX, a file used as a directory) is bad input, not a filesystem_error.
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(s->world.robot.urdf_path, error);
  if (std::filesystem::is_directory(status)) {
    robot.Fail("urdf", "'" + s->world.robot.urdf_path + "' is a directory, not a URDF file");
  }
  if (!std::filesystem::is_regular_file(status)) {
    const bool missing = !error || error == std::errc::no_such_file_or_directory;
    robot.Fail("urdf", "URDF file '" + s->world.robot.urdf_path + "' " +
                           (missing ? "does not exist" : "cannot be looked up: " + error.message()));
  }
  const std::vector<double> pose = robot.Doubles("pose", 3);
  if (!OnTheFloor(pose[0], pose[1])) robot.Fail("pose", kOffTheFloor);
  s->world.robot.initial_pose = {pose[0], pose[1], pose[2]};
  robot.Finish();
}

void ReadCamera(MapReader& c, sim::CameraParams* cam) {
  cam->width = c.Int("width", cam->width);
  cam->height = c.Int("height", cam->height);
  if (cam->width < 16 || cam->width > 8192) c.Fail("width", "width must be in [16, 8192] pixels");
  if (cam->height < 16 || cam->height > 8192) c.Fail("height", "height must be in [16, 8192] pixels");
  cam->fov_deg = c.DoubleIn("fov_deg", 1.0, 170.0, cam->fov_deg);
  cam->rate_hz = c.DoubleIn("rate_hz", 0.1, 240.0, cam->rate_hz);
  cam->near_m = c.DoubleIn("near_m", 1e-3, 10.0, cam->near_m);
  cam->far_m = c.DoubleIn("far_m", 0.1, 1000.0, cam->far_m);
  if (cam->far_m <= cam->near_m) c.Fail("far_m", "far_m must exceed near_m");
}

YAML::Node ReadObjects(MapReader& r, const std::string& file, sim::Scenario* s) {
  const YAML::Node objects = r.Node("objects");
  if (!objects.IsSequence() || objects.size() == 0) r.FailAt(objects, "objects", "expected a non-empty list of objects");
  if (objects.size() > static_cast<std::size_t>(sim::kMaxLabelledObjects)) {
    r.FailAt(objects, "objects",
             std::to_string(objects.size()) + " objects, more than the limit of " +
                 std::to_string(sim::kMaxLabelledObjects) + " (the camera labels each object's pixels with one byte)");
  }
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const std::string key = "objects[" + std::to_string(i) + "]";
    sim::ObjectSpec o = ReadObject(MapReader(objects[i], file, key));
    for (const auto& other : s->world.objects) {
      if (other.name == o.name) r.FailAt(objects[i], key + ".name", "duplicate object name '" + o.name + "'");
    }
    s->world.objects.push_back(o);
  }
  return objects;
}

// The map's reference markers: `markers: [{name, position: [x, y], diameter, color}]`.
void ReadMarkers(MapReader& r, const std::string& file, sim::Scenario* s) {
  const std::optional<YAML::Node> markers = r.OptionalNode("markers");
  if (!markers) return;
  if (!markers->IsSequence()) r.FailAt(*markers, "markers", "expected a list of markers");
  for (std::size_t i = 0; i < markers->size(); ++i) {
    const std::string key = "markers[" + std::to_string(i) + "]";
    MapReader m((*markers)[i], file, key);
    sim::MarkerSpec spec;
    spec.name = m.String("name");
    if (spec.name.empty()) m.Fail("name", "marker name is empty");
    for (const sim::MarkerSpec& other : s->world.markers) {
      if (other.name == spec.name) m.Fail("name", "duplicate marker name '" + spec.name + "'");
    }
    const std::vector<double> c = m.Doubles("position", 2);
    if (!OnTheFloor(c[0], c[1])) m.Fail("position", kOffTheFloor);
    spec.center_xy_m = Eigen::Vector2d(c[0], c[1]);
    spec.diameter_m = m.DoubleIn("diameter", 0.05, 2.0, spec.diameter_m);
    spec.rgb = Color(m, "color", spec.rgb);
    m.Finish();
    s->world.markers.push_back(spec);
  }
}

sim::TableSpec ReadTable(MapReader& t) {
  sim::TableSpec table;
  const std::vector<double> c = t.Doubles("center", 2);
  if (!OnTheFloor(c[0], c[1])) t.Fail("center", kOffTheFloor);
  table.center_xy_m = Eigen::Vector2d(c[0], c[1]);
  table.yaw_rad = t.Double("yaw", 0.0);
  if (t.Has("size")) {
    const std::vector<double> size = t.Doubles("size", 3);
    table.size_m = Eigen::Vector3d(size[0], size[1], size[2]);
    if ((table.size_m.array() <= 0.0).any() || (table.size_m.array() > 10.0).any()) {
      t.Fail("size", "sizes must be in (0, 10] m");
    }
  } else {
    t.OptionalNode("size");
  }
  table.rgb = Color(t, "color", table.rgb);
  table.friction = t.DoubleIn("friction", 0.0, 10.0, table.friction);
  return table;
}

void ReadPlan(MapReader& r, sim::Scenario* s) {
  const YAML::Node plan = r.Node("plan");
  if (!plan.IsSequence() || plan.size() == 0) r.FailAt(plan, "plan", "expected a non-empty list of actions");
  if (plan.size() > static_cast<std::size_t>(isolation::kDefaultMaxNodes)) {
    r.FailAt(plan, "plan",
             std::to_string(plan.size()) + " actions, more than the limit of " +
                 std::to_string(isolation::kDefaultMaxNodes) + " (the isolator's max_nodes)");
  }
  for (std::size_t i = 0; i < plan.size(); ++i) {
    s->plan.push_back(ParsePlanStep(r, plan[i], "plan[" + std::to_string(i) + "]", *s));
  }
}

void ReadGripper(MapReader& g, sim::GripperParams* p) {
  p->grip_force_N = g.DoubleIn("grip_force_N", 0.0, 200.0, p->grip_force_N);
  p->close_speed_mps = g.DoubleIn("close_speed_mps", 1e-3, 1.0, p->close_speed_mps);
  p->open_force_N = g.DoubleIn("open_force_N", 0.1, 200.0, p->open_force_N);
  p->pressure_noise_N = g.DoubleIn("pressure_noise_N", 0.0, 10.0, p->pressure_noise_N);
}

void ReadPhysics(MapReader& p, sim::PhysicsParams* ph) {
  ph->dt_s = p.DoubleIn("dt_s", 1e-4, 0.02, ph->dt_s);
  ph->solver_iterations = p.Int("solver_iterations", ph->solver_iterations);
  if (ph->solver_iterations < 1 || ph->solver_iterations > 1000) {
    p.Fail("solver_iterations", "solver_iterations must be in [1, 1000]");
  }
  ph->gravity_W_mps2.z() = -p.DoubleIn("gravity_mps2", 0.0, 100.0, -ph->gravity_W_mps2.z());
  ph->ground_friction = p.DoubleIn("ground_friction", 0.0, 10.0, ph->ground_friction);
  ph->max_speed_mps = p.DoubleIn("max_speed_mps", 0.1, 1e4, ph->max_speed_mps);
}

void ReadFaults(MapReader& r, const std::string& file, sim::Scenario* s) {
  if (auto faults = r.OptionalNode("faults")) {
    if (!faults->IsSequence()) r.FailAt(*faults, "faults", "expected a list");
    for (std::size_t i = 0; i < faults->size(); ++i) {
      s->faults.push_back(ReadFault(MapReader((*faults)[i], file, "faults[" + std::to_string(i) + "]"), *s));
    }
  }
}

Scenario Read(const YAML::Node& root, const std::string& file, const std::string& base_dir) {
  MapReader r(root, file);
  Scenario s;
  s.source = file;
  s.name = r.String("name");
  const int seed = r.Int("seed", 0);
  if (seed < 0) r.Fail("seed", "seed must be >= 0");
  s.seed = static_cast<std::uint64_t>(seed);
  ReadRobot(r, base_dir, &s);
  OptionalSection(r, "camera", [&](MapReader& c) { ReadCamera(c, &s.world.camera); });
  const YAML::Node objects = ReadObjects(r, file, &s);
  OptionalSection(r, "table", [&](MapReader& t) { s.world.table = ReadTable(t); });
  ReadMarkers(r, file, &s);
  OptionalSection(r, "locations", [&](MapReader& l) {
    for (const std::string& key : l.Keys()) {
      const std::vector<double> p = l.Doubles(key, 3);
      if (!OnTheFloor(p[0], p[1])) l.Fail(key, kOffTheFloor);
      s.locations[key] = {p[0], p[1], p[2]};
    }
  });
  ReadPlan(r, &s);
  OptionalSection(r, "jitter", [&](MapReader& j) {
    s.jitter.position_m = j.DoubleIn("position_m", 0.0, 0.2, 0.0);
    s.jitter.yaw_rad = j.DoubleIn("yaw_deg", 0.0, 180.0, 0.0) * kDegToRad;
  });
  const std::string control = r.String("control", ControlModeName(s.control));
  const std::optional<ControlMode> mode = ParseControlMode(control);
  if (!mode) r.Fail("control", "unknown control mode '" + control + "' (expected perceived or oracle)");
  s.control = *mode;
  OptionalSection(r, "gripper", [&](MapReader& g) { ReadGripper(g, &s.world.gripper); });
  OptionalSection(r, "physics", [&](MapReader& p) { ReadPhysics(p, &s.world.physics); });
  OptionalSection(r, "time_limits", [&](MapReader& t) {
    s.time_limits.move_s = t.DoubleIn("move_s", 0.1, 3600.0, s.time_limits.move_s);
    s.time_limits.manipulate_s = t.DoubleIn("manipulate_s", 0.1, 3600.0, s.time_limits.manipulate_s);
  });
  ReadFaults(r, file, &s);
  ReadParamsSection(r, "navigation", kNavigationFields, sim::ValidateNavigationParams, &s.navigation);
  ReadParamsSection(r, "manipulation", kManipulationFields, sim::ValidateManipulationParams, &s.manipulation);
  ReadParamsSection(r, "success_checks", kSuccessChecksFields, sim::ValidateSuccessCheckParams, &s.success_checks);
  ReadParamsSection(r, "servo", kServoFields, sim::ValidateJointServoParams, &s.world.servo);
  ReadParamsSection(r, "depth_noise", kDepthNoiseFields, sim::ValidateDepthNoiseParams, &s.depth_noise);
  ReadParamsSection(r, "perception", kPerceptionFields,
                    [](const perception::PerceptionParams& p) { p.Validate(); }, &s.perception);
  ReadParamsSection(r, "monitor", kMonitorFields, ValidateMonitorParams, &s.monitor);
  r.Finish();
  CheckPlacement(r, objects, s);
  CheckRobotClear(r, objects, s);
  return s;
}

}  // namespace

const char* ControlModeName(ControlMode mode) { return mode == ControlMode::kOracle ? "oracle" : "perceived"; }

std::optional<ControlMode> ParseControlMode(const std::string& name) {
  if (name == "perceived") return ControlMode::kPerceived;
  if (name == "oracle") return ControlMode::kOracle;
  return std::nullopt;
}

Scenario LoadScenario(const std::string& path) {
  const YAML::Node root = yaml::LoadFile(path);
  return Read(root, path, std::filesystem::absolute(path).parent_path().string());
}

Scenario LoadScenarioFromString(const std::string& text, const std::string& source_name,
                                     const std::string& base_dir) {
  return Read(yaml::LoadString(text, source_name), source_name, base_dir);
}

}  // namespace faultline::testbed
