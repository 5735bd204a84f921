// `faultline hmm FILE.json`: runs the plain discrete HMM algorithms on a model and
// an observation sequence and prints one JSON object.
#include <iostream>
#include <limits>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "faultline/isolation/hmm.h"
#include "faultline/isolation/log_math.h"
#include "faultline/common/files.h"
#include "faultline/common/input_error.h"
#include "faultline/common/json_reader.h"

namespace faultline::cli {
namespace {

using common::AsDouble;
using common::AsInt;
using common::JsonObject;
using common::JsonPlace;
using common::ParseJson;
using common::ReadTextFile;

constexpr std::size_t kMaxHmmFileBytes = std::size_t{64} << 20;

Eigen::MatrixXd ReadMatrix(JsonObject& obj, const std::string& key) {
  const nlohmann::json& rows = obj.Array(key);
  if (rows.empty()) obj.Fail(key, "expected a non-empty list of rows");
  Eigen::MatrixXd m;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string row_key = obj.Path(key) + "[" + std::to_string(i) + "]";
    if (!rows[i].is_array() || rows[i].empty()) {
      throw InputError(obj.place().Describe(row_key) + "expected a non-empty list of numbers");
    }
    if (i == 0) m.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows[0].size()));
    if (static_cast<Eigen::Index>(rows[i].size()) != m.cols()) {
      throw InputError(obj.place().Describe(row_key) + "has " + std::to_string(rows[i].size()) +
                       " entries, row 0 has " + std::to_string(m.cols()));
    }
    for (std::size_t j = 0; j < rows[i].size(); ++j) {
      m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          AsDouble(rows[i][j], obj.place(), row_key + "[" + std::to_string(j) + "]");
    }
  }
  return m;
}

void RunHmm(const std::string& path) {
  const JsonPlace place{path, 0};
  const nlohmann::json doc = ParseJson(ReadTextFile(path, kMaxHmmFileBytes), place);
  JsonObject obj(doc, place);
  const std::vector<double> start = obj.Doubles("start");
  const Eigen::MatrixXd transition = ReadMatrix(obj, "transition");
  const Eigen::MatrixXd emission = ReadMatrix(obj, "emission");
  const nlohmann::json& obs_json = obj.Array("observations");
  std::vector<int> obs;
  obs.reserve(obs_json.size());
  for (std::size_t t = 0; t < obs_json.size(); ++t) {
    obs.push_back(AsInt(obs_json[t], place, "observations[" + std::to_string(t) + "]"));
  }
  obj.Finish();

  std::optional<isolation::DiscreteHmm> model;
  try {
    model.emplace(Eigen::Map<const Eigen::VectorXd>(start.data(), static_cast<Eigen::Index>(start.size())),
                  transition, emission);
  } catch (const std::invalid_argument& e) {
    throw InputError(path + ": " + e.what());
  }
  for (std::size_t t = 0; t < obs.size(); ++t) {
    if (obs[t] < 0 || obs[t] >= model->num_symbols()) {
      throw InputError(path + ": observations[" + std::to_string(t) + "] = " + std::to_string(obs[t]) +
                       " is outside the emission alphabet [0, " + std::to_string(model->num_symbols()) + ")");
    }
  }
  const double ll = isolation::LogLikelihood(*model, obs);
  if (ll == isolation::kLogZero) {
    throw InputError(path + ": the observations have probability 0 under the model");
  }
  const isolation::PosteriorResult fb = isolation::ForwardBackward(*model, obs);
  const isolation::ViterbiResult vit = isolation::Viterbi(*model, obs);
  nlohmann::json out;
  out["log_likelihood"] = ll;
  out["viterbi_path"] = vit.path;
  out["viterbi_log_probability"] = vit.log_probability;
  nlohmann::json post = nlohmann::json::array();
  for (Eigen::Index t = 0; t < fb.posteriors.rows(); ++t) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index i = 0; i < fb.posteriors.cols(); ++i) row.push_back(fb.posteriors(t, i));
    post.push_back(std::move(row));
  }
  out["posteriors"] = std::move(post);
  std::cout << out.dump() << "\n";
}

}  // namespace

void AddHmmCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("hmm", "Run Viterbi, forward-backward and the log-likelihood of a discrete HMM");
  cmd->footer(
      "FILE is a JSON object with keys start (length N), transition (N x N), emission (N x M) and\n"
      "observations (symbols in 0..M-1). Prints one JSON object: log_likelihood, viterbi_path,\n"
      "viterbi_log_probability, posteriors (T x N). All natural logs.");
  auto path = std::make_shared<std::string>();
  cmd->add_option("FILE", *path, "HMM file (JSON)")->required()->check(CLI::ExistingFile);
  cmd->callback([path] { RunHmm(*path); });
}

}  // namespace faultline::cli
