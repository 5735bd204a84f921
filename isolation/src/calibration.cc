#include "faultline/isolation/calibration.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace faultline::isolation {
namespace {

TypeCounts& At(std::array<TypeCounts, kNumFailureTypes>& c, FailureType t) {
  return c[static_cast<std::size_t>(t)];
}

// Zeroed next-symbol counts (TypeCounts::next) of a k-symbol alphabet.
std::vector<std::vector<double>> ZeroNextCounts(std::size_t k) {
  return std::vector<std::vector<double>>(static_cast<std::size_t>(kMaxRunClassEdge) * k, std::vector<double>(k, 0.0));
}

// The counts of `action` within the type's, zeroed (one entry per symbol) when new.
ActionTickCounts& ActionCounts(TypeCounts* c, const std::string& action) {
  auto [it, fresh] = c->by_action.try_emplace(action);
  if (fresh) {
    for (auto& row : it->second.emissions) row.assign(c->emissions[0].size(), 0.0);
    for (auto& table : it->second.next) table = ZeroNextCounts(c->emissions[0].size());
  }
  return it->second;
}

// Adds b's next-symbol counts into a's.
void AddNextCounts(const std::array<std::vector<std::vector<double>>, 2>& b,
                   std::array<std::vector<std::vector<double>>, 2>* a) {
  for (std::size_t z = 0; z < 2; ++z) {
    for (std::size_t row = 0; row < b[z].size(); ++row) {
      for (std::size_t y = 0; y < b[z][row].size(); ++y) (*a)[z][row][y] += b[z][row][y];
    }
  }
}

// The next-symbol counts after previous symbol p over the run lengths d with
// first <= d < end (TypeCounts::next's layout, k symbols).
std::vector<double> RunCounts(const std::vector<std::vector<double>>& next, std::size_t k, std::size_t p, int first,
                              int end) {
  std::vector<double> n(k, 0.0);
  for (int d = first; d < end && d <= kMaxRunClassEdge; ++d) {
    const std::vector<double>& row = next[static_cast<std::size_t>(d - 1) * k + p];
    for (std::size_t y = 0; y < k; ++y) n[y] += row[y];
  }
  return n;
}

// The lower edge of run class r and the lower edge of the next one (past the last: beyond
// every counted length).
std::pair<int, int> RunClassRange(const std::vector<int>& run_bins, std::size_t r) {
  return {run_bins[r], r + 1 < run_bins.size() ? run_bins[r + 1] : kMaxRunClassEdge + 1};
}

void CheckLatent(int latent) {
  if (latent != kSuccess && latent != kFailure) {
    throw std::invalid_argument("latent must be 0 (success) or 1 (failure), got " +
                                std::to_string(latent));
  }
}

// Smoothed distribution over counts; returns false (and leaves `out`) when there
// is no sample at all.
bool Smooth(const std::vector<double>& counts, double pseudocount, std::vector<double>* out) {
  const double total = std::accumulate(counts.begin(), counts.end(), 0.0);
  if (total <= 0.0) return false;
  const double denom = total + pseudocount * static_cast<double>(counts.size());
  out->resize(counts.size());
  for (std::size_t i = 0; i < counts.size(); ++i) (*out)[i] = (counts[i] + pseudocount) / denom;
  return true;
}

// Each type's no-evidence symbol (index 0) gets the pooled probability p0 in both rows; the
// other symbols of each row are rescaled to fill the rest.
void TieNoEvidence(double p0, std::vector<double>* row_s, std::vector<double>* row_f) {
  for (std::vector<double>* row : {row_s, row_f}) {
    const double rest = 1.0 - (*row)[0];
    for (std::size_t y = 1; y < row->size(); ++y) (*row)[y] *= rest > 0.0 ? (1.0 - p0) / rest : 0.0;
    (*row)[0] = p0;
  }
}

// The pooled smoothed probability of symbol 0 over both latents' counts.
double PooledNoEvidence(const std::vector<double>& s, const std::vector<double>& f, double pseudocount) {
  const double k = static_cast<double>(s.size());
  const double n = std::accumulate(s.begin(), s.end(), 0.0) + std::accumulate(f.begin(), f.end(), 0.0);
  return (s[0] + f[0] + 2.0 * pseudocount) / (n + 2.0 * k * pseudocount);
}

// Counts by check, in detection_checks order; a counted check not in the list throws.
std::vector<double> CheckCounts(const std::map<std::string, double>& counts, const std::vector<std::string>& checks) {
  std::vector<double> n(checks.size(), 0.0);
  for (const auto& [check, count] : counts) {
    const auto it = std::find(checks.begin(), checks.end(), check);
    if (it == checks.end()) {
      throw std::invalid_argument("detection check '" + check + "' of the records is not in the base's detection_checks");
    }
    n[static_cast<std::size_t>(it - checks.begin())] = count;
  }
  return n;
}

// Within one action: (n_a(x, y) + s P(y | x)) / (n_a(x) + s), P the type's estimate.
std::vector<double> TowardsPooled(const std::vector<double>& counts, const std::vector<double>& pooled, double s) {
  const double total = std::accumulate(counts.begin(), counts.end(), 0.0);
  std::vector<double> out(counts.size());
  for (std::size_t y = 0; y < counts.size(); ++y) out[y] = (counts[y] + s * pooled[y]) / (total + s);
  return out;
}

// Next-symbol tables in FailureModelParams::next_success's layout from `counts`
// (TypeCounts::next): each run class's row smoothed towards the same row of `towards_*`
// with s pseudo-observations (TowardsPooled), its no-evidence symbol tied across the pair
// when `tie_no_evidence`.
void SmoothNextTables(const std::array<std::vector<std::vector<double>>, 2>& counts, const std::vector<int>& run_bins,
                      std::size_t k, const std::vector<std::vector<double>>& towards_s,
                      const std::vector<std::vector<double>>& towards_f, double s, bool tie_no_evidence,
                      std::vector<std::vector<double>>* next_s, std::vector<std::vector<double>>* next_f) {
  next_s->assign(run_bins.size() * k, {});
  next_f->assign(run_bins.size() * k, {});
  for (std::size_t r = 0; r < run_bins.size(); ++r) {
    const auto [first, end] = RunClassRange(run_bins, r);
    for (std::size_t p = 0; p < k; ++p) {
      const std::size_t row = r * k + p;
      const std::vector<double> n_s = RunCounts(counts[0], k, p, first, end);
      const std::vector<double> n_f = RunCounts(counts[1], k, p, first, end);
      (*next_s)[row] = TowardsPooled(n_s, towards_s[row], s);
      (*next_f)[row] = TowardsPooled(n_f, towards_f[row], s);
      if (!tie_no_evidence) continue;
      const double total = std::accumulate(n_s.begin(), n_s.end(), 0.0) + std::accumulate(n_f.begin(), n_f.end(), 0.0);
      const double p0 = (n_s[0] + n_f[0] + s * (towards_s[row][0] + towards_f[row][0])) / (total + 2.0 * s);
      TieNoEvidence(p0, &(*next_s)[row], &(*next_f)[row]);
    }
  }
}

// The per-action tables of Calibrate's `by_action`, from the type's estimates in `m`.
void EstimateActionTables(const TypeCounts& c, FailureType t, const IsolatorParams& base, double pseudocount,
                          bool tie_no_evidence, const std::string& field, FailureModelParams* m,
                          std::vector<EstimateSupport>* support) {
  const double k = static_cast<double>(NumSymbols(t));
  const double s = k * pseudocount / m->evidence_weight;
  for (const auto& [action, a] : c.by_action) {
    const auto rel = base.relations.find(action);
    if (rel == base.relations.end() ||
        std::none_of(rel->second.begin(), rel->second.end(), [t](const Relation& r) { return r.type == t; })) {
      continue;  // counted, but this base does not relate the type to the action
    }
    const double n_s = std::accumulate(a.emissions[0].begin(), a.emissions[0].end(), 0.0);
    const double n_f = std::accumulate(a.emissions[1].begin(), a.emissions[1].end(), 0.0);
    if (n_s + n_f <= 0.0) continue;
    ActionEmissions e;
    const bool autoregressive = base.emissions == EmissionModel::kAutoregressive;
    e.evidence_weight = autoregressive ? 1.0 : a.runs / (n_s + n_f);
    e.cpt_success = TowardsPooled(a.emissions[0], m->cpt_success, s);
    e.cpt_failure = TowardsPooled(a.emissions[1], m->cpt_failure, s);
    if (tie_no_evidence) {
      // The action's pooled share of "no evidence", under the same prior.
      const double p0 = (a.emissions[0][0] + a.emissions[1][0] + s * (m->cpt_success[0] + m->cpt_failure[0])) /
                        (n_s + n_f + 2.0 * s);
      TieNoEvidence(p0, &e.cpt_success, &e.cpt_failure);
    }
    const std::string where = field + ".by_action." + action;
    support->push_back({where + ".cpt.success", n_s});
    support->push_back({where + ".cpt.failure", n_f});
    if (autoregressive) {
      SmoothNextTables(a.next, base.run_bins, static_cast<std::size_t>(k), m->next_success, m->next_failure,
                       k * pseudocount, tie_no_evidence, &e.next_success, &e.next_failure);
      for (std::size_t z = 0; z < 2; ++z) {
        double samples = 0.0;
        for (const std::vector<double>& row : a.next[z]) samples = std::accumulate(row.begin(), row.end(), samples);
        support->push_back({where + (z == 0 ? ".next.success" : ".next.failure"), samples});
      }
    }
    const double from_s = a.transitions_into[0][0] + a.transitions_into[0][1];
    if (from_s > 0.0) {
      const double s_onset = 2.0 * pseudocount;
      e.onset = (a.transitions_into[0][1] + s_onset * m->onset) / (from_s + s_onset);
      support->push_back({where + ".onset", from_s});
    }
    const bool detected_here = !a.detection[0].empty() || !a.detection[1].empty();
    if (!base.detection_checks.empty() && detected_here) {
      const double s_checks = static_cast<double>(base.detection_checks.size()) * pseudocount;
      for (std::size_t z = 0; z < 2; ++z) {
        const std::vector<double> n = CheckCounts(a.detection[z], base.detection_checks);
        (z == 0 ? e.check_success : e.check_failure) =
            TowardsPooled(n, z == 0 ? m->check_success : m->check_failure, s_checks);
        support->push_back({where + (z == 0 ? ".detection.success" : ".detection.failure"),
                            std::accumulate(n.begin(), n.end(), 0.0)});
      }
    }
    m->by_action[action] = std::move(e);
  }
}

}  // namespace

CalibrationCounts::CalibrationCounts() {
  for (FailureType t : kAllFailureTypes) {
    const auto n = static_cast<std::size_t>(NumSymbols(t));
    TypeCounts& c = At(counts_, t);
    for (auto& row : c.emissions) row.assign(n, 0.0);
    for (auto& table : c.next) table = ZeroNextCounts(n);
  }
}

void CalibrationCounts::AddTick(FailureType type, int latent, int symbol, int previous_symbol,
                                const std::string& action, int previous_run_length) {
  CheckLatent(latent);
  const auto check = [type](int y, int lowest) {
    if (y < lowest || y >= NumSymbols(type)) {
      throw std::invalid_argument("symbol " + std::to_string(y) + " is outside the " +
                                  std::string(FailureTypeKey(type)) + " alphabet");
    }
  };
  check(symbol, 0);
  check(previous_symbol, -1);  // -1: the action's first tick
  if (previous_symbol >= 0 && previous_run_length < 1) {
    throw std::invalid_argument("the previous symbol's run must have lasted at least one tick, got " +
                                std::to_string(previous_run_length));
  }
  TypeCounts& c = At(counts_, type);
  const auto z = static_cast<std::size_t>(latent);
  const auto y = static_cast<std::size_t>(symbol);
  // The row of (run length, previous symbol) in TypeCounts::next.
  const std::size_t row = previous_symbol < 0 ? 0
                                              : static_cast<std::size_t>(std::min(previous_run_length, kMaxRunClassEdge) - 1) *
                                                        c.emissions[0].size() +
                                                    static_cast<std::size_t>(previous_symbol);
  c.emissions[z][y] += 1.0;
  if (previous_symbol >= 0) c.next[z][row][y] += 1.0;
  if (previous_symbol != symbol) c.runs += 1.0;
  if (action.empty()) return;
  ActionTickCounts& a = ActionCounts(&c, action);
  a.emissions[z][y] += 1.0;
  if (previous_symbol >= 0) a.next[z][row][y] += 1.0;
  if (previous_symbol != symbol) a.runs += 1.0;
}

void CalibrationCounts::AddFirstNode(FailureType type, int latent) {
  CheckLatent(latent);
  At(counts_, type).first[static_cast<std::size_t>(latent)] += 1.0;
}

void CalibrationCounts::AddNodeTransition(FailureType type, int from_latent, int to_latent, const std::string& action) {
  CheckLatent(from_latent);
  CheckLatent(to_latent);
  const auto a = static_cast<std::size_t>(from_latent), b = static_cast<std::size_t>(to_latent);
  TypeCounts& c = At(counts_, type);
  c.transitions[a][b] += 1.0;
  if (!action.empty()) ActionCounts(&c, action).transitions_into[a][b] += 1.0;
}

void CalibrationCounts::AddOnsetTick(FailureType type, bool started) {
  (started ? At(counts_, type).onset_start : At(counts_, type).onset_stay) += 1.0;
}

void CalibrationCounts::AddDetection(FailureType type, int latent, const std::string& check,
                                     const std::string& action) {
  CheckLatent(latent);
  TypeCounts& c = At(counts_, type);
  c.detection[static_cast<std::size_t>(latent)][check] += 1.0;
  if (action.empty()) return;
  ActionCounts(&c, action).detection[static_cast<std::size_t>(latent)][check] += 1.0;
}

void CalibrationCounts::Merge(const CalibrationCounts& other) {
  for (FailureType t : kAllFailureTypes) {
    TypeCounts& a = At(counts_, t);
    const TypeCounts& b = other.counts(t);
    for (std::size_t z = 0; z < 2; ++z) {
      for (std::size_t y = 0; y < a.emissions[z].size(); ++y) a.emissions[z][y] += b.emissions[z][y];
      a.first[z] += b.first[z];
      for (std::size_t k = 0; k < 2; ++k) a.transitions[z][k] += b.transitions[z][k];
    }
    for (std::size_t z = 0; z < 2; ++z) {
      for (const auto& [check, n] : b.detection[z]) a.detection[z][check] += n;
    }
    AddNextCounts(b.next, &a.next);
    a.runs += b.runs;
    for (const auto& [action, tb] : b.by_action) {
      ActionTickCounts& ta = ActionCounts(&a, action);
      AddNextCounts(tb.next, &ta.next);
      for (std::size_t z = 0; z < 2; ++z) {
        for (std::size_t k = 0; k < 2; ++k) ta.transitions_into[z][k] += tb.transitions_into[z][k];
      }
      for (std::size_t z = 0; z < 2; ++z) {
        for (std::size_t y = 0; y < tb.emissions[z].size(); ++y) ta.emissions[z][y] += tb.emissions[z][y];
      }
      ta.runs += tb.runs;
      for (std::size_t z = 0; z < 2; ++z) {
        for (const auto& [check, n] : tb.detection[z]) ta.detection[z][check] += n;
      }
    }
    a.onset_stay += b.onset_stay;
    a.onset_start += b.onset_start;
  }
}

CalibrationResult Calibrate(const CalibrationCounts& counts, const IsolatorParams& base,
                            double pseudocount, bool tie_no_evidence, bool by_action) {
  if (!std::isfinite(pseudocount) || pseudocount < 0.0) {
    throw std::invalid_argument("pseudocount must be finite and >= 0");
  }
  CalibrationResult result{base, {}};
  for (FailureType t : kAllFailureTypes) {
    const TypeCounts& c = counts.counts(t);
    FailureModelParams& m = result.params.models[static_cast<std::size_t>(t)];
    const std::string field = "models." + std::string(FailureTypeKey(t));
    auto report = [&](const std::string& name, const std::vector<double>& n) {
      result.support.push_back({field + "." + name, std::accumulate(n.begin(), n.end(), 0.0)});
    };
    const double n_s = std::accumulate(c.emissions[0].begin(), c.emissions[0].end(), 0.0);
    const double n_f = std::accumulate(c.emissions[1].begin(), c.emissions[1].end(), 0.0);
    std::vector<double> p;
    if (Smooth(c.emissions[0], pseudocount, &p)) m.cpt_success = p;
    report("cpt.success", c.emissions[0]);
    if (Smooth(c.emissions[1], pseudocount, &p)) m.cpt_failure = p;
    report("cpt.failure", c.emissions[1]);
    if (tie_no_evidence) {
      TieNoEvidence(PooledNoEvidence(c.emissions[0], c.emissions[1], pseudocount), &m.cpt_success, &m.cpt_failure);
    }
    if (base.emissions == EmissionModel::kAutoregressive) {
      // The first-order rows over every run length, replicated per run class ...
      const std::size_t k = c.emissions[0].size();
      std::vector<std::vector<double>> first_s(k, m.cpt_success), first_f(k, m.cpt_failure);
      std::array<std::vector<double>, 2> samples{std::vector<double>(k, 0.0), std::vector<double>(k, 0.0)};
      for (std::size_t prev = 0; prev < k; ++prev) {
        const std::array<std::vector<double>, 2> n{RunCounts(c.next[0], k, prev, 1, kMaxRunClassEdge + 1),
                                                   RunCounts(c.next[1], k, prev, 1, kMaxRunClassEdge + 1)};
        for (std::size_t z = 0; z < 2; ++z) {
          std::vector<double> p_row;
          if (Smooth(n[z], pseudocount, &p_row)) (z == 0 ? first_s : first_f)[prev] = p_row;
          samples[z][prev] = std::accumulate(n[z].begin(), n[z].end(), 0.0);
        }
        if (tie_no_evidence) TieNoEvidence(PooledNoEvidence(n[0], n[1], pseudocount), &first_s[prev], &first_f[prev]);
      }
      std::vector<std::vector<double>> towards_s, towards_f;
      for (std::size_t r = 0; r < base.run_bins.size(); ++r) {
        towards_s.insert(towards_s.end(), first_s.begin(), first_s.end());
        towards_f.insert(towards_f.end(), first_f.begin(), first_f.end());
      }
      // ... and with several classes each class's rows smoothed towards them (one class: the
      // first-order rows themselves).
      if (base.run_bins.size() == 1) {
        m.next_success = std::move(towards_s);
        m.next_failure = std::move(towards_f);
      } else {
        SmoothNextTables(c.next, base.run_bins, k, towards_s, towards_f, static_cast<double>(k) * pseudocount,
                         tie_no_evidence, &m.next_success, &m.next_failure);
      }
      report("next.success", samples[0]);
      report("next.failure", samples[1]);
      m.evidence_weight = 1.0;
    } else {
      // Runs are pooled over both latents, as a run may span a fault's onset.
      if (n_s + n_f > 0.0) m.evidence_weight = c.runs / (n_s + n_f);
      result.support.push_back({field + ".evidence_weight", n_s + n_f});
    }
    const std::vector<double> first{c.first[0], c.first[1]};
    if (Smooth(first, pseudocount, &p)) m.prior_failure = p[1];
    report("prior", first);
    const std::vector<double> from_s{c.transitions[0][0], c.transitions[0][1]};
    if (Smooth(from_s, pseudocount, &p)) m.onset = p[1];
    report("onset", from_s);
    const std::vector<double> from_f{c.transitions[1][0], c.transitions[1][1]};
    if (Smooth(from_f, pseudocount, &p)) m.recovery = p[0];
    report("recovery", from_f);
    if (!base.detection_checks.empty()) {
      for (std::size_t z = 0; z < 2; ++z) {
        const std::vector<double> n = CheckCounts(c.detection[z], base.detection_checks);
        if (Smooth(n, pseudocount, &p)) (z == 0 ? m.check_success : m.check_failure) = p;
        report(z == 0 ? "detection.success" : "detection.failure", n);
      }
    }
    // After the type's CPTs, weight and check tables: the action tables are smoothed towards them.
    m.by_action.clear();
    if (by_action) EstimateActionTables(c, t, base, pseudocount, tie_no_evidence, field, &m, &result.support);
    const std::vector<double> hazard{c.onset_stay, c.onset_start};
    if (Smooth(hazard, pseudocount, &p)) m.tick_onset = p[1];
    report("tick_onset", hazard);
  }
  ValidateParams(result.params);
  return result;
}

namespace {

// log sigmoid(z) without overflow.
double LogSigmoid(double z) { return z >= 0.0 ? -std::log1p(std::exp(-z)) : z - std::log1p(std::exp(z)); }

// Labelled scores as the fit reads them: validated, each score's logit, Platt's targets.
struct PlattData {
  std::vector<double> logits;
  double positive_target = 1.0, negative_target = 0.0;
  std::size_t positives = 0;
};

PlattData ReadPlattData(std::span<const double> scores, std::span<const int> labels) {
  if (scores.size() != labels.size()) {
    throw std::invalid_argument("FitProbabilityMap: " + std::to_string(scores.size()) + " scores but " +
                                std::to_string(labels.size()) + " labels");
  }
  PlattData d;
  for (int y : labels) {
    if (y != 0 && y != 1) throw std::invalid_argument("FitProbabilityMap: label " + std::to_string(y) + " is not 0 or 1");
    d.positives += static_cast<std::size_t>(y);
  }
  const auto n_pos = static_cast<double>(d.positives);
  const double n_neg = static_cast<double>(labels.size()) - n_pos;
  d.positive_target = (n_pos + 1.0) / (n_pos + 2.0);
  d.negative_target = 1.0 / (n_neg + 2.0);
  d.logits.resize(scores.size());
  std::transform(scores.begin(), scores.end(), d.logits.begin(), ProbabilityMapLogit);
  return d;
}

double Loss(double slope, double intercept, const PlattData& d, std::span<const int> labels) {
  double loss = 0.0;
  for (std::size_t i = 0; i < d.logits.size(); ++i) {
    const double z = slope * d.logits[i] + intercept;
    const double target = labels[i] ? d.positive_target : d.negative_target;
    loss -= target * LogSigmoid(z) + (1.0 - target) * LogSigmoid(-z);
  }
  return loss;
}

}  // namespace

double ProbabilityMapLoss(const ProbabilityMap& map, std::span<const double> scores, std::span<const int> labels) {
  return Loss(map.slope, map.intercept, ReadPlattData(scores, labels), labels);
}

std::optional<ProbabilityMap> FitProbabilityMap(std::span<const double> scores, std::span<const int> labels) {
  const PlattData d = ReadPlattData(scores, labels);
  if (d.positives == 0 || d.positives == labels.size()) return std::nullopt;
  const std::vector<double>& logits = d.logits;
  const auto [lo, hi] = std::minmax_element(logits.begin(), logits.end());
  if (*hi - *lo < 1e-9) return std::nullopt;

  double a = 1.0, b = 0.0;
  double loss = Loss(a, b, d, labels);
  for (int iteration = 0; iteration < 200; ++iteration) {
    double ga = 0.0, gb = 0.0, haa = 0.0, hab = 0.0, hbb = 0.0;
    for (std::size_t i = 0; i < logits.size(); ++i) {
      const double x = logits[i];
      const double z = a * x + b;
      const double q = std::exp(LogSigmoid(z));
      const double r = q - (labels[i] ? d.positive_target : d.negative_target);
      const double w = q * (1.0 - q);
      ga += r * x;
      gb += r;
      haa += w * x * x;
      hab += w * x;
      hbb += w;
    }
    // The Hessian is positive definite for two distinct logits and q in (0, 1); the ridge
    // only guards q rounding to 0 or 1 at every pair.
    const double ridge = 1e-12 * (haa + hbb) + 1e-300;
    haa += ridge;
    hbb += ridge;
    const double det = haa * hbb - hab * hab;
    if (!(det > 0.0)) break;
    const double da = (hbb * ga - hab * gb) / det;
    const double db = (haa * gb - hab * ga) / det;
    double step = 1.0;
    double next = Loss(a - da, b - db, d, labels);
    for (int halving = 0; halving < 60 && !(next <= loss); ++halving) {
      step *= 0.5;
      next = Loss(a - step * da, b - step * db, d, labels);
    }
    if (!(next <= loss)) break;
    a -= step * da;
    b -= step * db;
    const bool converged = step * (std::abs(da) + std::abs(db)) < 1e-12 * (1.0 + std::abs(a) + std::abs(b));
    loss = next;
    if (converged) break;
  }
  if (!(a > 0.0) || !std::isfinite(a) || !std::isfinite(b)) return std::nullopt;
  return ProbabilityMap{a, b};
}

}  // namespace faultline::isolation
