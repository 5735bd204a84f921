#pragma once
/// @file
/// Scoring of episode records, without files or drawing (used by report.cc, tested
/// directly). Labels, predictions, confusion matrices, per-label metrics, top-2 and
/// calibration, as described in report.h, and the diagnosis metrics (ScoreDiagnosis).

#include <array>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "faultline/record/episode_record.h"

namespace faultline::scoring::internal {

/// Class labels, in matrix order.
inline const std::vector<std::string> kClassLabels = {"none",         "vision",   "gripper",
                                                      "localization", "external", "multiple"};
inline const std::string kNone = "none";
inline const std::string kMultiple = "multiple";

/// Probabilities within this of the top one count as tied with it. Posteriors are
/// normalised doubles (rounding ~1e-15 per model) written with round-trip precision, so
/// anything below 1e-9 is numerical noise, and nothing a person reads is that small.
inline constexpr double kTieTolerance = 1e-9;

/// Bins of the expected calibration error and the reliability diagram.
inline constexpr int kCalibrationBins = 10;

struct Candidate {
  std::string model;  ///< "Vision(red_box)", ...
  std::string type;   ///< vision | gripper | localization | external
  double probability = 0.0;  ///< the isolator's score (ranking, threshold)
  double calibrated = 0.0;   ///< the score through the params' probability map (calibration)
};

/// One injected fault of a scored episode, as the diagnosis metrics see it.
struct ScoredFault {
  std::string type;   ///< vision | gripper | localization | external
  std::string model;  ///< its model's name ("Vision(red_box)")
  bool started = false;
  double start_s = 0.0;  ///< simulated time the fault began
  bool manifested = false;
  bool consequence = false;  ///< record::FaultTruth::consequence
};

/// One succeeded or failed episode, reduced to what scoring needs.
struct ScoredEpisode {
  std::string origin;  ///< "episodes.jsonl:12" or "record 3", for messages
  int episode = 0;
  std::set<std::string> truth_models;                    ///< manifested injected faults as model names
  std::map<std::string, std::string> truth_model_types;  ///< model -> type
  bool unmanifested_only = false;                        ///< faults injected, none manifested
  bool detected = false;
  double threshold = 0.0;  ///< the record's isolation threshold
  std::optional<double> onset_to_detection_s;
  std::optional<double> detection_time_s;  ///< simulated time of the detection
  /// Simulated time of the isolators' final answer: the diagnostic look's last tick when the
  /// record has a look step (features with action_index = the number of plan actions), else
  /// the detection's.
  std::optional<double> isolation_time_s;
  std::vector<ScoredFault> faults;         ///< every injected fault, manifested or not
  double wall_time_s = 0.0;
  /// Per isolator, candidates by descending probability (ties in record order); empty
  /// without a detection.
  std::map<std::string, std::vector<Candidate>> ranked;
  /// The same at detection, before the diagnostic look; empty without a look.
  std::map<std::string, std::vector<Candidate>> ranked_at_detection;
};

/// All records, split.
struct ParsedRecords {
  std::vector<ScoredEpisode> scored;
  std::map<std::string, int> excluded_by_status;  ///< invalid | crashed | timeout -> count
  int excluded = 0;
};

/// Reduces `records` (already validated by record::FromJson); origins[i] names record i
/// (empty: "record <i+1>").
ParsedRecords ParseRecords(const std::vector<record::EpisodeRecord>& records, const std::vector<std::string>& origins);

using record::FaultModelName;

struct Label {
  std::string class_label;     ///< one of kClassLabels
  std::string instance_label;  ///< none | multiple | a model name
};

/// Truth: none without a manifested fault; else one class / one model, or multiple.
Label TruthLabel(const ScoredEpisode& episode);

struct Prediction {
  std::set<std::string> models;  ///< the predicted set (empty: none)
  Label label;
  bool from_tie = false;  ///< no candidate passed the threshold and the top was tied
};

/// The prediction rule of report.h: none without a detection; else the candidates at
/// or above `threshold`; if none passes, every model tied with the top probability.
/// One class -> that class, more -> multiple; one model -> it, more -> multiple.
Prediction Predict(const std::vector<Candidate>& ranked, double threshold, bool detected);

/// Rows truth, columns prediction, over `labels`.
struct Confusion {
  std::vector<std::string> labels;
  std::vector<std::vector<int>> counts;       ///< counts[truth][prediction]
  int Index(const std::string& label) const;  ///< throws std::out_of_range
  void Add(const std::string& truth, const std::string& prediction);
  int Total() const;
};

struct LabelMetrics {
  int support = 0;    ///< row sum (truth)
  int predicted = 0;  ///< column sum
  double precision = 0.0, recall = 0.0, f1 = 0.0;
  /// Metrics whose denominator was zero (reported as 0): "precision", "recall", "f1".
  std::vector<std::string> zero_division;
};

struct ConfusionMetrics {
  double accuracy = 0.0;  ///< NaN for an empty matrix
  std::map<std::string, LabelMetrics> per_label;
  /// Mean F1 over labels present in truth or prediction (sklearn's default label set);
  /// NaN if there are none.
  double macro_f1 = 0.0;
  std::vector<std::string> macro_labels;
};

ConfusionMetrics ComputeMetrics(const Confusion& confusion);

/// Top-2 credit of one single-fault episode: 1 if the truth class is among the classes
/// of the two top-ranked models. Ties across the second place are broken at random, so
/// the credit is the probability of a hit under a uniform tie break (the record's model
/// order would otherwise decide). 0 without candidates.
double TopTwoCredit(const std::vector<Candidate>& ranked, const std::string& truth_class);

struct Interval {
  double lower = 0.0, upper = 0.0;  ///< NaN without trials
};

struct CalibrationBin {
  double lower = 0.0, upper = 0.0;
  int count = 0;
  double mean_probability = 0.0;    ///< NaN if empty
  double observed_frequency = 0.0;  ///< NaN if empty
};

struct Calibration {
  int pairs = 0;
  double brier = 0.0;  ///< mean (p - y)^2; NaN without pairs
  double ece = 0.0;    ///< sum_b n_b / N |mean p_b - mean y_b|; NaN without pairs
  std::array<CalibrationBin, kCalibrationBins> bins;
};

/// Pairs (probability, indicator); bin b holds p in [b/10, (b+1)/10), the last bin
/// includes 1 (probabilities are clamped into [0, 1] for binning only).
Calibration ComputeCalibration(const std::vector<std::pair<double, int>>& pairs);

/// Bootstrap resamples of EceInterval.
inline constexpr int kEceResamples = 2000;

/// 95% percentile interval of the ECE by a bootstrap over episodes: kEceResamples resamples of
/// as many episodes as given, drawn with replacement, each episode's pairs together (the
/// candidates of one isolation are not independent draws). The draws come from a fixed seed
/// (platform-independent arithmetic), so a report is the same on every run. NaN without pairs.
Interval EceInterval(const std::vector<std::vector<std::pair<double, int>>>& pairs_by_episode);

struct Quantiles {
  int count = 0;
  double mean = 0.0, median = 0.0, p90 = 0.0;  ///< NaN without values
};

/// Mean, median and 90th percentile (linear interpolation between order statistics at
/// position q (n - 1), numpy's default).
Quantiles ComputeQuantiles(std::vector<double> values);

/// Two-sided exact McNemar p-value for paired classifiers: `b` episodes only the first
/// got right, `c` only the second: min(1, 2 P[Binomial(b + c, 1/2) <= min(b, c)]).
/// 1 when b + c = 0.
double McNemarExactP(int b, int c);

/// Everything scored for one isolator.
struct IsolatorScore {
  std::string name;
  Confusion class_confusion, instance_confusion;
  ConfusionMetrics class_metrics, instance_metrics;
  int single_fault_episodes = 0;
  int single_fault_correct_class = 0, single_fault_correct_instance = 0;
  double top2_credit = 0.0;  ///< sum over single-fault episodes
  int tied_predictions = 0;
  /// Of the calibrated probabilities (record::Candidate::calibrated), and of the scores
  /// themselves (the same without a probability map).
  Calibration calibration, score_calibration;
  Interval ece_95;  ///< EceInterval of the calibrated probabilities' ECE

  /// Per scored episode (in order): class prediction correct?
  std::vector<bool> class_correct;
  /// Per scored episode (in order): the predicted labels, the matrices' columns (the HTML
  /// report lists each cell's episodes from them).
  std::vector<Label> predicted;
};

/// Scores one isolator on all scored episodes. `instance_labels` is the matrix order.
IsolatorScore ScoreIsolator(const std::string& name, const std::vector<ScoredEpisode>& episodes,
                            const std::vector<std::string>& instance_labels);

/// none, every Vision(...) model sorted, Gripper(Robot), Localization(Robot),
/// ExternalEvent, other models sorted, multiple: every model in any truth or candidate list.
std::vector<std::string> InstanceLabels(const std::vector<ScoredEpisode>& episodes);

/// The standard normal quantile of 0.975: the z of a two-sided 95% interval.
inline constexpr double kZ95 = 1.959963984540054;

/// Wilson score interval for a binomial proportion (Wilson 1927; Newcombe 1998's method
/// 3, without continuity correction): the p with |x/n - p| <= z sqrt(p (1 - p) / n),
/// i.e. (x/n + z^2/2n -+ z sqrt(x/n (1 - x/n) / n + z^2/4n^2)) / (1 + z^2/n). Unlike the
/// normal approximation it stays in [0, 1] and is not empty at 0 of n.
Interval WilsonInterval(int successes, int trials, double z = kZ95);

/// How many of some faults the monitor detected.
struct DetectionCount {
  int count = 0;
  int detected = 0;
};

/// Detection of the injected faults of one class (or of all), fault by fault. A fault is
/// detected when its episode raised a failure at or after the fault started (a detection
/// before that is a false alarm, as the DX competitions score it). Manifested faults are
/// consequential (record::FaultTruth::consequence) or latent; unmanifested ones, with or
/// without a consequence, are counted apart.
struct FaultDetection {
  DetectionCount consequential, latent, unmanifested;
  /// Detection time - fault start, over detected manifested faults (consequential and
  /// latent). For an episode with one started fault it equals the record's
  /// latency.onset_to_detection_s, which is measured from the earliest started fault.
  Quantiles time_to_detection_s;
  /// ScoredEpisode::isolation_time_s - fault start, over the same faults.
  Quantiles time_to_isolation_s;
};

/// Class-level isolation of one isolator on episodes with exactly one manifested fault
/// (of one class, or of any).
struct IsolationCount {
  int episodes = 0;  ///< single manifested fault episodes
  int detected = 0;  ///< ... whose fault was detected (FaultDetection's rule)
  int correct = 0;   ///< ... detected, and Predict's class is the fault's class
};

/// Ambiguity group of one isolator: how many models reach the isolation threshold, over
/// detected episodes. Size 0: none reached it (Predict then falls back to the top tie).
struct AmbiguityGroups {
  int episodes = 0;
  double mean = 0.0;                ///< NaN without detected episodes
  std::map<int, int> size_counts;  ///< group size -> episodes
};

/// The diagnostic look's worth to one isolator, on the single-fault episodes whose fault was
/// detected and a look followed: right at detection, and right after the look.
struct LookComparison {
  int episodes = 0;
  int correct_at_detection = 0;
  int correct_after_look = 0;
};

struct IsolatorDiagnosis {
  IsolationCount overall;
  std::map<std::string, IsolationCount> by_class;  ///< every fault class, in kFaultClasses
  AmbiguityGroups ambiguity;
  LookComparison look;
};

/// The fault classes (kClassLabels without none and multiple).
inline const std::vector<std::string> kFaultClasses = {"vision", "gripper", "localization", "external"};

/// Diagnosis metrics as the DX competitions score them (DESIGN.md section 7).
struct DiagnosisScore {
  FaultDetection overall;
  std::map<std::string, FaultDetection> by_class;  ///< every fault class, in kFaultClasses
  int fault_free = 0;           ///< episodes with no injected fault at all
  int fault_free_detected = 0;  ///< ... that raised a failure (false alarms)
  Interval false_alarm_95;      ///< Wilson score interval of fault_free_detected / fault_free
  /// Episodes with injected faults whose failure was raised before any of them started
  /// (or none ever did): false alarms too, as the DX competitions count them, though not
  /// in the rate above.
  int detected_before_fault_start = 0;
  Quantiles wall_time_s;  ///< per scored episode
  std::map<std::string, IsolatorDiagnosis> isolators;  ///< keyed by isolator name
};

/// Scores the diagnosis metrics of `episodes` for `isolators` (the keys of each
/// episode's `ranked`).
DiagnosisScore ScoreDiagnosis(const std::vector<ScoredEpisode>& episodes, const std::vector<std::string>& isolators);

/// Isolation of one isolator on the episodes with two or more manifested faults (truth
/// class or instance `multiple` in the confusion matrices, where any partial answer is
/// simply wrong). Over the *detected* ones (a failure raised at or after one of the
/// manifested faults started, FaultDetection's rule), with the *group* the models at or
/// above the record's threshold (no top-tie fallback: a cause is named only if it passes):
struct MultiFaultCounts {
  int episodes = 0;       ///< two or more manifested faults
  int detected = 0;       ///< ... detected
  int all_classes = 0;    ///< ... every manifested fault's class has a model in the group
  int any_class = 0;      ///< ... at least one has
  int all_instances = 0;  ///< ... every manifested fault's model is in the group
  int any_instance = 0;   ///< ... at least one is
  /// Detected episodes whose failure has two or more possible causes: manifested faults that
  /// started at or before the detection. The isolators name the cause of the detected failure
  /// (exact mode: a model that failed at or before the detected step), and a fault that began
  /// later, during the diagnostic look, cannot have caused it.
  int with_causes = 0;
  int all_cause_classes = 0;    ///< ... every such fault's class has a model in the group
  int all_cause_instances = 0;  ///< ... every such fault's model is in the group
  int started_later = 0;  ///< detected episodes with a manifested fault begun after the detection
};

struct MultiFaultIsolation {
  MultiFaultCounts overall;
  /// By the manifested faults' classes, sorted and joined by '+' ("gripper+vision").
  std::map<std::string, MultiFaultCounts> by_classes;
  AmbiguityGroups ambiguity;  ///< group sizes over the detected episodes
};

/// Scores the episodes of two or more manifested faults for `isolators`.
std::map<std::string, MultiFaultIsolation> ScoreMultiFault(const std::vector<ScoredEpisode>& episodes,
                                                           const std::vector<std::string>& isolators);

/// A proportion of one run against the same proportion of another, independent run (other
/// episodes: unpaired, so McNemar does not apply).
struct ProportionGap {
  int successes_a = 0, trials_a = 0, successes_b = 0, trials_b = 0;
  double rate_a = 0.0, rate_b = 0.0;  ///< NaN without trials
  Interval interval_a, interval_b;    ///< Wilson 95%
  double difference = 0.0;            ///< rate_a - rate_b; NaN if either is undefined
  Interval difference_95;             ///< Newcombe's hybrid score interval; NaN if undefined
  /// The difference interval contains 0: the gap is within sampling noise at the 5% level.
  /// False when undefined.
  bool within_noise = false;
};

/// rate_a - rate_b with a 95% interval by Newcombe (1998)'s method 10, the hybrid score
/// interval built from the two Wilson intervals [l, u]:
///   d - sqrt((p_a - l_a)^2 + (u_b - p_b)^2),  d + sqrt((u_a - p_a)^2 + (p_b - l_b)^2).
/// Why this test rather than "do the two Wilson intervals overlap": non-overlap of two 95%
/// intervals is a test at about the 0.5% level, so overlap would call many real gaps noise;
/// and why not the pooled two-proportion z test: its normal approximation misbehaves near 0
/// and 1, where detection and accuracy rates live, and it gives no interval for the gap.
/// Newcombe's interval keeps close to 95% coverage there (his simulations) and agrees with
/// the Wilson intervals printed beside it.
ProportionGap CompareProportions(int successes_a, int trials_a, int successes_b, int trials_b);

/// One isolator's headline gap between two runs: class isolation of single manifested
/// faults, given detection and end to end (IsolatorDiagnosis::overall).
struct IsolatorGap {
  ProportionGap given_detection, end_to_end;
};

/// Run a against run b, both scored by ScoreDiagnosis with the same code.
struct RunComparison {
  /// Manifested faults (consequential and latent) detected, fault by fault; shared by
  /// the isolators (one monitor detects for all of them).
  ProportionGap detection;
  ProportionGap false_alarms;  ///< episodes without any injected fault that raised a failure
  std::map<std::string, IsolatorGap> isolators;  ///< the isolators present in both
};

RunComparison CompareRuns(const DiagnosisScore& a, const DiagnosisScore& b);

}  // namespace faultline::scoring::internal
