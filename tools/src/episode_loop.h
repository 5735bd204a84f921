#pragma once
/// @file
/// The episode loop of Algorithm 1 (Altan & Sariel-Talay 2014) around the simulator:
/// physics steps at 240 Hz with fault injection; at the camera rate, render, perceive
/// into predicates in the believed frame, let the monitor judge the running action
/// from the predicates and feed the isolator's active models; at each action's end
/// the vertical transition; on a detected failure, upper-level labelling and
/// isolation. Ground truth (the controllers' own success checks, the injected
/// faults) is kept beside the robot's view for scoring only; nothing the isolator or
/// the monitor sees is derived from it.
///
/// The episode record (one JSON line, DESIGN.md section 7), schema 1:
///   version, scenario, source, episode, seed,
///   status: succeeded | failed | invalid   (campaigns add crashed | timeout)
///   invalid_reason,
///   faults: [{type, target (object name or "robot"), mode, onset_action, onset_time_s,
///             persistent, duration_s, intensity, started, start_s, manifested}],
///   actions: [{action, status (the monitor's verdict), truth (ground-truth outcome:
///              success | failure | not_run), start_s, end_s, reason}],
///   detection: null | {action_index, action, time_s},
///   isolation: null | {threshold, exact: [...], paper: [...], flat: [...],
///                      relation_only: [...]}, each a list of every model
///              {model ("Vision(red_box)", "Gripper(Robot)", "Localization(Robot)",
///               "ExternalEvent"), type (vision | gripper | localization | external),
///               target (object name or "robot"), probability, onset_action (the
///               first failure-labelled related action: where the isolator puts the
///               cause in time; null if none)}
///              ranked by probability (ties in model order),
///   latency: {onset_to_detection_s, onset_to_isolation_s} (null without a started fault),
///   objects: final ground-truth poses [{name, p_W, q_WO}],
///   features: per action run, [{action_index, times: [tick times], models:
///             {model name: one digit per tick, the model's feature symbol}}]
///             (what `faultline calibrate` counts against the injected truth),
///   sim_time_s, wall_time_s, ticks (perception ticks run).

#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "faultline/isolation/params.h"
#include "faultline/sim/world_config.h"

namespace faultline::tools {

struct EpisodeOptions {
  /// If not empty: per perception tick, RGB PNG, depth PNG (mm), segmented PCD and
  /// predicates JSON, written under this folder.
  std::string frames_dir;
  /// If not empty: the isolator's inputs (action starts and ends with the monitor's
  /// verdicts, each tick's predicates and expectation) as a plan trace in the format of
  /// `faultline isolate`, so the in-loop isolation can be replayed from predicates alone.
  std::string trace_path;
};

/// Runs episodes in one process. Holds what is expensive to build and safe to reuse
/// between episodes: the OSMesa camera (one rendering context per process), parsed
/// robot models by URDF path, and object templates per scenario. Never shares
/// simulation state between episodes (each gets a fresh World).
class EpisodeRunner {
 public:
  explicit EpisodeRunner(isolation::IsolatorParams params);
  ~EpisodeRunner();
  EpisodeRunner(const EpisodeRunner&) = delete;
  EpisodeRunner& operator=(const EpisodeRunner&) = delete;

  /// Runs one episode of `scenario` (with its faults and jitter) from `seed` and returns
  /// its record. `episode_index` is copied into the record. A function of its arguments
  /// and the build alone, wall_time_s excepted. Throws on bad input (URDF, scenario).
  nlohmann::json Run(const sim::Scenario& scenario, std::uint64_t seed, int episode_index,
                     const EpisodeOptions& options = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace faultline::tools
