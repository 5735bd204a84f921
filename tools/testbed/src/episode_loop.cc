#include "faultline/testbed/episode_loop.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "faultline/common/files.h"
#include "faultline/common/input_error.h"
#include "faultline/isolation/isolator.h"
#include "faultline/perception/perception.h"
#include "faultline/robots/robot_model.h"
#include "faultline/sim/camera.h"
#include "faultline/sim/depth_noise.h"
#include "faultline/sim/episode.h"
#include "faultline/sim/faults.h"
#include "faultline/record/isolation_lists.h"
#include "faultline/record/trace_file.h"
#include "faultline/sim/random.h"
#include "faultline/sim/stage_time.h"
#include "faultline/testbed/monitor.h"
#include "faultline/testbed/object_tracker.h"
#include "faultline/testbed/reference_scenes.h"
#include "faultline/testbed/senses.h"
#include "faultline/version.h"

namespace faultline::testbed {
namespace {

using isolation::kNoObject;

// Finger encoder speed below which a closing gripper has come to rest [m/s]: a
// twentieth of the 5 cm/s closing speed.
constexpr double kFingerAtRest_mps = 0.0025;

// Distance in front of the base at which each object's template is rendered [m]: mid-range
// of the arm's grasp approach, where most detections happen.
constexpr double kTemplateDistance_m = 0.9;

// The self filter inflates the robot's links by this [m]: covers the depth noise at the
// links' range and the pixel at their silhouette.
constexpr double kSelfFilterPadding_m = 0.01;

// Salt of the per-tick noise streams ("tick" in ASCII), mixed with the episode seed.
constexpr std::uint64_t kTickStreamSalt = 0x7469636bULL;

// The stages of the episode profile (EpisodeOptions::profile), in loop order.
// kObserver runs only with an observer (EpisodeOptions::observer, the episode video).
enum Stage {
  kSetup, kPhysics, kControllers, kRender, kSelfFilter, kDepthNoise, kPerception, kMonitor, kIsolator, kRecord,
  kObserver, kStages
};
constexpr std::array<const char*, kStages> kStageNames = {
    "setup (world, templates)", "physics (world step, fault hooks)", "controllers (targets, IK)", "render",
    "self filter", "depth noise", "perception", "monitor (expect, watch, track)", "isolator",
    "record (trace, frames, record)", "observer (video)"};

// Templates rendered from the object models at startup, as a robot's object database
// would be built: each object alone on nothing, kTemplateDistance_m in front of the base, seen from the
// robot's own camera mount X_RC.
std::vector<perception::ObjectModel> ObjectModels(const sim::Scenario& scenario, sim::Camera* camera,
                                                  const Eigen::Isometry3d& X_RC) {
  std::vector<perception::ObjectModel> models;
  for (const sim::ObjectSpec& spec : scenario.world.objects) {
    sim::RenderScene alone;
    alone.primitives.push_back(sim::ObjectPrimitive(
        spec, Eigen::Isometry3d(Eigen::Translation3d(kTemplateDistance_m, 0.0, spec.size_m.z() / 2.0)), static_cast<int>(models.size())));
    perception::ObjectModel m;
    m.name = spec.name;
    m.shape = spec.shape == sim::ObjectShape::kBox ? perception::ObjectShape::kBox : perception::ObjectShape::kCylinder;
    m.size_m = spec.size_m;  // perception's convention is sim::ObjectSpec's
    m.appearance = perception::TemplateFromFrame(ToPerceptionFrame(camera->Render(alone, X_RC), Eigen::Isometry3d::Identity()));
    models.push_back(std::move(m));
  }
  return models;
}

// The map's reference markers, their appearance rendered as the object templates are.
std::vector<perception::MarkerModel> MarkerModels(const sim::Scenario& scenario, sim::Camera* camera,
                                                  const Eigen::Isometry3d& X_RC) {
  std::vector<perception::MarkerModel> models;
  for (const sim::MarkerSpec& spec : scenario.world.markers) models.push_back(MapMarkerModel(spec, camera, X_RC));
  return models;
}

// Self-filtering, as robots do with their URDF (ROS robot_self_filter): the robot's own
// links, inflated by `padding_m`, are the hull the camera's self filter draws (pixels where
// a link is the nearest surface, or nearly so, lose their depth return, so the arm and
// mast never become segments) and the monitor casts rays against (is the arm in front of
// an object?).
void RobotHull(const sim::RenderScene& scene, double padding_m, sim::RenderScene* robot_only) {
  robot_only->primitives.clear();
  for (const sim::RenderPrimitive& p : scene.primitives) {
    if (!p.robot_link) continue;
    sim::RenderPrimitive q = p;
    switch (q.shape) {
      case sim::PrimitiveShape::kBox: q.size_m.array() += 2.0 * padding_m; break;
      case sim::PrimitiveShape::kCylinder:
      case sim::PrimitiveShape::kSphere: q.size_m.array() += padding_m; break;
      case sim::PrimitiveShape::kMesh:
      case sim::PrimitiveShape::kPlane: break;
    }
    robot_only->primitives.push_back(std::move(q));
  }
}

nlohmann::json ObservationJson(const isolation::Observation& obs, const sim::Scenario& scenario) {
  nlohmann::json objects = nlohmann::json::array();
  for (const isolation::ObjectPercept& o : obs.objects) {
    objects.push_back({{"object", scenario.world.objects.at(static_cast<std::size_t>(o.object)).name},
                       {"p_W", {o.p_W.x(), o.p_W.y(), o.p_W.z()}},
                       {"score", o.score},
                       {"clear", o.clear},
                       {"onground", o.onground},
                       {"yaw_rad", o.yaw_rad ? nlohmann::json(*o.yaw_rad) : nlohmann::json(nullptr)}});
  }
  const auto names = [&](const std::vector<int>& list) {
    nlohmann::json out = nlohmann::json::array();
    for (const int o : list) out.push_back(scenario.world.objects.at(static_cast<std::size_t>(o)).name);
    return out;
  };
  nlohmann::json segments = nlohmann::json::array();
  for (const isolation::SegmentPercept& s : obs.segments) {
    segments.push_back({{"p_W", {s.p_W.x(), s.p_W.y(), s.p_W.z()}},
                        {"extent_m", {s.extent_m.x(), s.extent_m.y(), s.extent_m.z()}},
                        {"num_points", s.num_points},
                        {"shaped_like", names(s.shaped_like)},
                        {"coloured_like", names(s.coloured_like)}});
  }
  nlohmann::json markers = nlohmann::json::array();
  for (const isolation::MarkerPercept& m : obs.markers) {
    markers.push_back({{"marker", scenario.world.markers.at(static_cast<std::size_t>(m.marker)).name},
                       {"p_W", {m.p_W.x(), m.p_W.y(), m.p_W.z()}}});
  }
  return {{"time_s", obs.time_s},
          {"objects", objects},
          {"segments", segments},
          {"markers", markers},
          {"handempty", obs.handempty},
          {"holding", obs.holding == kNoObject
                          ? nlohmann::json(nullptr)
                          : nlohmann::json(scenario.world.objects.at(static_cast<std::size_t>(obs.holding)).name)},
          {"grip_force_N", obs.grip_force_N},
          {"finger_gap_m", obs.finger_gap_m ? nlohmann::json(*obs.finger_gap_m) : nlohmann::json(nullptr)}};
}

std::string TargetName(const sim::Scenario& scenario, int object) {
  return object < 0 ? std::string("robot") : scenario.world.objects.at(static_cast<std::size_t>(object)).name;
}


std::vector<record::FaultTruth> Faults(const std::vector<sim::FaultRecord>& records, const sim::Scenario& scenario) {
  std::vector<record::FaultTruth> out;
  for (const sim::FaultRecord& r : records) {
    const sim::FaultSpec& f = r.spec;
    out.push_back({sim::FaultTypeName(f.type), TargetName(scenario, f.target), f.mode, f.onset.action, f.onset.time_s,
                   f.persistent, f.duration_s, f.intensity, r.started, r.start_s, r.manifested});
    if (r.manifested) out.back().manifested_s = r.manifested_s;
  }
  return out;
}

record::ObjectPose Pose(const std::string& name, const Eigen::Isometry3d& X) {
  const Eigen::Vector3d p = X.translation();
  const Eigen::Quaterniond q(X.linear());
  return {name, {p.x(), p.y(), p.z()}, {q.w(), q.x(), q.y(), q.z()}};
}

std::vector<std::string> ObjectNames(const sim::Scenario& scenario) {
  std::vector<std::string> names;
  for (const sim::ObjectSpec& o : scenario.world.objects) names.push_back(o.name);
  return names;
}

}  // namespace

struct EpisodeRunner::Impl {
  isolation::IsolatorParams params;
  std::optional<learned::Forest> forest;  // the learned baseline, when the params have one
  std::map<std::string, std::unique_ptr<robots::RobotModel>> robots;
  std::unique_ptr<sim::Camera> camera;
  sim::CameraParams camera_params;  // what `camera` was built from
  struct PerScenario {
    std::unique_ptr<perception::Perception> perception;
    std::unique_ptr<isolation::IsolatorModel> model;
  };
  std::map<std::string, PerScenario> scenarios;
  // Buffers reused frame after frame.
  sim::RenderScene scene, robot_only;
  sim::CameraFrame frame;
  sim::SceneRays robot_rays;  // the robot's padded links, for the monitor
  sim::DepthNoiseWorkspace depth_noise;
  perception::PerceptionWorkspace perception_workspace;

  const robots::RobotModel& Robot(const std::string& urdf) {
    auto& slot = robots[urdf];
    if (!slot) slot = std::make_unique<robots::RobotModel>(robots::LoadRobotModel(urdf));
    return *slot;
  }

  // The camera is rebuilt whenever any of its parameters differ (resolution, field of
  // view, clip planes, rate): a camera from another scenario must never be reused.
  sim::Camera& CameraFor(const sim::CameraParams& p) {
    if (!camera || !(p == camera_params)) {
      camera = std::make_unique<sim::Camera>(p);
      camera_params = p;
    }
    return *camera;
  }
};

namespace {

// One episode: the loop of Algorithm 1 over a fresh sim::Episode, with the caches of the
// runner. Run() once.
class EpisodeLoop {
 public:
  EpisodeLoop(EpisodeRunner::Impl* runner, const Scenario& scenario, std::uint64_t seed, int episode_index,
              const EpisodeOptions& options)
      : im_(*runner),
        scenario_(scenario),
        seed_(seed),
        episode_index_(episode_index),
        options_(options),
        camera_(im_.CameraFor(scenario.world.camera)),
        episode_(scenario, im_.Robot(scenario.world.robot.urdf_path), seed),
        world_(episode_.world()),
        object_names_(ObjectNames(scenario)),
        X_RC_(sim::ToIsometry(world_.true_base_pose()).inverse() * world_.X_WC()),
        per_(PerScenario()),
        state_(*per_.model),
        monitor_(scenario, scenario.monitor),
        tracker_(scenario),
        symbols_(static_cast<std::size_t>(per_.model->num_instances())) {
    episode_.ContinueAfterFailure();
    if (options.profile) episode_.SetStepTimes(&times_[kControllers], &times_[kPhysics]);
    if (scenario.control == ControlMode::kPerceived) episode_.SetObjectBeliefs(&tracker_);
    steps_per_tick_ = std::max(1, static_cast<int>(std::lround(1.0 / (scenario.world.camera.rate_hz * world_.dt_s()))));
    if (!options.frames_dir.empty()) {
      frames_dir_ = options.frames_dir;
      std::error_code error;
      std::filesystem::create_directories(*frames_dir_, error);
      if (error) throw InputError(options.frames_dir + ": cannot create the frames directory: " + error.message());
    }
  }

  /// The episode; `setup` is the time its construction took (profiled runs).
  record::EpisodeRecord Run(const sim::StageTime& setup);

 private:
  // Where stage `s`'s time goes: null (nothing timed) unless profiling.
  sim::StageTime* Time(Stage s) { return options_.profile ? &times_[static_cast<std::size_t>(s)] : nullptr; }
  // f(), its time added to stage `s`.
  template <typename F>
  auto Timed(Stage s, F&& f) {
    sim::ScopedStageTime time(Time(s));
    return f();
  }
  const EpisodeRunner::Impl::PerScenario& PerScenario();
  isolation::Observation Sense();
  /// Where the executor believes the object the look presents is (the tracker's pose of it
  /// in the grasp frame, through the arm's encoders on the believed base); nullopt when the
  /// look presents nothing or the tracker has no grasp of it.
  std::optional<Eigen::Vector3d> InHand() const {
    const int o = monitor_.presented();
    if (o == kNoObject) return std::nullopt;
    const sim::ObjectBelief belief = tracker_.Belief(o);
    if (!belief.X_GO) return std::nullopt;
    return (sim::ToIsometry(world_.base_pose()) * world_.arm().Forward(world_.arm_q()) * *belief.X_GO).translation();
  }
  /// What the controllers aim at from now on (perceived control): `obs` placed through the
  /// arm's encoders on the believed base.
  void Track(const isolation::Observation& obs, int holding) {
    tracker_.Update(obs, sim::ToIsometry(world_.base_pose()) * world_.arm().Forward(world_.arm_q()),
                    monitor_.grasp_object(), holding);
  }
  void WriteFrames(const perception::RgbdFrame& rgbd, const perception::PerceptionDebug& debug,
                   const isolation::Observation& obs) const;
  // Shows the tick just sensed (rgbd_, debug_) to the observer, if there is one.
  void Notify(int k, const isolation::Observation& obs, const isolation::Expectation& expect);
  // What every tick of step k does with its observation: the monitor's expectation (with the
  // gripper `closing` and `closed` on its object) and the tracker, the isolator's update, the
  // observer, the trace and the features. Returns the expectation.
  isolation::Expectation Perceived(int k, const isolation::Observation& obs, bool closing, bool closed);
  // The opening the executor holds the fingers at (Expectation::finger_gap_m): the last
  // gripper command's position target, from the first tick the encoders read it within
  // finger_hold_tolerance_m until the next command. Its own command and encoders: no ground
  // truth.
  std::optional<double> HeldGap(const isolation::Observation& obs) {
    const std::optional<double> hold = world_.gripper_hold_m();
    if (hold != hold_m_) {
      hold_m_ = hold;
      hold_reached_ = false;
    }
    if (!hold || !obs.finger_gap_m) return std::nullopt;
    const double gap_m = 2.0 * *hold;  // both fingers at the target (finger_gap_m's sum)
    const double tolerance_m = per_.model->params().features.finger_hold_tolerance_m;
    if (std::abs(*obs.finger_gap_m - gap_m) <= tolerance_m) hold_reached_ = true;
    return hold_reached_ ? std::optional<double>(gap_m) : std::nullopt;
  }
  void Trace(const isolation::TraceEvent& event) {
    if (!options_.trace_path.empty()) trace_ += record::TraceEventLine(event, object_names_);
  }
  void BeginAction(int k);
  // Appends this tick's symbol of each active model to the running step's features.
  void RecordSymbols(double time_s) {
    tick_times_.push_back(time_s);
    for (int i : state_.active()) {
      symbols_[static_cast<std::size_t>(i)] +=
          static_cast<char>('0' + state_.instances()[static_cast<std::size_t>(i)].last_symbol);
    }
  }
  // The running step's features, k its index (the plan's size for the diagnostic look).
  void CloseFeatures(int k);

  // Ends action k with `verdict` (a failure found by verdict.check); on a failure,
  // isolates. True when it succeeded.
  bool EndAction(int k, const Verdict& verdict);
  // Every isolator's candidates now.
  std::map<std::string, std::vector<record::Candidate>> Isolate() const;
  // After a detection whose check named `named` (kNoObject: none): the diagnostic look
  // (MonitorParams::look) as the isolator's step `observe`, then isolation again; the
  // candidates at detection move to at_detection.
  void Look(int named);
  record::EpisodeRecord MakeRecord(double wall_time_s) const;
  record::EpisodeProfile Profile(double wall_s, double cpu_s) const;

  EpisodeRunner::Impl& im_;
  const Scenario& scenario_;
  const std::uint64_t seed_;
  const int episode_index_;
  const EpisodeOptions& options_;
  sim::Camera& camera_;
  sim::Episode episode_;
  sim::World& world_;
  const std::vector<std::string> object_names_;
  const Eigen::Isometry3d X_RC_;
  const EpisodeRunner::Impl::PerScenario& per_;
  isolation::IsolatorState state_;
  Monitor monitor_;
  ObjectTracker tracker_;
  // Where the hand last held the object the executor expects in it (Monitor::PlanLook).
  std::optional<Monitor::LastHeld> last_held_;
  int steps_per_tick_ = 1;
  std::optional<std::filesystem::path> frames_dir_;
  // The latest tick's frame and, for --frames or an observer, perception's debug output.
  perception::RgbdFrame rgbd_;
  perception::PerceptionDebug debug_;
  int look_object_ = kNoObject;  // the diagnostic look's object, once it runs
  // The gripper command the fingers are held at, and whether the encoders have read its
  // opening since it was given (HeldGap).
  std::optional<double> hold_m_;
  bool hold_reached_ = false;

  std::array<sim::StageTime, kStages> times_{};
  int tick_ = 0;
  std::string trace_;  // JSONL, written at the end when asked for
  std::vector<std::string> verdicts_;

  std::optional<record::Detection> detection_;
  std::optional<record::Isolation> isolation_;
  // Per action, the symbol each active model saw at each tick (for `calibrate`).
  std::vector<record::ActionFeatures> features_;
  std::vector<std::string> symbols_;
  std::vector<double> tick_times_;
};

const EpisodeRunner::Impl::PerScenario& EpisodeLoop::PerScenario() {
  EpisodeRunner::Impl::PerScenario& per = im_.scenarios[scenario_.source + "#" + scenario_.name];
  if (!per.perception) {
    CheckParamsFitScenario(im_.params, scenario_);
    per.perception = std::make_unique<perception::Perception>(
        ObjectModels(scenario_, &camera_, X_RC_), scenario_.perception, MarkerModels(scenario_, &camera_, X_RC_));
    per.model = std::make_unique<isolation::IsolatorModel>(im_.params, object_names_);
  }
  return per;
}

// One perception tick: render (with vision faults), self-filter, depth noise, perceive
// through the believed base pose, with the pressure pads and the finger encoders.
isolation::Observation EpisodeLoop::Sense() {
  {
    sim::ScopedStageTime time(Time(kRender), /*counts_call=*/false);  // the rest of this call below
    world_.FillRenderScene(&im_.scene);
    episode_.faults().PerturbScene(world_, &im_.scene);
  }
  {
    sim::ScopedStageTime time(Time(kSelfFilter));
    RobotHull(im_.scene, kSelfFilterPadding_m, &im_.robot_only);
    im_.robot_rays.Set(im_.robot_only, world_.X_WC(), camera_.intrinsics(), camera_.params().near_m,
                       camera_.params().far_m);
  }
  {
    // The scene and, in the same pass, the self filter's hull.
    sim::ScopedStageTime time(Time(kRender));
    const sim::SelfFilter self_filter{&im_.robot_only, 2.0 * kSelfFilterPadding_m};
    camera_.Render(im_.scene, world_.X_WC(), &im_.frame, &self_filter);
  }
  // Ground truth for scoring: did a vision fault change pixels of its object that perception
  // consumes (the frame's labels, after the self filter)?
  const perception::PerceptionParams& p = scenario_.perception;
  episode_.faults().ObserveFrame(im_.frame, {p.pixel_stride, p.max_range_m, p.min_segment_points}, world_.time_s());
  const std::uint64_t tick_seed =
      sim::SplitMix64(sim::SplitMix64(seed_) ^ (kTickStreamSalt + static_cast<std::uint64_t>(tick_)));
  // A frame kept (--frames, the observer's video) is measured whole; otherwise only the
  // pixels perception reads, which come out the same (ApplyDepthNoise's grid_stride).
  const bool debug = frames_dir_ || options_.observer;
  {
    sim::ScopedStageTime time(Time(kDepthNoise));
    sim::ApplyDepthNoise(scenario_.depth_noise, tick_seed, &im_.frame, &im_.depth_noise, debug ? 1 : p.pixel_stride);
  }
  std::optional<sim::ScopedStageTime> perceiving(std::in_place, Time(kPerception));
  perception::GripperSensors gripper;
  gripper.left_N = world_.MeasurePadForce_N(sim::Finger::kLeft);
  gripper.right_N = world_.MeasurePadForce_N(sim::Finger::kRight);
  gripper.grasp_object = monitor_.grasp_object();
  // The pads cannot pass through each other: a gap below 0 is the solver's slack on the
  // joints' lower limit (micrometres), which an encoder of the real pads would read as 0.
  gripper.finger_gap_m =
      std::max(0.0, world_.finger_q_m(sim::Finger::kLeft) + world_.finger_q_m(sim::Finger::kRight));
  const Eigen::Isometry3d X_WR_believed = sim::ToIsometry(world_.base_pose());
  // This tick's image moves into rgbd_ (which keeps it for the observer) and rgbd_'s buffers,
  // the last tick's, go back to the camera for the next render: no copy and no allocation
  // per tick.
  std::vector<std::uint8_t> spare_rgb = std::move(rgbd_.rgb8);
  std::vector<float> spare_depth = std::move(rgbd_.depth_m);
  std::vector<std::uint8_t> labels = std::move(im_.frame.labels);  // ground truth: never perception's
  rgbd_ = ToPerceptionFrame(std::move(im_.frame), sim::ToIsometry(world_.true_base_pose()), world_.time_s());
  im_.frame.rgb8 = std::move(spare_rgb);
  im_.frame.depth_m = std::move(spare_depth);
  im_.frame.labels = std::move(labels);
  isolation::Observation obs = per_.perception->Perceive(rgbd_, X_WR_believed, gripper, sim::SplitMix64(tick_seed),
                                                        &im_.perception_workspace, debug ? &debug_ : nullptr);
  perceiving.reset();
  if (frames_dir_) {
    sim::ScopedStageTime time(Time(kRecord));
    WriteFrames(rgbd_, debug_, obs);
  }
  ++tick_;
  return obs;
}

void EpisodeLoop::WriteFrames(const perception::RgbdFrame& rgbd, const perception::PerceptionDebug& debug,
                              const isolation::Observation& obs) const {
  const std::string stem = (*frames_dir_ / fmt::format("tick_{:05d}", tick_)).string();
  perception::SaveRgbPng(stem + "_rgb.png", rgbd);
  perception::SaveDepthPngMm(stem + "_depth.png", rgbd);
  perception::SavePcd(stem + "_cloud.pcd", debug);
  nlohmann::json j = ObservationJson(obs, scenario_);
  j["tick"] = tick_;
  j["action_index"] = episode_.current_action();
  common::WriteFileAtomic(stem + "_predicates.json", j.dump(2) + "\n");
}

isolation::Expectation EpisodeLoop::Perceived(int k, const isolation::Observation& obs, bool closing,
                                              bool closed) {
  const isolation::Expectation expect = Timed(kMonitor, [&] {
    isolation::Expectation e = monitor_.Expect(world_.base_pose(), im_.robot_rays, closing, closed, InHand());
    e.finger_gap_m = HeldGap(obs);
    if (e.holding == kNoObject) {
      last_held_.reset();
    } else if (obs.holding == e.holding) {
      // The grasp frame from the arm's encoders on the believed base, and its velocity since
      // the previous tick that held the same object.
      const Eigen::Vector3d p = (sim::ToIsometry(world_.base_pose()) * world_.arm().Forward(world_.arm_q())).translation();
      const bool before = last_held_ && last_held_->object == e.holding && obs.time_s > last_held_->time_s;
      const Eigen::Vector3d v = before ? Eigen::Vector3d((p - last_held_->p_W) / (obs.time_s - last_held_->time_s))
                                       : Eigen::Vector3d::Zero();
      last_held_ = Monitor::LastHeld{e.holding, p, v, obs.time_s};
    }
    Track(obs, e.holding);
    return e;
  });
  Timed(kIsolator, [&] { isolation::Update(*per_.model, obs, expect, &state_); });
  Notify(k, obs, expect);
  Timed(kRecord, [&] {
    if (!options_.trace_path.empty()) Trace(isolation::TickEvent{obs, expect});
    RecordSymbols(obs.time_s);
  });
  return expect;
}

void EpisodeLoop::Notify(int k, const isolation::Observation& obs, const isolation::Expectation& expect) {
  if (!options_.observer) return;
  sim::ScopedStageTime time(Time(kObserver));
  std::string action;
  if (k >= 0 && k < static_cast<int>(scenario_.plan.size())) {
    action = sim::ActionText(scenario_, scenario_.plan[static_cast<std::size_t>(k)]);
  } else if (k >= 0) {
    action = fmt::format("{}({})", isolation::kObserveAction, object_names_.at(static_cast<std::size_t>(look_object_)));
  }
  options_.observer->OnTick(TickView{tick_ - 1, k, std::move(action), scenario_, rgbd_, debug_, obs, expect, world_,
                                     episode_.faults().records(), *per_.model, state_});
}

void EpisodeLoop::BeginAction(int k) {
  const sim::ActionCall& call = scenario_.plan[static_cast<std::size_t>(k)];
  std::vector<int> args = call.objects;
  if (call.type == sim::ActionType::kMoveToLoc) args = {kNoObject};
  isolation::BeginAction(*per_.model, k, sim::ActionName(call.type), args, world_.time_s(), &state_);
  isolation::ActionStartEvent start{k, sim::ActionName(call.type), {}, world_.time_s()};
  if (call.type == sim::ActionType::kMoveToLoc) start.args.push_back(call.location);
  for (int o : call.objects) start.args.push_back(object_names_.at(static_cast<std::size_t>(o)));
  Trace(start);
  monitor_.BeginAction(k);
}

void EpisodeLoop::CloseFeatures(int k) {
  record::ActionFeatures f;
  f.action_index = k;
  f.times_s = tick_times_;
  for (int i : state_.active()) {
    f.models[per_.model->instances()[static_cast<std::size_t>(i)].name] = symbols_[static_cast<std::size_t>(i)];
  }
  features_.push_back(std::move(f));
  for (std::string& x : symbols_) x.clear();
  tick_times_.clear();
}

bool EpisodeLoop::EndAction(int k, const Verdict& verdict) {
  const isolation::IsolatorModel& model = *per_.model;
  isolation::EndAction(model, world_.time_s(), &state_);
  Trace(isolation::ActionEndEvent{k, verdict.success ? isolation::ActionStatus::kSuccess : isolation::ActionStatus::kFailure,
                                  world_.time_s(), verdict.success ? std::string() : verdict.check});
  verdicts_.push_back(verdict.success ? "success" : "failure");
  if (options_.observer) options_.observer->OnActionEnd(k, verdict, world_.time_s());
  if (verdict.success) return true;
  isolation::ObserveDetection(model, verdict.check, &state_, verdict.object);
  const std::string named =
      verdict.object == kNoObject ? std::string() : object_names_.at(static_cast<std::size_t>(verdict.object));
  detection_ = record::Detection{k, sim::ActionText(scenario_, scenario_.plan[static_cast<std::size_t>(k)]),
                                 world_.time_s(), verdict.reason, verdict.check, named};
  isolation_ = record::Isolation{model.params().threshold, Isolate(), {}};
  return false;
}

std::map<std::string, std::vector<record::Candidate>> EpisodeLoop::Isolate() const {
  std::map<std::string, std::vector<record::Candidate>> by = record::IsolateAll(*per_.model, state_);
  if (im_.forest && detection_) {
    std::vector<std::string> plan;
    for (const sim::ActionCall& call : scenario_.plan) plan.push_back(sim::ActionText(scenario_, call));
    by[record::kForestIsolator] = im_.forest->Isolate(features_, plan, *detection_);
  }
  return by;
}

void EpisodeLoop::Look(int named) {
  if (!scenario_.monitor.look || !world_.health().valid) return;
  const std::optional<Monitor::Look> look = monitor_.PlanLook(world_.base_pose(), named, last_held_);
  if (!look) return;
  const isolation::IsolatorModel& model = *per_.model;
  const int index = static_cast<int>(scenario_.plan.size());
  const std::vector<int> args = {look->object};
  look_object_ = look->object;
  isolation::BeginAction(model, index, isolation::kObserveAction, args, world_.time_s(), &state_);
  Trace(isolation::ActionStartEvent{index, isolation::kObserveAction, {object_names_.at(static_cast<std::size_t>(look->object))},
                                    world_.time_s()});
  monitor_.BeginLook(*look);
  episode_.StartLook(sim::LookCommand{look->yaw_rad, look->stand_xy_m, scenario_.monitor.look_dwell_s, look->present});
  int steps = 0;
  while (!episode_.done()) {
    episode_.Step();
    ++steps;
    if (!world_.health().valid) return;
    if (!episode_.done() && steps % steps_per_tick_ != 0) continue;
    const isolation::Observation obs = Sense();
    Perceived(index, obs, false, false);
  }
  Timed(kRecord, [&] { CloseFeatures(index); });
  Timed(kIsolator, [&] { isolation::EndAction(model, world_.time_s(), &state_); });
  if (options_.observer) options_.observer->OnActionEnd(index, Verdict{}, world_.time_s());
  Timed(kRecord, [&] {
    Trace(isolation::ActionEndEvent{index, isolation::ActionStatus::kSuccess, world_.time_s(), {}});
  });
  Timed(kIsolator, [&] {
    isolation_->at_detection = std::move(isolation_->isolators);
    isolation_->isolators = Isolate();
  });
}

record::EpisodeRecord EpisodeLoop::Run(const sim::StageTime& setup) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = options_.profile ? sim::ProcessCpuSeconds() : 0.0;
  const isolation::IsolatorModel& model = *per_.model;
  isolation::BeginPlan(model, &state_);
  // The executor's world model starts from the task's object poses, re-anchored by a
  // first look (the robot has not moved yet).
  const isolation::Observation first_look = Sense();
  Timed(kMonitor, [&] {
    monitor_.Anchor(first_look, X_RC_, camera_.intrinsics(), scenario_.world.camera);
    Track(first_look, kNoObject);
  });
  if (options_.observer) Notify(-1, first_look, monitor_.Expect(world_.base_pose(), im_.robot_rays, false, false));
  if (!options_.trace_path.empty()) {
    trace_ = record::TraceHeaderLine(fmt::format("{} seed {}", scenario_.name, seed_), object_names_);
  }
  if (!scenario_.plan.empty()) Timed(kIsolator, [&] { BeginAction(0); });

  int steps = 0;
  while (!episode_.done()) {
    const int k = episode_.current_action();
    const sim::ActionStatus status = episode_.Step();
    ++steps;
    if (!world_.health().valid) break;
    const bool ended = status != sim::ActionStatus::kInExecution;
    if (!ended && steps % steps_per_tick_ != 0) continue;
    const isolation::Observation obs = Sense();
    const bool fingers_at_rest = std::abs(world_.finger_qd_mps(sim::Finger::kLeft)) < kFingerAtRest_mps &&
                                 std::abs(world_.finger_qd_mps(sim::Finger::kRight)) < kFingerAtRest_mps;
    const isolation::Expectation expect =
        Perceived(k, obs, world_.gripper_closing(), world_.gripper_closing() && fingers_at_rest);
    std::optional<Violation> violation;
    Timed(kMonitor, [&] {
      monitor_.Remember(obs, world_.base_pose());
      // While it runs: the action's invariants; one that keeps failing stops it.
      if (!ended) violation = monitor_.Watch(obs, expect, world_.base_pose(), im_.robot_rays, world_.gripper_closing());
    });
    if (!ended && !violation) continue;
    Timed(kRecord, [&] { CloseFeatures(k); });
    // A violation stopped the action; else the controller has finished its motions and the
    // monitor judges from the predicates.
    const Verdict verdict =
        violation ? Verdict{false, violation->detail, violation->check, violation->object}
                  : Timed(kMonitor, [&] { return monitor_.JudgeAtEnd(); });
    if (!Timed(kIsolator, [&] { return EndAction(k, verdict); })) {
      Look(verdict.object);
      break;
    }
    Timed(kMonitor, [&] { monitor_.Commit(); });
    if (k + 1 < static_cast<int>(scenario_.plan.size())) Timed(kIsolator, [&] { BeginAction(k + 1); });
  }
  record::EpisodeRecord r = Timed(kRecord, [&] {
    if (!options_.trace_path.empty()) common::WriteFileAtomic(options_.trace_path, trace_);
    return MakeRecord(std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count());
  });
  if (options_.profile) {
    times_[kSetup] = setup;
    r.profile = Profile(setup.wall_s + r.wall_time_s, setup.cpu_s + sim::ProcessCpuSeconds() - cpu_start);
  }
  return r;
}

record::EpisodeProfile EpisodeLoop::Profile(double wall_s, double cpu_s) const {
  record::EpisodeProfile p{wall_s, cpu_s, {}};
  for (int s = 0; s < kStages; ++s) {
    const sim::StageTime& t = times_[static_cast<std::size_t>(s)];
    p.stages.push_back({kStageNames[static_cast<std::size_t>(s)], t.wall_s, t.cpu_s, static_cast<long>(t.calls)});
  }
  return p;
}

record::EpisodeRecord EpisodeLoop::MakeRecord(double wall_time_s) const {
  const sim::EpisodeResult& truth = episode_.result();
  const bool invalid = !world_.health().valid;
  record::EpisodeRecord r;
  r.version = kVersion;
  r.scenario = scenario_.name;
  r.source = scenario_.source;
  r.control = ControlModeName(scenario_.control);
  r.episode = episode_index_;
  r.seed = seed_;
  r.status = invalid ? record::kInvalid : (detection_ ? record::kFailed : record::kSucceeded);
  r.invalid_reason = invalid ? world_.health().reason : std::string();
  r.faults = Faults(episode_.faults().records(), scenario_);
  for (std::size_t i = 0; i < scenario_.plan.size(); ++i) {
    record::ActionOutcome a;
    a.action = sim::ActionText(scenario_, scenario_.plan[i]);
    if (i < truth.actions.size()) {
      const sim::ActionRecord& t = truth.actions[i];
      a.status = i < verdicts_.size() ? verdicts_[i] : std::string(invalid ? "invalid" : "inExecution");
      a.truth = t.status == sim::ActionStatus::kInExecution ? "inExecution" : sim::StatusName(t.status);
      a.ran = true;
      a.start_s = t.start_s;
      a.end_s = t.end_s;
      a.reason = t.reason;
    } else {
      a.status = "not_run";
      a.truth = "not_run";
    }
    r.actions.push_back(std::move(a));
  }
  record::FillConsequences(&r);
  r.detection = detection_;
  r.isolation = isolation_;
  // Latency from the earliest started fault.
  std::optional<double> onset;
  for (const sim::FaultRecord& f : episode_.faults().records()) {
    if (f.started) onset = std::min(onset.value_or(f.start_s), f.start_s);
  }
  if (onset && detection_) r.onset_to_detection_s = detection_->time_s - *onset;
  for (int i = 0; i < world_.num_objects(); ++i) r.objects.push_back(Pose(world_.object_spec(i).name, world_.X_WO(i)));
  r.features = features_;
  r.sim_time_s = world_.time_s();
  r.ticks = tick_;
  r.wall_time_s = wall_time_s;
  return r;
}

}  // namespace

EpisodeRunner::EpisodeRunner(isolation::IsolatorParams params, std::optional<learned::Forest> forest)
    : impl_(std::make_unique<Impl>()) {
  impl_->params = std::move(params);
  impl_->forest = std::move(forest);
}
EpisodeRunner::~EpisodeRunner() = default;

record::EpisodeRecord EpisodeRunner::Run(const Scenario& scenario, std::uint64_t seed, int episode_index,
                                         const EpisodeOptions& options) {
  // The loop's construction builds the world (and, first in a process, the templates).
  sim::StageTime setup;
  std::optional<EpisodeLoop> loop;
  {
    sim::ScopedStageTime time(options.profile ? &setup : nullptr);
    loop.emplace(impl_.get(), scenario, seed, episode_index, options);
  }
  return loop->Run(setup);
}

}  // namespace faultline::testbed
