#pragma once
/// @file
/// The episode record (DESIGN.md section 7): one JSON line per episode, typed. Every
/// writer builds an EpisodeRecord and every reader (scoring, calibration, merge, resume,
/// the summary printer, the regression tests) goes through FromJson, never through raw
/// JSON.
///
/// Schema versions (the `schema` key; records without it are schema 1):
///   1  (faultline 0.1.0 until 2026-12-16) latency held `onset_to_isolation_s`, always equal
///      to `onset_to_detection_s` (isolation ran at the detecting tick); campaign records of
///      crashed and timeout episodes carried the planned faults' `as`, `direction_deg`,
///      `yaw_deg`, `offset_m` and a null `start_s`. Read: the duplicate latency is dropped,
///      the planned-fault details are dropped, a null start_s reads as 0 (never started).
///   2  without `control`; read as "oracle" (before closed-loop control).
///   3  `control`; faults without `consequence` and `consequence_action`, which are derived
///      on reading (FillConsequences), as for schemas 1 and 2.
///   4  without `isolation.at_detection`; read as no diagnostic look.
///   5  without the optional `forest` lists; read as without the learned baseline.
///   6  without the optional `profile`; read as unprofiled.
///   7  faults without `manifested_s`; read as unknown (nullopt).
///   8  the Gripper features without closed_empty: read as they are, but calibration and
///      re-isolation refuse their features (RequireCurrentFeatures).
///   9  this layout. A record of a later schema is refused with a message saying so.
///
/// Layout (schema 9), units in the key names:
///   schema, version (software), scenario, source (scenario file), control, episode, seed,
///   status: succeeded | failed | invalid   (campaigns add crashed | timeout)
///   invalid_reason,
///   faults: [{type, target (object name or "robot"), mode, onset_action, onset_time_s,
///             persistent, duration_s, intensity, started, start_s, manifested,
///             manifested_s (null | s: set when manifested, null if unknown), consequence,
///             consequence_action (null | index into actions)}],
///   actions: [{action, status (the monitor's verdict), truth (ground-truth outcome),
///              start_s, end_s, reason}]  (an action never run has action, status, truth),
///   detection: null | {action_index, action, time_s, reason, check, object (null | name;
///              schema 13 on)},
///   isolation: null | {threshold, exact: [...], paper: [...], flat: [...],
///                      relation_only: [...], forest (optional): [...],
///                      at_detection: null | {exact: [...], ..., forest (optional)}},
///              each list every model {model, type, target, probability (the
///              isolator's score), calibrated (the score through the params' probability
///              map), onset_action (null if none)}, ranked by probability; at_detection holds the isolators'
///              lists at detection when a diagnostic look followed (the lists above are
///              after it); `forest` (learned::Forest) is there iff the parameters had a
///              forest file,
///   latency: {onset_to_detection_s: null | s},
///   objects: final ground-truth poses [{name, p_W, q_WO (w, x, y, z)}],
///   features: [{action_index, times: [tick times], models: {model name: one digit per
///             tick, the model's feature symbol}}] (the diagnostic look's step has
///             action_index = the number of plan actions),
///   sim_time_s, wall_time_s, ticks,
///   worker (campaigns only): {pid, episode_in_worker, rss_kb},
///   profile (optional, `--profile` only): {wall_s, cpu_s, stages: [{stage, wall_s, cpu_s,
///            calls}]} (EpisodeProfile).

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "faultline/isolation/features.h"

namespace faultline::record {

/// The schema this build writes.
/// 3: `control` (where the controllers took their targets from); records of schema 1
/// and 2 predate closed-loop control and read as "oracle".
/// 4: each fault's `consequence` and `consequence_action` (FillConsequences); records of
/// schema 1 to 3 get them derived from their actions on reading.
/// 5: `isolation.at_detection` (the diagnostic look); earlier records read without it.
/// 6: the optional `forest` lists (the learned baseline, issue 13); earlier records read
/// without them.
/// 7: the optional `profile` (where the episode's time went, issue 14).
/// 8: each fault's `manifested_s` (when it first manifested; vision manifestation is
/// measured on the labelled pixels perception consumes, issue 12).
/// 9: the Gripper features' symbol 4, closed_empty (the finger encoders); in earlier
/// records `empty` (3) stands for both an empty hand closed shut and one that did not
/// close.
/// 10: the Gripper features' symbol 5, off_command (open fingers off the opening they are
/// held at); in earlier records such ticks are `idle` (0), a no-evidence symbol, so their
/// features still calibrate and re-isolate, without that evidence.
/// 11: Localization's common_shift and ExternalEvent's all_shifted take the references seen
/// as displaced by one rigid motion of the plane (a shift and a turn), not by one offset; in
/// earlier records references displaced by a turn read partial_shift and displaced. Their
/// features still calibrate and re-isolate, with those ticks as they were read.
/// 12: each candidate's `calibrated` probability (isolation::ProbabilityMap); earlier
/// records read with calibrated = probability.
/// 13: the detection's `object`, the object its check named (its Vision model is related to
/// the detected action, isolation::ObserveDetection); earlier records read with none.
inline constexpr int kEpisodeSchema = 13;
/// The first schema whose features use this build's symbol alphabets.
inline constexpr int kFeatureAlphabetSchema = 9;

/// An injected fault as ground truth (never seen by the monitor or the isolator).
struct FaultTruth {
  std::string type;    ///< vision | gripper | localization | external
  std::string target;  ///< object name, or "robot"
  std::string mode;
  int onset_action = 0;
  double onset_time_s = 0.0;
  bool persistent = true;
  double duration_s = 0.0;
  double intensity = 0.0;
  bool started = false;
  double start_s = 0.0;  ///< simulated time the fault began (0 if never started)
  bool manifested = false;
  /// Whether the fault had a consequence: an action that ran, at or after onset_action,
  /// failed by the ground truth, and the fault had started (FillConsequences).
  bool consequence = false;
  /// The first such action (index into EpisodeRecord::actions); set iff `consequence`.
  std::optional<int> consequence_action = std::nullopt;
  /// Simulated time the fault first manifested: set when `manifested` (schema 8 on; null in
  /// records of earlier schemas and in those converted from them: unknown).
  std::optional<double> manifested_s = std::nullopt;

  bool operator==(const FaultTruth&) const = default;
};

/// One plan step: the monitor's verdict beside the ground truth.
struct ActionOutcome {
  std::string action;  ///< "pick-up(red_box)"
  std::string status;  ///< monitor: success | failure | inExecution | invalid | not_run
  std::string truth;   ///< ground truth: success | failure | inExecution | not_run
  bool ran = false;    ///< false: never started (start_s, end_s and reason absent)
  double start_s = 0.0;
  double end_s = 0.0;
  std::string reason;  ///< the controller's ground-truth reason

  bool operator==(const ActionOutcome&) const = default;
};

struct Detection {
  int action_index = 0;
  std::string action;
  double time_s = 0.0;
  std::string reason;  ///< what the monitor saw, for a person
  /// Which check fired: "effect" (the action's expected effects at its end), "pose" (the
  /// reference markers against the believed pose, at the end or while running) or a
  /// per-tick invariant of the running action, "held", "grip", "still" or "seen"
  /// (testbed::Monitor).
  /// Records before schema 4 read as "effect".
  std::string check = "effect";
  /// The object the check named (`still`, `seen`: the monitor watches every object in view),
  /// empty for none. Records before schema 13 read as none.
  std::string object;

  bool operator==(const Detection&) const = default;
};

/// One model's isolation result.
struct Candidate {
  std::string model;   ///< "Vision(red_box)", "Gripper(Robot)", ...
  std::string type;    ///< vision | gripper | localization | external
  std::string target;  ///< object name, or "robot"
  double probability = 0.0;  ///< the isolator's score: its ranking and threshold read it
  double calibrated = 0.0;   ///< the score as a frequency (the params' probability map)
  std::optional<int> onset_action;  ///< first failure-labelled related action

  bool operator==(const Candidate&) const = default;
};

/// The isolators every record holds, in report order.
inline const std::vector<std::string> kIsolatorNames = {"exact", "paper", "flat", "relation_only"};
/// The learned baseline (learned::Forest): in a record's isolation lists only when the
/// parameters came with a forest file (schema 6 on).
inline constexpr const char* kForestIsolator = "forest";

struct Isolation {
  double threshold = 0.0;
  /// Per isolator (exact, paper, flat, relation_only, and forest when there is one), every
  /// model ranked by probability;
  /// after the diagnostic look when there was one.
  std::map<std::string, std::vector<Candidate>> isolators;
  /// With a diagnostic look: the same at detection, before the look's evidence; else empty.
  std::map<std::string, std::vector<Candidate>> at_detection;

  bool operator==(const Isolation&) const = default;
};

struct ObjectPose {
  std::string name;
  std::array<double, 3> p_W{};
  std::array<double, 4> q_WO{1.0, 0.0, 0.0, 0.0};  ///< w, x, y, z

  bool operator==(const ObjectPose&) const = default;
};

/// The symbols each active model saw during one action (what `calibrate` counts).
struct ActionFeatures {
  int action_index = 0;
  std::vector<double> times_s;
  /// Model name -> one digit per tick, the model's feature symbol.
  std::map<std::string, std::string> models;

  bool operator==(const ActionFeatures&) const = default;
};

/// The campaign worker that ran the episode (depends on the pool, like wall_time_s).
struct WorkerInfo {
  long pid = 0;
  int episode_in_worker = 0;
  long rss_kb = 0;

  bool operator==(const WorkerInfo&) const = default;
};

/// Time spent in one stage of the episode loop (`--profile`), summed over its calls.
struct ProfileStage {
  std::string stage;
  double wall_s = 0.0;
  double cpu_s = 0.0;  ///< CPU time of the process running the episode (all its threads)
  long calls = 0;

  bool operator==(const ProfileStage&) const = default;
};

/// Where an episode's time went: the stages in loop order, and the whole episode (which
/// also holds what no stage covers). Depends on the machine, like wall_time_s.
struct EpisodeProfile {
  double wall_s = 0.0;
  double cpu_s = 0.0;
  std::vector<ProfileStage> stages;

  bool operator==(const EpisodeProfile&) const = default;
};

/// Episode statuses: scored ones and the ones only counted.
inline constexpr const char* kSucceeded = "succeeded";
inline constexpr const char* kFailed = "failed";
inline constexpr const char* kInvalid = "invalid";
inline constexpr const char* kCrashed = "crashed";
inline constexpr const char* kTimeout = "timeout";

struct EpisodeRecord {
  int schema = kEpisodeSchema;  ///< the schema it was read from (ToJson writes kEpisodeSchema)
  std::string version;  ///< software version that wrote it
  std::string scenario;
  std::string source;
  std::string control = "perceived";  ///< "perceived" or "oracle" (testbed::ControlMode)
  int episode = 0;
  std::uint64_t seed = 0;
  std::string status;  ///< kSucceeded, kFailed, kInvalid, kCrashed or kTimeout
  std::string invalid_reason;
  std::vector<FaultTruth> faults;
  std::vector<ActionOutcome> actions;
  std::optional<Detection> detection;
  std::optional<Isolation> isolation;
  std::optional<double> onset_to_detection_s;  ///< null without a started fault or a detection
  std::vector<ObjectPose> objects;
  std::vector<ActionFeatures> features;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  int ticks = 0;
  std::optional<WorkerInfo> worker;
  std::optional<EpisodeProfile> profile;

  /// Succeeded or failed: the episodes that are scored.
  bool scored() const { return status == kSucceeded || status == kFailed; }

  bool operator==(const EpisodeRecord&) const = default;
};

/// The record as JSON, schema kEpisodeSchema (also for a record read from an older
/// schema: FromJson has filled what that schema lacked).
nlohmann::json ToJson(const EpisodeRecord& record);

/// Sets every fault's `consequence` and `consequence_action` from the record's actions
/// (the one definition, DESIGN.md section 5): a fault that `started` had a consequence
/// when some action with index >= its onset_action ran and has ground-truth outcome
/// "failure" (it failed while or after the fault acted); consequence_action is the first
/// such action's index. A fault that never started has none. Whether the fault
/// manifested does not enter: a consequence without manifestation is possible (the
/// action failed for another reason) and is for the reader to treat as it sees fit.
void FillConsequences(EpisodeRecord* record);

/// Reads a record of schema 1 to 11. Strict: unknown keys, missing keys, wrong types,
/// non-finite numbers and unknown statuses throw InputError naming `where` (e.g.
/// "runs/x/episodes.jsonl:12") and the key path; a later schema is refused. Schema 4:
/// a fault's consequence_action must index an action, be set iff consequence is true,
/// and agree with FillConsequences over the record's actions. Schemas 1 to 3: both are
/// derived with FillConsequences.
EpisodeRecord FromJson(const nlohmann::json& json, const std::string& where);

/// Throws InputError naming `where` when `record` holds features written with older symbol
/// alphabets (schema < kFeatureAlphabetSchema): calibrating or re-isolating from them would
/// read their Gripper `empty` as "did not close" where it may have been "closed on nothing".
/// Every consumer of features (calibration, re-isolation, the forest's training) calls it.
void RequireCurrentFeatures(const EpisodeRecord& record, const std::string& where);

/// Parses one JSON line and reads it (FromJson). Throws InputError naming `where`.
EpisodeRecord ParseRecordLine(const std::string& line, const std::string& where);

/// Reads a JSON Lines file of records (blank lines skipped); `lines`, when given, receives
/// each record's line number. Throws InputError naming path:line, or when the file is
/// missing or not a regular file.
std::vector<EpisodeRecord> ReadRecordsFile(const std::string& path, std::vector<int>* lines = nullptr);

/// The record files of `inputs`: a folder stands for its episodes*.jsonl files (sorted;
/// none is an error), a file for itself. Throws InputError for a missing input.
std::vector<std::string> RecordInputFiles(const std::vector<std::string>& inputs);

/// Model name of an injected fault: Vision(<target>), Gripper(Robot),
/// Localization(Robot), ExternalEvent. Throws std::invalid_argument for an unknown type.
std::string FaultModelName(const std::string& type, const std::string& target);

/// The model type of a model name ("Vision(red_box)" -> kVision, "ExternalEvent" ->
/// kExternal); nullopt for a name of none of the four types.
std::optional<isolation::FailureType> ModelFailureType(const std::string& model);

}  // namespace faultline::record
