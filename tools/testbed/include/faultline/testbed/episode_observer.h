#pragma once
/// @file
/// A viewer's hook into the episode loop (EpisodeOptions::observer): once per perception
/// tick, a const view of what the robot sensed and concluded at that tick, and the
/// monitor's verdict at each action's end. The episode video (tools/video) is one; the
/// loop does no work for viewers when there is none (no perception debug output, no
/// copies). An observer only reads: the episode's record is the same with or without one.

#include <span>
#include <string>

#include "faultline/isolation/isolator.h"
#include "faultline/isolation/observation.h"
#include "faultline/perception/perception.h"
#include "faultline/sim/faults.h"
#include "faultline/sim/world.h"
#include "faultline/testbed/monitor.h"
#include "faultline/testbed/scenario_loader.h"

namespace faultline::testbed {

/// One perception tick, valid for the duration of EpisodeObserver::OnTick only.
struct TickView {
  int tick = 0;  ///< 0 is the first look before the plan; then one per camera period
  /// The plan step running: 0..plan size - 1, the plan's size for the diagnostic look
  /// (`observe`), -1 for the first look.
  int action_index = -1;
  std::string action;  ///< "pick-up(red_box)", "observe(red_box)"; empty for the first look
  const Scenario& scenario;
  /// The frame perception consumed (after vision faults, the self filter and depth noise),
  /// its time_s the tick's time.
  const perception::RgbdFrame& frame;
  const perception::PerceptionDebug& debug;  ///< perception's labelled cloud of this frame
  const isolation::Observation& observation;
  /// The executor's expectation this tick (believed world frame), as the isolator got it.
  const isolation::Expectation& expectation;
  /// The simulated world: ground truth (true_base_pose(), X_WO) beside the belief
  /// (base_pose()), for views a robot would not have.
  const sim::World& world;
  std::span<const sim::FaultRecord> faults;  ///< the injected faults so far (ground truth)
  const isolation::IsolatorModel& model;
  /// The isolator after this tick's update; state.active() are the running step's models.
  const isolation::IsolatorState& state;
};

class EpisodeObserver {
 public:
  virtual ~EpisodeObserver() = default;
  /// After the tick's isolator update, before the monitor's verdict on it.
  virtual void OnTick(const TickView& view) = 0;
  /// Plan step `action_index` ended at `time_s` with the monitor's `verdict` (the
  /// diagnostic look always succeeds). A failure is the detection.
  virtual void OnActionEnd(int action_index, const Verdict& verdict, double time_s) = 0;
};

}  // namespace faultline::testbed
