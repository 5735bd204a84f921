#pragma once
/// @file
/// Did a manifested fault's own model see anything of it? The bound the symbols put on any
/// isolator that reads them (used by report.cc, tested directly).
///
/// A fault's model *saw evidence* of it when, at a tick at or after the fault's start, the
/// emission factor exact mode reads (IsolatorModel::Emissions: the action's own tables, the
/// evidence weight, under autoregressive emissions given the previous symbol) is larger under
/// failure than under success. Without such a tick the model's symbols cannot raise its
/// belief above its prior probability of having failed: every path of the latents that has
/// the model failed from the fault's start on has an emission product at most that of the
/// all-success path, in exact mode and the flat baseline alike, so the posterior odds are at
/// most the prior odds. Only the detection can lift it then: its check, and in exact mode its
/// meaning that some model failed (which names the one model the others' evidence leaves).

#include <map>
#include <set>
#include <string>
#include <vector>

#include "faultline/isolation/isolator.h"
#include "faultline/isolation/params.h"
#include "faultline/record/episode_record.h"

namespace faultline::scoring::internal {

/// One manifested fault of an episode.
struct FaultEvidence {
  std::string model;          ///< "Vision(red_box)", "Gripper(Robot)", ...
  std::string type;           ///< vision | gripper | localization | external
  bool by_detection = false;  ///< such a tick at or before the detection
  bool by_end = false;        ///< such a tick at all (the diagnostic look's included)
  bool cause = false;         ///< begun at or before the detection (a possible cause of it)
};

/// The evidence of each manifested fault of `record` (record order), its features replayed
/// through `model` (the record's ReplayModel). Without a detection every fault is listed as
/// seeing none. Throws InputError naming `where` for features that do not fit, as Reisolate.
std::vector<FaultEvidence> SymbolEvidence(const record::EpisodeRecord& record, const isolation::IsolatorModel& model,
                                          const std::string& where);

struct EvidenceCounts {
  int faults = 0;
  int by_detection = 0;
  int by_end = 0;
};

/// Over the detected scored episodes (`detected`: their episode indices, the report's rule):
struct EvidenceScore {
  std::map<std::string, EvidenceCounts> single;  ///< by class: the fault of each one-fault episode
  std::map<std::string, EvidenceCounts> multi;   ///< by class: the faults of the others
  int multi_episodes = 0;            ///< episodes with two or more manifested faults
  int multi_every_by_detection = 0;  ///< ... every fault with evidence by the detection
  int multi_every_by_end = 0;        ///< ... every fault with evidence at all
  int multi_cause_episodes = 0;      ///< episodes with two or more causes (FaultEvidence::cause)
  int multi_every_cause_by_end = 0;  ///< ... every cause with evidence at all
};

/// Scores `records` (origins[i] names record i in messages; "record i" when empty).
EvidenceScore ScoreEvidence(const std::vector<record::EpisodeRecord>& records, const std::vector<std::string>& origins,
                            const std::set<int>& detected, const isolation::IsolatorParams& params);

}  // namespace faultline::scoring::internal
