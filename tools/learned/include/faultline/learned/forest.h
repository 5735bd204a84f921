#pragma once
/// @file
/// The learned baseline isolator `forest` (issue 13): a discriminative classifier (a
/// random forest, OpenCV's ml::RTrees, private to this library) from the symbols an
/// episode record's models saw to the class of the fault that caused the detected failure.
/// It is the bar a generative isolator must clear. `faultline calibrate` trains it beside
/// the HHMM parameters; the episode loop runs it at detection and after the diagnostic
/// look; `faultline reisolate` re-isolates stored records with it.
///
/// Feature vector (FeatureVector; every entry in [0, 1], FeatureNames names them). For
/// each failure type t in FailureType order (vision, gripper, localization, external),
/// for each window w in the order
///   all     every tick of the steps passed in (the related ticks so far: a step lists only
///           the models related to it, so a type's ticks are the ticks its models were
///           related; after the look the look's ticks are included),
///   failed  the ticks of the step whose action_index is the detection's (the failed action),
///   look    the ticks of the diagnostic look's step (action_index = plan size), when the
///           steps passed in hold one; else every entry of this window is 0,
/// and for each symbol s of t's alphabet (isolation/features.h, in enum order), the
/// frequency of s among the ticks of all instances of type t in w (pooled: two Vision(o)
/// instances over 10 ticks are 20 ticks); 0 when t has no tick in w. 18 symbols x 3
/// windows = 54 entries. Then a one-hot of the failed action's name (the part of
/// detection.action before '(', over FeatureLayout::actions; all 0 for a name not in it),
/// then a one-hot of detection.check over FeatureLayout::checks.
///
/// Output (Isolate): a candidate for every model of the failed action's step (the models
/// related to it), probability = the fraction of the trees voting for its type. Several
/// related Vision(o) instances: the whole vision fraction goes to the one whose symbols over
/// the failed action and the look are least often `detected` (the object the camera lost),
/// first by name on a tie; the others get 0 (the forest sees pooled frequencies and cannot
/// tell the objects apart; giving the class to the least-seen object is what the symbols
/// suggest). onset_action = the failed action's index for a candidate with a positive
/// probability (the forest does not estimate onsets), null otherwise. Ranked by probability,
/// ties by model name. calibrated = probability: the forest gets no probability map, since
/// its votes on the very episodes it was trained on are overconfident (a map fitted on them
/// would need out-of-bag votes, which OpenCV's RTrees does not expose per sample).

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "faultline/isolation/features.h"
#include "faultline/record/episode_record.h"

namespace faultline::learned {

/// The monitor's checks (record::Detection::check), the order of their one-hot.
inline const std::vector<std::string> kDetectionChecks = {"effect", "pose", "held", "grip", "still", "seen"};

/// The vocabulary the feature vector's one-hot entries use; saved with the forest.
struct FeatureLayout {
  std::vector<std::string> actions;  ///< relation-table action names, e.g. "pick-up"
  std::vector<std::string> checks = kDetectionChecks;

  /// 54 symbol frequencies + actions + checks.
  int size() const;
  bool operator==(const FeatureLayout&) const = default;
};

/// Number of symbol-frequency entries (18 symbols x 3 windows).
int NumFrequencyEntries();

/// One name per entry, e.g. "vision.failed.detected", "action=pick-up", "check=grip".
std::vector<std::string> FeatureNames(const FeatureLayout& layout);

/// The layout for a relation table's action names (sorted, as the params file's map).
FeatureLayout LayoutForActions(std::vector<std::string> actions);

/// The feature vector of the file comment. `features` are the steps so far (in-loop: the
/// record's features at that moment), `plan` the plan's action texts (its size is the
/// look's action_index). Throws InputError naming the model for an unknown model name or a
/// symbol outside the model's alphabet.
std::vector<float> FeatureVector(const FeatureLayout& layout, const std::vector<record::ActionFeatures>& features,
                                 const std::vector<std::string>& plan, const record::Detection& detection);

/// Training hyper-parameters (fixed; see ForestParams() defaults).
struct ForestParams {
  int trees = 300;            ///< forest size (the offline analysis' 300)
  int max_depth = 12;         ///< deep enough to separate 72 features over a few hundred samples
  int min_sample_count = 2;   ///< a leaf may hold 2 samples: little data, let trees grow
  int active_var_count = 0;   ///< features tried per split; 0 = sqrt(size) (Breiman's default)
  std::uint64_t seed = 13;    ///< cv::RNG state seeded before training
};

/// Labelled examples: x[i] a feature vector of the layout, label[i] a FailureType.
struct TrainingSet {
  std::vector<std::vector<float>> x;
  std::vector<isolation::FailureType> label;
};

/// The label of an episode record as a training example: the class of its one manifested
/// fault when it had exactly one and raised a detection; nullopt otherwise.
std::optional<isolation::FailureType> TrainingLabel(const record::EpisodeRecord& record);

/// Features of `record` at the end of its isolation (every step, the look's included),
/// as the in-loop forest sees them after the look. Requires a detection; throws InputError
/// for features of an older alphabet (record::RequireCurrentFeatures).
std::vector<float> RecordFeatureVector(const FeatureLayout& layout, const record::EpisodeRecord& record);

/// A trained forest with its layout; movable, not copyable.
class Forest {
 public:
  /// Trains on `set` (at least two classes present; throws std::invalid_argument otherwise
  /// or for vectors of the wrong size). Deterministic for equal arguments.
  static Forest Train(const FeatureLayout& layout, const TrainingSet& set, const ForestParams& params = {});
  /// Reads a file written by Save. Throws InputError naming `path` when it is missing,
  /// unreadable, not a forest file or inconsistent (layout size against the trees).
  static Forest Load(const std::string& path);

  Forest(Forest&&) noexcept;
  Forest& operator=(Forest&&) noexcept;
  ~Forest();

  /// The forest as text (OpenCV FileStorage YAML): `header` lines as comments, the sample
  /// count per class, the layout and the trees.
  std::string Serialize(const std::string& header) const;
  /// Serialize, written atomically (common::WriteFileAtomic).
  void Save(const std::string& path, const std::string& header) const;

  /// Fraction of the trees voting for each class, indexed by FailureType.
  std::array<double, isolation::kNumFailureTypes> Votes(const std::vector<float>& x) const;
  /// The most voted class (lowest FailureType on a tie).
  isolation::FailureType Classify(const std::vector<float>& x) const;

  /// The ranked candidate list of the file comment for the steps so far.
  std::vector<record::Candidate> Isolate(const std::vector<record::ActionFeatures>& features,
                                         const std::vector<std::string>& plan,
                                         const record::Detection& detection) const;

  const FeatureLayout& layout() const { return layout_; }
  /// Training examples per class, indexed by FailureType.
  const std::array<int, isolation::kNumFailureTypes>& samples() const { return samples_; }

 private:
  struct Model;  // the cv::ml::RTrees
  Forest(FeatureLayout layout, std::array<int, isolation::kNumFailureTypes> samples, std::unique_ptr<Model> model);
  FeatureLayout layout_;
  std::array<int, isolation::kNumFailureTypes> samples_{};
  std::unique_ptr<Model> model_;
};

/// Where the forest of a parameter file lives: beside it, the extension replaced by
/// ".forest.yml" ("params/default.yaml" -> "params/default.forest.yml"). The HHMM
/// parameter file's strict reader (isolation/yaml) admits no key to point at it.
std::string ForestPathFor(const std::string& params_path);

/// The forest beside `params_path` (ForestPathFor), or nullopt when there is no such file.
/// Throws InputError when the file exists but cannot be read as a forest, or when its name
/// cannot be looked up (longer than the system allows).
std::optional<Forest> LoadForestBeside(const std::string& params_path);

/// What TrainFromRecords made.
struct TrainingRun {
  std::optional<Forest> forest;  ///< nullopt: fewer than two classes among the examples
  std::array<int, isolation::kNumFailureTypes> samples{};  ///< examples per class
  int episodes = 0;    ///< scored records seen
  std::string header;  ///< the forest file's header comment: sources, parameters, samples
};

/// Trains on every record with a TrainingLabel (scored records only), in the order of their
/// episode index (ties: the order given), so the forest is the same whatever order the
/// records were written in.
TrainingRun TrainFromRecords(const std::vector<record::EpisodeRecord>& records, const FeatureLayout& layout,
                             const ForestParams& params = {});

/// Sets record->isolation's `forest` lists from the record's features: after the look (all
/// steps) and, when the record has a look, at detection (the steps without it). A record
/// without a detection is left as it is.
void AddForestIsolation(const Forest& forest, record::EpisodeRecord* record);

}  // namespace faultline::learned
