#pragma once
/// @file
/// Scoring a campaign (DESIGN.md section 7): `faultline report DIR` reads
/// DIR/episodes.jsonl (record::EpisodeRecord) and writes, each atomically
/// (common::WriteFileAtomic: temporary file, fsync, rename), into DIR:
///   confusion_<isolator>_<class|instance>.csv and .png  (rows truth, columns prediction)
///   reliability_<isolator>.png, metrics.json, report.md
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

#include <functional>
#include <map>
#include <string>
#include <vector>

#include <ostream>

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
};

/// Scores `records` and writes the outputs listed in the file comment into `dir` (which
/// must exist); origins[i] names record i (e.g. "episodes.jsonl:12"). Throws InputError if
/// there are no records.
ReportSummary WriteReport(const std::string& dir, const std::vector<record::EpisodeRecord>& records,
                          const std::vector<std::string>& origins = {});

/// What `faultline report DIR` does: reads DIR/episodes.jsonl and writes the report into
/// DIR. Throws InputError if DIR or the file is missing, the file holds no records, a
/// record is malformed or an episode index appears twice (messages name
/// DIR/episodes.jsonl:line).
/// `amend`, when given, is applied to every record before scoring (e.g. learned::
/// AddForestIsolation for `faultline report --forest`).
ReportSummary ReportDirectory(const std::string& dir,
                              const std::function<void(record::EpisodeRecord*)>& amend = nullptr);

/// The headline numbers of a report on a few lines: records, per isolator accuracy,
/// macro-F1, top-2, Brier and ECE, detection and false-alarm rates, the best isolator and
/// the report's path. Rates without episodes print as n/a.
void PrintReportSummary(const ReportSummary& summary, std::ostream& out);

}  // namespace faultline::scoring
