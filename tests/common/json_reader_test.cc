// The strict JSON reader (faultline/common/json_reader.h): what nlohmann alone accepts or
// throws as a bug (a repeated key, a number beyond double) is bad input named by place.
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "faultline/common/input_error.h"
#include "faultline/common/json_reader.h"

namespace faultline::common {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const JsonPlace kLine3{"t.jsonl", 3};

TEST(ParseJson, DuplicateKeyIsNamedWithItsPath) {
  EXPECT_THAT([] { ParseJson(R"({"event":"episode","objects":["a"],"objects":["b"]})", kLine3); },
              ThrowsMessage<InputError>(HasSubstr("t.jsonl:3: objects: duplicate key 'objects'")));
  EXPECT_THAT([] { ParseJson(R"({"observe":{"objects":[{"p":[0,0,0]},{"p":[0,0,0],"p":[1,1,1]}]}})", kLine3); },
              ThrowsMessage<InputError>(HasSubstr("t.jsonl:3: observe.objects[1].p: duplicate key 'p'")));
  EXPECT_THAT([] { ParseJson("{\n \"campaign\": {\"episodes\": 3,\n \"episodes\": 4}}", JsonPlace{"campaign.json", 0}); },
              ThrowsMessage<InputError>(HasSubstr("campaign.json: campaign.episodes: duplicate key 'episodes'")));
}

TEST(ParseJson, EqualKeysInDifferentObjectsAreFine) {
  const nlohmann::json j = ParseJson(R"({"a":{"x":1},"b":{"x":2},"c":[{"x":3},{"x":4}]})", kLine3);
  EXPECT_EQ(j["c"][1]["x"], 4);
}

TEST(ParseJson, NumberBeyondDoubleIsAnInputErrorNamingTheKey) {
  EXPECT_THAT([] { ParseJson(R"({"event":"tick","time_s":1e400})", kLine3); },
              ThrowsMessage<InputError>(HasSubstr("t.jsonl:3: time_s: number out of range")));
  EXPECT_THAT([] { ParseJson(R"({"start":[0.5,-1e400]})", kLine3); },
              ThrowsMessage<InputError>(HasSubstr("t.jsonl:3: start: number out of range")));
}

TEST(ParseJson, SyntaxErrorNamesTheByte) {
  EXPECT_THAT([] { ParseJson(R"({"a":)", kLine3); },
              ThrowsMessage<InputError>(HasSubstr("t.jsonl:3: invalid JSON at byte 6")));
}

TEST(AsInt, OutOfRangeNamesTheValue) {
  EXPECT_THAT([] { AsInt(nlohmann::json(99999999999LL), kLine3, "episodes"); },
              ThrowsMessage<InputError>(HasSubstr("t.jsonl:3: episodes: integer 99999999999 is out of range")));
}

}  // namespace
}  // namespace faultline::common
