// The forest baseline (learned/forest.h): the feature vector against hand-counted
// frequencies, training on a separable synthetic set, the file round trip, determinism
// and the errors for missing or corrupt files.
#include "faultline/learned/forest.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>

#include "faultline/common/input_error.h"
#include "test_paths.h"

namespace faultline::learned {
namespace {

using isolation::FailureType;

const std::vector<std::string> kPlan = {"move-to-obj(a)", "pick-up(a)"};

FeatureLayout Layout() { return LayoutForActions({"pick-up", "move-to-obj", "observe"}); }

// Two plan steps and the look (action_index 2 = plan size); pick-up failed on a grip check.
std::vector<record::ActionFeatures> Steps(bool with_second_vision = false) {
  record::ActionFeatures move{0, {0.1, 0.2, 0.3, 0.4},
                              {{"Vision(a)", "1111"}, {"Localization(Robot)", "1111"}, {"ExternalEvent", "1111"}}};
  record::ActionFeatures pick{
      1, {0.5, 0.6}, {{"Vision(a)", "14"}, {"Gripper(Robot)", "23"}, {"Localization(Robot)", "11"}, {"ExternalEvent", "12"}}};
  if (with_second_vision) pick.models["Vision(b)"] = "11";
  record::ActionFeatures look{2, {0.7, 0.8}, {{"Vision(a)", "44"}, {"Vision(b)", "11"}, {"Gripper(Robot)", "3"}}};
  return {move, pick, look};
}

record::Detection GripDetection() { return {1, "pick-up(a)", 0.6, "grip force low", "grip", ""}; }

TEST(ForestFeatures, HandBuiltRecordGivesHandCountedFrequencies) {
  const FeatureLayout layout = Layout();
  ASSERT_EQ(layout.size(), 60 + 3 + 6);  // 3 windows x 20 symbols, 3 failed actions, 6 checks
  const std::vector<float> x = FeatureVector(layout, Steps(), kPlan, GripDetection());
  // Hand counts, entries (type, window, symbol) as in the header:
  std::vector<double> expected = {
      // vision all: 10 ticks, detected 7, missing 3; failed "14"; look "44" + "11" (pooled)
      0, 0.7, 0, 0, 0.3, 0, 0.5, 0, 0, 0.5, 0, 0.5, 0, 0, 0.5,
      // gripper all "23"+"3"; failed "23"; look "3"
      0, 0, 1.0 / 3, 2.0 / 3, 0, 0, 0, 0, 0.5, 0.5, 0, 0, 0, 0, 0, 1, 0, 0,
      // localization all "1111"+"11"; failed "11"; no look ticks -> zeros
      0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0,
      // external all "1111"+"12"; failed "12"; no look ticks
      0, 5.0 / 6, 1.0 / 6, 0, 0, 0, 0.5, 0.5, 0, 0, 0, 0, 0, 0, 0,
      // actions move-to-obj, observe, pick-up; checks effect, pose, held, grip, still, seen
      0, 0, 1, 0, 0, 0, 1, 0, 0};
  ASSERT_EQ(x.size(), expected.size());
  const std::vector<std::string> names = FeatureNames(layout);
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_FLOAT_EQ(x[i], static_cast<float>(expected[i])) << "entry " << i << " " << names[i];
  }
  EXPECT_EQ(names[1], "vision.all.detected");
  EXPECT_EQ(names[60 + 2], "action=pick-up");
  EXPECT_EQ(names[63 + 3], "check=grip");
}

TEST(ForestFeatures, WithoutLookTheLookWindowIsZero) {
  std::vector<record::ActionFeatures> steps = Steps();
  steps.pop_back();
  const std::vector<float> x = FeatureVector(Layout(), steps, kPlan, GripDetection());
  EXPECT_FLOAT_EQ(x[10 + 4], 0.0f);  // vision.look.missing
  EXPECT_FLOAT_EQ(x[4], 1.0f / 6);   // vision.all.missing: "1111" + "14"
}

TEST(ForestFeatures, SymbolOutsideAlphabetNamesTheModel) {
  std::vector<record::ActionFeatures> steps = Steps();
  steps[0].models["Gripper(Robot)"] = "9";
  try {
    FeatureVector(Layout(), steps, kPlan, GripDetection());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Gripper(Robot)"), std::string::npos) << e.what();
  }
}

// A separable synthetic set: class c lifts a block of 8 entries of its own.
TrainingSet Synthetic(int per_class, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> noise(0.0f, 0.3f);
  TrainingSet set;
  const int d = Layout().size();
  for (int i = 0; i < per_class; ++i) {
    for (FailureType t : isolation::kAllFailureTypes) {
      std::vector<float> x(static_cast<std::size_t>(d));
      for (float& v : x) v = noise(rng);
      for (int j = 0; j < 8; ++j) x[static_cast<std::size_t>(8 * static_cast<int>(t) + j)] += 0.7f;
      set.x.push_back(std::move(x));
      set.label.push_back(t);
    }
  }
  return set;
}

ForestParams SmallForest(std::uint64_t seed = 13) {
  ForestParams p;
  p.trees = 50;  // enough for a separable set; keeps the test fast
  p.seed = seed;
  return p;
}

TEST(ForestTraining, ClassifiesHeldOutPointsOfASeparableSet) {
  const Forest forest = Forest::Train(Layout(), Synthetic(30, 1), SmallForest());
  const TrainingSet held_out = Synthetic(20, 2);
  int correct = 0;
  for (std::size_t i = 0; i < held_out.x.size(); ++i) correct += forest.Classify(held_out.x[i]) == held_out.label[i];
  EXPECT_EQ(correct, static_cast<int>(held_out.x.size()));
  const std::array<double, 4> votes = forest.Votes(held_out.x[0]);
  EXPECT_NEAR(votes[0] + votes[1] + votes[2] + votes[3], 1.0, 1e-12);
  EXPECT_EQ(forest.samples(), (std::array<int, 4>{30, 30, 30, 30}));
}

TEST(ForestTraining, SameSeedGivesIdenticalFiles) {
  const std::string a = Forest::Train(Layout(), Synthetic(30, 1), SmallForest(5)).Serialize("h");
  const std::string b = Forest::Train(Layout(), Synthetic(30, 1), SmallForest(5)).Serialize("h");
  EXPECT_EQ(a, b);
}

TEST(ForestTraining, TheSeedDrivesTheBootstrap) {
  const std::string a = Forest::Train(Layout(), Synthetic(30, 1), SmallForest(5)).Serialize("h");
  const std::string b = Forest::Train(Layout(), Synthetic(30, 1), SmallForest(6)).Serialize("h");
  EXPECT_NE(a, b);
}

// A campaign's workers write records in the order they finish: the same records in another
// order train the same forest.
TEST(ForestTraining, TheOrderTheRecordsWereWrittenInDoesNotMatter) {
  std::mt19937 rng(3);
  const std::array<const char*, 4> types = {"vision", "gripper", "localization", "external"};
  std::vector<record::EpisodeRecord> records;
  for (int k = 0; k < 40; ++k) {
    record::EpisodeRecord r;
    r.episode = k;
    r.status = record::kFailed;
    r.actions = {{kPlan[0], "success", "success", true, 0, 0.4, ""}, {kPlan[1], "failure", "failure", true, 0.4, 0.6, ""}};
    r.detection = GripDetection();
    r.features = Steps();
    for (record::ActionFeatures& s : r.features) {
      for (auto& [name, symbols] : s.models) {
        for (char& c : symbols) c = static_cast<char>('0' + rng() % 4);  // in every model's alphabet
      }
    }
    record::FaultTruth f;
    f.type = types[static_cast<std::size_t>(k % 4)];
    f.target = k % 4 == 0 ? "a" : "robot";
    f.started = f.manifested = true;
    r.faults = {f};
    records.push_back(std::move(r));
  }
  const TrainingRun in_order = TrainFromRecords(records, Layout(), SmallForest());
  std::shuffle(records.begin(), records.end(), rng);
  const TrainingRun shuffled = TrainFromRecords(records, Layout(), SmallForest());
  ASSERT_TRUE(in_order.forest && shuffled.forest);
  EXPECT_EQ(in_order.forest->Serialize("h"), shuffled.forest->Serialize("h"));
}

TEST(ForestTraining, FewerThanTwoClassesIsRefused) {
  TrainingSet set = Synthetic(3, 1);
  for (FailureType& t : set.label) t = FailureType::kVision;
  EXPECT_THROW(Forest::Train(Layout(), set, SmallForest()), std::invalid_argument);
}

TEST(ForestFile, SaveLoadRoundTripPredictsTheSame) {
  const Forest forest = Forest::Train(Layout(), Synthetic(30, 1), SmallForest());
  const std::string path = testing::MakeTempDir("forest_roundtrip") + "/p.forest.yml";
  forest.Save(path, "made by a test\nsecond line");
  const Forest loaded = Forest::Load(path);
  EXPECT_EQ(loaded.layout(), forest.layout());
  EXPECT_EQ(loaded.samples(), forest.samples());
  const TrainingSet probe = Synthetic(10, 3);
  for (const std::vector<float>& x : probe.x) EXPECT_EQ(loaded.Votes(x), forest.Votes(x));
  EXPECT_EQ(loaded.Serialize("made by a test\nsecond line"), forest.Serialize("made by a test\nsecond line"));
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("# made by a test"), std::string::npos);
}

TEST(ForestFile, MissingFileNamesIt) {
  const std::string path = testing::MakeTempDir("forest_missing") + "/none.forest.yml";
  try {
    Forest::Load(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(ForestFile, CorruptFilesNameTheFile) {
  const std::string dir = testing::MakeTempDir("forest_corrupt");
  const std::string full = Forest::Train(Layout(), Synthetic(10, 1), SmallForest()).Serialize("");
  const std::vector<std::string> bad = {"not a forest at all: [", "%YAML:1.0\n---\nother: 1\n",
                                        full.substr(0, full.size() / 2)};
  for (std::size_t i = 0; i < bad.size(); ++i) {
    const std::string path = dir + "/bad" + std::to_string(i) + ".forest.yml";
    std::ofstream(path) << bad[i];
    try {
      Forest::Load(path);
      ADD_FAILURE() << "no error for case " << i;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
}

TEST(ForestFile, ParamsWithoutForestHaveNone) {
  const std::string dir = testing::MakeTempDir("forest_beside");
  EXPECT_EQ(ForestPathFor(dir + "/p.yaml"), dir + "/p.forest.yml");
  EXPECT_FALSE(LoadForestBeside(dir + "/p.yaml").has_value());
  Forest::Train(Layout(), Synthetic(10, 1), SmallForest()).Save(dir + "/p.forest.yml", "");
  EXPECT_TRUE(LoadForestBeside(dir + "/p.yaml").has_value());
}

// A parameter file whose forest name the system refuses: an InputError naming it, not the
// filesystem_error that once surfaced as an internal error. A 251-byte stem fits a name
// ("p.yaml" style) but not its forest's (".forest.yml" adds 11 bytes, past NAME_MAX 255).
TEST(ForestFile, ForestNameTheSystemRefusesIsAnInputError) {
  const std::string params = testing::MakeTempDir("forest_beside_refused") + "/" + std::string(251, 'p') + ".yaml";
  try {
    LoadForestBeside(params);
    ADD_FAILURE() << "no error for " << params;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(ForestPathFor(params)), std::string::npos) << e.what();
  }
}

TEST(ForestIsolate, RelatedModelsRankedVisionToTheLeastDetectedObject) {
  const Forest forest = Forest::Train(Layout(), Synthetic(30, 1), SmallForest());
  const std::vector<record::ActionFeatures> steps = Steps(/*with_second_vision=*/true);
  const std::vector<record::Candidate> c = forest.Isolate(steps, kPlan, GripDetection());
  ASSERT_EQ(c.size(), 5u);  // the failed step's models
  const std::array<double, 4> votes = forest.Votes(FeatureVector(Layout(), steps, kPlan, GripDetection()));
  double total = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (i > 0) {
      EXPECT_GE(c[i - 1].probability, c[i].probability);
    }
    total += c[i].probability;
    EXPECT_EQ(c[i].onset_action.has_value(), c[i].probability > 0.0) << c[i].model;
    if (c[i].onset_action) {
      EXPECT_EQ(*c[i].onset_action, 1);
    }
    if (c[i].model == "Vision(a)") {  // detected 1 of 4 ticks
      EXPECT_EQ(c[i].probability, votes[0]);
    }
    if (c[i].model == "Vision(b)") {       // detected 4 of 4
      EXPECT_EQ(c[i].probability, 0.0);
    }
    if (c[i].model == "Gripper(Robot)") {
      EXPECT_EQ(c[i].probability, votes[1]);
    }
    if (c[i].model == "Vision(a)") {
      EXPECT_EQ(c[i].target, "a");
    }
    if (c[i].model == "Gripper(Robot)") {
      EXPECT_EQ(c[i].target, "robot");
    }
  }
  EXPECT_NEAR(total, 1.0, 1e-12);  // all four types related to pick-up
}

TEST(ForestIsolate, RecordGetsListsAfterAndBeforeTheLook) {
  const Forest forest = Forest::Train(Layout(), Synthetic(30, 1), SmallForest());
  record::EpisodeRecord r;
  r.status = record::kFailed;
  r.actions = {{kPlan[0], "success", "success", true, 0, 0.4, ""}, {kPlan[1], "failure", "failure", true, 0.4, 0.6, ""}};
  r.detection = GripDetection();
  r.features = Steps();
  r.isolation = record::Isolation{0.5, {{"exact", {}}}, {{"exact", {}}}};
  AddForestIsolation(forest, &r);
  std::vector<record::ActionFeatures> before = Steps();
  before.pop_back();
  EXPECT_EQ(r.isolation->isolators.at("forest"), forest.Isolate(Steps(), kPlan, GripDetection()));
  EXPECT_EQ(r.isolation->at_detection.at("forest"), forest.Isolate(before, kPlan, GripDetection()));
}

}  // namespace
}  // namespace faultline::learned
