#include <sstream>

#include "faultline/isolation/params_yaml.h"

namespace faultline::isolation {
namespace {

std::string RelationText(const Relation& r) {
  std::string text(FailureTypeKey(r.type));
  if (r.argument >= 0) text += "(arg" + std::to_string(r.argument + 1) + ")";
  return text;
}

void WriteCheckTables(std::ostream& out, const std::vector<std::string>& checks, const std::vector<double>& success,
                      const std::vector<double>& failure, const std::string& indent) {
  for (const auto& [name, table] : {std::pair{"success", &success}, std::pair{"failure", &failure}}) {
    out << indent << name << ": {";
    for (std::size_t c = 0; c < table->size(); ++c) out << (c ? ", " : "") << checks[c] << ": " << (*table)[c];
    out << "}\n";
  }
}

void WriteCpt(std::ostream& out, FailureType t, const std::vector<double>& cpt) {
  out << '{';
  for (int s = 0; s < NumSymbols(t); ++s) {
    out << (s ? ", " : "") << SymbolName(t, s) << ": " << cpt[static_cast<std::size_t>(s)];
  }
  out << '}';
}

// "cpt:" and its success and failure rows, the key at `indent`.
void WriteCpts(std::ostream& out, FailureType t, const std::vector<double>& success, const std::vector<double>& failure,
               const std::string& indent) {
  out << indent << "cpt:\n" << indent << "  success: ";
  WriteCpt(out, t, success);
  out << "\n" << indent << "  failure: ";
  WriteCpt(out, t, failure);
  out << "\n";
}

// "next:" and its success and failure tables (FailureModelParams::next_success), the key at
// `indent`; with several run classes each previous symbol maps every class's lower edge to its row.
void WriteNextTables(std::ostream& out, FailureType t, const std::vector<int>& run_bins,
                     const std::vector<std::vector<double>>& success, const std::vector<std::vector<double>>& failure,
                     const std::string& indent) {
  out << indent << "next:  # P(symbol | previous symbol" << (run_bins.size() > 1 ? ", the run it ends" : "")
      << ", latent)\n";
  const auto k = static_cast<std::size_t>(NumSymbols(t));
  for (const auto& [name, table] : {std::pair{"success", &success}, std::pair{"failure", &failure}}) {
    out << indent << "  " << name << ":\n";
    for (std::size_t prev = 0; prev < k; ++prev) {
      out << indent << "    " << SymbolName(t, static_cast<int>(prev)) << ":";
      if (run_bins.size() == 1) {
        out << " ";
        WriteCpt(out, t, (*table)[prev]);
        out << "\n";
        continue;
      }
      out << "\n";
      for (std::size_t r = 0; r < run_bins.size(); ++r) {
        out << indent << "      " << run_bins[r] << ": ";
        WriteCpt(out, t, (*table)[r * k + prev]);
        out << "\n";
      }
    }
  }
}

}  // namespace

std::string WriteParams(const IsolatorParams& p, const std::string& comment) {
  ValidateParams(p);
  std::ostringstream out;
  out.precision(12);
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  out << "version: " << p.version << "\n"
      << "mode: " << VerticalModeKey(p.mode) << "\n"
      << "emissions: " << EmissionModelKey(p.emissions) << "\n";
  if (p.run_bins.size() > 1) {
    out << "run_bins: [";
    for (std::size_t r = 0; r < p.run_bins.size(); ++r) out << (r ? ", " : "") << p.run_bins[r];
    out << "]  # run-length classes of the next-symbol tables, by lower edge [ticks]\n";
  }
  out
      << "threshold: " << p.threshold << "\n"
      << "carry_belief: " << (p.carry_belief ? "true" : "false") << "\n";
  if (!p.detection_checks.empty()) {
    out << "detection_checks: [";
    for (std::size_t c = 0; c < p.detection_checks.size(); ++c) out << (c ? ", " : "") << p.detection_checks[c];
    out << "]\n";
  }
  out << "\n"
      << "features:\n"
      << "  position_tolerance_m: " << p.features.position_tolerance_m << "\n"
      << "  shift_agreement_m: " << p.features.shift_agreement_m << "\n"
      << "  min_grip_fraction: " << p.features.min_grip_fraction << "\n"
      << "  min_grip_force_N: " << p.features.min_grip_force_N << "\n"
      << "  closed_gap_m: " << p.features.closed_gap_m << "\n"
      << "  finger_hold_tolerance_m: " << p.features.finger_hold_tolerance_m << "\n"
      << "  markers_frame: " << (p.features.markers_frame ? "true" : "false") << "\n"
      << "  drop_radius_m: " << p.features.drop_radius_m << "\n\n"
      << "baselines:\n"
      << "  flat_ticks_per_action: " << p.flat_ticks_per_action << "\n\n";
  if (p.probability_maps != ProbabilityMaps{}) {
    out << "probability_maps:  # calibrated probability = sigmoid(slope * logit(score) + intercept), the\n"
           "                   # scores first conditioned on some model having failed when `conditioned`\n";
    for (std::string_view name : kMappedIsolators) {
      const ProbabilityMap& map = *p.probability_maps.Find(name);
      out << "  " << name << ": {slope: " << map.slope << ", intercept: " << map.intercept
          << (map.conditioned ? ", conditioned: true" : "") << "}\n";
    }
    out << "\n";
  }
  out << "relations:\n";
  for (const auto& [action, related] : p.relations) {
    out << "  " << action << ": [";
    for (std::size_t i = 0; i < related.size(); ++i) out << (i ? ", " : "") << RelationText(related[i]);
    out << "]\n";
  }
  out << "\nmodels:\n";
  for (FailureType t : kAllFailureTypes) {
    const FailureModelParams& m = p.models[static_cast<std::size_t>(t)];
    out << "  " << FailureTypeKey(t) << ":\n"
        << "    prior: " << m.prior_failure << "\n"
        << "    onset: " << m.onset << "\n"
        << "    recovery: " << m.recovery << "\n"
        << "    tick_onset: " << m.tick_onset << "\n"
        << "    evidence_weight: " << m.evidence_weight << "\n";
    WriteCpts(out, t, m.cpt_success, m.cpt_failure, "    ");
    if (!p.detection_checks.empty()) {
      out << "    detection:  # P(the check that found the failure | latent at the failed action)\n";
      WriteCheckTables(out, p.detection_checks, m.check_success, m.check_failure, "      ");
    }
    if (!m.by_action.empty()) out << "    by_action:  # the emissions within these actions\n";
    for (const auto& [action, e] : m.by_action) {
      out << "      " << action << ":\n";
      if (e.onset) out << "        onset: " << *e.onset << "\n";
      out << "        evidence_weight: " << e.evidence_weight << "\n";
      WriteCpts(out, t, e.cpt_success, e.cpt_failure, "        ");
      if (p.emissions == EmissionModel::kAutoregressive) {
        WriteNextTables(out, t, p.run_bins, e.next_success, e.next_failure, "        ");
      }
      if (e.check_success.empty()) continue;
      out << "        detection:\n";
      WriteCheckTables(out, p.detection_checks, e.check_success, e.check_failure, "          ");
    }
    if (p.emissions == EmissionModel::kAutoregressive) {
      WriteNextTables(out, t, p.run_bins, m.next_success, m.next_failure, "    ");
    }
  }
  return out.str();
}

}  // namespace faultline::isolation
