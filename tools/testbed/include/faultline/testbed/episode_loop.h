#pragma once
/// @file
/// The episode loop of Algorithm 1 (Altan & Sariel-Talay 2014) around the simulator:
/// physics steps at 240 Hz with fault injection; at the camera rate, render, perceive
/// into predicates in the believed frame, let the monitor judge the running action
/// from the predicates and feed the isolator's active models; at each action's end
/// the vertical transition; on a detected failure, upper-level labelling and
/// isolation. Ground truth (the controllers' own success checks, the injected
/// faults) is kept beside the robot's view for scoring only; nothing the isolator or
/// the monitor sees is derived from it. The result is a record::EpisodeRecord
/// (faultline/record/episode_record.h holds its schema).

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "faultline/isolation/params.h"
#include "faultline/learned/forest.h"
#include "faultline/record/episode_record.h"
#include "faultline/testbed/episode_observer.h"
#include "faultline/testbed/scenario_loader.h"

namespace faultline::testbed {

struct EpisodeOptions {
  /// If not empty: per perception tick, RGB PNG, depth PNG (mm), segmented PCD and
  /// predicates JSON, written under this folder.
  std::string frames_dir;
  /// If not empty: the isolator's inputs (action starts and ends with the monitor's
  /// verdicts, each tick's predicates and expectation) as a plan trace in the format of
  /// `faultline isolate`, so the in-loop isolation can be replayed from predicates alone.
  std::string trace_path;
  /// Time every stage of the loop (setup, physics, controllers, render, self filter, depth
  /// noise, perception, monitor, isolator, record, the observer) into the record's `profile`. Off, no
  /// clock is read.
  bool profile = false;
  /// If not null: called once per perception tick and at each action's end (the episode
  /// video). Not owned; must outlive Run().
  EpisodeObserver* observer = nullptr;
};

/// Runs episodes in one process. Holds what is expensive to build and safe to reuse
/// between episodes: the OSMesa camera (one rendering context per process), parsed
/// robot models by URDF path, and object templates per scenario. Never shares
/// simulation state between episodes (each gets a fresh World).
class EpisodeRunner {
 public:
  /// `forest`, when given, runs beside the HHMM isolators at detection and after the look
  /// (the records' `forest` lists); without it the records have none.
  explicit EpisodeRunner(isolation::IsolatorParams params, std::optional<learned::Forest> forest = std::nullopt);
  ~EpisodeRunner();
  EpisodeRunner(const EpisodeRunner&) = delete;
  EpisodeRunner& operator=(const EpisodeRunner&) = delete;

  /// Runs one episode of `scenario` (with its faults and jitter) from `seed` and returns
  /// its record. `episode_index` is copied into the record. A function of its arguments
  /// and the build alone, wall_time_s excepted. Throws on bad input (URDF, scenario).
  record::EpisodeRecord Run(const Scenario& scenario, std::uint64_t seed, int episode_index,
                            const EpisodeOptions& options = {});

  struct Impl;  ///< the caches; defined in episode_loop.cc

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace faultline::testbed
