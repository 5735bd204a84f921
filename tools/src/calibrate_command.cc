#include "calibrate_command.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include <fmt/format.h>

#include "commands.h"
#include "faultline/isolation/params_yaml.h"
#include "run_command.h"

namespace faultline::tools {
namespace {

namespace fs = std::filesystem;

struct ActiveWindow {
  isolation::FailureType type;
  std::string target;  // object name, or "robot"
  double start_s = 0.0;
  double end_s = 0.0;  // infinity when persistent
};

std::vector<ActiveWindow> Windows(const nlohmann::json& record) {
  std::vector<ActiveWindow> out;
  for (const auto& f : record.at("faults")) {
    if (!f.at("started").get<bool>()) continue;
    const auto type = isolation::ParseFailureType(f.at("type").get<std::string>());
    if (!type) continue;
    const double start = f.at("start_s").get<double>();
    out.push_back({*type, f.at("target").get<std::string>(), start,
                   f.at("persistent").get<bool>() ? std::numeric_limits<double>::infinity()
                                                  : start + f.at("duration_s").get<double>()});
  }
  return out;
}

// "Vision(red_box)" -> (kVision, "red_box"); robot-level models -> (type, "robot").
std::optional<std::pair<isolation::FailureType, std::string>> ParseModelName(const std::string& name) {
  for (isolation::FailureType t : isolation::kAllFailureTypes) {
    const std::string label(isolation::FailureTypeLabel(t));
    if (name.rfind(label, 0) != 0) continue;
    if (!isolation::IsPerObject(t)) return std::make_pair(t, std::string("robot"));
    if (name.size() > label.size() + 2 && name[label.size()] == '(' && name.back() == ')') {
      return std::make_pair(t, name.substr(label.size() + 1, name.size() - label.size() - 2));
    }
  }
  return std::nullopt;
}

std::vector<fs::path> RecordFiles(const std::vector<std::string>& inputs) {
  std::vector<fs::path> files;
  for (const std::string& in : inputs) {
    const fs::path p(in);
    if (fs::is_directory(p)) {
      std::vector<fs::path> found;
      for (const auto& e : fs::directory_iterator(p)) {
        const std::string name = e.path().filename().string();
        if (name.rfind("episodes", 0) == 0 && e.path().extension() == ".jsonl") found.push_back(e.path());
      }
      if (found.empty()) throw InputError(in + ": no episodes*.jsonl in this folder");
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (fs::is_regular_file(p)) {
      files.push_back(p);
    } else {
      throw InputError(in + ": no such file or folder");
    }
  }
  return files;
}

}  // namespace

void CountEpisode(const nlohmann::json& record, const std::string& where, isolation::CalibrationCounts* counts) {
  if (!record.contains("features") || !record.contains("faults")) {
    throw InputError(where + ": record has no 'features' or 'faults' (not a faultline episode record)");
  }
  const std::vector<ActiveWindow> windows = Windows(record);
  struct Chain {
    isolation::FailureType type;
    std::vector<int> node_latents;
  };
  std::map<std::string, Chain> chains;  // per model instance, its related actions in order
  for (const auto& action : record.at("features")) {
    const auto& times = action.at("times");
    for (const auto& [name, symbols_json] : action.at("models").items()) {
      const auto parsed = ParseModelName(name);
      if (!parsed) throw InputError(fmt::format("{}: unknown model '{}' in features", where, name));
      const auto [type, target] = *parsed;
      const std::string symbols = symbols_json.get<std::string>();
      if (symbols.size() != times.size()) {
        throw InputError(fmt::format("{}: model '{}' has {} symbols for {} ticks", where, name, symbols.size(),
                                     times.size()));
      }
      auto active_at = [&](double t) {
        for (const ActiveWindow& w : windows) {
          const bool matches = w.type == type && (!isolation::IsPerObject(type) || w.target == target);
          if (matches && t >= w.start_s && t < w.end_s) return true;
        }
        return false;
      };
      bool node_failed = false;
      bool started_here = false;
      bool seen_success = false;
      for (std::size_t i = 0; i < symbols.size(); ++i) {
        const int y = symbols[i] - '0';
        if (y < 0 || y >= isolation::NumSymbols(type)) {
          throw InputError(fmt::format("{}: model '{}' has symbol '{}' outside its alphabet", where, name, symbols[i]));
        }
        const bool f = active_at(times[i].get<double>());
        counts->AddTick(type, f ? 1 : 0, y, /*new_run=*/i == 0 || symbols[i] != symbols[i - 1]);
        if (!f) seen_success = true;
        if (f && !node_failed && seen_success) started_here = true;
        node_failed = node_failed || f;
      }
      if (started_here) {
        // Hazard of a fault starting within the action: success ticks, then the onset tick.
        for (std::size_t i = 0; i < symbols.size(); ++i) {
          const bool f = active_at(times[i].get<double>());
          counts->AddOnsetTick(type, f);
          if (f) break;
        }
      }
      Chain& chain = chains.try_emplace(name, Chain{type, {}}).first->second;
      chain.node_latents.push_back(node_failed ? 1 : 0);
    }
  }
  for (const auto& [name, chain] : chains) {
    counts->AddFirstNode(chain.type, chain.node_latents.front());
    for (std::size_t n = 1; n < chain.node_latents.size(); ++n) {
      counts->AddNodeTransition(chain.type, chain.node_latents[n - 1], chain.node_latents[n]);
    }
  }
}

void AddCalibrateCommand(CLI::App& app) {
  struct Options {
    std::vector<std::string> inputs;
    std::string out_path;
    std::string base_path;
    double pseudocount = 1.0;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("calibrate", "Estimate isolator CPTs and rates from labelled episode records");
  cmd->add_option("episodes", opt->inputs, "Campaign folders (episodes*.jsonl) or JSONL files")->required();
  cmd->add_option("--out", opt->out_path, "Parameter file to write (YAML)")->required();
  cmd->add_option("--base", opt->base_path, "Parameters to start from (default: the bundled ones)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--pseudocount", opt->pseudocount, "Additive smoothing per outcome")->check(CLI::NonNegativeNumber);
  cmd->callback([opt] {
    const isolation::IsolatorParams base =
        isolation::LoadParamsFile(opt->base_path.empty() ? DefaultParamsPath() : opt->base_path);
    isolation::CalibrationCounts counts;
    int episodes = 0;
    for (const fs::path& file : RecordFiles(opt->inputs)) {
      std::ifstream in(file);
      std::string line;
      int line_no = 0;
      while (std::getline(in, line)) {
        ++line_no;
        if (line.empty()) continue;
        const std::string where = fmt::format("{}:{}", file.string(), line_no);
        nlohmann::json record;
        try {
          record = nlohmann::json::parse(line);
        } catch (const nlohmann::json::parse_error& e) {
          throw InputError(where + ": not JSON: " + e.what());
        }
        const std::string status = record.value("status", "");
        if (status == "crashed" || status == "timeout" || status == "invalid") continue;
        CountEpisode(record, where, &counts);
        ++episodes;
      }
    }
    if (episodes == 0) throw InputError("no usable episode records in the inputs");
    const isolation::CalibrationResult result = isolation::Calibrate(counts, base, opt->pseudocount, /*tie_no_evidence=*/true);
    std::string comment = fmt::format(
        "Calibrated by `faultline calibrate` from {} episodes (pseudocount {:g}; the no-evidence symbols\n"
        "unobserved, idle and no_reference tied across latents). Samples per estimate:\n",
        episodes, opt->pseudocount);
    for (const isolation::EstimateSupport& s : result.support) {
      comment += fmt::format("  {}: {:g}\n", s.field, s.samples);
      std::cerr << fmt::format("{:<44} {:>10g} samples\n", s.field, s.samples);
    }
    const std::string tmp = opt->out_path + ".tmp";
    {
      std::ofstream out(tmp, std::ios::trunc);
      out << isolation::WriteParams(result.params, comment);
      out.flush();
      if (!out) throw InputError(opt->out_path + ": cannot write");
    }
    fs::rename(tmp, opt->out_path);
    std::cerr << fmt::format("calibrate: {} episodes -> {}\n", episodes, opt->out_path);
  });
}

}  // namespace faultline::tools
