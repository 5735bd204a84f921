// The typed episode record: ToJson/FromJson round trips, schema-1 records read as they
// were meant, later schemas and malformed records refused with the key named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "faultline/common/input_error.h"
#include "faultline/record/episode_record.h"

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
  r.detection = Detection{1, "pick-up(red_box)", 6.0, "holding(red_box) not perceived"};
  Isolation iso;
  iso.threshold = 0.5;
  for (const std::string& name : kIsolatorNames) {
    iso.isolators[name] = {{"Vision(red_box)", "vision", "red_box", 0.75, 1},
                           {"Gripper(Robot)", "gripper", "robot", 0.125, std::nullopt}};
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

// A schema-1 line as faultline 0.1.0 wrote it before the schema key existed: latency
// carried a copy of onset_to_detection_s as onset_to_isolation_s.
TEST(EpisodeRecord, ReadsSchemaOneRecords) {
  nlohmann::json j = ToJson(FullRecord());
  j.erase("schema");
  j.erase("control");
  j["latency"]["onset_to_isolation_s"] = 2.75;
  const EpisodeRecord r = FromJson(j, "old.jsonl:3");
  EXPECT_EQ(r.schema, 1);
  EXPECT_EQ(r.control, "oracle");  // written before the controllers used perception
  EXPECT_EQ(r.onset_to_detection_s, 2.75);
  EXPECT_EQ(r.faults, FullRecord().faults);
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
              ::testing::ThrowsMessage<InputError>(HasSubstr("new.jsonl:1: schema: record schema 4 is newer")));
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
