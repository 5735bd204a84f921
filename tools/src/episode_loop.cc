#include "episode_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "faultline/isolation/isolator.h"
#include "faultline/perception/perception.h"
#include "faultline/robots/robot_model.h"
#include "faultline/sim/camera.h"
#include "faultline/sim/depth_noise.h"
#include "faultline/sim/episode.h"
#include "faultline/sim/faults.h"
#include "faultline/sim/random.h"
#include "monitor.h"
#include "senses.h"

namespace faultline::tools {
namespace {

using isolation::kNoObject;

// Finger encoder speed below which a closing gripper has come to rest [m/s]: a
// twentieth of the 5 cm/s closing speed.
constexpr double kFingerAtRest_mps = 0.0025;

Eigen::Isometry3d PlanarPose(const sim::Pose2& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(p.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(p.x_m, p.y_m, 0.0);
  return X;
}

// Templates rendered from the object models at startup, as a robot's object database
// would be built: each object alone on nothing, 0.9 m in front of the base, seen from the
// robot's own camera mount X_RC.
std::vector<perception::ObjectModel> ObjectModels(const sim::Scenario& scenario, const sim::Camera& camera,
                                                  const Eigen::Isometry3d& X_RC) {
  std::vector<perception::ObjectModel> models;
  for (const sim::ObjectSpec& spec : scenario.world.objects) {
    sim::RenderScene alone;
    alone.primitives.push_back(sim::ObjectPrimitive(
        spec, Eigen::Isometry3d(Eigen::Translation3d(0.9, 0.0, spec.size_m.z() / 2.0)), static_cast<int>(models.size())));
    perception::ObjectModel m;
    m.name = spec.name;
    m.shape = spec.shape == sim::ObjectShape::kBox ? perception::ObjectShape::kBox : perception::ObjectShape::kCylinder;
    m.size_m = spec.size_m;  // perception's convention is sim::ObjectSpec's
    m.appearance = perception::TemplateFromFrame(ToPerceptionFrame(camera.Render(alone, X_RC), Eigen::Isometry3d::Identity()));
    models.push_back(std::move(m));
  }
  return models;
}

bool IsRobotPrimitive(const sim::RenderPrimitive& p) {
  return p.object < 0 && p.name != "ground" && p.name != "table";
}

// Self-filtering, as robots do with their URDF (ROS robot_self_filter): the robot's own
// links, inflated by `padding_m`, are rendered alone; pixels where a link is the nearest
// surface lose their depth return, so the arm and mast never become segments.
void RemoveRobotPixels(const sim::RenderScene& scene, const sim::Camera& camera, double padding_m,
                       sim::RenderScene* robot_only, sim::CameraFrame* robot_frame, sim::CameraFrame* frame) {
  robot_only->primitives.clear();
  for (const sim::RenderPrimitive& p : scene.primitives) {
    if (!IsRobotPrimitive(p)) continue;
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
  // Depth only: the hull's colour is never looked at (robot_frame->rgb8 stays empty).
  camera.RenderDepth(*robot_only, frame->X_WC, &robot_frame->depth_m);
  robot_frame->width = frame->width;
  robot_frame->height = frame->height;
  robot_frame->intrinsics = frame->intrinsics;
  robot_frame->X_WC = frame->X_WC;
  for (std::size_t i = 0; i < frame->depth_m.size(); ++i) {
    const float robot = robot_frame->depth_m[i];
    // The padded robot hull is the nearest surface along this ray, or nearly so.
    if (robot > 0.0f && (frame->depth_m[i] == 0.0f || robot <= frame->depth_m[i] + 2.0f * static_cast<float>(padding_m))) {
      frame->depth_m[i] = 0.0f;
    }
  }
}

nlohmann::json ObservationJson(const isolation::Observation& obs, const sim::Scenario& scenario) {
  nlohmann::json objects = nlohmann::json::array();
  for (const isolation::ObjectPercept& o : obs.objects) {
    objects.push_back({{"object", scenario.world.objects.at(static_cast<std::size_t>(o.object)).name},
                       {"p_W", {o.p_W.x(), o.p_W.y(), o.p_W.z()}},
                       {"score", o.score},
                       {"clear", o.clear},
                       {"onground", o.onground}});
  }
  nlohmann::json segments = nlohmann::json::array();
  for (const isolation::SegmentPercept& s : obs.segments) {
    segments.push_back({{"p_W", {s.p_W.x(), s.p_W.y(), s.p_W.z()}},
                        {"extent_m", {s.extent_m.x(), s.extent_m.y(), s.extent_m.z()}},
                        {"num_points", s.num_points}});
  }
  return {{"time_s", obs.time_s},
          {"objects", objects},
          {"segments", segments},
          {"handempty", obs.handempty},
          {"holding", obs.holding == kNoObject
                          ? nlohmann::json(nullptr)
                          : nlohmann::json(scenario.world.objects.at(static_cast<std::size_t>(obs.holding)).name)},
          {"grip_force_N", obs.grip_force_N}};
}

std::string TargetName(const sim::Scenario& scenario, int object) {
  return object < 0 ? std::string("robot") : scenario.world.objects.at(static_cast<std::size_t>(object)).name;
}

nlohmann::json CandidatesJson(const isolation::IsolatorModel& model, const isolation::IsolationResult& result,
                              const sim::Scenario& scenario) {
  // Every model appears: those never related to an action carry probability 0.
  std::vector<bool> listed(static_cast<std::size_t>(model.num_instances()), false);
  nlohmann::json out = nlohmann::json::array();
  auto add = [&](int instance, double probability, int onset_action) {
    const isolation::ModelInstance& m = model.instances().at(static_cast<std::size_t>(instance));
    out.push_back({{"model", m.name},
                   {"type", std::string(isolation::FailureTypeKey(m.type))},
                   {"target", TargetName(scenario, m.object)},
                   {"probability", probability},
                   {"onset_action", onset_action < 0 ? nlohmann::json(nullptr) : nlohmann::json(onset_action)}});
    listed[static_cast<std::size_t>(instance)] = true;
  };
  for (const isolation::ModelBelief& b : result.beliefs) add(b.instance, b.probability, b.onset_action);
  for (int i = 0; i < model.num_instances(); ++i) {
    if (!listed[static_cast<std::size_t>(i)]) add(i, 0.0, -1);
  }
  return out;
}

nlohmann::json FaultsJson(const std::vector<sim::FaultRecord>& records, const sim::Scenario& scenario) {
  nlohmann::json out = nlohmann::json::array();
  for (const sim::FaultRecord& r : records) {
    const sim::FaultSpec& f = r.spec;
    out.push_back({{"type", sim::FaultTypeName(f.type)},
                   {"target", TargetName(scenario, f.target)},
                   {"mode", f.mode},
                   {"onset_action", f.onset.action},
                   {"onset_time_s", f.onset.time_s},
                   {"persistent", f.persistent},
                   {"duration_s", f.duration_s},
                   {"intensity", f.intensity},
                   {"started", r.started},
                   {"start_s", r.start_s},
                   {"manifested", r.manifested}});
  }
  return out;
}

nlohmann::json Vec(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

// One tick in the trace format of tools/src/trace_json.h.
nlohmann::json TraceTick(const isolation::Observation& obs, const isolation::Expectation& expect,
                         const sim::Scenario& scenario) {
  auto name = [&](int o) {
    return o == kNoObject ? nlohmann::json(nullptr)
                          : nlohmann::json(scenario.world.objects.at(static_cast<std::size_t>(o)).name);
  };
  nlohmann::json expected = nlohmann::json::array();
  for (const isolation::ExpectedObject& e : expect.objects) {
    expected.push_back({{"name", name(e.object)}, {"p", Vec(e.p_W)}, {"visible", e.visible}, {"onground", e.onground}});
  }
  nlohmann::json seen = nlohmann::json::array();
  for (const isolation::ObjectPercept& o : obs.objects) {
    seen.push_back({{"name", name(o.object)}, {"p", Vec(o.p_W)}, {"score", o.score}, {"clear", o.clear},
                    {"onground", o.onground}});
  }
  nlohmann::json segments = nlohmann::json::array();
  for (const isolation::SegmentPercept& s : obs.segments) {
    segments.push_back({{"p", Vec(s.p_W)}, {"extent", Vec(s.extent_m)}, {"points", s.num_points}});
  }
  return {{"event", "tick"},
          {"time_s", obs.time_s},
          {"expect", {{"objects", expected}, {"holding", name(expect.holding)}}},
          {"observe",
           {{"objects", seen},
            {"segments", segments},
            {"handempty", obs.handempty},
            {"holding", name(obs.holding)},
            {"grip_force_N", obs.grip_force_N}}}};
}

nlohmann::json PoseJson(const std::string& name, const Eigen::Isometry3d& X) {
  const Eigen::Vector3d p = X.translation();
  const Eigen::Quaterniond q(X.linear());
  return {{"name", name}, {"p_W", {p.x(), p.y(), p.z()}}, {"q_WO", {q.w(), q.x(), q.y(), q.z()}}};
}

// Atomically writes `text` to `path` (temporary file, then rename).
void WriteFileAtomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error(tmp.string() + ": cannot write");
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace

struct EpisodeRunner::Impl {
  isolation::IsolatorParams params;
  std::map<std::string, std::unique_ptr<robots::RobotModel>> robots;
  std::unique_ptr<sim::Camera> camera;
  std::string camera_key;
  struct PerScenario {
    std::unique_ptr<perception::Perception> perception;
    std::unique_ptr<isolation::IsolatorModel> model;
  };
  std::map<std::string, PerScenario> scenarios;
  // Buffers reused frame after frame.
  sim::RenderScene scene, robot_only;
  sim::CameraFrame frame, robot_frame;
  perception::PerceptionWorkspace perception_workspace;

  const robots::RobotModel& Robot(const std::string& urdf) {
    auto& slot = robots[urdf];
    if (!slot) slot = std::make_unique<robots::RobotModel>(robots::LoadRobotModel(urdf));
    return *slot;
  }

  sim::Camera& CameraFor(const sim::CameraParams& p) {
    const std::string key = fmt::format("{}x{}@{}", p.width, p.height, p.fov_deg);
    if (!camera || key != camera_key) {
      camera = std::make_unique<sim::Camera>(p);
      camera_key = key;
    }
    return *camera;
  }
};

EpisodeRunner::EpisodeRunner(isolation::IsolatorParams params) : impl_(std::make_unique<Impl>()) {
  impl_->params = std::move(params);
}
EpisodeRunner::~EpisodeRunner() = default;

nlohmann::json EpisodeRunner::Run(const sim::Scenario& scenario, std::uint64_t seed, int episode_index,
                                  const EpisodeOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  Impl& im = *impl_;
  const robots::RobotModel& robot = im.Robot(scenario.world.robot.urdf_path);
  sim::Camera& camera = im.CameraFor(scenario.world.camera);

  sim::Episode episode(scenario, robot, seed);
  episode.ContinueAfterFailure();
  sim::World& world = episode.world();
  const Eigen::Isometry3d X_RC = PlanarPose(world.true_base_pose()).inverse() * world.X_WC();

  Impl::PerScenario& per = im.scenarios[scenario.source + "#" + scenario.name];
  if (!per.perception) {
    per.perception = std::make_unique<perception::Perception>(ObjectModels(scenario, camera, X_RC));
    std::vector<std::string> names;
    for (const sim::ObjectSpec& o : scenario.world.objects) names.push_back(o.name);
    per.model = std::make_unique<isolation::IsolatorModel>(im.params, names);
  }
  const perception::Perception& perceive = *per.perception;
  const isolation::IsolatorModel& model = *per.model;
  isolation::IsolatorState state(model);
  isolation::BeginPlan(model, &state);

  Monitor monitor(scenario, MonitorParams{});
  const int steps_per_tick =
      std::max(1, static_cast<int>(std::lround(1.0 / (scenario.world.camera.rate_hz * world.dt_s()))));
  std::optional<std::filesystem::path> frames_dir;
  if (!options.frames_dir.empty()) {
    frames_dir = options.frames_dir;
    std::filesystem::create_directories(*frames_dir);
  }

  int tick = 0;
  // One perception tick: render (with vision faults), self-filter, depth noise, perceive
  // through the believed base pose, with the pressure pads.
  auto sense = [&]() -> isolation::Observation {
    world.FillRenderScene(&im.scene);
    episode.faults().PerturbScene(world, &im.scene);
    camera.Render(im.scene, world.X_WC(), &im.frame);
    RemoveRobotPixels(im.scene, camera, 0.01, &im.robot_only, &im.robot_frame, &im.frame);
    const std::uint64_t tick_seed = sim::SplitMix64(sim::SplitMix64(seed) ^ (0x7469636bULL + static_cast<std::uint64_t>(tick)));
    sim::ApplyDepthNoise(sim::DepthNoiseParams{}, tick_seed, &im.frame);
    perception::PadForces pads;
    pads.left_N = world.MeasurePadForce_N(sim::Finger::kLeft);
    pads.right_N = world.MeasurePadForce_N(sim::Finger::kRight);
    pads.grasp_object = monitor.grasp_object();
    const Eigen::Isometry3d X_WR_believed = PlanarPose(world.base_pose());
    perception::RgbdFrame rgbd = ToPerceptionFrame(im.frame, PlanarPose(world.true_base_pose()), world.time_s());
    perception::PerceptionDebug debug;
    isolation::Observation obs =
        perceive.Perceive(rgbd, X_WR_believed, pads, sim::SplitMix64(tick_seed), &im.perception_workspace,
                          frames_dir ? &debug : nullptr);
    if (frames_dir) {
      const std::string stem = (*frames_dir / fmt::format("tick_{:05d}", tick)).string();
      perception::SaveRgbPng(stem + "_rgb.png", rgbd);
      perception::SaveDepthPngMm(stem + "_depth.png", rgbd);
      perception::SavePcd(stem + "_cloud.pcd", debug);
      nlohmann::json j = ObservationJson(obs, scenario);
      j["tick"] = tick;
      j["action_index"] = episode.current_action();
      WriteFileAtomically(stem + "_predicates.json", j.dump(2) + "\n");
    }
    ++tick;
    return obs;
  };

  // The executor's world model starts from the task's object poses, re-anchored by a
  // first look (the robot has not moved yet).
  monitor.Anchor(sense(), X_RC, camera.intrinsics(), scenario.world.camera);

  std::string trace;  // JSONL, written at the end when asked for
  auto trace_line = [&](const nlohmann::json& event) {
    if (!options.trace_path.empty()) trace += event.dump() + "\n";
  };
  {
    nlohmann::json names = nlohmann::json::array();
    for (const sim::ObjectSpec& o : scenario.world.objects) names.push_back(o.name);
    trace_line({{"event", "episode"}, {"name", fmt::format("{} seed {}", scenario.name, seed)}, {"objects", names}});
  }

  nlohmann::json detection = nullptr;
  nlohmann::json isolation_json = nullptr;
  std::vector<std::string> verdicts;
  double detection_time_s = 0.0;
  // Per action, the symbol each active model saw at each tick (for `calibrate`).
  nlohmann::json features = nlohmann::json::array();
  std::vector<std::string> symbols(static_cast<std::size_t>(model.num_instances()));
  std::vector<double> tick_times;
  auto close_features = [&](int k) {
    nlohmann::json models = nlohmann::json::object();
    for (int i : state.active()) {
      models[model.instances()[static_cast<std::size_t>(i)].name] = symbols[static_cast<std::size_t>(i)];
    }
    features.push_back({{"action_index", k}, {"times", tick_times}, {"models", models}});
    for (std::string& x : symbols) x.clear();
    tick_times.clear();
  };
  auto begin_action = [&](int k) {
    const sim::ActionCall& call = scenario.plan[static_cast<std::size_t>(k)];
    std::vector<int> args = call.objects;
    if (call.type == sim::ActionType::kMoveToLoc) args = {kNoObject};
    isolation::BeginAction(model, k, sim::ActionName(call.type), args, world.time_s(), &state);
    nlohmann::json arg_names = nlohmann::json::array();
    if (call.type == sim::ActionType::kMoveToLoc) arg_names.push_back(call.location);
    for (int o : call.objects) arg_names.push_back(scenario.world.objects.at(static_cast<std::size_t>(o)).name);
    trace_line({{"event", "action_start"}, {"index", k}, {"action", sim::ActionName(call.type)}, {"args", arg_names},
                {"time_s", world.time_s()}});
    monitor.BeginAction(k);
  };
  if (!scenario.plan.empty()) begin_action(0);

  int steps = 0;
  while (!episode.done()) {
    const int k = episode.current_action();
    const sim::ActionStatus status = episode.Step();
    ++steps;
    if (!world.health().valid) break;
    const bool ended = status != sim::ActionStatus::kInExecution;
    if (!ended && steps % steps_per_tick != 0) continue;
    const isolation::Observation obs = sense();
    const isolation::Expectation expect = monitor.Expect(
        world.base_pose(), im.robot_frame, world.gripper_closing(),
        world.gripper_closing() && std::abs(world.finger_qd_mps(sim::Finger::kLeft)) < kFingerAtRest_mps &&
            std::abs(world.finger_qd_mps(sim::Finger::kRight)) < kFingerAtRest_mps);
    isolation::Update(model, obs, expect, &state);
    trace_line(TraceTick(obs, expect, scenario));
    tick_times.push_back(obs.time_s);
    for (int i : state.active()) {
      symbols[static_cast<std::size_t>(i)] +=
          static_cast<char>('0' + state.instances()[static_cast<std::size_t>(i)].last_symbol);
    }
    if (!ended) continue;
    close_features(k);

    // The controller has finished its motions: the monitor judges from the predicates.
    const Verdict verdict = monitor.Judge(obs, world.base_pose());
    isolation::EndAction(model, world.time_s(), &state);
    trace_line({{"event", "action_end"}, {"index", k}, {"status", verdict.success ? "success" : "failure"},
                {"time_s", world.time_s()}});
    verdicts.push_back(verdict.success ? "success" : "failure");
    if (!verdict.success) {
      detection_time_s = world.time_s();
      detection = {{"action_index", k},
                   {"action", sim::ActionText(scenario, scenario.plan[static_cast<std::size_t>(k)])},
                   {"time_s", detection_time_s},
                   {"reason", verdict.reason}};
      isolation_json = {
          {"threshold", model.params().threshold},
          {"exact", CandidatesJson(model, isolation::Isolate(model, state, isolation::VerticalMode::kExact), scenario)},
          {"paper", CandidatesJson(model, isolation::Isolate(model, state, isolation::VerticalMode::kPaper), scenario)},
          {"flat", CandidatesJson(model, isolation::IsolateFlat(model, state), scenario)},
          {"relation_only", CandidatesJson(model, isolation::IsolateRelationOnly(model, state), scenario)}};
      break;
    }
    monitor.Commit(obs);
    if (k + 1 < static_cast<int>(scenario.plan.size())) begin_action(k + 1);
  }

  if (!options.trace_path.empty()) WriteFileAtomically(options.trace_path, trace);

  const sim::EpisodeResult& truth = episode.result();
  nlohmann::json j;
  j["version"] = FAULTLINE_VERSION;
  j["scenario"] = scenario.name;
  j["source"] = scenario.source;
  j["episode"] = episode_index;
  j["seed"] = seed;
  const bool invalid = !world.health().valid;
  j["status"] = invalid ? "invalid" : (detection.is_null() ? "succeeded" : "failed");
  j["invalid_reason"] = invalid ? world.health().reason : std::string();
  j["faults"] = FaultsJson(episode.faults().records(), scenario);
  nlohmann::json actions = nlohmann::json::array();
  for (std::size_t i = 0; i < scenario.plan.size(); ++i) {
    nlohmann::json a = {{"action", sim::ActionText(scenario, scenario.plan[i])}};
    if (i < truth.actions.size()) {
      const sim::ActionRecord& r = truth.actions[i];
      a["status"] = i < verdicts.size() ? verdicts[i] : std::string(invalid ? "invalid" : "inExecution");
      a["truth"] = r.status == sim::ActionStatus::kInExecution ? "inExecution" : sim::StatusName(r.status);
      a["start_s"] = r.start_s;
      a["end_s"] = r.end_s;
      a["reason"] = r.reason;
    } else {
      a["status"] = "not_run";
      a["truth"] = "not_run";
    }
    actions.push_back(a);
  }
  j["actions"] = actions;
  j["detection"] = detection;
  j["isolation"] = isolation_json;
  // Latency from the earliest started fault.
  std::optional<double> onset;
  for (const sim::FaultRecord& r : episode.faults().records()) {
    if (r.started) onset = std::min(onset.value_or(r.start_s), r.start_s);
  }
  const bool detected = !detection.is_null();
  j["latency"] = {{"onset_to_detection_s", onset && detected ? nlohmann::json(detection_time_s - *onset) : nullptr},
                  // Isolation runs at the detecting tick: the same simulated time.
                  {"onset_to_isolation_s", onset && detected ? nlohmann::json(detection_time_s - *onset) : nullptr}};
  nlohmann::json objects = nlohmann::json::array();
  for (int i = 0; i < world.num_objects(); ++i) objects.push_back(PoseJson(world.object_spec(i).name, world.X_WO(i)));
  j["objects"] = objects;
  j["features"] = features;
  j["sim_time_s"] = world.time_s();
  j["ticks"] = tick;
  j["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return j;
}

}  // namespace faultline::tools
