// The typed episode record: ToJson/FromJson round trips, schema-1 records read as they
// were meant, the faults' consequences derived for old schemas and checked for schema 4,
// later schemas and malformed records refused with the key named.
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "faultline/common/input_error.h"
#include "faultline/record/episode_record.h"
#include "faultline/record/record_diff.h"

namespace faultline::record {
namespace {

using ::testing::HasSubstr;

EpisodeRecord FullRecord() {
  EpisodeRecord r;
  r.version = "0.1.0";
  r.scenario = "transport";
  r.source = "scenarios/transport.yaml";
  r.control = "oracle";
  r.episode = 7;
  r.seed = 18446744073709551557ULL;  // above 2^63: must survive as unsigned
  r.status = kFailed;
  r.faults = {{"vision", "red_box", "degrade", 1, 0.5, false, 2.0, 0.8, true, 3.25, true},
              {"gripper", "robot", "weak", 2, 0.0, true, 0.0, 0.02, false, 0.0, false}};
  r.actions = {{"move-to-obj(red_box)", "success", "success", true, 0.0, 3.1, ""},
               {"pick-up(red_box)", "failure", "failure", true, 3.1, 6.0, "grasp: nothing held"},
               {"move-to-loc(dest)", "not_run", "not_run", false, 0.0, 0.0, ""}};
  // The vision fault (onset action 1, started) precedes the failed pick-up; the gripper
  // fault never started. Set by hand, not by FillConsequences, which the tests check.
  r.faults[0].consequence = true;
  r.faults[0].consequence_action = 1;
  r.faults[0].manifested_s = 3.5;
  r.detection = Detection{1, "pick-up(red_box)", 6.0, "holding(red_box) expected, the pads read 0.0 N", "held", ""};
  Isolation iso;
  iso.threshold = 0.5;
  for (const std::string& name : kIsolatorNames) {
    iso.isolators[name] = {{"Vision(red_box)", "vision", "red_box", 0.75, 0.625, 1},
                           {"Gripper(Robot)", "gripper", "robot", 0.125, 0.25, std::nullopt}};
    // Before the diagnostic look the order was the other way round.
    iso.at_detection[name] = {{"Gripper(Robot)", "gripper", "robot", 0.5, 0.375, 1},
                              {"Vision(red_box)", "vision", "red_box", 0.25, 0.25, std::nullopt}};
  }
  r.isolation = iso;
  r.onset_to_detection_s = 2.75;
  r.objects = {{"red_box", {1.0, 0.25, 0.025}, {1.0, 0.0, 0.0, 0.0}}};
  r.features = {{0, {0.1, 0.2, 0.3}, {{"Vision(red_box)", "001"}, {"ExternalEvent", "222"}}}};
  r.sim_time_s = 6.0;
  r.wall_time_s = 1.5;
  r.ticks = 61;
  r.worker = WorkerInfo{4242, 3, 110000};
  return r;
}

// `faultline replay`'s comparison: the machine's fields are not compared, the first other
// differing field is named with both values (nested lists by index), and a record read
// back from its line equals itself exactly.
TEST(FirstDifference, IgnoresTheMachinesFieldsAndNamesTheFirstOther) {
  const EpisodeRecord stored = FullRecord();
  EpisodeRecord replayed = ParseRecordLine(ToJson(stored).dump(), "test");
  EXPECT_EQ(FirstDifference(stored, replayed), std::nullopt);
  replayed.wall_time_s = 99.0;
  replayed.worker = std::nullopt;
  EXPECT_EQ(FirstDifference(stored, replayed), std::nullopt);
  replayed.isolation->isolators["exact"][1].probability = 0.25;
  replayed.ticks = 62;
  EXPECT_EQ(FirstDifference(stored, replayed), "isolation.exact[1].probability: stored 0.125, replayed 0.25");
  replayed.features.clear();
  EXPECT_EQ(FirstDifference(stored, replayed), "features: stored 1 entries, replayed 0");
}

// The counterfactual's reading, model by model: the first tick whose symbol differs (by
// name, "absent" where one record has no such tick), a model only one record has, and every
// isolator's probability of the removed fault's model in both.
TEST(FirstSymbolDifference, NamesTheFirstDifferingTickOrAMissingOne) {
  const EpisodeRecord stored = FullRecord();
  EpisodeRecord without = stored;
  EXPECT_EQ(FirstSymbolDifference(stored, without, "Vision(red_box)"), std::nullopt);
  without.features[0].models["Vision(red_box)"] = "011";
  const auto d = FirstSymbolDifference(stored, without, "Vision(red_box)");
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->action_index, 0);
  EXPECT_EQ(d->tick, 1);
  EXPECT_DOUBLE_EQ(d->time_s, 0.2);
  EXPECT_EQ(d->stored, "unobserved");
  EXPECT_EQ(d->replayed, "detected");
  EXPECT_EQ(FirstSymbolDifference(stored, without, "ExternalEvent"), std::nullopt);
  // One tick fewer (the episode ended sooner), and an action only one record has.
  without.features[0].models["ExternalEvent"] = "22";
  const auto shorter = FirstSymbolDifference(stored, without, "ExternalEvent");
  ASSERT_TRUE(shorter.has_value());
  EXPECT_EQ(shorter->tick, 2);
  EXPECT_EQ(shorter->stored, "displaced");
  EXPECT_EQ(shorter->replayed, "absent");
  without.features.push_back({1, {0.4}, {{"Gripper(Robot)", "1"}}});
  const auto extra = FirstSymbolDifference(stored, without, "Gripper(Robot)");
  ASSERT_TRUE(extra.has_value());
  EXPECT_EQ(extra->action_index, 1);
  EXPECT_EQ(extra->stored, "absent");
  EXPECT_EQ(extra->replayed, "holding");
  EXPECT_THROW(FirstSymbolDifference(stored, without, "Camera(red_box)"), std::invalid_argument);
}

TEST(CounterfactualComparison, ReadsTheEpisodeWithoutItsFaultAgainstTheStoredOne) {
  const EpisodeRecord stored = FullRecord();
  EpisodeRecord without = stored;
  without.faults.erase(without.faults.begin());
  without.status = kSucceeded;
  without.detection.reset();
  without.isolation.reset();
  without.features[0].models["Vision(red_box)"] = "011";
  const std::string text = CounterfactualComparison(stored, without, {stored.faults[0]});
  EXPECT_THAT(text,
              HasSubstr("without vision(red_box) degrade: onset action 1 + 0.50 s, started at 3.25 s, manifested\n"));
  EXPECT_THAT(text, HasSubstr("status: stored failed, without succeeded\n"));
  EXPECT_THAT(text, HasSubstr("detection: stored pick-up(red_box) by the held check at 6.00 s; without: none\n"));
  EXPECT_THAT(text, HasSubstr("symbols ExternalEvent: same\n"));
  EXPECT_THAT(text, HasSubstr("symbols Vision(red_box): first differ at action 0 tick 1 (0.20 s): stored unobserved, "
                              "without detected\n"));
  for (const std::string& isolator : kIsolatorNames) {
    EXPECT_THAT(text, HasSubstr(isolator + " Vision(red_box): stored 0.75, without no isolation\n"));
  }
}

TEST(EpisodeRecord, RoundTripsThroughJson) {
  const EpisodeRecord r = FullRecord();
  const nlohmann::json j = ToJson(r);
  EXPECT_EQ(j["schema"], kEpisodeSchema);
  EXPECT_EQ(FromJson(j, "test"), r);
  // And through text, as records travel in JSON Lines.
  EXPECT_EQ(ParseRecordLine(j.dump(), "test"), r);
  EXPECT_EQ(ToJson(FromJson(j, "test")), j);
}

TEST(EpisodeRecord, SyntheticRecordWithoutDetectionRoundTrips) {
  EpisodeRecord r;
  r.version = "0.1.0";
  r.scenario = "table";
  r.status = kCrashed;
  r.invalid_reason = "worker killed by signal SIGSEGV";
  EXPECT_EQ(FromJson(ToJson(r), "test"), r);
}

// The record as a writer of schema 4 to 7 wrote it: no fault's manifested_s (schema 8), no
// candidate's calibrated probability (schema 12).
// j without its candidates' calibrated probabilities, as schemas before 12 wrote it.
void EraseCalibrated(nlohmann::json* j) {
  for (const char* part : {"", "at_detection"}) {
    nlohmann::json& lists = *part ? (*j)["isolation"][part] : (*j)["isolation"];
    if (!lists.is_object()) continue;
    for (auto& [name, list] : lists.items()) {
      if (!list.is_array()) continue;
      for (nlohmann::json& c : list) c.erase("calibrated");
    }
  }
}

// j without the detection's object, as schemas before 13 wrote it.
void EraseDetectionObject(nlohmann::json* j) {
  if ((*j)["detection"].is_object()) (*j)["detection"].erase("object");
}

nlohmann::json OlderSchema(const EpisodeRecord& r, int schema) {
  nlohmann::json j = ToJson(r);
  j["schema"] = schema;
  for (nlohmann::json& f : j["faults"]) f.erase("manifested_s");
  EraseCalibrated(&j);
  EraseDetectionObject(&j);
  return j;
}

// r as read from an older schema: when its faults manifested is unknown, and each
// candidate's calibrated probability is its score.
EpisodeRecord WithoutManifestationTimes(EpisodeRecord r) {
  for (FaultTruth& f : r.faults) f.manifested_s.reset();
  if (r.isolation) {
    for (auto* lists : {&r.isolation->isolators, &r.isolation->at_detection}) {
      for (auto& [name, list] : *lists) {
        for (Candidate& c : list) c.calibrated = c.probability;
      }
    }
  }
  return r;
}

// The record as a schema-3 writer wrote it: no consequence fields on the faults, no check
// on the detection, no isolation at detection (no diagnostic look).
nlohmann::json SchemaThree(const EpisodeRecord& r) {
  nlohmann::json j = OlderSchema(r, 3);
  j["isolation"].erase("at_detection");
  j["detection"].erase("check");
  for (nlohmann::json& f : j["faults"]) {
    f.erase("consequence");
    f.erase("consequence_action");
  }
  return j;
}

// A schema-1 line as faultline 0.1.0 wrote it before the schema key existed: latency
// carried a copy of onset_to_detection_s as onset_to_isolation_s.
TEST(EpisodeRecord, ReadsSchemaOneRecords) {
  nlohmann::json j = SchemaThree(FullRecord());
  j.erase("schema");
  j.erase("control");
  j["latency"]["onset_to_isolation_s"] = 2.75;
  const EpisodeRecord r = FromJson(j, "old.jsonl:3");
  EXPECT_EQ(r.schema, 1);
  EXPECT_EQ(r.control, "oracle");  // written before the controllers used perception
  EXPECT_EQ(r.onset_to_detection_s, 2.75);
  EXPECT_EQ(r.faults, WithoutManifestationTimes(FullRecord()).faults);  // consequences derived
  EXPECT_EQ(r.detection->check, "effect");   // the only check there was
}

TEST(EpisodeRecord, DerivesTheConsequencesOfSchemaThreeRecords) {
  const EpisodeRecord r = FromJson(SchemaThree(FullRecord()), "old.jsonl:1");
  EXPECT_EQ(r.schema, 3);
  ASSERT_EQ(r.faults.size(), 2u);
  EXPECT_TRUE(r.faults[0].consequence);  // the pick-up (action 1) failed at its onset action
  EXPECT_EQ(r.faults[0].consequence_action, 1);
  EXPECT_FALSE(r.faults[1].consequence);  // never started
  EXPECT_EQ(r.faults[1].consequence_action, std::nullopt);
  // Written again, it is the current schema's record, equal to one that was never old (its
  // failure found by the only check there was).
  EpisodeRecord current = WithoutManifestationTimes(FullRecord());
  current.detection->check = "effect";
  current.isolation->at_detection.clear();
  EXPECT_EQ(ToJson(r), ToJson(current));
  EXPECT_EQ(FromJson(ToJson(r), "again").faults, r.faults);
}

// Schema 4 predates the diagnostic look: its isolation has no at_detection.
TEST(EpisodeRecord, ForestListsRoundTripAndAreOptional) {
  EpisodeRecord r = FullRecord();
  r.isolation->isolators[kForestIsolator] = {{"Gripper(Robot)", "gripper", "robot", 0.6, 0.6, 1},
                                             {"Vision(red_box)", "vision", "red_box", 0.0, 0.0, std::nullopt}};
  r.isolation->at_detection[kForestIsolator] = {{"Vision(red_box)", "vision", "red_box", 0.7, 0.7, 1}};
  const nlohmann::json j = ToJson(r);
  EXPECT_TRUE(j["isolation"].contains("forest"));
  EXPECT_EQ(FromJson(j, "test"), r);
  // Without a forest (params without a forest file) the record has no such key.
  EXPECT_FALSE(ToJson(FullRecord())["isolation"].contains("forest"));
}

TEST(EpisodeRecord, RefusesForestListsInSchemaFiveRecords) {
  EpisodeRecord r = FullRecord();
  r.isolation->isolators[kForestIsolator] = {};
  nlohmann::json j = OlderSchema(r, 5);
  EXPECT_THROW(FromJson(j, "old"), InputError);
  j["isolation"].erase("forest");
  EXPECT_FALSE(FromJson(j, "old").isolation->isolators.count(kForestIsolator));
}

TEST(EpisodeRecord, ProfileRoundTripsIsOptionalAndIsChecked) {
  EpisodeRecord r = FullRecord();
  r.profile = EpisodeProfile{2.5, 2.25, {{"render", 0.75, 0.5, 61}, {"perception", 1.0, 1.0, 61}}};
  nlohmann::json j = ToJson(r);
  EXPECT_EQ(FromJson(j, "test"), r);
  EXPECT_FALSE(ToJson(FullRecord()).contains("profile"));
  j["profile"]["stages"][0]["wall_s"] = -1.0;
  EXPECT_THAT([&] { FromJson(j, "p.jsonl:3"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("profile.stages[0].wall_s")));
  j["profile"]["stages"][0]["wall_s"] = 0.75;
  j["schema"] = 6;  // schema 6 has no profile
  EXPECT_THROW(FromJson(j, "old"), InputError);
}

// Schema 8's manifested_s: null when the fault did not manifest (or, in a record converted
// from an older schema, unknown); never set without manifested, never before the onset;
// unknown to older schemas.
TEST(EpisodeRecord, ManifestationTimeIsCheckedAndNewInSchemaEight) {
  nlohmann::json j = ToJson(FullRecord());
  EXPECT_EQ(j["faults"][0]["manifested_s"], 3.5);
  EXPECT_TRUE(j["faults"][1]["manifested_s"].is_null());
  j["faults"][0]["manifested_s"] = nullptr;  // unknown
  EXPECT_FALSE(FromJson(j, "t").faults[0].manifested_s.has_value());
  j["faults"][1]["manifested_s"] = 1.0;
  EXPECT_THAT([&] { FromJson(j, "m.jsonl:2"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("faults[1].manifested_s: set, but the fault did not manifest")));
  j["faults"][1]["manifested_s"] = nullptr;
  j["faults"][0]["manifested_s"] = 3.0;  // start_s is 3.25
  EXPECT_THAT([&] { FromJson(j, "m.jsonl:2"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("faults[0].manifested_s: before the fault started")));
  j["schema"] = 7;
  EXPECT_THAT([&] { FromJson(j, "m.jsonl:2"); }, ::testing::ThrowsMessage<InputError>(HasSubstr("unknown key 'manifested_s'")));
  for (auto& f : j["faults"]) f.erase("manifested_s");
  EraseCalibrated(&j);
  EraseDetectionObject(&j);
  EXPECT_FALSE(FromJson(j, "old").faults[0].manifested_s.has_value());
}

TEST(EpisodeRecord, ReadsSchemaFourRecordsWithoutALook) {
  nlohmann::json j = OlderSchema(FullRecord(), 4);
  j["isolation"].erase("at_detection");
  const EpisodeRecord r = FromJson(j, "old.jsonl:4");
  EXPECT_TRUE(r.isolation->at_detection.empty());
  EXPECT_EQ(r.isolation->isolators, WithoutManifestationTimes(FullRecord()).isolation->isolators);
}

// Schema 12's calibrated probability: read back as written, checked as a probability, and
// the score itself in older records (which had no probability maps).
TEST(EpisodeRecord, CalibratedProbabilityIsNewInSchemaTwelve) {
  nlohmann::json j = ToJson(FullRecord());
  EXPECT_EQ(j["isolation"]["exact"][0]["calibrated"], 0.625);
  EXPECT_EQ(FromJson(j, "t").isolation->isolators.at("exact")[0].calibrated, 0.625);
  j["isolation"]["exact"][0]["calibrated"] = 1.5;
  EXPECT_THAT([&] { FromJson(j, "m.jsonl:3"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("isolation.exact[0].calibrated: not in [0, 1]")));
  j["isolation"]["exact"][0].erase("calibrated");
  EXPECT_THAT([&] { FromJson(j, "m.jsonl:3"); }, ::testing::ThrowsMessage<InputError>(HasSubstr("calibrated")));
  j = ToJson(FullRecord());
  j["schema"] = 11;
  EraseCalibrated(&j);
  EraseDetectionObject(&j);
  const EpisodeRecord old = FromJson(j, "old");
  EXPECT_EQ(old.isolation->isolators.at("exact")[0].calibrated, 0.75);
  EXPECT_EQ(old.isolation->at_detection.at("paper")[0].calibrated, 0.5);
}

// Schema 13's detection.object: the object the check named, null for none; unknown to older
// schemas, whose records read with none.
TEST(EpisodeRecord, DetectionObjectIsNewInSchemaThirteen) {
  EpisodeRecord r = FullRecord();
  EXPECT_TRUE(ToJson(r)["detection"]["object"].is_null());
  r.detection->check = "seen";
  r.detection->object = "red_box";
  nlohmann::json j = ToJson(r);
  EXPECT_EQ(j["detection"]["object"], "red_box");
  EXPECT_EQ(FromJson(j, "t"), r);
  j["schema"] = 12;
  EXPECT_THAT([&] { FromJson(j, "o.jsonl:2"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("detection.object: unknown key 'object'")));
  EraseDetectionObject(&j);
  EXPECT_EQ(FromJson(j, "old").detection->object, "");
}

TEST(EpisodeRecord, RefusesConsequenceKeysInSchemaThreeRecords) {
  nlohmann::json j = ToJson(FullRecord());
  j["schema"] = 3;
  EXPECT_THAT([&] { FromJson(j, "old.jsonl:2"); }, ::testing::ThrowsMessage<InputError>(HasSubstr(
                                                       "old.jsonl:2: faults[0].consequence: unknown key 'consequence'")));
}

// Four actions around a fault with onset action 1: which of them is its consequence.
EpisodeRecord ConsequenceCase(const std::vector<std::string>& truths, bool started) {
  EpisodeRecord r;
  for (const std::string& truth : truths) {
    ActionOutcome a;
    a.action = "a";
    a.truth = truth;
    a.status = truth;
    a.ran = truth != "not_run";
    r.actions.push_back(a);
  }
  FaultTruth f;
  f.onset_action = 1;
  f.started = started;
  r.faults = {f};
  FillConsequences(&r);
  return r;
}

TEST(FillConsequences, FirstGroundTruthFailureAtOrAfterOnsetIsTheConsequence) {
  // Action 0 failed before the onset action: not this fault's; 2 is the first after it.
  const EpisodeRecord r = ConsequenceCase({"failure", "success", "failure", "failure"}, true);
  EXPECT_TRUE(r.faults[0].consequence);
  EXPECT_EQ(r.faults[0].consequence_action, 2);
  // The onset action itself counts (the fault acted while it ran).
  EXPECT_EQ(ConsequenceCase({"success", "failure", "not_run", "not_run"}, true).faults[0].consequence_action, 1);
}

TEST(FillConsequences, FailureOnlyBeforeOnsetIsNoConsequence) {
  const EpisodeRecord r = ConsequenceCase({"failure", "success", "success", "inExecution"}, true);
  EXPECT_FALSE(r.faults[0].consequence);
  EXPECT_EQ(r.faults[0].consequence_action, std::nullopt);
}

TEST(FillConsequences, AFaultThatNeverStartedHasNone) {
  const EpisodeRecord r = ConsequenceCase({"success", "failure", "not_run", "not_run"}, false);
  EXPECT_FALSE(r.faults[0].consequence);
  EXPECT_EQ(r.faults[0].consequence_action, std::nullopt);
}

TEST(FillConsequences, AnEpisodeWithoutActionsHasNone) {
  const EpisodeRecord r = ConsequenceCase({}, true);
  EXPECT_FALSE(r.faults[0].consequence);
}

// Schema-1 crashed/timeout records carried the planned faults' details and a null start_s.
TEST(EpisodeRecord, ReadsSchemaOneSyntheticRecords) {
  const nlohmann::json j = nlohmann::json::parse(R"({"version":"0.1.0","scenario":"table","source":"s.yaml",
    "episode":3,"seed":5,"status":"timeout","invalid_reason":"exceeded timeout_s = 40 s of wall time",
    "faults":[{"type":"external","mode":"move","target":"red_box","as":null,"onset_action":0,"onset_time_s":0.5,
               "persistent":true,"duration_s":1.0,"intensity":0.0,"direction_deg":0.0,"yaw_deg":0.0,
               "offset_m":[0.1,0.0],"started":false,"start_s":null,"manifested":false}],
    "actions":[],"detection":null,"isolation":null,"latency":null,"objects":[],"sim_time_s":0.0,
    "wall_time_s":40.1,"ticks":0,"features":[]})");
  const EpisodeRecord r = FromJson(j, "old.jsonl:4");
  ASSERT_EQ(r.faults.size(), 1u);
  EXPECT_FALSE(r.faults[0].started);
  EXPECT_EQ(r.faults[0].start_s, 0.0);
  EXPECT_EQ(r.status, kTimeout);
  EXPECT_FALSE(r.scored());
}

TEST(EpisodeRecord, RefusesALaterSchema) {
  nlohmann::json j = ToJson(FullRecord());
  j["schema"] = kEpisodeSchema + 1;
  EXPECT_THAT([&] { FromJson(j, "new.jsonl:1"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("new.jsonl:1: schema: record schema " +
                                                             std::to_string(kEpisodeSchema + 1) + " is newer")));
}

TEST(EpisodeRecord, NamesTheKeyOfAMalformedRecord) {
  struct Case {
    std::string what;
    std::function<void(nlohmann::json*)> edit;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"unknown key", [](nlohmann::json* j) { (*j)["colour"] = 1; }, "unknown key 'colour'"},
      {"unknown status", [](nlohmann::json* j) { (*j)["status"] = "ok"; }, "status: unknown status 'ok'"},
      {"unknown control", [](nlohmann::json* j) { (*j)["control"] = "magic"; }, "control: unknown control mode"},
      {"no control", [](nlohmann::json* j) { j->erase("control"); }, "missing required key 'control'"},
      {"negative seed", [](nlohmann::json* j) { (*j)["seed"] = -1; }, "seed: expected a non-negative integer"},
      {"fault type", [](nlohmann::json* j) { (*j)["faults"][0]["type"] = "cosmic"; }, "faults[0].type: unknown type"},
      {"probability", [](nlohmann::json* j) { (*j)["isolation"]["exact"][0]["probability"] = 1.5; },
       "isolation.exact[0].probability: not in [0, 1]"},
      {"missing isolator", [](nlohmann::json* j) { (*j)["isolation"].erase("flat"); }, "missing required key 'flat'"},
      {"detection without isolation", [](nlohmann::json* j) { (*j)["isolation"] = nullptr; },
       "missing or null although a failure was detected"},
      {"symbols vs ticks", [](nlohmann::json* j) { (*j)["features"][0]["models"]["ExternalEvent"] = "22"; },
       "2 symbols for 3 ticks"},
      {"unknown check", [](nlohmann::json* j) { (*j)["detection"]["check"] = "hunch"; },
       "detection.check: expected effect, held, grip, still, seen or pose, got 'hunch'"},
      {"no check", [](nlohmann::json* j) { (*j)["detection"].erase("check"); }, "missing required key 'check'"},
      {"no at_detection", [](nlohmann::json* j) { (*j)["isolation"].erase("at_detection"); },
       "missing required key 'at_detection'"},
      {"consequence missing", [](nlohmann::json* j) { (*j)["faults"][0].erase("consequence"); },
       "faults[0]: missing required key 'consequence'"},
      {"consequence_action missing", [](nlohmann::json* j) { (*j)["faults"][0].erase("consequence_action"); },
       "faults[0]: missing required key 'consequence_action'"},
      {"consequence not a bool", [](nlohmann::json* j) { (*j)["faults"][0]["consequence"] = 1; },
       "faults[0].consequence: expected true or false"},
      {"consequence_action out of range", [](nlohmann::json* j) { (*j)["faults"][0]["consequence_action"] = 3; },
       "faults[0].consequence_action: 3 is not an action index (the record has 3 actions)"},
      {"consequence_action negative", [](nlohmann::json* j) { (*j)["faults"][0]["consequence_action"] = -1; },
       "faults[0].consequence_action: -1 is not an action index"},
      {"consequence without its action", [](nlohmann::json* j) { (*j)["faults"][0]["consequence_action"] = nullptr; },
       "faults[0].consequence_action: null although consequence is true"},
      {"action without a consequence", [](nlohmann::json* j) { (*j)["faults"][1]["consequence_action"] = 1; },
       "faults[1].consequence_action: set although consequence is false"},
      {"consequence of a fault that never started",
       [](nlohmann::json* j) {
         (*j)["faults"][1]["consequence"] = true;
         (*j)["faults"][1]["consequence_action"] = 1;
       },
       "faults[1].consequence: disagrees with the record's actions: the fault never started"},
      {"consequence at an action that succeeded",
       [](nlohmann::json* j) { (*j)["faults"][0]["consequence_action"] = 0; },
       "faults[0].consequence_action: disagrees with the record's actions: the first action at or after onset "
       "action 1 that ran and failed by the ground truth is action 1"},
      {"no consequence although the pick-up failed",
       [](nlohmann::json* j) {
         (*j)["faults"][0]["consequence"] = false;
         (*j)["faults"][0]["consequence_action"] = nullptr;
       },
       "faults[0].consequence: disagrees with the record's actions"},
      {"schema-2 copy of the latency", [](nlohmann::json* j) { (*j)["latency"]["onset_to_isolation_s"] = 1.0; },
       "unknown key 'onset_to_isolation_s'"},
  };
  for (const Case& c : cases) {
    nlohmann::json j = ToJson(FullRecord());
    c.edit(&j);
    EXPECT_THAT([&] { FromJson(j, "r.jsonl:9"); }, ::testing::ThrowsMessage<InputError>(HasSubstr(c.message)))
        << c.what;
  }
}

}  // namespace
}  // namespace faultline::record
