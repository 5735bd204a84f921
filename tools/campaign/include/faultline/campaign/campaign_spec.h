#pragma once
/// @file
/// Campaign files and the derivation of each episode's specification (DESIGN.md
/// sections 6 and 8). A campaign is read strictly (unknown keys, wrong types and
/// impossible values are faultline::yaml::YamlError naming file:line:col and the key).
///
/// Format (paths relative to the campaign file; angles in degrees as the keys say):
///   name: default                       # required
///   master_seed: 20261214               # required, unsigned 64-bit integer
///   episodes: 240                       # required, >= 1 (`--episodes` overrides)
///   timeout_s: 300                      # required: wall-clock limit per episode
///   params: ../params/default.yaml      # required: isolator parameter file
///   control: perceived                  # optional: replaces every scenario's `control`
///                                       #   (perceived | oracle; `--control` overrides)
///   diagnostic_look: false              # optional: replaces every scenario's monitor.look
///                                       #   (the look after a detection; on by default)
///   scenarios:                          # required, at least one with weight > 0
///     - {path: ../transport.yaml, weight: 2}   # weight >= 0, default 1
///     - ../table.yaml                          # same as {path: ..., weight: 1}
///   randomisation:                      # required
///     jitter: {position_m: 0.03, yaw_deg: 10}  # optional: replaces every scenario's jitter
///     multiple_probability: 0.0         # optional: P(a second fault of another class)
///     faults:                           # required; keys none, vision, gripper,
///       none: {weight: 1}               #   localization, external (each optional)
///       vision:
///         weight: 1                     # >= 0; the class is drawn by these weights
///         modes: [degrade, misidentify, flicker]   # drawn uniformly (feasible ones)
///         onset: {actions: [move-to-obj, pick-up], time_s: [0.0, 1.5]}
///                                       # action index drawn uniformly among the plan's
///                                       # actions of these names (all when absent);
///                                       # time after that action's start, uniform
///         intensity: [0.7, 1.0]         # uniform; or per mode {degrade: [..], flicker: [..]}
///         persistent: 0.8               # probability that the fault is persistent
///         duration_s: [1.0, 3.0]        # intermittent duration, uniform
///       localization: {..., direction_deg: [0, 360], yaw_deg: [-10, 10]}
///       external: {..., distance_m: [0.2, 0.4]}   # offset length; direction uniform
/// Every range is [lo, hi] with lo <= hi; a scalar x means [x, x].
///
/// Episode k's specification is a pure function of (master_seed, k): see EpisodeRng
/// and DeriveEpisode for the exact stream and the order of the draws. No std::
/// distribution is used (their output differs between standard libraries).
/// Scenarios of a campaign must have `faults: []`: the campaign draws the faults.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "faultline/isolation/params.h"
#include "faultline/sim/world_config.h"
#include "faultline/testbed/scenario_loader.h"

namespace faultline::campaign {

/// The finaliser of SplitMix64 (Steele, Lea & Flood 2014, constants of Vigna's
/// reference splitmix64.c): a bijective 64-bit mix.
std::uint64_t Mix64(std::uint64_t x);

/// One SplitMix64 step: *state += 0x9E3779B97F4A7C15, returns Mix64(*state). From
/// state 1234567 the outputs are 6457827717110365317, 3203168211198807973, ...
std::uint64_t SplitMix64Next(std::uint64_t* state);

/// Episode k's random stream: SplitMix64Next from the state
///   Mix64(master_seed) ^ Mix64(k + 0x9E3779B97F4A7C15).
class EpisodeRng {
 public:
  EpisodeRng(std::uint64_t master_seed, std::uint64_t k);
  std::uint64_t Next();
  /// (Next() >> 11) * 2^-53: uniform in [0, 1) on 53 bits.
  double Uniform01();
  /// lo + (hi - lo) * Uniform01(); exactly lo when lo == hi.
  double Uniform(double lo, double hi);
  /// floor(Next() * n / 2^64) (Lemire's multiply-shift), in [0, n); n >= 1.
  int Index(int n);
  /// Index i with probability w[i] / sum(w) (cumulative sums, first i whose sum
  /// exceeds Uniform01() * total); at least one weight must be > 0.
  int Weighted(const std::vector<double>& weights);
  bool Bernoulli(double p) { return Uniform01() < p; }

 private:
  std::uint64_t state_;
};

struct Range {
  double lo = 0.0;
  double hi = 0.0;
};

/// Randomisation of one fault class.
struct FaultClassConfig {
  sim::FaultType type = sim::FaultType::kVision;
  double weight = 0.0;
  std::vector<std::string> modes;
  std::vector<std::string> onset_actions;  ///< action names; empty: every action
  Range onset_time_s{0.0, 0.0};
  std::map<std::string, Range> intensity;  ///< per mode (every listed mode has one)
  double persistent_probability = 1.0;
  Range duration_s{1.0, 1.0};
  Range direction_deg{0.0, 360.0};  ///< localization
  Range yaw_deg{-10.0, 10.0};       ///< localization jump
  Range distance_m{0.2, 0.4};       ///< external move/remove offset length
};

struct CampaignScenario {
  std::string path;           ///< as written in the campaign file
  std::string resolved_path;  ///< absolute
  std::string content_hash;   ///< Fnv1a64Hex of the file's bytes
  double weight = 1.0;
  testbed::Scenario scenario;
};

struct Campaign {
  std::string name;
  std::string source;  ///< the campaign file as given
  std::uint64_t master_seed = 0;
  int episodes = 0;
  double timeout_s = 0.0;
  std::string params_path;  ///< as written
  std::string params_resolved_path;
  std::string params_hash;  ///< of the params file and, when there is one, its forest file
  isolation::IsolatorParams params;
  std::vector<CampaignScenario> scenarios;
  std::optional<sim::JitterParams> jitter;  ///< replaces every scenario's jitter
  std::optional<testbed::ControlMode> control;  ///< replaces every scenario's control mode
  std::optional<bool> diagnostic_look;  ///< replaces every scenario's monitor.look
  double none_weight = 0.0;
  /// Always four entries, in FaultType order (vision, gripper, localization, external).
  std::vector<FaultClassConfig> classes;
  double multiple_probability = 0.0;
};

/// Everything episode k runs with.
struct EpisodeSpec {
  int index = 0;
  std::uint64_t seed = 0;  ///< the episode seed handed to EpisodeRunner::Run
  int scenario = 0;        ///< index into Campaign::scenarios
  sim::JitterParams jitter;
  std::vector<sim::FaultSpec> faults;
};

/// Reads and validates the campaign, its scenarios and its parameter file. Throws
/// faultline::yaml::YamlError naming file:line:col and the key.
Campaign LoadCampaign(const std::string& path);
Campaign LoadCampaignFromString(const std::string& text, const std::string& source_name,
                                const std::string& base_dir);

/// Episode k's specification. Draws, in this order, from EpisodeRng(master_seed, k):
///  1. seed = Next();  2. scenario = Weighted(scenario weights);
///  3. class = Weighted([none, vision, gripper, localization, external]);
///  4. unless none, one fault of that class (DrawFault below);
///  5. unless none and when multiple_probability > 0: Bernoulli(multiple_probability),
///     and if true a second class Weighted over the other fault classes and its fault.
/// A fault draws exactly eight values, always, in this order: mode = Index(feasible
/// modes), target = Index(objects), other = Index(objects - 1) (misidentify's
/// colour source, skipping the target), onset action = Index(allowed actions),
/// onset time, intensity, persistent = Bernoulli, duration; then the class's
/// extras: localization direction and yaw, external direction and distance.
EpisodeSpec DeriveEpisode(const Campaign& campaign, int k);

/// The campaign's scenario with the episode's jitter and faults (and the campaign's
/// control mode, when it sets one).
testbed::Scenario EpisodeScenario(const Campaign& campaign, const EpisodeSpec& spec);

/// {episode, seed, scenario, jitter: {position_m, yaw_deg}, faults: [{type, mode,
/// target, as, onset_action, onset_time_s, persistent, duration_s, intensity,
/// direction_deg, yaw_deg, offset_m}]} (object names, not indices).
nlohmann::json SpecJson(const Campaign& campaign, const EpisodeSpec& spec);

/// The resolved campaign (every default filled in, file hashes), as written to
/// campaign.json. Independent of the campaign file's own path.
nlohmann::json ResolvedJson(const Campaign& campaign);

/// FNV-1a 64-bit hash of `bytes` as 16 lower-case hex digits.
std::string Fnv1a64Hex(const std::string& bytes);

}  // namespace faultline::campaign
