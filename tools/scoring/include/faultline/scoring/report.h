#pragma once
/// @file
/// Scoring a campaign (DESIGN.md section 7): `faultline report DIR` reads
/// DIR/episodes.jsonl (record::EpisodeRecord) and writes, each atomically
/// (common::WriteFileAtomic: temporary file, fsync, rename), into DIR:
///   confusion_<isolator>_<class|instance>.csv and .png  (rows truth, columns prediction)
///   reliability_<isolator>.png, metrics.json, report.html, report.md
///   timelines/episode_<K>.png  (with parameters; see report.html below)
/// for the isolators exact, paper, flat and relation_only, and the learned baseline forest
/// when the records hold its lists (report.md then says whether the best generative
/// isolator clears it; without them it says the forest is absent).
///
/// Truth of an episode: its manifested injected faults (unmanifested ones count as none).
/// Prediction: none without a detection; else the candidates at or above the record's
/// threshold, or, if none passes, every model tied with the top probability. For truth
/// and prediction alike, the class label is `multiple` when the models span two or more
/// classes and the instance label is `multiple` when there are two or more models (two
/// Vision faults on different objects: class vision, instance multiple). A top
/// probability tied across classes is therefore `multiple`: the isolator could not
/// discriminate. Succeeded and failed episodes are scored; invalid, crashed and timeout
/// ones are counted only.
///
/// metrics.json's `diagnosis` and report.md's Diagnosis section hold the DX-competition
/// metrics of internal::ScoreDiagnosis (fault by fault: consequential, latent and
/// unmanifested detection, false alarms on episodes without any injected fault with a
/// Wilson interval, isolation given detection and end to end, ambiguity groups, times);
/// the per-isolator keys above keep their meaning ("fault-free" there: no manifested fault).
///
/// metrics.json's `multi_fault` and report.md's "Two or more manifested faults" section
/// (only when there are such episodes) hold internal::ScoreMultiFault: whether each
/// isolator names every (at least one) manifested fault's class and instance at or above
/// the threshold, with the ambiguity group size; and apart, over the episodes with two or
/// more causes (manifested faults begun at or before the detection), whether it names every
/// cause.
///
/// With the parameters (`--params`, and always in a campaign's own report), metrics.json's
/// `evidence` and report.md's "Evidence in the symbols" section hold internal::ScoreEvidence:
/// for each manifested fault of a detected episode, whether its own model saw a symbol that
/// favours failure since the fault began (faultline/scoring/evidence.h says why that bounds
/// what the symbols can name), by class, for one-fault episodes and the others, and how many
/// episodes of two or more faults had every fault seen. Without the parameters it is null.
///
/// With a run to compare with (`faultline report DIR --compare OTHER`, the hold-out gap of
/// issue 13), OTHER's episodes.jsonl is re-scored by this code (its metrics.json is not
/// read: it may be from older code) and metrics.json's `comparison` and report.md's
/// "Comparison" section give, for both runs and their difference, detection and false
/// alarms, and per isolator the class isolation given detection and end to end, with 95%
/// intervals (internal::CompareProportions). Nothing is written into OTHER.
///
/// report.html is one self-contained page (inline CSS, no script, no network reference)
/// showing what report.md scored: the headline numbers and verdict, every confusion matrix
/// (class and instance level, per isolator) as a table whose non-empty cells link to the
/// list of their episodes, and every scored episode: scenario, seed, injected truth,
/// detection, each isolator's candidates and the command that replays it with a video
/// (`faultline replay DIR --episode K --video episode_K.mp4`). Its images are the PNG
/// files beside it. Given the isolator parameters the campaign ran with, each misclassified
/// episode (detected, and `exact` names another class than the truth), the first
/// internal::kMaxTimelines of them by record order, gets its belief timeline
/// (scoring/timeline.h) as timelines/episode_<K>.png; one whose features the parameters
/// do not reproduce (not the ones it ran with) gets a sentence saying so instead.
///
/// A verdict needs something to judge: on a campaign without a manifested fault the report
/// names no best isolator (ReportSummary::best_isolator empty, metrics.json null).

#include <map>
#include <string>
#include <vector>

#include <ostream>

#include "faultline/isolation/params.h"
#include "faultline/record/episode_record.h"

namespace faultline::scoring {

/// The four isolators of an episode record's `isolation`, in report order.
inline const std::vector<std::string>& kReportIsolators = record::kIsolatorNames;

/// Headline numbers of one isolator (all rates in [0, 1]; NaN where undefined, e.g.
/// no fault-free episodes for the false-alarm rate).
struct IsolatorSummary {
  double accuracy = 0.0;               ///< class level, over all scored episodes
  double single_fault_accuracy = 0.0;  ///< class level, episodes with exactly one manifested fault
  double macro_f1 = 0.0;               ///< class level, over the labels present in truth or prediction
  double detection_rate = 0.0;         ///< detected / episodes with a manifested fault
  double false_alarm_rate = 0.0;       ///< detections / fault-free episodes
  double top2_accuracy = 0.0;          ///< single manifested fault episodes
  double brier = 0.0;                  ///< over (probability, is-manifested-fault) pairs
  double ece = 0.0;                    ///< 10 equal-width bins, count-weighted
};

/// What WriteReport scored, for a caller's one-line summary.
struct ReportSummary {
  int records = 0;   ///< records read
  int scored = 0;    ///< succeeded or failed episodes
  int excluded = 0;  ///< crashed, timeout or invalid (not scored)
  std::map<std::string, int> excluded_by_status;
  int unmanifested = 0;  ///< scored episodes whose injected faults all stayed unmanifested
  int fault_free = 0;    ///< scored episodes without a manifested fault (unmanifested included)
  std::map<std::string, IsolatorSummary> isolators;  ///< keyed by kReportIsolators (+ forest)
  /// Highest single_fault_accuracy (accuracy without single-fault episodes), macro-F1
  /// breaking ties, then report order; empty if nothing was scored.
  std::string best_isolator;
  std::vector<std::string> files;  ///< paths written, report.md last
  /// With a comparison: the other run's directory, how many headline gaps were compared
  /// and how many of them are beyond sampling noise.
  std::string compared_with;
  int compared_figures = 0;
  int gaps_beyond_noise = 0;
};

/// Another run to compare with: its directory (as given, for the report and to refuse the
/// run itself) and its records.
struct ComparedRun {
  std::string dir;
  std::vector<record::EpisodeRecord> records;
};

/// Scores `records` and writes the outputs listed in the file comment into `dir` (which
/// must exist); origins[i] names record i (e.g. "episodes.jsonl:12"). With `compare`, adds
/// the comparison with that run; with `params` (those the episodes ran with), the belief
/// timelines of report.html. Throws InputError, before writing anything, if there are
/// no records, `compare` has none, is the same directory as `dir`, or its runs cover other
/// scenarios (a hold-out gap is only one between campaigns of the same scenarios).
ReportSummary WriteReport(const std::string& dir, const std::vector<record::EpisodeRecord>& records,
                          const std::vector<std::string>& origins = {}, const ComparedRun* compare = nullptr,
                          const isolation::IsolatorParams* params = nullptr);

/// Reads DIR/episodes.jsonl; origins[i] receives "DIR/episodes.jsonl:<line>" of record i.
/// Throws InputError if DIR or the file is missing, the file holds no records, a record
/// is malformed or an episode index appears twice (messages name DIR/episodes.jsonl:line).
std::vector<record::EpisodeRecord> ReadCampaignRecords(const std::string& dir, std::vector<std::string>* origins);

/// What `faultline report DIR [--compare OTHER] [--params P.yaml]` does: reads
/// DIR/episodes.jsonl (and OTHER/episodes.jsonl when `compare_dir` is not empty), loads the
/// isolator parameters from `params_path` when it is not empty, and writes the report into
/// DIR. Throws ReadCampaignRecords' errors (for OTHER prefixed "comparison run: "), the
/// params loader's (naming the file and key) and WriteReport's.
ReportSummary ReportDirectory(const std::string& dir, const std::string& compare_dir = "",
                              const std::string& params_path = "");

/// The headline numbers of a report on a few lines: records, per isolator accuracy,
/// macro-F1, top-2, Brier and ECE, detection and false-alarm rates, the best isolator and
/// the report's path, and with a comparison how many gaps are beyond sampling noise.
/// Rates without episodes print as n/a.
void PrintReportSummary(const ReportSummary& summary, std::ostream& out);

}  // namespace faultline::scoring
