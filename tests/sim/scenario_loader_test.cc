// The scenario loader: bundled files load, bad files name file, line and key.
#include <regex>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "faultline/isolation/strict_yaml.h"
#include "scenario_loader.h"
#include "test_paths.h"

namespace faultline::tools {
namespace {

using faultline::testing::SourcePath;
using ::testing::HasSubstr;

TEST(ScenarioLoader, BundledScenariosLoad) {
  for (const char* name : {"transport", "blocks_tower", "table"}) {
    const sim::Scenario s = LoadScenario(SourcePath(std::string("scenarios/") + name + ".yaml"));
    EXPECT_FALSE(s.plan.empty()) << name;
    EXPECT_FALSE(s.world.objects.empty()) << name;
  }
  const sim::Scenario t = LoadScenario(SourcePath("scenarios/transport.yaml"));
  EXPECT_EQ(t.name, "transport");
  EXPECT_EQ(t.seed, 7u);
  ASSERT_EQ(t.plan.size(), 4u);
  EXPECT_EQ(sim::ActionText(t, t.plan[2]), "move-to-loc(dest)");
  EXPECT_DOUBLE_EQ(t.world.objects[0].mass_kg, 0.1);
  EXPECT_EQ(t.world.camera.width, 640);
  const sim::Scenario b = LoadScenario(SourcePath("scenarios/blocks_tower.yaml"));
  EXPECT_EQ(sim::ActionText(b, b.plan[2]), "stack(green_block, red_block)");
  EXPECT_TRUE(LoadScenario(SourcePath("scenarios/table.yaml")).world.table.has_value());
}

// A valid scenario; each case replaces one line (line numbers are 1-based).
const char* kValid =
    "name: t\n"                                                                         // 1
    "seed: 1\n"                                                                         // 2
    "robot: {urdf: ../robots/urdf/faultline_mm.urdf, pose: [0.0, 0.0, 0.0]}\n"          // 3
    "objects:\n"                                                                        // 4
    "  - {name: a, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1, pose: [1.0, 0.0, 0.025, 0.0]}\n"  // 5
    "  - {name: b, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1, pose: [1.0, 0.5, 0.025, 0.0]}\n"  // 6
    "locations: {dest: [2.0, 0.0, 0.0]}\n"                                              // 7
    "plan: [move-to-obj(a), pick-up(a), \"stack(a, b)\", move-to-loc(dest)]\n";         // 8

std::string Replace(int line, const std::string& text) {
  std::string out;
  std::istringstream in(kValid);
  int n = 0;
  for (std::string l; std::getline(in, l);) out += (++n == line ? text : l) + "\n";
  return out;
}

struct BadScenario {
  const char* name;
  int line;           // line to replace
  std::string text;   // replacement
  const char* where;  // expected "file:line:" prefix's line and the key
  const char* what;
};

class ScenarioErrors : public ::testing::TestWithParam<BadScenario> {};

TEST_P(ScenarioErrors, NameFileLineAndKey) {
  const BadScenario& c = GetParam();
  try {
    LoadScenarioFromString(Replace(c.line, c.text), "bad.yaml", SourcePath("scenarios"));
    FAIL() << "expected YamlError";
  } catch (const yaml::YamlError& e) {
    EXPECT_THAT(e.what(), HasSubstr(std::string("bad.yaml:") + c.where)) << e.what();
    EXPECT_THAT(e.what(), HasSubstr(c.what)) << e.what();
  }
}

const std::string kObjA = "  - {name: a, shape: box, size: [0.05, 0.05, 0.05], mass: ";
INSTANTIATE_TEST_SUITE_P(
    Table, ScenarioErrors,
    ::testing::Values(
        BadScenario{"UnknownTopLevelKey", 2, "sede: 1", "2:1: sede", "unknown key 'sede'"},
        BadScenario{"UnknownObjectKey", 5, kObjA + "0.1, pose: [1.0, 0.0, 0.025, 0.0], weight: 2}", "5:",
                    "objects[0].weight: unknown key 'weight'"},
        BadScenario{"WrongType", 5, kObjA + "heavy, pose: [1.0, 0.0, 0.025, 0.0]}", "5:", "objects[0].mass"},
        BadScenario{"NegativeMass", 5, kObjA + "-0.1, pose: [1.0, 0.0, 0.025, 0.0]}", "5:",
                    "objects[0].mass: mass must be in (0, 50] kg"},
        BadScenario{"ObjectInsideAnother", 6,
                    "  - {name: b, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1, pose: [1.02, 0.0, 0.025, 0.0]}",
                    "6:", "objects[1].pose: object 'b' overlaps object 'a'"},
        BadScenario{"ObjectBelowFloor", 5, kObjA + "0.1, pose: [1.0, 0.0, 0.0, 0.0]}", "5:",
                    "object 'a' is below the floor"},
        BadScenario{"UnknownAction", 8, "plan: [fly-to(a)]", "8:", "plan[0]: unknown action 'fly-to'"},
        BadScenario{"UnknownObjectInPlan", 8, "plan: [pick-up(c)]", "8:", "plan[0]: unknown object 'c'"},
        BadScenario{"UnknownLocation", 8, "plan: [move-to-loc(home)]", "8:", "plan[0]: unknown location 'home'"},
        BadScenario{"WrongArity", 8, "plan: [\"pick-up(a, b)\"]", "8:", "pick-up takes 1 argument(s), got 2"},
        BadScenario{"UnquotedTwoArguments", 8, "plan: [stack(a, b)]", "8:", "quote actions with several arguments"},
        BadScenario{"MissingUrdf", 3, "robot: {urdf: nowhere.urdf, pose: [0.0, 0.0, 0.0]}", "3:",
                    "robot.urdf: URDF file"},
        BadScenario{"ShortPose", 3, "robot: {urdf: ../robots/urdf/faultline_mm.urdf, pose: [0.0, 0.0]}", "3:",
                    "robot.pose: expected 3 numbers, got 2"},
        BadScenario{"NanSize", 5,
                    "  - {name: a, shape: box, size: [.nan, 0.05, 0.05], mass: 0.1, pose: [1.0, 0.0, 0.025, 0.0]}",
                    "5:", "objects[0].size[0]"},
        BadScenario{"UnknownShape", 5,
                    "  - {name: a, shape: cone, size: [0.05, 0.05, 0.05], mass: 0.1, pose: [1.0, 0.0, 0.025, 0.0]}",
                    "5:", "unknown shape 'cone'"},
        BadScenario{"FaultsNotYetSupported", 2, "faults: [{type: vision}]", "2:", "fault injection is not implemented"},
        BadScenario{"MissingPlan", 8, "", "1:1:", "missing required key 'plan'"}),
    [](const ::testing::TestParamInfo<BadScenario>& param_info) { return std::string(param_info.param.name); });

TEST(ScenarioLoader, MissingFileNamesTheFile) {
  try {
    LoadScenario(SourcePath("scenarios/no_such.yaml"));
    FAIL();
  } catch (const yaml::YamlError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no_such.yaml"));
  }
}

}  // namespace
}  // namespace faultline::tools
