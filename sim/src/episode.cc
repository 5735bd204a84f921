#include "faultline/sim/episode.h"

#include <stdexcept>

#include "controllers.h"
#include "faultline/sim/random.h"

namespace faultline::sim {

const char* StatusName(ActionStatus status) {
  switch (status) {
    case ActionStatus::kInExecution: return "inExecution";
    case ActionStatus::kSuccess: return "success";
    case ActionStatus::kFailure: return "failure";
  }
  return "?";
}

const char* EpisodeStatusName(EpisodeStatus status) {
  switch (status) {
    case EpisodeStatus::kRunning: return "running";
    case EpisodeStatus::kSucceeded: return "succeeded";
    case EpisodeStatus::kFailed: return "failed";
    case EpisodeStatus::kInvalid: return "invalid";
  }
  return "?";
}

std::vector<ObjectSpec> JitteredObjects(const Scenario& scenario, std::uint64_t seed) {
  RandomStream rng(seed, StreamId::kPoseJitter);
  std::vector<ObjectSpec> objects = scenario.world.objects;
  for (ObjectSpec& o : objects) {
    // Always three draws per object, so one object's jitter does not depend on
    // whether another's is zero.
    const double dx = rng.Uniform(-1.0, 1.0) * scenario.jitter.position_m;
    const double dy = rng.Uniform(-1.0, 1.0) * scenario.jitter.position_m;
    const double dyaw = rng.Uniform(-1.0, 1.0) * scenario.jitter.yaw_rad;
    o.p_WO.x() += dx;
    o.p_WO.y() += dy;
    o.yaw_rad += dyaw;
  }
  return objects;
}

namespace {

// Validated before the injector is built from them.
const std::vector<FaultSpec>& CheckedFaults(const Scenario& scenario) {
  for (const FaultSpec& f : scenario.faults) {
    ValidateFault(f, static_cast<int>(scenario.world.objects.size()), static_cast<int>(scenario.plan.size()));
  }
  return scenario.faults;
}

}  // namespace

Episode::Episode(const Scenario& scenario, const robots::RobotModel& robot, std::uint64_t seed)
    : scenario_(scenario), faults_(CheckedFaults(scenario), seed) {
  ValidateNavigationParams(scenario.navigation);
  ValidateManipulationParams(scenario.manipulation);
  ValidateSuccessCheckParams(scenario.success_checks);
  WorldConfig config = scenario.world;
  config.objects = JitteredObjects(scenario, seed);
  config.seed = seed;
  world_ = std::make_unique<World>(config, robot);
  if (scenario.plan.empty()) Finish(EpisodeStatus::kSucceeded);
}

Episode::~Episode() = default;

void Episode::StartNextAction() {
  const ActionCall& call = scenario_.plan[static_cast<std::size_t>(action_)];
  controller_ = std::make_unique<ActionController>(world_.get(), scenario_, call, beliefs_);
  ActionRecord record;
  record.action = ActionText(scenario_, call);
  record.start_s = world_->time_s();
  result_.actions.push_back(record);
}

void Episode::StartLook(const LookCommand& look) {
  if (looking_ || result_.status == EpisodeStatus::kInvalid || result_.actions.empty()) {
    throw std::logic_error("Episode::StartLook: no action has run, the physics is invalid, or already looking");
  }
  // The plan's last action may have ended it: the look runs on.
  result_.status = EpisodeStatus::kRunning;
  controller_ = std::make_unique<ActionController>(world_.get(), scenario_, look);
  looking_ = true;
}

ActionStatus Episode::Step() {
  if (done()) return ActionStatus::kFailure;
  if (looking_) {
    // Faults see the last action that started: the robot started no other.
    ActionStatus status;
    {
      ScopedStageTime physics(physics_time_);
      faults_.BeforeStep(world_.get(), static_cast<int>(result_.actions.size()) - 1, result_.actions.back().start_s);
    }
    {
      ScopedStageTime controllers(controller_time_);
      status = controller_->Tick();
    }
    {
      ScopedStageTime physics(physics_time_);
      world_->Step();
      faults_.AfterStep(*world_);
    }
    if (!world_->health().valid) {
      result_.invalid_reason = world_->health().reason;
      Finish(EpisodeStatus::kInvalid);
    } else if (status != ActionStatus::kInExecution) {
      Finish(EpisodeStatus::kFailed);
    }
    return status;
  }
  if (!controller_) StartNextAction();
  ActionRecord& record = result_.actions.back();
  // Faults act before the controller reads its sensors, so a fault present from an
  // action's start is in place when the action computes its targets.
  {
    ScopedStageTime physics(physics_time_);
    faults_.BeforeStep(world_.get(), action_, record.start_s);
  }
  ActionStatus status;
  {
    ScopedStageTime controllers(controller_time_);
    status = controller_->Tick();
  }
  {
    // A finished action still lets this step run, so every Step() advances time.
    ScopedStageTime physics(physics_time_);
    world_->Step();
    faults_.AfterStep(*world_);
  }
  record.status = status;
  record.end_s = world_->time_s();
  if (!world_->health().valid) {
    result_.invalid_reason = world_->health().reason;
    Finish(EpisodeStatus::kInvalid);
    return status;
  }
  if (status == ActionStatus::kFailure) {
    record.reason = controller_->reason();
    any_failed_ = true;
    if (!continue_after_failure_) {
      Finish(EpisodeStatus::kFailed);
      return status;
    }
  }
  if (status != ActionStatus::kInExecution) {
    controller_.reset();
    ++action_;
    if (action_ == static_cast<int>(scenario_.plan.size())) {
      Finish(any_failed_ ? EpisodeStatus::kFailed : EpisodeStatus::kSucceeded);
    }
  }
  return status;
}

void Episode::Finish(EpisodeStatus status) {
  result_.status = status;
  result_.sim_time_s = world_->time_s();
  result_.faults = faults_.records();
  result_.final_objects.clear();
  for (int i = 0; i < world_->num_objects(); ++i) {
    result_.final_objects.push_back({world_->object_spec(i).name, world_->X_WO(i)});
  }
}

void Episode::ContinueAfterFailure() { continue_after_failure_ = true; }
void Episode::SetObjectBeliefs(const ObjectBeliefs* beliefs) { beliefs_ = beliefs; }
void Episode::SetStepTimes(StageTime* controllers, StageTime* physics) {
  controller_time_ = controllers;
  physics_time_ = physics;
}

bool Episode::done() const { return result_.status != EpisodeStatus::kRunning; }
int Episode::current_action() const { return action_; }
World& Episode::world() { return *world_; }
const World& Episode::world() const { return *world_; }
FaultInjector& Episode::faults() { return faults_; }
const FaultInjector& Episode::faults() const { return faults_; }
const EpisodeResult& Episode::result() const { return result_; }

EpisodeResult RunEpisode(const Scenario& scenario, const robots::RobotModel& robot, std::uint64_t seed) {
  Episode episode(scenario, robot, seed);
  while (!episode.done()) episode.Step();
  return episode.result();
}

}  // namespace faultline::sim
