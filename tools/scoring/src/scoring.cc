#include "faultline/scoring/scoring.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>


namespace faultline::scoring::internal {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Candidates of one isolator, by descending probability: the schema ranks them already;
// sorting (stable: ties keep record order) makes the scoring independent of that promise.
std::vector<Candidate> Ranked(const std::vector<record::Candidate>& list) {
  std::vector<Candidate> ranked;
  for (const record::Candidate& c : list) ranked.push_back({c.model, c.type, c.probability, c.calibrated});
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const Candidate& a, const Candidate& b) { return a.probability > b.probability; });
  return ranked;
}

ScoredEpisode ParseScored(const record::EpisodeRecord& record, const std::string& origin) {
  ScoredEpisode e;
  e.origin = origin;
  e.episode = record.episode;
  for (const record::FaultTruth& f : record.faults) {
    if (!f.manifested) continue;
    const std::string model = FaultModelName(f.type, f.target);
    e.truth_models.insert(model);
    e.truth_model_types[model] = f.type;
  }
  e.unmanifested_only = !record.faults.empty() && e.truth_models.empty();
  e.detected = record.detection.has_value();
  if (e.detected) {
    e.threshold = record.isolation->threshold;
    for (const std::string& name : record::kIsolatorNames) e.ranked[name] = Ranked(record.isolation->isolators.at(name));
    const auto forest = record.isolation->isolators.find(record::kForestIsolator);
    if (forest != record.isolation->isolators.end()) e.ranked[forest->first] = Ranked(forest->second);
    for (const auto& [name, candidates] : record.isolation->at_detection) e.ranked_at_detection[name] = Ranked(candidates);
  }
  e.onset_to_detection_s = record.onset_to_detection_s;
  if (record.detection) e.detection_time_s = record.detection->time_s;
  e.isolation_time_s = e.detection_time_s;
  for (const record::ActionFeatures& f : record.features) {
    if (e.detected && f.action_index == static_cast<int>(record.actions.size()) && !f.times_s.empty()) {
      e.isolation_time_s = f.times_s.back();  // after the diagnostic look
    }
  }
  for (const record::FaultTruth& f : record.faults) {
    e.faults.push_back({f.type, FaultModelName(f.type, f.target), f.started, f.start_s, f.manifested, f.consequence});
  }
  e.wall_time_s = record.wall_time_s;
  return e;
}

// A fault counts as detected when the episode raised a failure at or after its start.
bool FaultDetected(const ScoredEpisode& e, const ScoredFault& f) {
  return f.started && e.detection_time_s && *e.detection_time_s >= f.start_s;
}

double Choose(int n, int k) {
  if (k < 0 || k > n) return 0.0;
  double c = 1.0;
  for (int i = 0; i < k; ++i) c = c * (n - i) / (i + 1);
  return c;
}

std::string ClassOf(const std::set<std::string>& types) {
  if (types.empty()) return kNone;
  return types.size() == 1 ? *types.begin() : kMultiple;
}

std::string InstanceOf(const std::set<std::string>& models) {
  if (models.empty()) return kNone;
  return models.size() == 1 ? *models.begin() : kMultiple;
}

AmbiguityGroups GroupsOf(const std::vector<int>& sizes) {
  AmbiguityGroups a;
  a.episodes = static_cast<int>(sizes.size());
  a.mean = sizes.empty() ? kNaN : std::accumulate(sizes.begin(), sizes.end(), 0.0) / static_cast<double>(sizes.size());
  for (int size : sizes) ++a.size_counts[size];
  return a;
}

// The models at or above the record's threshold (the ambiguity group).
std::vector<const Candidate*> Group(const std::vector<Candidate>& ranked, double threshold) {
  std::vector<const Candidate*> group;
  for (const Candidate& c : ranked) {
    if (c.probability >= threshold) group.push_back(&c);
  }
  return group;
}

}  // namespace

ParsedRecords ParseRecords(const std::vector<record::EpisodeRecord>& records, const std::vector<std::string>& origins) {
  ParsedRecords out;
  for (std::size_t i = 0; i < records.size(); ++i) {
    const record::EpisodeRecord& r = records[i];
    if (!r.scored()) {
      ++out.excluded;
      ++out.excluded_by_status[r.status];
      continue;
    }
    out.scored.push_back(
        ParseScored(r, i < origins.size() && !origins[i].empty() ? origins[i] : "record " + std::to_string(i + 1)));
  }
  return out;
}

Label TruthLabel(const ScoredEpisode& episode) {
  std::set<std::string> types;
  for (const auto& [model, type] : episode.truth_model_types) types.insert(type);
  return {ClassOf(types), InstanceOf(episode.truth_models)};
}

Prediction Predict(const std::vector<Candidate>& ranked, double threshold, bool detected) {
  Prediction p;
  if (!detected || ranked.empty()) {
    p.label = {kNone, kNone};
    return p;
  }
  std::set<std::string> types;
  for (const Candidate& c : ranked) {
    if (c.probability >= threshold) {
      p.models.insert(c.model);
      types.insert(c.type);
    }
  }
  if (p.models.empty()) {
    double top = ranked.front().probability;
    for (const Candidate& c : ranked) top = std::max(top, c.probability);
    for (const Candidate& c : ranked) {
      if (c.probability >= top - kTieTolerance) {
        p.models.insert(c.model);
        types.insert(c.type);
      }
    }
    p.from_tie = p.models.size() > 1;
  }
  p.label = {ClassOf(types), InstanceOf(p.models)};
  return p;
}

int Confusion::Index(const std::string& label) const {
  const auto it = std::find(labels.begin(), labels.end(), label);
  if (it == labels.end()) throw std::out_of_range("confusion matrix has no label '" + label + "'");
  return static_cast<int>(it - labels.begin());
}

void Confusion::Add(const std::string& truth, const std::string& prediction) {
  if (counts.size() != labels.size()) {
    counts.assign(labels.size(), std::vector<int>(labels.size(), 0));
  }
  ++counts[Index(truth)][Index(prediction)];
}

int Confusion::Total() const {
  int total = 0;
  for (const auto& row : counts) {
    for (int c : row) total += c;
  }
  return total;
}

ConfusionMetrics ComputeMetrics(const Confusion& confusion) {
  ConfusionMetrics m;
  const std::size_t n = confusion.labels.size();
  std::vector<std::vector<int>> counts = confusion.counts;
  if (counts.size() != n) counts.assign(n, std::vector<int>(n, 0));
  int total = 0, correct = 0;
  double f1_sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    LabelMetrics l;
    const int tp = counts[i][i];
    for (std::size_t j = 0; j < n; ++j) {
      l.support += counts[i][j];
      l.predicted += counts[j][i];
      total += counts[i][j];
    }
    correct += tp;
    const int fp = l.predicted - tp, fn = l.support - tp;
    if (l.predicted > 0) {
      l.precision = static_cast<double>(tp) / l.predicted;
    } else {
      l.zero_division.push_back("precision");
    }
    if (l.support > 0) {
      l.recall = static_cast<double>(tp) / l.support;
    } else {
      l.zero_division.push_back("recall");
    }
    // 2PR/(P+R) = 2tp/(2tp+fp+fn) wherever both are defined.
    if (2 * tp + fp + fn > 0) {
      l.f1 = 2.0 * tp / (2 * tp + fp + fn);
    } else {
      l.zero_division.push_back("f1");
    }
    if (l.support > 0 || l.predicted > 0) {
      m.macro_labels.push_back(confusion.labels[i]);
      f1_sum += l.f1;
    }
    m.per_label[confusion.labels[i]] = l;
  }
  m.accuracy = total > 0 ? static_cast<double>(correct) / total : kNaN;
  m.macro_f1 = m.macro_labels.empty() ? kNaN : f1_sum / static_cast<double>(m.macro_labels.size());
  return m;
}

double TopTwoCredit(const std::vector<Candidate>& ranked, const std::string& truth_class) {
  if (ranked.empty()) return 0.0;
  std::vector<Candidate> sorted = ranked;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const Candidate& a, const Candidate& b) { return a.probability > b.probability; });
  int slots = 2;
  std::size_t i = 0;
  while (i < sorted.size() && slots > 0) {
    // The group of models tied with sorted[i].
    std::size_t j = i;
    int hits = 0;
    while (j < sorted.size() && sorted[j].probability >= sorted[i].probability - kTieTolerance) {
      if (sorted[j].type == truth_class) ++hits;
      ++j;
    }
    const int group = static_cast<int>(j - i);
    if (group <= slots) {
      if (hits > 0) return 1.0;
      slots -= group;
    } else {
      // `slots` of `group` chosen uniformly: P(no hit) = C(group - hits, slots) / C(group, slots).
      return 1.0 - Choose(group - hits, slots) / Choose(group, slots);
    }
    i = j;
  }
  return 0.0;
}

double McNemarExactP(int b, int c) {
  const int n = b + c, k_max = std::min(b, c);
  if (n == 0) return 1.0;
  // Sum of C(n, k) / 2^n in log space: n can be thousands of episodes.
  double tail = 0.0;
  for (int k = 0; k <= k_max; ++k) {
    tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0) - n * std::log(2.0));
  }
  return std::min(1.0, 2.0 * tail);
}

Calibration ComputeCalibration(const std::vector<std::pair<double, int>>& pairs) {
  Calibration c;
  std::array<double, kCalibrationBins> sum_p{}, sum_y{};
  double squared = 0.0;
  for (int b = 0; b < kCalibrationBins; ++b) {
    c.bins[b].lower = static_cast<double>(b) / kCalibrationBins;
    c.bins[b].upper = static_cast<double>(b + 1) / kCalibrationBins;
  }
  for (const auto& [p, y] : pairs) {
    squared += (p - y) * (p - y);
    const double clamped = std::clamp(p, 0.0, 1.0);
    const int b = std::min(kCalibrationBins - 1, static_cast<int>(std::floor(clamped * kCalibrationBins)));
    ++c.bins[b].count;
    sum_p[b] += p;
    sum_y[b] += y;
  }
  c.pairs = static_cast<int>(pairs.size());
  if (c.pairs == 0) {
    c.brier = c.ece = kNaN;
  } else {
    c.brier = squared / c.pairs;
    c.ece = 0.0;
  }
  for (int b = 0; b < kCalibrationBins; ++b) {
    CalibrationBin& bin = c.bins[b];
    if (bin.count == 0) {
      bin.mean_probability = bin.observed_frequency = kNaN;
      continue;
    }
    bin.mean_probability = sum_p[b] / bin.count;
    bin.observed_frequency = sum_y[b] / bin.count;
    c.ece += static_cast<double>(bin.count) / c.pairs * std::abs(bin.mean_probability - bin.observed_frequency);
  }
  return c;
}

Interval EceInterval(const std::vector<std::vector<std::pair<double, int>>>& pairs_by_episode) {
  std::size_t total = 0;
  for (const auto& e : pairs_by_episode) total += e.size();
  if (total == 0) return {kNaN, kNaN};
  const std::size_t n = pairs_by_episode.size();
  std::mt19937_64 rng(0x5eedece);  // fixed: the interval is part of the report
  std::vector<double> eces;
  eces.reserve(kEceResamples);
  std::vector<std::pair<double, int>> resample;
  for (int r = 0; r < kEceResamples; ++r) {
    resample.clear();
    for (std::size_t k = 0; k < n; ++k) {
      // Uniform on [0, n) from the top 53 bits (std::uniform_int_distribution is
      // implementation-defined).
      const auto pick = static_cast<std::size_t>(static_cast<double>(rng() >> 11) * 0x1.0p-53 * static_cast<double>(n));
      const auto& e = pairs_by_episode[std::min(pick, n - 1)];
      resample.insert(resample.end(), e.begin(), e.end());
    }
    if (!resample.empty()) eces.push_back(ComputeCalibration(resample).ece);
  }
  if (eces.empty()) return {kNaN, kNaN};
  std::sort(eces.begin(), eces.end());
  // Order statistics at 2.5% and 97.5% (nearest rank).
  const auto at = [&eces](double q) {
    const auto i = static_cast<std::size_t>(std::ceil(q * static_cast<double>(eces.size()))) - 1;
    return eces[std::min(i, eces.size() - 1)];
  };
  return {at(0.025), at(0.975)};
}

Quantiles ComputeQuantiles(std::vector<double> values) {
  Quantiles q;
  q.count = static_cast<int>(values.size());
  if (values.empty()) {
    q.mean = q.median = q.p90 = kNaN;
    return q;
  }
  std::sort(values.begin(), values.end());
  double sum = 0.0;
  for (double v : values) sum += v;
  q.mean = sum / static_cast<double>(values.size());
  const auto at = [&values](double fraction) {
    const double pos = fraction * static_cast<double>(values.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(pos));
    const std::size_t hi = std::min(lo + 1, values.size() - 1);
    return values[lo] + (pos - static_cast<double>(lo)) * (values[hi] - values[lo]);
  };
  q.median = at(0.5);
  q.p90 = at(0.9);
  return q;
}

IsolatorScore ScoreIsolator(const std::string& name, const std::vector<ScoredEpisode>& episodes,
                            const std::vector<std::string>& instance_labels) {
  IsolatorScore s;
  s.name = name;
  s.class_confusion.labels = kClassLabels;
  s.class_confusion.counts.assign(kClassLabels.size(), std::vector<int>(kClassLabels.size(), 0));
  s.instance_confusion.labels = instance_labels;
  s.instance_confusion.counts.assign(instance_labels.size(), std::vector<int>(instance_labels.size(), 0));
  std::vector<std::pair<double, int>> pairs, score_pairs;
  std::vector<std::vector<std::pair<double, int>>> by_episode;  // the calibrated pairs, episode by episode
  static const std::vector<Candidate> kNoCandidates;
  for (const ScoredEpisode& e : episodes) {
    const auto it = e.ranked.find(name);
    const std::vector<Candidate>& ranked = it == e.ranked.end() ? kNoCandidates : it->second;
    const Label truth = TruthLabel(e);
    const Prediction prediction = Predict(ranked, e.threshold, e.detected);
    s.class_confusion.Add(truth.class_label, prediction.label.class_label);
    s.instance_confusion.Add(truth.instance_label, prediction.label.instance_label);
    s.class_correct.push_back(truth.class_label == prediction.label.class_label);
    s.predicted.push_back(prediction.label);
    if (prediction.from_tie) ++s.tied_predictions;
    if (e.truth_models.size() == 1) {
      ++s.single_fault_episodes;
      if (truth.class_label == prediction.label.class_label) ++s.single_fault_correct_class;
      if (truth.instance_label == prediction.label.instance_label) ++s.single_fault_correct_instance;
      s.top2_credit += e.detected ? TopTwoCredit(ranked, truth.class_label) : 0.0;
    }
    if (e.detected) {
      by_episode.emplace_back();
      for (const Candidate& c : ranked) {
        const int cause = e.truth_models.count(c.model) ? 1 : 0;
        pairs.emplace_back(c.calibrated, cause);
        score_pairs.emplace_back(c.probability, cause);
        by_episode.back().emplace_back(c.calibrated, cause);
      }
    }
  }
  s.class_metrics = ComputeMetrics(s.class_confusion);
  s.instance_metrics = ComputeMetrics(s.instance_confusion);
  s.calibration = ComputeCalibration(pairs);
  s.score_calibration = ComputeCalibration(score_pairs);
  s.ece_95 = EceInterval(by_episode);
  return s;
}

std::vector<std::string> InstanceLabels(const std::vector<ScoredEpisode>& episodes) {
  std::set<std::string> vision, other;
  const std::vector<std::string> robot_models = {"Gripper(Robot)", "Localization(Robot)", "ExternalEvent"};
  const auto add = [&](const std::string& model) {
    if (model.rfind("Vision(", 0) == 0) {
      vision.insert(model);
    } else if (std::find(robot_models.begin(), robot_models.end(), model) == robot_models.end()) {
      other.insert(model);
    }
  };
  for (const ScoredEpisode& e : episodes) {
    for (const std::string& m : e.truth_models) add(m);
    for (const auto& [isolator, ranked] : e.ranked) {
      for (const Candidate& c : ranked) add(c.model);
    }
  }
  std::vector<std::string> labels = {kNone};
  labels.insert(labels.end(), vision.begin(), vision.end());
  labels.insert(labels.end(), robot_models.begin(), robot_models.end());
  labels.insert(labels.end(), other.begin(), other.end());
  labels.push_back(kMultiple);
  return labels;
}

Interval WilsonInterval(int successes, int trials, double z) {
  if (trials <= 0) return {kNaN, kNaN};
  const double n = trials, p = static_cast<double>(successes) / n, z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half = z / denominator * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  // At 0 (n) of n the lower (upper) end is exactly 0 (1): centre and half-width are equal
  // there but for rounding, which would otherwise leave e.g. 3e-17.
  return {successes <= 0 ? 0.0 : std::max(0.0, centre - half),
          successes >= trials ? 1.0 : std::min(1.0, centre + half)};
}

DiagnosisScore ScoreDiagnosis(const std::vector<ScoredEpisode>& episodes, const std::vector<std::string>& isolators) {
  DiagnosisScore d;
  std::map<std::string, std::vector<double>> times, isolation_times;  // by class; "" for all
  for (const std::string& c : kFaultClasses) d.by_class[c] = {};
  for (const std::string& name : isolators) {
    for (const std::string& c : kFaultClasses) d.isolators[name].by_class[c] = {};
  }
  std::map<std::string, std::vector<int>> group_sizes;
  std::vector<double> wall;
  for (const ScoredEpisode& e : episodes) {
    wall.push_back(e.wall_time_s);
    if (e.faults.empty()) {
      ++d.fault_free;
      if (e.detected) ++d.fault_free_detected;
    }
    bool manifested_detected = false;
    for (const ScoredFault& f : e.faults) {
      const bool detected = FaultDetected(e, f);
      if (f.manifested && detected) manifested_detected = true;
      for (FaultDetection* into : {&d.overall, &d.by_class.at(f.type)}) {
        DetectionCount& count = !f.manifested ? into->unmanifested : f.consequence ? into->consequential : into->latent;
        ++count.count;
        if (detected) ++count.detected;
      }
      if (f.manifested && detected) {
        times[""].push_back(*e.detection_time_s - f.start_s);
        times[f.type].push_back(*e.detection_time_s - f.start_s);
        isolation_times[""].push_back(*e.isolation_time_s - f.start_s);
        isolation_times[f.type].push_back(*e.isolation_time_s - f.start_s);
      }
    }
    const bool any_fault_detected =
        std::any_of(e.faults.begin(), e.faults.end(), [&e](const ScoredFault& f) { return FaultDetected(e, f); });
    if (!e.faults.empty() && e.detected && !any_fault_detected) ++d.detected_before_fault_start;
    for (const std::string& name : isolators) {
      IsolatorDiagnosis& isolator = d.isolators.at(name);
      const auto it = e.ranked.find(name);
      if (e.detected && it != e.ranked.end()) {
        group_sizes[name].push_back(static_cast<int>(Group(it->second, e.threshold).size()));
      }
      if (e.truth_models.size() != 1) continue;
      const std::string truth_class = TruthLabel(e).class_label;
      const bool correct = manifested_detected && it != e.ranked.end() &&
                           Predict(it->second, e.threshold, true).label.class_label == truth_class;
      for (IsolationCount* into : {&isolator.overall, &isolator.by_class.at(truth_class)}) {
        ++into->episodes;
        if (manifested_detected) ++into->detected;
        if (correct) ++into->correct;
      }
      const auto before = e.ranked_at_detection.find(name);
      if (manifested_detected && before != e.ranked_at_detection.end()) {
        ++isolator.look.episodes;
        if (Predict(before->second, e.threshold, true).label.class_label == truth_class) {
          ++isolator.look.correct_at_detection;
        }
        if (correct) ++isolator.look.correct_after_look;
      }
    }
  }
  d.overall.time_to_detection_s = ComputeQuantiles(times[""]);
  d.overall.time_to_isolation_s = ComputeQuantiles(isolation_times[""]);
  for (const std::string& c : kFaultClasses) {
    d.by_class.at(c).time_to_detection_s = ComputeQuantiles(times[c]);
    d.by_class.at(c).time_to_isolation_s = ComputeQuantiles(isolation_times[c]);
  }
  d.false_alarm_95 = WilsonInterval(d.fault_free_detected, d.fault_free);
  d.wall_time_s = ComputeQuantiles(wall);
  for (const std::string& name : isolators) d.isolators.at(name).ambiguity = GroupsOf(group_sizes[name]);
  return d;
}

std::map<std::string, MultiFaultIsolation> ScoreMultiFault(const std::vector<ScoredEpisode>& episodes,
                                                           const std::vector<std::string>& isolators) {
  std::map<std::string, MultiFaultIsolation> out;
  std::map<std::string, std::vector<int>> group_sizes;
  for (const std::string& name : isolators) out[name] = {};
  for (const ScoredEpisode& e : episodes) {
    if (e.truth_models.size() < 2) continue;
    std::set<std::string> truth_types;
    for (const auto& [model, type] : e.truth_model_types) truth_types.insert(type);
    std::string pair;
    for (const std::string& type : truth_types) pair += (pair.empty() ? "" : "+") + type;
    const bool detected = std::any_of(e.faults.begin(), e.faults.end(),
                                      [&e](const ScoredFault& f) { return f.manifested && FaultDetected(e, f); });
    std::set<std::string> cause_models, cause_types;
    bool later = false;
    for (const ScoredFault& f : e.faults) {
      if (!f.manifested) continue;
      if (!FaultDetected(e, f)) {
        later = true;
        continue;
      }
      cause_models.insert(f.model);
      cause_types.insert(f.type);
    }
    for (const std::string& name : isolators) {
      MultiFaultIsolation& isolator = out.at(name);
      std::vector<MultiFaultCounts*> into = {&isolator.overall, &isolator.by_classes[pair]};
      for (MultiFaultCounts* c : into) ++c->episodes;
      const auto it = e.ranked.find(name);
      if (!detected || it == e.ranked.end()) continue;
      std::set<std::string> group_models, group_types;
      for (const Candidate* c : Group(it->second, e.threshold)) {
        group_models.insert(c->model);
        group_types.insert(c->type);
      }
      group_sizes[name].push_back(static_cast<int>(group_models.size()));
      const auto named = [](const std::set<std::string>& truth, const std::set<std::string>& group, bool all) {
        const auto in_group = [&group](const std::string& t) { return group.count(t) > 0; };
        return all ? std::all_of(truth.begin(), truth.end(), in_group)
                   : std::any_of(truth.begin(), truth.end(), in_group);
      };
      for (MultiFaultCounts* c : into) {
        ++c->detected;
        if (named(truth_types, group_types, true)) ++c->all_classes;
        if (named(truth_types, group_types, false)) ++c->any_class;
        if (named(e.truth_models, group_models, true)) ++c->all_instances;
        if (named(e.truth_models, group_models, false)) ++c->any_instance;
        if (later) ++c->started_later;
        if (cause_models.size() < 2) continue;
        ++c->with_causes;
        if (named(cause_types, group_types, true)) ++c->all_cause_classes;
        if (named(cause_models, group_models, true)) ++c->all_cause_instances;
      }
    }
  }
  for (const std::string& name : isolators) out.at(name).ambiguity = GroupsOf(group_sizes[name]);
  return out;
}

ProportionGap CompareProportions(int successes_a, int trials_a, int successes_b, int trials_b) {
  ProportionGap g;
  g.successes_a = successes_a;
  g.trials_a = trials_a;
  g.successes_b = successes_b;
  g.trials_b = trials_b;
  g.rate_a = trials_a > 0 ? static_cast<double>(successes_a) / trials_a : kNaN;
  g.rate_b = trials_b > 0 ? static_cast<double>(successes_b) / trials_b : kNaN;
  g.interval_a = WilsonInterval(successes_a, trials_a);
  g.interval_b = WilsonInterval(successes_b, trials_b);
  if (trials_a <= 0 || trials_b <= 0) {
    g.difference = kNaN;
    g.difference_95 = {kNaN, kNaN};
    return g;
  }
  g.difference = g.rate_a - g.rate_b;
  const double below_a = g.rate_a - g.interval_a.lower, above_a = g.interval_a.upper - g.rate_a;
  const double below_b = g.rate_b - g.interval_b.lower, above_b = g.interval_b.upper - g.rate_b;
  g.difference_95 = {g.difference - std::hypot(below_a, above_b), g.difference + std::hypot(above_a, below_b)};
  g.within_noise = g.difference_95.lower <= 0.0 && 0.0 <= g.difference_95.upper;
  return g;
}

RunComparison CompareRuns(const DiagnosisScore& a, const DiagnosisScore& b) {
  RunComparison r;
  const auto manifested = [](const FaultDetection& f, bool detected) {
    return detected ? f.consequential.detected + f.latent.detected : f.consequential.count + f.latent.count;
  };
  r.detection = CompareProportions(manifested(a.overall, true), manifested(a.overall, false),
                                   manifested(b.overall, true), manifested(b.overall, false));
  r.false_alarms = CompareProportions(a.fault_free_detected, a.fault_free, b.fault_free_detected, b.fault_free);
  for (const auto& [name, ia] : a.isolators) {
    const auto ib = b.isolators.find(name);
    if (ib == b.isolators.end()) continue;
    const IsolationCount &x = ia.overall, &y = ib->second.overall;
    r.isolators[name] = {CompareProportions(x.correct, x.detected, y.correct, y.detected),
                         CompareProportions(x.correct, x.episodes, y.correct, y.episodes)};
  }
  return r;
}

}  // namespace faultline::scoring::internal
