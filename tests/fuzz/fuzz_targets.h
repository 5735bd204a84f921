#pragma once
/// @file
/// The fuzz targets' entry functions. Each <name>_fuzz.cc defines one and, unless
/// FAULTLINE_FUZZ_NO_MAIN is defined, the LLVMFuzzerTestOneInput that calls it; the
/// normal build compiles them with FAULTLINE_FUZZ_NO_MAIN into fuzz_regression_test,
/// which replays tests/fuzz/corpus/<name>/ and tests/fuzz/regressions/<name>/.
///
/// An entry function feeds the bytes to one strict reader. The reader's documented
/// refusal of bad input (InputError, YamlError, std::invalid_argument where the API says
/// so) is a pass; anything else (a crash, a sanitizer report, another exception, a
/// broken round trip, which aborts) is a bug.

#include <cstddef>
#include <cstdint>

namespace faultline::fuzz {

/// isolation::ParseParams; an accepted file must build an IsolatorModel, write and read
/// back equal (WriteParams), and replay a bundled trace.
int ParamsYamlInput(const std::uint8_t* data, std::size_t size);
/// record::ParseTrace; an accepted trace is replayed through the isolator with the
/// default parameters.
int TraceFileInput(const std::uint8_t* data, std::size_t size);
/// record::ParseRecordLine; an accepted record must round-trip through ToJson/FromJson.
int EpisodeRecordInput(const std::uint8_t* data, std::size_t size);

// The readers built with FAULTLINE_BUILD_READERS (the simulator build, or the fuzz
// preset without it): their refusals are the types each file's comment names.

/// testbed::LoadScenarioFromString (YamlError, robots::UrdfError); an accepted scenario
/// must pass every validator sim::Episode runs, name existing plan objects and locations,
/// and fit the bundled parameters or say why (InputError).
int ScenarioYamlInput(const std::uint8_t* data, std::size_t size);
/// campaign::LoadCampaignFromString (YamlError, robots::UrdfError); the first episodes of
/// an accepted campaign must derive deterministically into faults sim::ValidateFault
/// accepts, on scenarios its parameters fit.
int CampaignYamlInput(const std::uint8_t* data, std::size_t size);
/// robots::LoadRobotModelFromString (UrdfError); an accepted model must be the tree
/// robot_model.h describes and give KDL a chain from its root to its last link.
int UrdfModelInput(const std::uint8_t* data, std::size_t size);

}  // namespace faultline::fuzz
