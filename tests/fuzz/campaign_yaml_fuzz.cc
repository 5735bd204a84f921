// Fuzz target: the campaign file reader (campaign::LoadCampaignFromString), with the
// scenario and parameter files it names, and the derivation of episodes from it.
//
// Boundary: the reader and DeriveEpisode/EpisodeScenario, everything a campaign does
// before a worker builds a world; running the episodes needs the simulator and is not
// fuzzed. Relative paths resolve against scenarios/campaigns/, as for the bundled
// campaigns of the corpus.
#include <algorithm>
#include <cstdlib>
#include <string>

#include "faultline/campaign/campaign_spec.h"
#include "faultline/isolation/strict_yaml.h"
#include "faultline/robots/robot_model.h"
#include "faultline/sim/fault_spec.h"
#include "faultline/testbed/scenario_loader.h"
#include "fuzz_targets.h"

namespace faultline::fuzz {
namespace {

// Episodes derived per accepted campaign: enough to draw every fault class of a small
// campaign a few times, few enough to keep the executions fast.
constexpr int kEpisodesChecked = 16;

}  // namespace

int CampaignYamlInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  campaign::Campaign c;
  try {
    c = campaign::LoadCampaignFromString(text, "fuzz.yaml", FAULTLINE_SOURCE_DIR "/scenarios/campaigns");
  } catch (const yaml::YamlError&) {
    return 0;  // the documented refusal
  } catch (const robots::UrdfError&) {
    return 0;  // a scenario's URDF is bad (as for the scenario reader)
  }
  (void)campaign::ResolvedJson(c);
  // Every derived episode is one the simulator accepts: its scenario exists, its faults
  // pass sim::ValidateFault (what sim::Episode checks), at most two of different classes,
  // the parameters fit it, and the derivation is a pure function of (master seed, k).
  for (int k = 0; k < std::min(c.episodes, kEpisodesChecked); ++k) {
    const campaign::EpisodeSpec spec = campaign::DeriveEpisode(c, k);
    if (spec.scenario < 0 || spec.scenario >= static_cast<int>(c.scenarios.size())) std::abort();
    if (spec.faults.size() > 2) std::abort();
    if (spec.faults.size() == 2 && spec.faults[0].type == spec.faults[1].type) std::abort();
    const testbed::Scenario s = campaign::EpisodeScenario(c, spec);
    for (const sim::FaultSpec& f : s.faults) {
      sim::ValidateFault(f, static_cast<int>(s.world.objects.size()), static_cast<int>(s.plan.size()));
    }
    testbed::CheckParamsFitScenario(c.params, s);
    if (campaign::SpecJson(c, campaign::DeriveEpisode(c, k)) != campaign::SpecJson(c, spec)) std::abort();
  }
  return 0;
}

}  // namespace faultline::fuzz

#ifndef FAULTLINE_FUZZ_NO_MAIN
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return faultline::fuzz::CampaignYamlInput(data, size);
}
#endif
