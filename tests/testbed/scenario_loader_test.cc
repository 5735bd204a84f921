// The scenario loader: bundled files load, bad files name file, line and key.
#include <regex>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "faultline/isolation/strict_yaml.h"
#include "faultline/testbed/scenario_loader.h"
#include "test_paths.h"

namespace faultline::testbed {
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
  ASSERT_EQ(t.world.markers.size(), 2u);
  EXPECT_EQ(t.world.markers[1].name, "east");
  EXPECT_EQ(t.world.markers[1].center_xy_m, Eigen::Vector2d(3.2, -0.1));
  EXPECT_DOUBLE_EQ(t.world.markers[1].diameter_m, 0.25);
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

TEST(ScenarioLoader, ControlIsPerceivedUnlessTheFileSaysOracle) {
  EXPECT_EQ(LoadScenarioFromString(kValid, "p.yaml", SourcePath("scenarios")).control, ControlMode::kPerceived);
  EXPECT_EQ(LoadScenarioFromString(std::string(kValid) + "control: oracle\n", "o.yaml", SourcePath("scenarios")).control,
            ControlMode::kOracle);
}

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

// A plan of `n` actions.
std::string PlanOf(int n) {
  std::string plan = "plan: [move-to-loc(dest)";
  for (int i = 1; i < n; ++i) plan += ", move-to-loc(dest)";
  return plan + "]";
}
// `n` objects named o0, o1, ... in a row, one per line.
std::string ObjectsOf(int n) {
  std::string objects;
  for (int i = 0; i < n; ++i) {
    if (i > 0) objects += "\n";
    objects += fmt::format("  - {{name: o{}, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1, pose: [1.0, {}, 0.025, 0.0]}}",
                           i, 0.1 * i);
  }
  return objects;
}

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
        // The base box is 0.5 x 0.4 m around the robot's pose: (0.2, 0.1) is inside it.
        BadScenario{"ObjectInsideTheRobot", 5, kObjA + "0.1, pose: [0.2, 0.1, 0.025, 0.0]}", "5:",
                    "objects[0].pose: object 'a' starts inside the robot's base"},
        BadScenario{"ObjectOffTheFloor", 5, kObjA + "0.1, pose: [1.0e9, 0.0, 0.025, 0.0]}", "5:",
                    "objects[0].pose: position off the floor (|x| and |y| at most 20 m)"},
        BadScenario{"RobotOffTheFloor", 3, "robot: {urdf: ../robots/urdf/faultline_mm.urdf, pose: [0.0, -1e9, 0.0]}",
                    "3:", "robot.pose: position off the floor"},
        BadScenario{"LocationOffTheFloor", 7, "locations: {dest: [25.0, 0.0, 0.0]}", "7:",
                    "locations.dest: position off the floor"},
        BadScenario{"MarkerWithoutPosition", 7, "markers: [{name: m, diameter: 0.2}]", "7:",
                    "markers[0]: missing required key 'position'"},
        BadScenario{"TinyMarker", 7, "markers: [{name: m, position: [1.0, 1.0], diameter: 0.01}]", "7:",
                    "markers[0].diameter"},
        BadScenario{"DuplicateMarker", 7,
                    "markers: [{name: m, position: [1.0, 1.0]}, {name: m, position: [2.0, 1.0]}]", "7:",
                    "markers[1].name: duplicate marker name 'm'"},
        BadScenario{"UnknownControlMode", 2, "control: telepathic", "2:", "control: unknown control mode 'telepathic'"},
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
        // Faults: each replaces the seed line (2) with a faults list.
        BadScenario{"FaultsNotAList", 2, "faults: {type: vision}", "2:", "faults: expected a list"},
        BadScenario{"UnknownFaultType", 2, "faults: [{type: cosmic, onset: {action: 0}}]", "2:",
                    "faults[0].type: unknown fault type 'cosmic'"},
        BadScenario{"UnknownFaultMode", 2, "faults: [{type: vision, mode: blur, target: a, onset: {action: 0}}]",
                    "2:", "faults[0].mode: unknown vision mode 'blur' (expected degrade, misidentify, flicker)"},
        BadScenario{"UnknownFaultKey", 2, "faults: [{type: vision, target: a, onset: {action: 0}, strength: 2}]",
                    "2:", "faults[0].strength: unknown key 'strength'"},
        BadScenario{"UnknownFaultTarget", 2, "faults: [{type: external, target: c, onset: {action: 0}}]", "2:",
                    "faults[0].target: unknown object 'c'"},
        BadScenario{"VisionFaultWithoutTarget", 2, "faults: [{type: vision, onset: {action: 0}}]", "2:",
                    "faults[0]: missing required key 'target'"},
        BadScenario{"RobotFaultWithTarget", 2, "faults: [{type: gripper, target: a, onset: {action: 1}}]", "2:",
                    "faults[0].target: has no meaning for gripper weak faults"},
        BadScenario{"MisidentifyWithoutAs", 2,
                    "faults: [{type: vision, mode: misidentify, target: a, onset: {action: 0}}]",
                    "2:", "faults[0]: missing required key 'as'"},
        BadScenario{"MisidentifiedAsItself", 2,
                    "faults: [{type: vision, mode: misidentify, target: a, as: a, onset: {action: 0}}]", "2:",
                    "faults[0].as: an object cannot be misidentified as itself"},
        BadScenario{"AsWithoutMisidentify", 2, "faults: [{type: vision, target: a, as: b, onset: {action: 0}}]", "2:",
                    "faults[0].as: has no meaning for vision degrade faults"},
        BadScenario{"MissingOnset", 2, "faults: [{type: vision, target: a}]", "2:",
                    "faults[0]: missing required key 'onset'"},
        BadScenario{"OnsetBeyondThePlan", 2, "faults: [{type: vision, target: a, onset: {action: 4}}]", "2:",
                    "faults[0].onset.action: onset action 4 is not in the plan of 4 actions"},
        BadScenario{"NegativeOnsetTime", 2, "faults: [{type: vision, target: a, onset: {action: 0, time_s: -1}}]",
                    "2:", "faults[0].onset.time_s: onset time must be finite and >= 0 s"},
        BadScenario{"OnsetActionNotAnInteger", 2, "faults: [{type: vision, target: a, onset: {action: first}}]", "2:",
                    "faults[0].onset.action: expected an integer"},
        BadScenario{"IntensityAboveOne", 2, "faults: [{type: vision, target: a, intensity: 1.5, onset: {action: 0}}]",
                    "2:", "faults[0].intensity: degrade intensity must be in [0, 1]"},
        BadScenario{"IntensityNotANumber", 2, "faults: [{type: gripper, intensity: strong, onset: {action: 1}}]", "2:",
                    "faults[0].intensity: expected a number"},
        BadScenario{"DriftTooFast", 2,
                    "faults: [{type: localization, mode: drift, intensity: 11, onset: {action: 0}}]", "2:",
                    "faults[0].intensity: drift rate must be in [0, 10] m/s"},
        BadScenario{"NanDirection", 2, "faults: [{type: localization, direction_deg: .nan, onset: {action: 0}}]", "2:",
                    "faults[0].direction_deg: expected a finite number"},
        BadScenario{"YawOfABias", 2, "faults: [{type: localization, yaw_deg: 5, onset: {action: 0}}]", "2:",
                    "faults[0].yaw_deg: has no meaning for localization bias faults"},
        BadScenario{"JumpYawBeyondHalfATurn", 2,
                    "faults: [{type: localization, mode: jump, yaw_deg: 270, onset: {action: 0}}]", "2:",
                    "faults[0].yaw_deg: jump yaw error must be in [-180, 180] deg"},
        BadScenario{"DurationOfAPersistentFault", 2,
                    "faults: [{type: vision, target: a, duration_s: 2, onset: {action: 0}}]", "2:",
                    "faults[0].duration_s: a persistent fault has no duration"},
        BadScenario{"ZeroDuration", 2,
                    "faults: [{type: vision, target: a, persistent: false, duration_s: 0, onset: {action: 0}}]", "2:",
                    "faults[0].duration_s: duration must be finite and > 0 s"},
        BadScenario{"PersistentNotABool", 2,
                    "faults: [{type: vision, target: a, persistent: maybe, onset: {action: 0}}]",
                    "2:", "faults[0].persistent"},
        BadScenario{"IntensityOfAKnock", 2,
                    "faults: [{type: external, mode: knock, target: a, intensity: 2, onset: {action: 0}}]", "2:",
                    "faults[0].intensity: has no meaning for external knock faults"},
        BadScenario{"ZeroOffset", 2, "faults: [{type: external, target: a, offset: [0, 0], onset: {action: 0}}]", "2:",
                    "faults[0].offset: move offset length must be in (0, 10] m"},
        BadScenario{"ShortOffset", 2, "faults: [{type: external, target: a, offset: [0.3], onset: {action: 0}}]", "2:",
                    "faults[0].offset: expected 2 numbers, got 1"},
        BadScenario{"SecondFaultNamed", 2,
                    "faults: [{type: vision, target: a, onset: {action: 0}}, "
                    "{type: gripper, mode: slip, onset: {action: 1}}]",
                    "2:", "faults[1].mode: unknown gripper mode 'slip'"},
        BadScenario{"MissingPlan", 8, "", "1:1:", "missing required key 'plan'"},
        BadScenario{"SecondPlan", 2, "plan: [pick-up(a)]", "8:1: plan", "duplicate key 'plan' (first at line 2)"},
        BadScenario{"KeyThatIsAList", 2, "? [a, b]\n: 1", "2:3:", "a mapping key must be a name (a scalar)"},
        BadScenario{"PlanBeyondTheIsolatorsLimit", 8, PlanOf(257), "8:7: plan",
                    "257 actions, more than the limit of 256 (the isolator's max_nodes)"},
        BadScenario{"ObjectsBeyondTheCamerasLabels", 6, ObjectsOf(253), "5:3: objects",
                    "254 objects, more than the limit of 253 (the camera labels each object's pixels with one byte)"},
        BadScenario{"UrdfIsADirectory", 3, "robot: {urdf: ../robots/urdf, pose: [0.0, 0.0, 0.0]}", "3:",
                    "is a directory, not a URDF file"},
        // Found by the scenario_yaml fuzz target: the file system's lookup fails (a name
        // beyond NAME_MAX, 255 bytes), which once escaped as a std::filesystem_error.
        BadScenario{"UrdfNameTooLong", 3, "robot: {urdf: " + std::string(300, 'u') + ".urdf, pose: [0.0, 0.0, 0.0]}",
                    "3:", "cannot be looked up: File name too long"},
        BadScenario{"ImpossibleReach", 2, "manipulation: {lift_m: 0.1, reach_m: -0.5}", "2:29: manipulation.reach_m",
                    "reach_m must be finite and > 0, got -0.5"},
        BadScenario{"UnknownPerceptionKey", 2, "perception: {min_match: 0.5}", "2:14: perception.min_match",
                    "unknown key 'min_match'"},
        BadScenario{"MonitorReachInverted", 2, "monitor: {reach_min_m: 0.9}", "2:11: monitor.reach_min_m",
                    "reach_min_m (0.9) must be below reach_max_m (0.8)"},
        BadScenario{"DepthNoiseProbability", 2, "depth_noise: {dropout_prob: 1.5}", "2:15: depth_noise.dropout_prob",
                    "dropout_prob"},
        BadScenario{"PerceptionIntegerField", 2, "perception: {pixel_stride: 1.5}", "2:28: perception.pixel_stride",
                    "integer"}),
    [](const ::testing::TestParamInfo<BadScenario>& param_info) { return std::string(param_info.param.name); });

// Every tuning section sets its struct's fields by name and leaves the rest at the defaults.
TEST(ScenarioLoader, ParameterSectionsSetTheirFields) {
  const Scenario s = LoadScenarioFromString(
      Replace(2,
              "seed: 1\nnavigation: {max_speed_mps: 0.3}\nmanipulation: {reach_m: 0.5, lift_m: 0.1}\n"
              "success_checks: {position_tolerance_m: 0.04}\nservo: {mimic_erp: 0.3}\n"
              "depth_noise: {dropout_prob: 0.01}\nperception: {min_match_score: 0.8, pixel_stride: 3}\n"
              "monitor: {place_tolerance_m: 0.1}"),
      "p.yaml", SourcePath("scenarios"));
  EXPECT_EQ(s.navigation.max_speed_mps, 0.3);
  EXPECT_EQ(s.manipulation.reach_m, 0.5);
  EXPECT_EQ(s.manipulation.lift_m, 0.1);
  EXPECT_EQ(s.manipulation.approach_height_m, sim::ManipulationParams{}.approach_height_m);
  EXPECT_EQ(s.success_checks.position_tolerance_m, 0.04);
  EXPECT_EQ(s.world.servo.mimic_erp, 0.3);
  EXPECT_EQ(s.depth_noise.dropout_prob, 0.01);
  EXPECT_EQ(s.perception.min_match_score, 0.8);
  EXPECT_EQ(s.perception.pixel_stride, 3);
  EXPECT_EQ(s.monitor.place_tolerance_m, 0.1);
  EXPECT_EQ(s.monitor.reach_max_m, MonitorParams{}.reach_max_m);
}

TEST(ScenarioLoader, FaultsAsInTheDesignExample) {
  const sim::Scenario s = LoadScenarioFromString(
      Replace(2, "faults: [{type: vision, target: b, onset: {action: 0}, persistent: true}]"), "f.yaml",
      SourcePath("scenarios"));
  ASSERT_EQ(s.faults.size(), 1u);
  const sim::FaultSpec& f = s.faults[0];
  EXPECT_EQ(f.type, sim::FaultType::kVision);
  EXPECT_EQ(f.mode, "degrade") << "the default vision mode";
  EXPECT_EQ(f.target, 1);
  EXPECT_EQ(f.as_object, -1);
  EXPECT_EQ(f.onset.action, 0);
  EXPECT_EQ(f.onset.time_s, 0.0);
  EXPECT_TRUE(f.persistent);
  EXPECT_EQ(f.intensity, 1.0);
}

TEST(ScenarioLoader, EveryFaultKeyIsRead) {
  const sim::Scenario s = LoadScenarioFromString(
      Replace(2,
              "faults: [{type: vision, mode: misidentify, target: a, as: b, intensity: 0.5, persistent: false, "
              "duration_s: 2.5, onset: {action: 1, time_s: 0.75}}, "
              "{type: localization, mode: jump, intensity: 0.2, direction_deg: 90, yaw_deg: -5, onset: {action: 2}}, "
              "{type: external, mode: remove, target: b, offset: [0.1, -0.4], onset: {action: 3}}, "
              "{type: gripper, onset: {action: 1}}]"),
      "f.yaml", SourcePath("scenarios"));
  ASSERT_EQ(s.faults.size(), 4u);
  const sim::FaultSpec& v = s.faults[0];
  EXPECT_EQ(v.mode, "misidentify");
  EXPECT_EQ(v.target, 0);
  EXPECT_EQ(v.as_object, 1);
  EXPECT_EQ(v.intensity, 0.5);
  EXPECT_FALSE(v.persistent);
  EXPECT_EQ(v.duration_s, 2.5);
  EXPECT_EQ(v.onset.action, 1);
  EXPECT_EQ(v.onset.time_s, 0.75);
  const sim::FaultSpec& l = s.faults[1];
  EXPECT_EQ(l.type, sim::FaultType::kLocalization);
  EXPECT_EQ(l.target, -1);
  EXPECT_EQ(l.direction_deg, 90.0);
  EXPECT_EQ(l.yaw_deg, -5.0);
  const sim::FaultSpec& e = s.faults[2];
  EXPECT_EQ(e.mode, "remove");
  EXPECT_EQ(e.offset_m, Eigen::Vector2d(0.1, -0.4));
  EXPECT_EQ(s.faults[3].type, sim::FaultType::kGripper);
  EXPECT_EQ(s.faults[3].mode, "weak") << "the default gripper mode";
}

TEST(ScenarioLoader, PlanAtTheIsolatorsLimitLoads) {
  const std::string text = std::string(kValid).replace(std::string(kValid).find("plan:"), std::string::npos, PlanOf(256));
  EXPECT_EQ(LoadScenarioFromString(text + "\n", "p.yaml", SourcePath("scenarios")).plan.size(), 256u);
}

TEST(ScenarioLoader, DirectoryIsNamedAsADirectory) {
  EXPECT_THAT([] { LoadScenario(SourcePath("scenarios")); },
              ::testing::ThrowsMessage<yaml::YamlError>(HasSubstr("scenarios: is a directory, not a file")));
}

TEST(ScenarioLoader, MissingFileNamesTheFile) {
  try {
    LoadScenario(SourcePath("scenarios/no_such.yaml"));
    FAIL();
  } catch (const yaml::YamlError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no_such.yaml"));
  }
}

}  // namespace
}  // namespace faultline::testbed
