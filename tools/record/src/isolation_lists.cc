#include "faultline/record/isolation_lists.h"

#include <optional>

namespace faultline::record {

std::vector<Candidate> CandidatesOf(const isolation::IsolatorModel& model, const isolation::IsolationResult& result,
                                   const isolation::ProbabilityMap& map) {
  std::vector<bool> listed(static_cast<std::size_t>(model.num_instances()), false);
  std::vector<Candidate> out;
  auto add = [&](int instance, double probability, int onset_action) {
    const isolation::ModelInstance& m = model.instances().at(static_cast<std::size_t>(instance));
    const std::string target =
        m.object < 0 ? std::string("robot") : model.object_names().at(static_cast<std::size_t>(m.object));
    out.push_back({m.name, std::string(isolation::FailureTypeKey(m.type)), target, probability, probability,
                   onset_action < 0 ? std::nullopt : std::optional<int>(onset_action)});
    listed[static_cast<std::size_t>(instance)] = true;
  };
  for (const isolation::ModelBelief& b : result.beliefs) add(b.instance, b.probability, b.onset_action);
  for (int i = 0; i < model.num_instances(); ++i) {
    if (!listed[static_cast<std::size_t>(i)]) add(i, 0.0, -1);
  }
  std::vector<double> scores;
  for (const Candidate& c : out) scores.push_back(c.probability);
  const std::vector<double> calibrated = isolation::CalibratedProbabilities(map, scores, result.detected);
  for (std::size_t k = 0; k < out.size(); ++k) out[k].calibrated = calibrated[k];
  return out;
}

std::map<std::string, std::vector<Candidate>> IsolateAll(const isolation::IsolatorModel& model,
                                                         const isolation::IsolatorState& state) {
  const isolation::ProbabilityMaps& maps = model.params().probability_maps;
  std::map<std::string, std::vector<Candidate>> by;
  by["exact"] = CandidatesOf(model, isolation::Isolate(model, state, isolation::VerticalMode::kExact), maps.exact);
  by["paper"] = CandidatesOf(model, isolation::Isolate(model, state, isolation::VerticalMode::kPaper), maps.paper);
  by["flat"] = CandidatesOf(model, isolation::IsolateFlat(model, state), maps.flat);
  by["relation_only"] = CandidatesOf(model, isolation::IsolateRelationOnly(model, state));
  return by;
}

}  // namespace faultline::record
