#include "faultline/scoring/report.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string_view>

#include <fmt/format.h>

#include "faultline/common/files.h"
#include "faultline/common/input_error.h"
#include "faultline/isolation/params_yaml.h"
#include "faultline/record/summary.h"
#include "faultline/scoring/evidence.h"
#include "faultline/scoring/plots.h"
#include "faultline/scoring/scoring.h"
#include "report_html.h"

namespace faultline::scoring {
namespace {

namespace fs = std::filesystem;
using internal::EceCell;
using internal::Fixed;
using internal::IsolatorScore;
using internal::Rate;
using internal::ScoredEpisode;

constexpr const char* kEpisodesFile = "episodes.jsonl";

void WriteFileAtomically(const fs::path& path, std::string_view bytes) {
  common::WriteFileAtomic(path.string(), std::string(bytes));
}

void WriteBytes(const fs::path& path, const std::vector<unsigned char>& bytes, ReportSummary* summary) {
  WriteFileAtomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  summary->files.push_back(path.string());
}

void WriteText(const fs::path& path, const std::string& text, ReportSummary* summary) {
  WriteFileAtomically(path, text);
  summary->files.push_back(path.string());
}

std::string CsvField(const std::string& field) {
  if (field.find_first_of(",\"\n\r") == std::string::npos) return field;
  std::string quoted = "\"";
  for (char c : field) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

std::string ConfusionCsv(const internal::Confusion& confusion) {
  std::string csv = "truth\\prediction";
  for (const std::string& label : confusion.labels) csv.append(",").append(CsvField(label));
  csv += "\n";
  for (std::size_t i = 0; i < confusion.labels.size(); ++i) {
    csv += CsvField(confusion.labels[i]);
    for (int count : confusion.counts[i]) csv.append(",").append(std::to_string(count));
    csv += "\n";
  }
  return csv;
}

nlohmann::json Num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

double Ratio(double numerator, int denominator) {
  return denominator > 0 ? numerator / denominator : std::numeric_limits<double>::quiet_NaN();
}


nlohmann::json MetricsJson(const internal::ConfusionMetrics& m, const internal::Confusion& c) {
  nlohmann::json per_label = nlohmann::json::object();
  for (const std::string& label : c.labels) {
    const internal::LabelMetrics& l = m.per_label.at(label);
    per_label[label] = {
        {"support", l.support}, {"predicted", l.predicted},        {"precision", l.precision}, {"recall", l.recall},
        {"f1", l.f1},           {"zero_division", l.zero_division}};
  }
  return {{"labels", c.labels},
          {"counts", c.counts},
          {"accuracy", Num(m.accuracy)},
          {"macro_f1", Num(m.macro_f1)},
          {"macro_f1_labels", m.macro_labels},
          {"per_label", per_label}};
}

// Episode-level facts shared by the isolators (one monitor detects for all of them).
struct EpisodeCounts {
  int with_fault = 0, detected_with_fault = 0;
  int fault_free = 0, detected_fault_free = 0;
  int unmanifested = 0, detected_unmanifested = 0;
  int single_fault = 0;
  std::map<std::string, int> truth_classes;
  internal::Quantiles time_to_detection;
};

EpisodeCounts CountEpisodes(const std::vector<ScoredEpisode>& episodes) {
  EpisodeCounts c;
  for (const std::string& label : internal::kClassLabels) c.truth_classes[label] = 0;
  std::vector<double> times;
  for (const ScoredEpisode& e : episodes) {
    ++c.truth_classes[internal::TruthLabel(e).class_label];
    if (e.truth_models.empty()) {
      ++c.fault_free;
      if (e.detected) ++c.detected_fault_free;
    } else {
      ++c.with_fault;
      if (e.detected) ++c.detected_with_fault;
      if (e.detected && e.onset_to_detection_s) times.push_back(*e.onset_to_detection_s);
    }
    if (e.truth_models.size() == 1) ++c.single_fault;
    if (e.unmanifested_only) {
      ++c.unmanifested;
      if (e.detected) ++c.detected_unmanifested;
    }
  }
  c.time_to_detection = internal::ComputeQuantiles(times);
  return c;
}

nlohmann::json IsolatorJson(const IsolatorScore& s, const EpisodeCounts& counts) {
  nlohmann::json bins = nlohmann::json::array();
  for (const internal::CalibrationBin& b : s.calibration.bins) {
    bins.push_back({{"lower", b.lower},
                    {"upper", b.upper},
                    {"count", b.count},
                    {"mean_probability", Num(b.mean_probability)},
                    {"observed_frequency", Num(b.observed_frequency)}});
  }
  const internal::Quantiles& t = counts.time_to_detection;
  return {
      {"class", MetricsJson(s.class_metrics, s.class_confusion)},
      {"instance", MetricsJson(s.instance_metrics, s.instance_confusion)},
      {"accuracy", Num(s.class_metrics.accuracy)},
      {"macro_f1", Num(s.class_metrics.macro_f1)},
      {"single_fault",
       {{"episodes", s.single_fault_episodes},
        {"class_accuracy", Num(Ratio(s.single_fault_correct_class, s.single_fault_episodes))},
        {"instance_accuracy", Num(Ratio(s.single_fault_correct_instance, s.single_fault_episodes))}}},
      {"detection_rate", Num(Ratio(counts.detected_with_fault, counts.with_fault))},
      {"false_alarm_rate", Num(Ratio(counts.detected_fault_free, counts.fault_free))},
      {"time_to_detection_s",
       {{"count", t.count}, {"mean", Num(t.mean)}, {"median", Num(t.median)}, {"p90", Num(t.p90)}}},
      {"top2_accuracy",
       {{"episodes", s.single_fault_episodes}, {"value", Num(Ratio(s.top2_credit, s.single_fault_episodes))}}},
      {"tied_predictions", s.tied_predictions},
      {"calibration",
       {{"pairs", s.calibration.pairs},
        {"brier", Num(s.calibration.brier)},
        {"ece", Num(s.calibration.ece)},
        {"ece_95",
         {{"method", "bootstrap over episodes, percentile"}, {"resamples", internal::kEceResamples},
          {"lower", Num(s.ece_95.lower)}, {"upper", Num(s.ece_95.upper)}}},
        {"score_brier", Num(s.score_calibration.brier)},
        {"score_ece", Num(s.score_calibration.ece)},
        {"bins", bins}}},
  };
}

nlohmann::json QuantilesJson(const internal::Quantiles& q) {
  return {{"count", q.count}, {"mean", Num(q.mean)}, {"median", Num(q.median)}, {"p90", Num(q.p90)}};
}

nlohmann::json DetectionCountJson(const internal::DetectionCount& c) {
  return {{"count", c.count}, {"detected", c.detected}, {"rate", Num(Ratio(c.detected, c.count))}};
}

nlohmann::json FaultDetectionJson(const internal::FaultDetection& f) {
  return {{"consequential", DetectionCountJson(f.consequential)},
          {"latent", DetectionCountJson(f.latent)},
          {"unmanifested", DetectionCountJson(f.unmanifested)},
          {"time_to_detection_s", QuantilesJson(f.time_to_detection_s)},
          {"time_to_isolation_s", QuantilesJson(f.time_to_isolation_s)}};
}

nlohmann::json IsolationCountJson(const internal::IsolationCount& c) {
  return {{"episodes", c.episodes},
          {"detected", c.detected},
          {"correct", c.correct},
          {"accuracy_given_detection", Num(Ratio(c.correct, c.detected))},
          {"end_to_end_accuracy", Num(Ratio(c.correct, c.episodes))}};
}

// metrics.json "diagnosis" (README "Outputs" lists the keys).
nlohmann::json DiagnosisJson(const internal::DiagnosisScore& d) {
  nlohmann::json by_class = nlohmann::json::object();
  for (const std::string& c : internal::kFaultClasses) by_class[c] = FaultDetectionJson(d.by_class.at(c));
  nlohmann::json isolators = nlohmann::json::object();
  for (const auto& [name, i] : d.isolators) {
    nlohmann::json isolation_by_class = nlohmann::json::object();
    for (const std::string& c : internal::kFaultClasses) isolation_by_class[c] = IsolationCountJson(i.by_class.at(c));
    nlohmann::json sizes = nlohmann::json::object();
    for (const auto& [size, n] : i.ambiguity.size_counts) sizes[std::to_string(size)] = n;
    isolators[name] = {
        {"isolation", {{"overall", IsolationCountJson(i.overall)}, {"by_class", isolation_by_class}}},
        {"diagnostic_look",
         {{"episodes", i.look.episodes},
          {"correct_at_detection", i.look.correct_at_detection},
          {"correct_after_look", i.look.correct_after_look}}},
        {"ambiguity_group", {{"episodes", i.ambiguity.episodes}, {"mean", Num(i.ambiguity.mean)}, {"sizes", sizes}}}};
  }
  return {{"faults", {{"overall", FaultDetectionJson(d.overall)}, {"by_class", by_class}}},
          {"false_alarms",
           {{"fault_free_episodes", d.fault_free},
            {"detected", d.fault_free_detected},
            {"rate", Num(Ratio(d.fault_free_detected, d.fault_free))},
            {"interval_95", {{"method", "wilson"}, {"lower", Num(d.false_alarm_95.lower)},
                             {"upper", Num(d.false_alarm_95.upper)}}},
            {"before_fault_start", d.detected_before_fault_start}}},
          {"time_to_isolation_s", nullptr},
          {"wall_time_s", QuantilesJson(d.wall_time_s)},
          {"isolators", isolators}};
}

std::string TimesCell(const internal::Quantiles& q) {
  if (q.count == 0) return "-";
  return fmt::format("{} / {} / {} ({})", Fixed(q.mean, 2), Fixed(q.median, 2), Fixed(q.p90, 2), q.count);
}

std::string DiagnosisMarkdown(const internal::DiagnosisScore& d, const std::vector<IsolatorScore>& scores) {
  std::string md = "## Diagnosis (as the DX competitions score it)\n\n";
  md +=
      "Fault by fault. A fault is *detected* when its episode raised a failure at or after the fault started (a "
      "detection before that is a false alarm). A manifested fault is *consequential* when an action at or after "
      "its onset failed by the ground truth (the record's `consequence`), else *latent*; unmanifested faults are "
      "apart (a detection in their episode is \"detected anyway\"). Time to detect: detection time minus the "
      "fault's start, over detected manifested faults, mean / median / p90 in seconds (count). Time to isolate: the "
      "same to the isolators' final answer, at the last tick of the look that follows a detection (at the "
      "detection when there was none).\n\n";
  md +=
      "| fault class | consequential, detected | latent, detected | unmanifested, detected anyway | time to detect | "
      "time to isolate |\n"
      "|---|---|---|---|---|---|\n";
  const auto row = [&md](const std::string& label, const internal::FaultDetection& f) {
    md += fmt::format("| {} | {} | {} | {} | {} | {} |\n", label, Rate(f.consequential.detected, f.consequential.count),
                      Rate(f.latent.detected, f.latent.count), Rate(f.unmanifested.detected, f.unmanifested.count),
                      TimesCell(f.time_to_detection_s), TimesCell(f.time_to_isolation_s));
  };
  for (const std::string& c : internal::kFaultClasses) row(c, d.by_class.at(c));
  row("**all**", d.overall);
  md += "\n";
  if (d.fault_free == 0) {
    md += "False alarms: no fault-free episode (one without any injected fault) was scored.\n\n";
  } else {
    md += fmt::format(
        "False alarms on the {} fault-free episodes (no injected fault at all; the table above counts unmanifested "
        "faults apart): {}, 95% interval [{}, {}] (Wilson score interval).\n\n",
        d.fault_free, Rate(d.fault_free_detected, d.fault_free), Fixed(d.false_alarm_95.lower),
        Fixed(d.false_alarm_95.upper));
  }
  if (d.detected_before_fault_start > 0) {
    md += fmt::format(
        "A further {} episode(s) with injected faults raised their failure before any of those faults had started: "
        "false alarms too, as the DX competitions count them, but not in the rate above.\n\n",
        d.detected_before_fault_start);
  }

  const internal::IsolationCount& any = d.isolators.at(scores.front().name).overall;
  md += fmt::format(
      "Isolation (class level) on the {} episodes with one manifested fault: *given detection* is right / "
      "detected, *end to end* right / all. The *ambiguity group* is the set of models at or above the isolation "
      "threshold, over every detected episode (false alarms included); size 0 means none reached it and the "
      "prediction fell back to the top probability.\n\n",
      any.episodes);
  md += "| isolator | given detection | end to end | ambiguity group, mean size | group sizes (size: episodes) |\n"
        "|---|---|---|---|---|\n";
  for (const IsolatorScore& s : scores) {
    const internal::IsolatorDiagnosis& i = d.isolators.at(s.name);
    std::vector<std::string> sizes;
    for (const auto& [size, n] : i.ambiguity.size_counts) sizes.push_back(fmt::format("{}: {}", size, n));
    const std::string mean = i.ambiguity.episodes > 0
                                 ? fmt::format("{} (n={})", Fixed(i.ambiguity.mean, 2), i.ambiguity.episodes)
                                 : std::string("n/a");
    md += fmt::format("| `{}` | {} | {} | {} | {} |\n", s.name, Rate(i.overall.correct, i.overall.detected),
                      Rate(i.overall.correct, i.overall.episodes), mean,
                      sizes.empty() ? std::string("-") : fmt::format("{}", fmt::join(sizes, ", ")));
  }
  md += "\nPer fault class, given detection / end to end:\n\n| isolator |";
  for (const std::string& c : internal::kFaultClasses) md += fmt::format(" {} |", c);
  md += "\n|---|---|---|---|---|\n";
  for (const IsolatorScore& s : scores) {
    md += fmt::format("| `{}` |", s.name);
    for (const std::string& c : internal::kFaultClasses) {
      const internal::IsolationCount& n = d.isolators.at(s.name).by_class.at(c);
      md += n.episodes == 0 ? std::string(" - |")
                            : fmt::format(" {} / {} |", Rate(n.correct, n.detected), Rate(n.correct, n.episodes));
    }
    md += "\n";
  }
  if (d.isolators.at(scores.front().name).look.episodes > 0) {
    md += fmt::format(
        "\nThe diagnostic look (after a detection, before isolating: the hand out of view or showing the camera what "
        "it holds, the gaze on the failed action's object, {} episodes of one detected manifested fault had one): isolation given detection at the "
        "detection and after the look.\n\n| isolator | at detection | after the look |\n|---|---|---|\n",
        d.isolators.at(scores.front().name).look.episodes);
    for (const IsolatorScore& s : scores) {
      const internal::LookComparison& l = d.isolators.at(s.name).look;
      md += fmt::format("| `{}` | {} | {} |\n", s.name, Rate(l.correct_at_detection, l.episodes),
                        Rate(l.correct_after_look, l.episodes));
    }
  }
  md += fmt::format(
      "\nWall time per scored episode: mean {} s, median {} s, p90 {} s ({} episodes). The records hold wall "
      "time, not CPU time; an episode is single-threaded in a campaign worker (llvmpipe with LP_NUM_THREADS=0 "
      "unless set: it rasterises on the worker's thread), so its wall time bounds its CPU time from above and is close to it when no more workers run "
      "than there are free cores.\n\n",
      Fixed(d.wall_time_s.mean, 2), Fixed(d.wall_time_s.median, 2), Fixed(d.wall_time_s.p90, 2), d.wall_time_s.count);
  return md;
}

nlohmann::json IntervalJson(const internal::Interval& i) {
  return {{"method", "wilson"}, {"lower", Num(i.lower)}, {"upper", Num(i.upper)}};
}

// "0.750 (3/4) [0.301, 0.954]": rate, counts and Wilson 95% interval; "n/a" without trials.
std::string RateInterval(int numerator, int denominator) {
  if (denominator == 0) return "n/a";
  const internal::Interval i = internal::WilsonInterval(numerator, denominator);
  return fmt::format("{} [{}, {}]", Rate(numerator, denominator), Fixed(i.lower), Fixed(i.upper));
}

std::string PairKeyList(const std::map<std::string, internal::MultiFaultCounts>& by_classes) {
  std::vector<std::string> parts;
  for (const auto& [classes, c] : by_classes) parts.push_back(fmt::format("{} {}", classes, c.episodes));
  return fmt::format("{}", fmt::join(parts, ", "));
}

nlohmann::json MultiFaultCountsJson(const internal::MultiFaultCounts& c) {
  const auto share_of = [](int n, int of) {
    return nlohmann::json{{"count", n}, {"rate", Num(Ratio(n, of))},
                          {"interval_95", IntervalJson(internal::WilsonInterval(n, of))}};
  };
  const auto share = [&](int n) { return share_of(n, c.detected); };
  return {{"episodes", c.episodes},
          {"detected", c.detected},
          {"all_classes_named", share(c.all_classes)},
          {"any_class_named", share(c.any_class)},
          {"all_instances_named", share(c.all_instances)},
          {"any_instance_named", share(c.any_instance)},
          {"started_later", c.started_later},
          {"with_causes", c.with_causes},
          {"all_cause_classes_named", share_of(c.all_cause_classes, c.with_causes)},
          {"all_cause_instances_named", share_of(c.all_cause_instances, c.with_causes)}};
}

// metrics.json "multi_fault".
nlohmann::json MultiFaultJson(const std::map<std::string, internal::MultiFaultIsolation>& multi) {
  nlohmann::json isolators = nlohmann::json::object();
  for (const auto& [name, m] : multi) {
    nlohmann::json by = nlohmann::json::object();
    for (const auto& [classes, c] : m.by_classes) by[classes] = MultiFaultCountsJson(c);
    nlohmann::json sizes = nlohmann::json::object();
    for (const auto& [size, n] : m.ambiguity.size_counts) sizes[std::to_string(size)] = n;
    isolators[name] = {{"overall", MultiFaultCountsJson(m.overall)},
                       {"by_classes", by},
                       {"ambiguity_group", {{"episodes", m.ambiguity.episodes}, {"mean", Num(m.ambiguity.mean)},
                                            {"sizes", sizes}}}};
  }
  const internal::MultiFaultCounts any = multi.empty() ? internal::MultiFaultCounts{} : multi.begin()->second.overall;
  return {{"episodes", any.episodes}, {"detected", any.detected}, {"isolators", isolators}};
}

std::string MultiFaultMarkdown(const std::map<std::string, internal::MultiFaultIsolation>& multi,
                               const std::vector<IsolatorScore>& scores) {
  const internal::MultiFaultIsolation& any = multi.at(scores.front().name);
  if (any.overall.episodes == 0) return "";
  std::string md = "## Two or more manifested faults\n\n";
  md += fmt::format(
      "{} scored episodes had two or more manifested faults (by their classes: {}); {} were detected (a failure "
      "raised at or after one of them started). The matrices above score them as truth `multiple`, where naming "
      "only one cause is simply wrong. Here each isolator's *group*, the models at or above the record's "
      "threshold (no fallback to the top probability: a cause counts only if it passes), is checked against "
      "every manifested fault, over the {} detected episodes; 95% Wilson intervals in brackets.\n\n",
      any.overall.episodes, PairKeyList(any.by_classes), any.overall.detected, any.overall.detected);
  md +=
      "| isolator | every class named | at least one class | every instance named | at least one instance | "
      "group size, mean |\n|---|---|---|---|---|---|\n";
  for (const IsolatorScore& s : scores) {
    const internal::MultiFaultIsolation& m = multi.at(s.name);
    const internal::MultiFaultCounts& c = m.overall;
    md += fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", s.name, RateInterval(c.all_classes, c.detected),
                      Rate(c.any_class, c.detected), RateInterval(c.all_instances, c.detected),
                      Rate(c.any_instance, c.detected), Fixed(m.ambiguity.mean, 2));
  }
  md += fmt::format(
      "\nIn {} of the {} detected episodes a manifested fault began after the detection, during the diagnostic "
      "look. It cannot have caused the detected failure, and the isolators name the cause of that failure "
      "(`exact`: a model that failed at or before the detected step), so the table below scores the {} detected "
      "episodes with two or more *causes*, manifested faults begun at or before the detection:\n\n"
      "| isolator | every cause's class named | every cause's instance named |\n|---|---|---|\n",
      any.overall.started_later, any.overall.detected, any.overall.with_causes);
  for (const IsolatorScore& s : scores) {
    const internal::MultiFaultCounts& c = multi.at(s.name).overall;
    md += fmt::format("| `{}` | {} | {} |\n", s.name, RateInterval(c.all_cause_classes, c.with_causes),
                      RateInterval(c.all_cause_instances, c.with_causes));
  }
  // One row per isolator, one column per class pair: the share `part` of `whole`.
  const auto by_classes = [&](const std::string& caption, int internal::MultiFaultCounts::*part,
                              int internal::MultiFaultCounts::*whole) {
    md += "\n" + caption + ":\n\n| isolator |";
    for (const auto& [classes, c] : any.by_classes) md += fmt::format(" {} |", classes);
    md += "\n|---|";
    for (std::size_t i = 0; i < any.by_classes.size(); ++i) md += "---|";
    md += "\n";
    for (const IsolatorScore& s : scores) {
      md += fmt::format("| `{}` |", s.name);
      for (const auto& [classes, c] : multi.at(s.name).by_classes) md += fmt::format(" {} |", Rate(c.*part, c.*whole));
      md += "\n";
    }
  };
  by_classes("Every class named, by the classes of the manifested faults (detected episodes)",
             &internal::MultiFaultCounts::all_classes, &internal::MultiFaultCounts::detected);
  by_classes("Every cause's class named, by the same classes (episodes with two or more causes)",
             &internal::MultiFaultCounts::all_cause_classes, &internal::MultiFaultCounts::with_causes);
  return md + "\n";
}

// metrics.json "evidence" (with the parameters only).
nlohmann::json EvidenceJson(const internal::EvidenceScore& e) {
  const auto by_type = [](const std::map<std::string, internal::EvidenceCounts>& counts) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [type, c] : counts) {
      j[type] = {{"faults", c.faults}, {"by_detection", c.by_detection}, {"by_end", c.by_end}};
    }
    return j;
  };
  return {{"single_fault", by_type(e.single)},
          {"multi_fault",
           {{"by_type", by_type(e.multi)},
            {"episodes", e.multi_episodes},
            {"every_fault_by_detection", e.multi_every_by_detection},
            {"every_fault_by_end", e.multi_every_by_end},
            {"cause_episodes", e.multi_cause_episodes},
            {"every_cause_by_end", e.multi_every_cause_by_end}}}};
}

std::string EvidenceMarkdown(const internal::EvidenceScore& e) {
  if (e.single.empty() && e.multi.empty()) return "";
  std::string md = "## Evidence in the symbols\n\n";
  md +=
      "For each manifested fault of a detected episode: did its own model see, at a tick at or after the fault's "
      "start, a symbol more likely under failure than under success, by the factors exact mode reads (the "
      "action's own tables and evidence weight, from the parameters given to the report)? A model that saw none "
      "cannot rise above its prior probability of having failed by its symbols, in exact mode and the flat "
      "baseline alike (every failure path's emission product is at most the all-success path's). Only the "
      "detection can lift it then: its check, and in exact mode its meaning that some model failed, which names "
      "the one model left when the others' evidence rules them out. With two faults at once the first explains "
      "the detection, so a second whose model saw nothing has the check alone to speak for it. A shortfall here "
      "is the sensing's, not the isolation's.\n\n"
      "| fault class | one-fault episodes: faults | seen by the detection | seen at all (the look's included) | "
      "two or more: faults | seen by the detection | seen at all |\n|---|---|---|---|---|---|---|\n";
  std::set<std::string> types;
  for (const auto& [type, c] : e.single) types.insert(type);
  for (const auto& [type, c] : e.multi) types.insert(type);
  for (const std::string& type : types) {
    const auto cell = [&type](const std::map<std::string, internal::EvidenceCounts>& counts) {
      const auto it = counts.find(type);
      const internal::EvidenceCounts c = it == counts.end() ? internal::EvidenceCounts{} : it->second;
      return fmt::format("{} | {} | {}", c.faults, Rate(c.by_detection, c.faults), Rate(c.by_end, c.faults));
    };
    md += fmt::format("| {} | {} | {} |\n", type, cell(e.single), cell(e.multi));
  }
  if (e.multi_episodes > 0) {
    md += fmt::format(
        "\nEpisodes with two or more manifested faults: every fault's model saw evidence of it by the detection in "
        "{}, at all in {}; in the others some cause has only the detection's check to speak for it.\n",
        RateInterval(e.multi_every_by_detection, e.multi_episodes), RateInterval(e.multi_every_by_end, e.multi_episodes));
    md += fmt::format(
        "Of the {} episodes with two or more causes (manifested faults begun at or before the detection), every "
        "cause's model saw evidence of it at all in {}.\n",
        e.multi_cause_episodes, RateInterval(e.multi_every_cause_by_end, e.multi_cause_episodes));
  }
  return md + "\n";
}

nlohmann::json GapJson(const internal::ProportionGap& g) {
  const auto side = [](int x, int n, double rate, const internal::Interval& i) {
    return nlohmann::json{{"successes", x}, {"trials", n}, {"rate", Num(rate)}, {"interval_95", IntervalJson(i)}};
  };
  return {{"this", side(g.successes_a, g.trials_a, g.rate_a, g.interval_a)},
          {"other", side(g.successes_b, g.trials_b, g.rate_b, g.interval_b)},
          {"difference", Num(g.difference)},
          {"difference_95",
           {{"method", "newcombe_hybrid_score"}, {"lower", Num(g.difference_95.lower)},
            {"upper", Num(g.difference_95.upper)}}},
          {"within_noise", std::isfinite(g.difference) ? nlohmann::json(g.within_noise) : nlohmann::json(nullptr)}};
}

std::string RunName(const std::string& dir) {
  std::error_code ignored;
  fs::path p = fs::weakly_canonical(fs::absolute(dir), ignored);
  if (p.filename().empty()) p = p.parent_path();  // "DIR/"
  return p.filename().string();
}

std::string Versions(const std::vector<record::EpisodeRecord>& records) {
  std::set<std::string> versions;
  for (const record::EpisodeRecord& r : records) versions.insert(r.version);
  return fmt::format("{}", fmt::join(versions, ", "));
}

// One comparison: its label, the isolator ("all" for the shared ones) and the gap.
struct GapRow {
  std::string figure, isolator;
  internal::ProportionGap gap;
};

std::vector<GapRow> GapRows(const internal::RunComparison& c, const std::vector<IsolatorScore>& scores) {
  std::vector<GapRow> rows = {{"detection rate (manifested faults)", "all (shared)", c.detection},
                              {"false alarms (fault-free episodes)", "all (shared)", c.false_alarms}};
  for (const char* figure : {"given detection", "end to end"}) {
    for (const IsolatorScore& s : scores) {
      const auto it = c.isolators.find(s.name);
      if (it == c.isolators.end()) continue;
      rows.push_back({std::string("class isolation ") + figure, fmt::format("`{}`", s.name),
                      std::string(figure) == "given detection" ? it->second.given_detection : it->second.end_to_end});
    }
  }
  return rows;
}

std::string ComparisonMarkdown(const std::string& dir, const ComparedRun& other,
                               const std::vector<record::EpisodeRecord>& records, int scored, int other_scored,
                               const std::vector<GapRow>& rows) {
  const std::string a = RunName(dir), b = RunName(other.dir);
  std::string md = fmt::format("## Comparison with `{}`\n\n", b);
  md += fmt::format(
      "This run, `{}` ({} scored episodes), against `{}` ({} scored episodes, read from {}), both scored by this "
      "code: the other run's episodes are re-scored, not its metrics.json. Isolation is class level on the "
      "episodes of one manifested fault, as in the Diagnosis section. Each run's rate carries its Wilson 95% "
      "interval; the difference (this minus the other) carries Newcombe's hybrid score 95% interval (1998, method "
      "10, built from the two Wilson intervals; the runs are independent samples of episodes). A gap is *within "
      "sampling noise* when that interval contains 0.\n\n",
      a, scored, b, other_scored, (fs::path(other.dir) / kEpisodesFile).string());
  const std::string va = Versions(records), vb = Versions(other.records);
  if (va == vb) {
    md += fmt::format("Both runs were recorded by software version {}.\n\n", va);
  } else {
    md += fmt::format(
        "The runs were recorded by different software versions ({}: {}; {}: {}): the gap mixes a change of code "
        "with the change of episodes.\n\n",
        a, va, b, vb);
  }
  md += fmt::format("| figure | isolator | `{}` | `{}` | difference [95%] | within noise |\n|---|---|---|---|---|---|\n",
                    a, b);
  std::vector<std::string> beyond;
  for (const GapRow& r : rows) {
    const internal::ProportionGap& g = r.gap;
    const bool defined = std::isfinite(g.difference);
    const std::string difference =
        defined ? fmt::format("{:+.3f} [{:+.3f}, {:+.3f}]", g.difference, g.difference_95.lower, g.difference_95.upper)
                : std::string("n/a");
    md += fmt::format("| {} | {} | {} | {} | {} | {} |\n", r.figure, r.isolator,
                      RateInterval(g.successes_a, g.trials_a), RateInterval(g.successes_b, g.trials_b), difference,
                      !defined ? "n/a" : g.within_noise ? "yes" : "**no**");
    if (defined && !g.within_noise) beyond.push_back(fmt::format("{} of {} ({})", r.figure, r.isolator, difference));
  }
  const int defined = static_cast<int>(
      std::count_if(rows.begin(), rows.end(), [](const GapRow& r) { return std::isfinite(r.gap.difference); }));
  md += "\n";
  if (beyond.empty()) {
    md += fmt::format("All {} defined gaps are within sampling noise: at this number of episodes the two runs cannot "
                      "be told apart on these figures.\n\n",
                      defined);
  } else {
    md += fmt::format("{} of {} defined gaps are beyond sampling noise (95%, each on its own, no correction for "
                      "testing {} at once): {}. The rest are within it.\n\n",
                      beyond.size(), defined, defined, fmt::join(beyond, "; "));
  }
  return md;
}

// True when both runs hold the very same episodes: scenario, seed, outcome, injected faults
// and detection (one campaign and its reisolation under other parameters, or the campaign run
// again by a build whose robot did the same but senses or isolates otherwise): then the runs
// can be compared episode by episode. The isolators' inputs may differ: they are the
// treatment, the episodes the subjects.
bool SameEpisodes(const std::vector<record::EpisodeRecord>& a, const std::vector<record::EpisodeRecord>& b) {
  if (a.size() != b.size()) return false;
  std::map<int, const record::EpisodeRecord*> by_index;
  for (const record::EpisodeRecord& r : b) by_index[r.episode] = &r;
  for (const record::EpisodeRecord& r : a) {
    const auto it = by_index.find(r.episode);
    if (it == by_index.end()) return false;
    const record::EpisodeRecord& o = *it->second;
    if (r.scenario != o.scenario || r.seed != o.seed || r.status != o.status || r.faults != o.faults ||
        r.detection != o.detection) {
      return false;
    }
  }
  return by_index.size() == a.size();
}

struct PairedCount {
  std::string isolator;
  int only_this = 0, only_other = 0;
};

// Per isolator of both runs: single manifested faults (class level) right in this run and
// wrong in the other, and the reverse. `episodes` and `other_episodes` hold the same episodes.
std::vector<PairedCount> PairedCounts(const std::vector<IsolatorScore>& scores,
                                      const std::vector<IsolatorScore>& other_scores,
                                      const std::vector<ScoredEpisode>& episodes,
                                      const std::vector<ScoredEpisode>& other_episodes) {
  std::map<int, std::size_t> at;
  for (std::size_t j = 0; j < other_episodes.size(); ++j) at[other_episodes[j].episode] = j;
  std::vector<PairedCount> out;
  for (const IsolatorScore& s : scores) {
    const auto o = std::find_if(other_scores.begin(), other_scores.end(),
                                [&s](const IsolatorScore& x) { return x.name == s.name; });
    if (o == other_scores.end()) continue;
    PairedCount c{s.name};
    for (std::size_t i = 0; i < episodes.size(); ++i) {
      if (episodes[i].truth_models.size() != 1) continue;
      const std::size_t j = at.at(episodes[i].episode);
      if (s.class_correct[i] && !o->class_correct[j]) ++c.only_this;
      if (!s.class_correct[i] && o->class_correct[j]) ++c.only_other;
    }
    out.push_back(c);
  }
  return out;
}

std::string PairedComparisonMarkdown(const std::string& dir, const std::string& other_dir,
                                     const std::vector<PairedCount>& counts) {
  std::string md = fmt::format(
      "Both runs hold the very same episodes: scenario, seed, outcome, injected faults and detection (e.g. one "
      "campaign and its `reisolate` under other parameters), so they are also compared episode by episode: per "
      "isolator, over the "
      "single manifested faults (class level), *b* = right in `{}` only, *c* = right in `{}` only, two-sided exact "
      "McNemar p. This paired test is the one to read here; the intervals above treat the runs as independent "
      "samples.\n\n| isolator | b | c | p |\n|---|---|---|---|\n",
      RunName(dir), RunName(other_dir));
  for (const PairedCount& c : counts) {
    md += fmt::format("| `{}` | {} | {} | {:.3g} |\n", c.isolator, c.only_this, c.only_other,
                      internal::McNemarExactP(c.only_this, c.only_other));
  }
  return md + "\n";
}

// The ranking key: accuracy on single manifested faults (all scored episodes if there
// are none), macro-F1 breaking ties; undefined values rank last.
std::pair<double, double> RankKey(const IsolatorScore& s) {
  const double accuracy = s.single_fault_episodes > 0
                              ? static_cast<double>(s.single_fault_correct_class) / s.single_fault_episodes
                              : s.class_metrics.accuracy;
  const auto defined = [](double v) { return std::isfinite(v) ? v : -1.0; };
  return {defined(accuracy), defined(s.class_metrics.macro_f1)};
}

// McNemar's b and c: episodes (single-fault ones when `single`) where `a` is right and `b`
// wrong, and the reverse.
std::pair<int, int> Discordant(const IsolatorScore& a, const IsolatorScore& b, const std::vector<ScoredEpisode>& episodes,
                               bool single) {
  int only_a = 0, only_b = 0;
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    if (single && episodes[i].truth_models.size() != 1) continue;
    if (a.class_correct[i] && !b.class_correct[i]) ++only_a;
    if (!a.class_correct[i] && b.class_correct[i]) ++only_b;
  }
  return {only_a, only_b};
}

// McNemar's b and c of the HHMM's exact mode against one other isolator.
struct ExactDiscordance {
  std::string other;
  int b = 0, c = 0;  // only exact right, only the other right
};

// Exact against every other isolator on one run's episodes (its single manifested faults
// when it has any); empty without exact or episodes.
std::vector<ExactDiscordance> ExactAgainstOthers(const std::vector<IsolatorScore>& scores,
                                                 const std::vector<ScoredEpisode>& episodes, const EpisodeCounts& counts) {
  const auto exact = std::find_if(scores.begin(), scores.end(), [](const IsolatorScore& s) { return s.name == "exact"; });
  std::vector<ExactDiscordance> out;
  if (exact == scores.end() || episodes.empty()) return out;
  for (const IsolatorScore& other : scores) {
    if (other.name == "exact") continue;
    const auto [b, c] = Discordant(*exact, other, episodes, counts.single_fault > 0);
    out.push_back({other.name, b, c});
  }
  return out;
}

// The HHMM's exact mode against every other isolator on the same episodes.
std::string PairedTable(const std::vector<IsolatorScore>& scores, const std::vector<ScoredEpisode>& episodes,
                        const EpisodeCounts& counts) {
  const std::vector<ExactDiscordance> rows = ExactAgainstOthers(scores, episodes, counts);
  if (rows.empty()) return "";
  const bool single = counts.single_fault > 0;
  std::string md = fmt::format(
      "`exact` against each other isolator on the same {} episodes ({}): *b* = only `exact` right, *c* = only the "
      "other right, two-sided exact McNemar p.\n\n| `exact` vs | b | c | p |\n|---|---|---|---|\n",
      single ? counts.single_fault : static_cast<int>(episodes.size()),
      single ? "single manifested faults, class level" : "class level");
  for (const ExactDiscordance& r : rows) {
    md += fmt::format("| `{}` | {} | {} | {:.3g} |\n", r.other, r.b, r.c, internal::McNemarExactP(r.b, r.c));
  }
  return md;
}

// Exact against each other isolator over two runs of different episodes: each run's
// discordant episodes added up (the runs are independent samples, so their pairs are too).
std::string PooledPairedMarkdown(const std::string& dir, const std::string& other_dir,
                                 const std::vector<ExactDiscordance>& here, const std::vector<ExactDiscordance>& there,
                                 nlohmann::json* metrics) {
  std::string md;
  *metrics = nlohmann::json::object();
  for (const ExactDiscordance& a : here) {
    const auto b = std::find_if(there.begin(), there.end(), [&a](const ExactDiscordance& x) { return x.other == a.other; });
    if (b == there.end()) continue;
    const int only_exact = a.b + b->b, only_other = a.c + b->c;
    const double p = internal::McNemarExactP(only_exact, only_other);
    md += fmt::format("| `{}` | {} + {} = {} | {} + {} = {} | {:.3g} |\n", a.other, a.b, b->b, only_exact, a.c, b->c,
                      only_other, p);
    (*metrics)[a.other] = {{"only_exact", only_exact}, {"only_other", only_other}, {"p", p}};
  }
  if (md.empty()) return "";
  return fmt::format(
             "`exact` against each other isolator pooled over both runs: the runs hold different episodes, independent "
             "samples of the same kind, so the episodes where exactly one of the two is right add up (each run's as "
             "in its own table: single manifested faults, class level). *b* = only `exact` right (`{}` + `{}`), *c* "
             "= only the other right, two-sided exact McNemar p.\n\n| `exact` vs | b | c | p |\n|---|---|---|---|\n",
             RunName(dir), RunName(other_dir)) +
         md + "\n";
}

std::string BestParagraph(const std::vector<IsolatorScore>& scores, const std::vector<ScoredEpisode>& episodes,
                          const EpisodeCounts& counts, std::string* best_name) {
  std::vector<const IsolatorScore*> order;
  for (const IsolatorScore& s : scores) order.push_back(&s);
  std::stable_sort(order.begin(), order.end(),
                   [](const IsolatorScore* a, const IsolatorScore* b) { return RankKey(*a) > RankKey(*b); });
  const IsolatorScore& best = *order[0];
  const IsolatorScore& second = *order[1];
  *best_name = best.name;
  if (episodes.empty()) {
    best_name->clear();
    return "No episode was scored, so no isolator can be ranked.\n";
  }
  if (counts.with_fault == 0) {
    // Without a fault to isolate every isolator is right exactly where the monitor stayed
    // quiet (the same episodes for all), and wrong on every false alarm whatever it names:
    // a ranking would be decided by how wrong answers spread over labels (macro-F1).
    best_name->clear();
    return "**No best isolator**: no scored episode had a manifested fault, so there was nothing to isolate. Every "
           "isolator is right exactly on the episodes without a detection and wrong on every false alarm, whatever "
           "it names there; the differences in macro-F1 above only say how those wrong answers spread over the "
           "labels. The false alarms are counted in the Diagnosis section.\n";
  }
  const bool single = counts.single_fault > 0;
  const std::string what = single ? "class accuracy on single manifested faults" : "class accuracy";
  const auto correct = [&](const IsolatorScore& s) {
    return single ? s.single_fault_correct_class
                  : static_cast<int>(std::count(s.class_correct.begin(), s.class_correct.end(), true));
  };
  const int n = single ? counts.single_fault : static_cast<int>(episodes.size());
  const auto [only_best, only_second] = Discordant(best, second, episodes, single);
  const double margin = 100.0 * (correct(best) - correct(second)) / std::max(n, 1);
  std::string text;
  if (RankKey(best) == RankKey(second)) {
    text = fmt::format("**No single best isolator**: {} and {} tie on {} ({}) and macro-F1.", best.name, second.name,
                       what, Rate(correct(best), n));
  } else {
    text = fmt::format("**Best: `{}`** by {}: {} against {} for the runner-up `{}`, {:+.1f} percentage points",
                       best.name, what, Rate(correct(best), n), Rate(correct(second), n), second.name, margin);
    if (margin == 0.0) text += " (ahead on macro-F1 only)";
    text += ".";
  }
  text += fmt::format(" On the same {} episodes, `{}` is right where `{}` is wrong {} times, the reverse {} times", n,
                      best.name, second.name, only_best, only_second);
  text += fmt::format(" (exact McNemar test: p = {:.3g}; below 0.05 the gap is unlikely to be chance).\n",
                      internal::McNemarExactP(only_best, only_second));
  return text;
}

// The isolators a report scores: the four every record holds, then the learned baseline
// `forest` when some scored record holds its lists.
std::vector<std::string> ReportedIsolators(const std::vector<ScoredEpisode>& episodes) {
  std::vector<std::string> names = kReportIsolators;
  if (std::any_of(episodes.begin(), episodes.end(),
                  [](const ScoredEpisode& e) { return e.ranked.count(record::kForestIsolator) > 0; })) {
    names.push_back(record::kForestIsolator);
  }
  return names;
}

// Whether the best generative isolator (exact, paper, flat: the HHMM and its flat
// variant; relation_only is the table alone) clears the learned baseline, said plainly.
std::string ForestParagraph(const std::vector<IsolatorScore>& scores, const std::vector<ScoredEpisode>& episodes,
                            const EpisodeCounts& counts) {
  const auto forest = std::find_if(scores.begin(), scores.end(),
                                   [](const IsolatorScore& s) { return s.name == record::kForestIsolator; });
  if (forest == scores.end()) {
    return "The learned baseline `forest` is absent: these records were made with parameters that had no forest "
           "file beside them (`faultline calibrate` writes one; `faultline reisolate RUN --params P.yaml` re-isolates "
           "stored records with the one beside P.yaml).\n";
  }
  const IsolatorScore* best = nullptr;
  for (const IsolatorScore& s : scores) {
    if (s.name != "exact" && s.name != "paper" && s.name != "flat") continue;
    if (best == nullptr || RankKey(s) > RankKey(*best)) best = &s;
  }
  if (best == nullptr || episodes.empty()) return "";
  if (counts.with_fault == 0) {
    return "The learned baseline `forest` is not ranked against the generative isolators: no scored episode had a "
           "manifested fault (see above).\n";
  }
  const bool single = counts.single_fault > 0;
  const auto correct = [&](const IsolatorScore& s) {
    return single ? s.single_fault_correct_class
                  : static_cast<int>(std::count(s.class_correct.begin(), s.class_correct.end(), true));
  };
  const int n = single ? counts.single_fault : static_cast<int>(episodes.size());
  const auto [only_generative, only_forest] = Discordant(*best, *forest, episodes, single);
  const auto missing = std::count_if(episodes.begin(), episodes.end(), [](const ScoredEpisode& e) {
    return e.detected && e.ranked.count(record::kForestIsolator) == 0;
  });
  const bool clears = RankKey(*best) > RankKey(*forest);
  std::string text = fmt::format(
      "{}The best generative isolator, `{}`, {} the learned baseline `forest`{}: {} against {}", clears ? "" : "**",
      best->name, clears ? "clears" : "does not clear", clears ? "" : "**", Rate(correct(*best), n),
      Rate(correct(*forest), n));
  text += fmt::format(" ({}; `{}` alone right {} times, `forest` alone {} times, exact McNemar p = {:.3g}).",
                      single ? "class accuracy on single manifested faults" : "class accuracy", best->name,
                      only_generative, only_forest, internal::McNemarExactP(only_generative, only_forest));
  text += " The forest is trained by `calibrate` on a calibration campaign's records; scored on those very "
          "records its figure would be optimistic.";
  if (missing > 0) text += fmt::format(" {} detected episodes have no forest lists and score `none` for it.", missing);
  return text + "\n";
}

// Resident size of each campaign worker over the episodes it ran, from the records'
// optional `worker` field {pid, episode_in_worker, rss_kb} (absent in `faultline run`
// records): after its first episode, after its 100th (if it ran that many) and after its
// last. A leak shows as growth from the 100th to the last.
struct WorkerMemory {
  long pid = 0;
  int episodes = 0;  // the highest episode_in_worker seen
  long first_kb = -1, hundredth_kb = -1, last_kb = -1;
  int first_index = 0;
};

std::vector<WorkerMemory> WorkerMemories(const std::vector<record::EpisodeRecord>& records) {
  std::map<long, WorkerMemory> by_pid;
  for (const record::EpisodeRecord& r : records) {
    if (!r.worker || r.worker->rss_kb < 0) continue;
    WorkerMemory& w = by_pid[r.worker->pid];
    w.pid = r.worker->pid;
    const int k = r.worker->episode_in_worker;
    const long rss = r.worker->rss_kb;
    if (w.first_kb < 0 || k < w.first_index) w.first_index = k, w.first_kb = rss;
    if (k == 100) w.hundredth_kb = rss;
    if (k >= w.episodes) w.episodes = k, w.last_kb = rss;
  }
  std::vector<WorkerMemory> out;
  for (const auto& [pid, w] : by_pid) out.push_back(w);
  return out;
}

nlohmann::json WorkerMemoryJson(const std::vector<WorkerMemory>& workers) {
  nlohmann::json out = nlohmann::json::array();
  for (const WorkerMemory& w : workers) {
    out.push_back({{"pid", w.pid},
                   {"episodes", w.episodes},
                   {"rss_kb_first", w.first_kb},
                   {"rss_kb_at_100", w.hundredth_kb < 0 ? nlohmann::json(nullptr) : nlohmann::json(w.hundredth_kb)},
                   {"rss_kb_last", w.last_kb}});
  }
  return out;
}

std::string WorkerMemoryMarkdown(const std::vector<WorkerMemory>& workers) {
  if (workers.empty()) return "";
  std::string md = "## Memory\n\nResident size of each worker process (the records' `worker.rss_kb`):\n\n";
  md += "| worker pid | episodes | after its 1st | after its 100th | after its last | last vs 100th |\n";
  md += "|---|---|---|---|---|---|\n";
  auto mb = [](long kb) { return static_cast<double>(kb) / 1024.0; };
  for (const WorkerMemory& w : workers) {
    const bool has_100 = w.hundredth_kb > 0;
    md += fmt::format("| {} | {} | {:.1f} MB | {} | {:.1f} MB | {} |\n", w.pid, w.episodes, mb(w.first_kb),
                      has_100 ? fmt::format("{:.1f} MB", mb(w.hundredth_kb)) : std::string("-"), mb(w.last_kb),
                      has_100 ? fmt::format("{:+.1f}%", 100.0 * (mb(w.last_kb) / mb(w.hundredth_kb) - 1.0))
                              : std::string("-"));
  }
  return md + "\n";
}

// Where the profiled episodes' time went (records of `--profile` runs; none: no section).
std::string ProfileMarkdown(const std::vector<record::EpisodeRecord>& records) {
  record::EpisodeProfile total;
  int episodes = 0;
  long ticks = 0;
  for (const record::EpisodeRecord& r : records) {
    if (!r.profile) continue;
    record::AddProfile(*r.profile, &total);
    ++episodes;
    ticks += r.ticks;
  }
  if (episodes == 0) return "";
  return "## Profile\n\nWhere the profiled episodes' time went (`--profile`), stage by stage of the episode loop; "
         "CPU is the worker process's, all threads. Times depend on the machine and on what else ran on it.\n\n" +
         record::ProfileTable(total, episodes, ticks) + "\n";
}

std::string ReportMarkdown(const std::string& dir, const internal::ParsedRecords& parsed, int records,
                           const EpisodeCounts& counts, const std::vector<IsolatorScore>& scores,
                           const std::vector<std::pair<std::string, int>>& scenarios,
                           const std::map<std::string, int>& control_counts,
                           const internal::DiagnosisScore& diagnosis, const std::string& extra_sections,
                           const std::string& best_paragraph, const std::string& forest_paragraph) {
  std::string md;
  md += fmt::format("# Failure isolation report: {}\n\n", RunName(dir));
  md += fmt::format("{} episode records: **{} scored**, {} excluded", records, parsed.scored.size(), parsed.excluded);
  if (parsed.excluded > 0) {
    std::vector<std::string> parts;
    for (const auto& [status, n] : parsed.excluded_by_status) parts.push_back(fmt::format("{} {}", n, status));
    md += fmt::format(" ({}; not scored)", fmt::join(parts, ", "));
  }
  md += ".";
  if (!scenarios.empty()) {
    std::vector<std::string> parts;
    for (const auto& [name, n] : scenarios) parts.push_back(fmt::format("{} ({})", name, n));
    md += fmt::format(" Scenarios: {}.", fmt::join(parts, ", "));
  }
  if (!control_counts.empty()) {
    std::vector<std::string> parts;
    for (const auto& [mode, n] : control_counts) parts.push_back(fmt::format("{} ({})", mode, n));
    md += fmt::format(" Control: {}{}.", fmt::join(parts, ", "),
                      control_counts.size() > 1 ? " (mixed: the scores below pool both modes)" : "");
    if (control_counts.count("oracle") > 0) {
      md += " `oracle`: the controllers were handed the true objects through the believed base pose (the "
            "ablation), so vision faults did not change what the robot did.";
    }
  }
  md += "\n\nTruth class of the scored episodes (the manifested injected faults):\n\n";
  md += "| none | vision | gripper | localization | external | multiple |\n|---|---|---|---|---|---|\n|";
  for (const std::string& label : internal::kClassLabels) md += fmt::format(" {} |", counts.truth_classes.at(label));
  md += "\n\n";
  md += fmt::format(
      "Episodes whose injected faults never manifested: {}; they count as `none`, and {} of them raised a "
      "detection (a false alarm). Detection rate (shared by all isolators: one monitor detects): {}. False-alarm "
      "rate on the {} episodes without a manifested fault: {}. Time from fault onset to detection over {} "
      "detected faults: mean {} s, median {} s, p90 {} s.\n\n",
      counts.unmanifested, counts.detected_unmanifested, Rate(counts.detected_with_fault, counts.with_fault),
      counts.fault_free, Rate(counts.detected_fault_free, counts.fault_free), counts.time_to_detection.count,
      Fixed(counts.time_to_detection.mean, 2), Fixed(counts.time_to_detection.median, 2),
      Fixed(counts.time_to_detection.p90, 2));

  md += "## Isolators\n\n";
  md += fmt::format(
      "| isolator | accuracy, single manifested fault (n={}) | macro-F1 (class) | false alarms (shared) | top-2 | "
      "Brier | ECE [95%] | ECE of the score | "
      "tied -> multiple |\n|---|---|---|---|---|---|---|---|---|\n",
      counts.single_fault);
  for (const IsolatorScore& s : scores) {
    md += fmt::format("| `{}` | {} | {} | {} | {} | {} | {} | {} | {} |\n", s.name,
                      Rate(s.single_fault_correct_class, s.single_fault_episodes), Fixed(s.class_metrics.macro_f1),
                      Rate(counts.detected_fault_free, counts.fault_free),
                      Fixed(Ratio(s.top2_credit, s.single_fault_episodes)), Fixed(s.calibration.brier),
                      EceCell(s), Fixed(s.score_calibration.ece), s.tied_predictions);
  }
  md +=
      "\nBrier and ECE read each candidate's calibrated probability: its score through the parameter file's "
      "probability map for exact, paper and flat (fitted by `calibrate` on the calibration campaign; the identity "
      "when the file has none), the score itself for relation_only and forest. The ECE of the score is the same "
      "without the map. The ranking and the threshold read the score.\n";
  md += fmt::format("\n{}\n", best_paragraph);
  md += fmt::format("{}\n", forest_paragraph);
  md += fmt::format("{}\n", PairedTable(scores, parsed.scored, counts));
  md +=
      "How predictions are scored: no detection is `none`; otherwise the candidates with probability at or above "
      "the record's threshold, or, if none passes, every model tied with the top probability. Candidates of more "
      "than one class are `multiple`. A top probability tied between classes therefore scores `multiple`, "
      "whatever order the record lists them in: the isolator could not discriminate. This is how the relation "
      "table's uniform output over the related models is scored honestly; the last column counts such episodes. "
      "Top-2 breaks ties at the second place at random (expected credit). Brier and ECE (10 equal-width bins) "
      "are over every (candidate probability, candidate is a manifested fault) pair of detected episodes; the "
      "ECE's 95% interval is a percentile bootstrap over the detected episodes (" +
      std::to_string(internal::kEceResamples) +
      " resamples, each episode's pairs together, a fixed seed). "
      "All numbers, per-class precision/recall/F1 and the instance level are in `metrics.json`.\n\n";
  md += DiagnosisMarkdown(diagnosis, scores);
  md += extra_sections;

  md += "## Confusion matrices (fault class; rows truth, colour = row-normalised rate)\n\n";
  for (const IsolatorScore& s : scores) {
    md += fmt::format("![{0} class confusion](confusion_{0}_class.png)\n", s.name);
  }
  md += "\nInstance level (per model): ";
  std::vector<std::string> links;
  for (const IsolatorScore& s : scores) {
    links.push_back(fmt::format("[{0}](confusion_{0}_instance.png) ([csv](confusion_{0}_instance.csv))", s.name));
  }
  md += fmt::format("{}", fmt::join(links, ", ")) + ". Reliability diagrams: ";
  links.clear();
  for (const IsolatorScore& s : scores) links.push_back(fmt::format("[{0}](reliability_{0}.png)", s.name));
  md += fmt::format("{}", fmt::join(links, ", ")) + ".\n";
  return md;
}

std::set<std::string> ScenarioNames(const std::vector<record::EpisodeRecord>& records) {
  std::set<std::string> names;
  for (const record::EpisodeRecord& r : records) names.insert(r.scenario);
  return names;
}

// The refusals of WriteReport's comparison, before anything is written.
void CheckComparable(const std::string& dir, const std::vector<record::EpisodeRecord>& records,
                     const ComparedRun& other) {
  if (other.records.empty()) throw InputError("comparison run " + other.dir + ": no episode records to score");
  std::error_code error;
  if (fs::equivalent(dir, other.dir, error)) {
    throw InputError("comparison run " + other.dir + " is the run being reported (" + dir +
                     "): compare with another campaign, e.g. the hold-out one");
  }
  const std::set<std::string> mine = ScenarioNames(records), theirs = ScenarioNames(other.records);
  if (mine != theirs) {
    throw InputError(fmt::format(
        "comparison run {}: its episodes are of scenarios {{{}}}, this run's ({}) of {{{}}}; a gap between "
        "different scenario sets is not a hold-out gap",
        other.dir, fmt::join(theirs, ", "), dir, fmt::join(mine, ", ")));
  }
}

}  // namespace

ReportSummary WriteReport(const std::string& dir, const std::vector<record::EpisodeRecord>& records,
                          const std::vector<std::string>& origins, const ComparedRun* compare,
                          const isolation::IsolatorParams* params) {
  if (!fs::is_directory(dir)) throw InputError(dir + ": not a directory");
  if (records.empty()) throw InputError(dir + ": no episode records to score");
  if (compare != nullptr) CheckComparable(dir, records, *compare);
  const internal::ParsedRecords parsed = internal::ParseRecords(records, origins);
  const EpisodeCounts counts = CountEpisodes(parsed.scored);
  const std::vector<std::string> instance_labels = internal::InstanceLabels(parsed.scored);

  ReportSummary summary;
  summary.records = static_cast<int>(records.size());
  summary.scored = static_cast<int>(parsed.scored.size());
  summary.excluded = parsed.excluded;
  summary.excluded_by_status = parsed.excluded_by_status;
  summary.unmanifested = counts.unmanifested;
  summary.fault_free = counts.fault_free;

  const std::vector<std::string> isolators = ReportedIsolators(parsed.scored);
  std::vector<IsolatorScore> scores;
  for (const std::string& name : isolators) {
    scores.push_back(internal::ScoreIsolator(name, parsed.scored, instance_labels));
  }
  std::map<std::string, int> scenario_counts;
  for (const record::EpisodeRecord& r : records) ++scenario_counts[r.scenario];
  std::vector<std::pair<std::string, int>> scenarios(scenario_counts.begin(), scenario_counts.end());
  std::stable_sort(scenarios.begin(), scenarios.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  if (scenarios.size() > 8) scenarios.resize(8);
  std::map<std::string, int> control_counts;
  for (const record::EpisodeRecord& r : records) ++control_counts[r.control];

  const fs::path out(dir);
  nlohmann::json metrics;
  metrics["schema"] = 1;
  nlohmann::json excluded = {{"total", parsed.excluded}};
  for (const auto& [status, n] : parsed.excluded_by_status) excluded[status] = n;
  metrics["episodes"] = {{"records", summary.records},
                         {"scored", summary.scored},
                         {"excluded", excluded},
                         {"unmanifested", {{"count", counts.unmanifested}, {"detected", counts.detected_unmanifested}}},
                         {"fault_free", counts.fault_free},
                         {"with_manifested_fault", counts.with_fault},
                         {"single_fault", counts.single_fault},
                         {"truth_classes", counts.truth_classes},
                         {"control", control_counts}};
  metrics["tie_tolerance"] = internal::kTieTolerance;
  for (const IsolatorScore& s : scores) {
    metrics["isolators"][s.name] = IsolatorJson(s, counts);
    IsolatorSummary& head = summary.isolators[s.name];
    head.accuracy = s.class_metrics.accuracy;
    head.single_fault_accuracy = Ratio(s.single_fault_correct_class, s.single_fault_episodes);
    head.macro_f1 = s.class_metrics.macro_f1;
    head.detection_rate = Ratio(counts.detected_with_fault, counts.with_fault);
    head.false_alarm_rate = Ratio(counts.detected_fault_free, counts.fault_free);
    head.top2_accuracy = Ratio(s.top2_credit, s.single_fault_episodes);
    head.brier = s.calibration.brier;
    head.ece = s.calibration.ece;
    for (const char* level : {"class", "instance"}) {
      const internal::Confusion& c = std::string(level) == "class" ? s.class_confusion : s.instance_confusion;
      const std::string stem = fmt::format("confusion_{}_{}", s.name, level);
      WriteText(out / (stem + ".csv"), ConfusionCsv(c), &summary);
      WriteBytes(out / (stem + ".png"),
                 internal::ConfusionHeatmapPng(
                     c, fmt::format("{}: {} confusion, {} episodes (rows truth)", s.name, level, c.Total())),
                 &summary);
    }
    WriteBytes(out / fmt::format("reliability_{}.png", s.name),
               internal::ReliabilityPng(s.calibration, fmt::format("{}: reliability of the posteriors", s.name)),
               &summary);
  }
  const internal::DiagnosisScore diagnosis = internal::ScoreDiagnosis(parsed.scored, isolators);
  metrics["diagnosis"] = DiagnosisJson(diagnosis);
  const std::map<std::string, internal::MultiFaultIsolation> multi =
      internal::ScoreMultiFault(parsed.scored, isolators);
  metrics["multi_fault"] = MultiFaultJson(multi);
  std::string extra_sections = MultiFaultMarkdown(multi, scores);
  metrics["evidence"] = nullptr;
  if (params != nullptr) {
    std::set<int> detected;
    for (const internal::ScoredEpisode& e : parsed.scored) {
      if (e.detected) detected.insert(e.episode);
    }
    const internal::EvidenceScore evidence = internal::ScoreEvidence(records, origins, detected, *params);
    metrics["evidence"] = EvidenceJson(evidence);
    extra_sections += EvidenceMarkdown(evidence);
  }
  metrics["comparison"] = nullptr;
  if (compare != nullptr) {
    const internal::ParsedRecords other = internal::ParseRecords(compare->records, {});
    const internal::RunComparison comparison =
        internal::CompareRuns(diagnosis, internal::ScoreDiagnosis(other.scored, ReportedIsolators(other.scored)));
    const std::vector<GapRow> rows = GapRows(comparison, scores);
    nlohmann::json gaps = nlohmann::json::object();
    for (const auto& [name, gap] : comparison.isolators) {
      gaps[name] = {{"given_detection", GapJson(gap.given_detection)}, {"end_to_end", GapJson(gap.end_to_end)}};
    }
    metrics["comparison"] = {{"other", compare->dir},
                             {"other_scored", other.scored.size()},
                             {"versions", {{"this", Versions(records)}, {"other", Versions(compare->records)}}},
                             {"detection", GapJson(comparison.detection)},
                             {"false_alarms", GapJson(comparison.false_alarms)},
                             {"isolators", gaps}};
    extra_sections += ComparisonMarkdown(dir, *compare, records, summary.scored,
                                         static_cast<int>(other.scored.size()), rows);
    metrics["comparison"]["paired"] = nullptr;
    metrics["comparison"]["pooled"] = nullptr;
    const std::vector<std::string> other_labels = internal::InstanceLabels(other.scored);
    std::vector<IsolatorScore> other_scores;
    for (const std::string& name : ReportedIsolators(other.scored)) {
      other_scores.push_back(internal::ScoreIsolator(name, other.scored, other_labels));
    }
    if (!SameEpisodes(records, compare->records)) {
      nlohmann::json pooled;
      extra_sections += PooledPairedMarkdown(
          dir, compare->dir, ExactAgainstOthers(scores, parsed.scored, counts),
          ExactAgainstOthers(other_scores, other.scored, CountEpisodes(other.scored)), &pooled);
      if (!pooled.empty()) metrics["comparison"]["pooled"] = std::move(pooled);
    } else {
      const std::vector<PairedCount> paired = PairedCounts(scores, other_scores, parsed.scored, other.scored);
      nlohmann::json pj = nlohmann::json::object();
      for (const PairedCount& c : paired) {
        pj[c.isolator] = {{"only_this", c.only_this},
                          {"only_other", c.only_other},
                          {"p", internal::McNemarExactP(c.only_this, c.only_other)}};
      }
      metrics["comparison"]["paired"] = pj;
      extra_sections += PairedComparisonMarkdown(dir, compare->dir, paired);
    }
    summary.compared_with = compare->dir;
    for (const GapRow& r : rows) {
      if (!std::isfinite(r.gap.difference)) continue;
      ++summary.compared_figures;
      if (!r.gap.within_noise) ++summary.gaps_beyond_noise;
    }
  }
  const std::vector<WorkerMemory> workers = WorkerMemories(records);
  metrics["workers"] = WorkerMemoryJson(workers);
  const std::string best = BestParagraph(scores, parsed.scored, counts, &summary.best_isolator);
  const std::string forest = ForestParagraph(scores, parsed.scored, counts);
  const std::string markdown = ReportMarkdown(dir, parsed, summary.records, counts, scores, scenarios, control_counts,
                                              diagnosis, extra_sections, best, forest) +
                               WorkerMemoryMarkdown(workers) + ProfileMarkdown(records);
  metrics["best_isolator"] =
      summary.best_isolator.empty() ? nlohmann::json(nullptr) : nlohmann::json(summary.best_isolator);

  internal::HtmlReportInput page;
  page.run_name = RunName(dir);
  std::error_code ignored;
  page.campaign_dir = fs::weakly_canonical(fs::absolute(dir), ignored).string();
  page.summary = &summary;
  page.scores = &scores;
  page.episodes = &parsed.scored;
  for (const record::EpisodeRecord& r : records) {
    if (r.scored()) page.records.push_back(&r);  // ParseRecords keeps the scored ones in order
  }
  page.verdict = {best, forest};
  page.params = params;
  std::vector<internal::HtmlFigure> figures;
  const std::string html = internal::ReportHtml(page, &figures);
  if (!figures.empty()) fs::create_directories(out / "timelines");
  for (const internal::HtmlFigure& f : figures) WriteBytes(out / f.path, f.png, &summary);

  WriteText(out / "metrics.json", metrics.dump(2) + "\n", &summary);
  WriteText(out / "report.html", html, &summary);
  WriteText(out / "report.md", markdown, &summary);
  return summary;
}

std::vector<record::EpisodeRecord> ReadCampaignRecords(const std::string& dir, std::vector<std::string>* origins) {
  if (!fs::is_directory(dir)) throw InputError(dir + ": not a directory");
  const std::string path = (fs::path(dir) / kEpisodesFile).string();
  if (!fs::exists(path)) throw InputError(dir + ": no " + kEpisodesFile + " (is this a campaign directory?)");
  std::vector<int> lines;
  std::vector<record::EpisodeRecord> records = record::ReadRecordsFile(path, &lines);
  if (records.empty()) throw InputError(path + ": no episode records");
  // A campaign records every episode once; a repeated index would be scored twice.
  std::map<int, int> line_of_episode;
  origins->clear();
  for (std::size_t i = 0; i < records.size(); ++i) {
    const auto [first, inserted] = line_of_episode.emplace(records[i].episode, lines[i]);
    if (!inserted) {
      throw InputError(fmt::format("{}:{}: episode {} is recorded twice (first at line {})", path, lines[i],
                                   records[i].episode, first->second));
    }
    origins->push_back(fmt::format("{}:{}", path, lines[i]));
  }
  return records;
}

ReportSummary ReportDirectory(const std::string& dir, const std::string& compare_dir,
                              const std::string& params_path) {
  std::vector<std::string> origins;
  const std::vector<record::EpisodeRecord> records = ReadCampaignRecords(dir, &origins);
  std::optional<isolation::IsolatorParams> params;
  if (!params_path.empty()) params = isolation::LoadParamsFile(params_path);
  const isolation::IsolatorParams* timeline_params = params ? &*params : nullptr;
  if (compare_dir.empty()) return WriteReport(dir, records, origins, nullptr, timeline_params);
  ComparedRun other{compare_dir, {}};
  try {
    std::vector<std::string> other_origins;
    other.records = ReadCampaignRecords(compare_dir, &other_origins);
  } catch (const InputError& e) {
    throw InputError(std::string("comparison run: ") + e.what());
  }
  return WriteReport(dir, records, origins, &other, timeline_params);
}

void PrintReportSummary(const ReportSummary& s, std::ostream& out) {
  out << fmt::format("report: {} records, {} scored, {} excluded (crashed, timeout, invalid), {} fault-free, {} with "
                     "unmanifested faults only\n",
                     s.records, s.scored, s.excluded, s.fault_free, s.unmanifested);
  auto percent = [](double rate) { return std::isfinite(rate) ? fmt::format("{:.1f}%", 100.0 * rate) : "n/a"; };
  std::vector<std::string> names = kReportIsolators;
  if (s.isolators.count(record::kForestIsolator) > 0) names.push_back(record::kForestIsolator);
  for (const std::string& name : names) {
    const IsolatorSummary& i = s.isolators.at(name);
    out << fmt::format("  {:<14} single-fault accuracy {:>6}  macro-F1 {}  top-2 {:>6}  Brier {}  ECE {}\n", name,
                       percent(i.single_fault_accuracy), Fixed(i.macro_f1), percent(i.top2_accuracy), Fixed(i.brier),
                       Fixed(i.ece));
  }
  if (!s.isolators.empty()) {
    const IsolatorSummary& any = s.isolators.begin()->second;  // one monitor: the same for every isolator
    out << fmt::format("  detection rate {}, false alarms on {} of fault-free episodes; best: {}\n",
                       percent(any.detection_rate), percent(any.false_alarm_rate),
                       s.best_isolator.empty() ? "-" : s.best_isolator);
  }
  if (!s.compared_with.empty()) {
    out << fmt::format("  compared with {}: {} of {} headline gaps beyond sampling noise (report.md, Comparison)\n",
                       s.compared_with, s.gaps_beyond_noise, s.compared_figures);
  }
  out << "report: " << (s.files.empty() ? std::string("(nothing written)") : s.files.back()) << "\n";
}

}  // namespace faultline::scoring
