// `faultline isolate --params P.yaml TRACE.jsonl`: replays a recorded plan trace
// through the isolator and prints the ranked candidate causes.
#include <iostream>
#include <map>

#include <fmt/format.h>

#include "commands.h"
#include "faultline/isolation/params_yaml.h"
#include "faultline/common/input_error.h"
#include "faultline/record/trace_file.h"
#include "faultline/version.h"

namespace faultline::cli {
namespace {

using record::LoadTraceFile;
using record::ToJson;
using record::TraceFile;
using record::TraceTruth;

struct IsolateOptions {
  std::string params_path;
  std::string trace_path;
  bool json = false;
};

std::string ActionLabel(const isolation::ActionRecord& a) {
  std::string args;
  for (const std::string& x : a.args) args += (args.empty() ? "" : ", ") + x;
  return a.action + "(" + args + ")";
}

// The ranked candidates; with a probability map, each one's calibrated probability beside
// its score (the threshold reads the score).
void PrintIsolation(const isolation::IsolationResult& r, const std::string& title, const isolation::ProbabilityMap& map) {
  std::vector<double> scores;
  for (const isolation::ModelBelief& b : r.beliefs) scores.push_back(b.probability);
  const std::vector<double> mapped = isolation::CalibratedProbabilities(map, scores, r.detected);
  std::map<int, double> calibrated_of;  // by instance
  for (std::size_t k = 0; k < mapped.size(); ++k) calibrated_of[r.beliefs[k].instance] = mapped[k];
  const auto calibrated = [&](const isolation::ModelBelief& b) {
    return map == isolation::ProbabilityMap{} ? std::string()
                                              : fmt::format(" (calibrated {:.3f})", calibrated_of.at(b.instance));
  };
  fmt::print("{} (threshold {:.2f}):\n", title, r.threshold);
  if (r.candidates.empty()) fmt::print("  no model reaches the threshold: cause not isolated\n");
  int rank = 0;
  for (const isolation::ModelBelief& b : r.candidates) {
    const std::string onset = b.onset_action < 0 ? std::string()
                                                 : fmt::format("   onset: action {} at {:.1f} s",
                                                               b.onset_action, b.onset_time_s);
    fmt::print("  {}. {:<24} P(failure) = {:.3f}{}{}\n", ++rank, b.name, b.probability, calibrated(b), onset);
  }
  std::string others;
  for (const isolation::ModelBelief& b : r.beliefs) {
    if (!b.isolated) others += fmt::format("{}{} {:.3f}", others.empty() ? "" : ", ", b.name, b.probability);
  }
  if (!others.empty()) fmt::print("  not isolated: {}\n", others);
}

void RunIsolate(const IsolateOptions& opt) {
  const isolation::IsolatorParams params = isolation::LoadParamsFile(opt.params_path);
  const TraceFile file = LoadTraceFile(opt.trace_path);
  isolation::ReplayResult result;
  try {
    const isolation::IsolatorModel model(params, file.trace.objects);
    result = isolation::Replay(model, file.trace);
  } catch (const isolation::ReplayError& e) {
    throw InputError(opt.trace_path + ":" + std::to_string(file.lines.at(e.event())) + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    throw InputError(opt.trace_path + ": " + e.what());
  }
  if (opt.json) {
    nlohmann::json out = ToJson(result);
    out["trace"] = opt.trace_path;
    out["name"] = file.name;
    out["primary_mode"] = std::string(isolation::VerticalModeKey(params.mode));
    nlohmann::json truth = nlohmann::json::array();
    for (const TraceTruth& t : file.truth) truth.push_back({{"type", t.type}, {"target", t.target}});
    out["truth"] = std::move(truth);
    out["version"] = kVersion;
    std::cout << out.dump() << "\n";
    return;
  }
  fmt::print("trace: {}{}\n", opt.trace_path, file.name.empty() ? "" : " (" + file.name + ")");
  fmt::print("actions:\n");
  for (const isolation::ActionRecord& a : result.actions) {
    std::string related;
    for (const std::string& r : a.related) related += (related.empty() ? "" : ", ") + r;
    fmt::print("  {} {:<28} {:<11} {:6.1f}-{:6.1f} s {:4} ticks  models: {}\n", a.index, ActionLabel(a),
               isolation::ActionStatusKey(a.status), a.start_time_s, a.end_time_s, a.num_ticks,
               related.empty() ? "-" : related);
  }
  if (!result.failure_detected) {
    fmt::print("no failure detected: nothing to isolate\n");
  } else {
    fmt::print("failure detected: action {} at {:.1f} s\n", result.failed_action, result.detection_time_s);
    const bool exact_primary = params.mode == isolation::VerticalMode::kExact;
    const isolation::ProbabilityMaps& maps = params.probability_maps;
    if (result.looked) {
      PrintIsolation(exact_primary ? result.exact_at_detection : result.paper_at_detection,
                     "primary mode at detection, before the diagnostic look", exact_primary ? maps.exact : maps.paper);
    }
    PrintIsolation(exact_primary ? result.exact : result.paper,
                   exact_primary ? "HHMM, exact mode (primary)" : "HHMM, paper mode (primary)",
                   exact_primary ? maps.exact : maps.paper);
    PrintIsolation(exact_primary ? result.paper : result.exact, exact_primary ? "HHMM, paper mode" : "HHMM, exact mode",
                   exact_primary ? maps.paper : maps.exact);
    PrintIsolation(result.flat, "baseline: flat HMM", maps.flat);
    std::string related;
    for (const isolation::ModelBelief& b : result.relation_only.candidates) {
      related += (related.empty() ? "" : ", ") + b.name;
    }
    fmt::print("baseline: relation table: {} (uniform)\n", related);
  }
  if (!file.truth.empty()) {
    std::string truth;
    for (const TraceTruth& t : file.truth) {
      truth += fmt::format("{}{}{}", truth.empty() ? "" : "; ", t.type, t.target.empty() ? "" : "(" + t.target + ")");
    }
    fmt::print("injected (recorded ground truth, not seen by the isolator): {}\n", truth);
  }
}

}  // namespace

void AddIsolateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("isolate", "Replay a recorded plan trace through the HHMM isolator");
  cmd->footer("TRACE is JSONL (see README, 'Trace format'). Both vertical-transition modes are\n"
              "reported; the parameter file's `mode` is the primary one.");
  auto opt = std::make_shared<IsolateOptions>();
  cmd->add_option("--params", opt->params_path, "Isolator parameter file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("TRACE", opt->trace_path, "Plan trace (JSONL)")->required()->check(CLI::ExistingFile);
  cmd->add_flag("--json", opt->json, "Print one JSON object instead of text");
  cmd->callback([opt] { RunIsolate(*opt); });
}

}  // namespace faultline::cli
