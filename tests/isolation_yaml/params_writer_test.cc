// WriteParams writes what ParseParams reads back.
#include <algorithm>
#include <optional>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "faultline/isolation/params_yaml.h"
#include "faultline/isolation/strict_yaml.h"
#include "test_paths.h"

namespace faultline::isolation {
namespace {

void ExpectEqual(const IsolatorParams& a, const IsolatorParams& b) {
  EXPECT_EQ(a.mode, b.mode);
  EXPECT_EQ(a.emissions, b.emissions);
  EXPECT_EQ(a.run_bins, b.run_bins);
  EXPECT_EQ(a.features.markers_frame, b.features.markers_frame);
  EXPECT_DOUBLE_EQ(a.threshold, b.threshold);
  EXPECT_EQ(a.carry_belief, b.carry_belief);
  EXPECT_DOUBLE_EQ(a.features.position_tolerance_m, b.features.position_tolerance_m);
  EXPECT_DOUBLE_EQ(a.features.min_grip_fraction, b.features.min_grip_fraction);
  EXPECT_DOUBLE_EQ(a.features.drop_radius_m, b.features.drop_radius_m);
  for (std::string_view name : kMappedIsolators) {
    EXPECT_NEAR(a.probability_maps.Find(name)->slope, b.probability_maps.Find(name)->slope, 1e-11) << name;
    EXPECT_NEAR(a.probability_maps.Find(name)->intercept, b.probability_maps.Find(name)->intercept, 1e-11) << name;
    EXPECT_EQ(a.probability_maps.Find(name)->conditioned, b.probability_maps.Find(name)->conditioned) << name;
  }
  ASSERT_EQ(a.relations.size(), b.relations.size());
  for (const auto& [action, related] : a.relations) {
    ASSERT_EQ(b.relations.count(action), 1u) << action;
    ASSERT_EQ(related.size(), b.relations.at(action).size()) << action;
    for (std::size_t i = 0; i < related.size(); ++i) {
      EXPECT_EQ(related[i].type, b.relations.at(action)[i].type);
      EXPECT_EQ(related[i].argument, b.relations.at(action)[i].argument);
    }
  }
  for (FailureType t : kAllFailureTypes) {
    const auto& x = a.models[static_cast<std::size_t>(t)];
    const auto& y = b.models[static_cast<std::size_t>(t)];
    // 12 significant digits: relative error below 5e-12.
    EXPECT_NEAR(x.prior_failure, y.prior_failure, 1e-12);
    EXPECT_NEAR(x.onset, y.onset, 1e-12);
    EXPECT_NEAR(x.recovery, y.recovery, 1e-12);
    EXPECT_NEAR(x.tick_onset, y.tick_onset, 1e-12);
    EXPECT_NEAR(x.evidence_weight, y.evidence_weight, 1e-12);
    for (std::size_t k = 0; k < x.cpt_success.size(); ++k) {
      EXPECT_NEAR(x.cpt_success[k], y.cpt_success[k], 1e-12);
      EXPECT_NEAR(x.cpt_failure[k], y.cpt_failure[k], 1e-12);
    }
    ASSERT_EQ(x.by_action.size(), y.by_action.size());
    for (const auto& [action, e] : x.by_action) {
      ASSERT_EQ(y.by_action.count(action), 1u) << action;
      const ActionEmissions& f = y.by_action.at(action);
      EXPECT_NEAR(e.evidence_weight, f.evidence_weight, 1e-12) << action;
      ASSERT_EQ(e.onset.has_value(), f.onset.has_value()) << action;
      if (e.onset) {
        EXPECT_NEAR(*e.onset, *f.onset, 1e-12) << action;
      }
      ASSERT_EQ(e.cpt_success.size(), f.cpt_success.size()) << action;
      for (std::size_t k = 0; k < e.cpt_success.size(); ++k) {
        EXPECT_NEAR(e.cpt_success[k], f.cpt_success[k], 1e-12) << action;
        EXPECT_NEAR(e.cpt_failure[k], f.cpt_failure[k], 1e-12) << action;
      }
      ASSERT_EQ(e.next_success.size(), f.next_success.size()) << action;
      for (std::size_t row = 0; row < e.next_success.size(); ++row) {
        for (std::size_t k = 0; k < e.next_success[row].size(); ++k) {
          EXPECT_NEAR(e.next_success[row][k], f.next_success[row][k], 1e-12) << action;
          EXPECT_NEAR(e.next_failure[row][k], f.next_failure[row][k], 1e-12) << action;
        }
      }
      ASSERT_EQ(e.check_success.size(), f.check_success.size()) << action;
      for (std::size_t k = 0; k < e.check_success.size(); ++k) {
        EXPECT_NEAR(e.check_success[k], f.check_success[k], 1e-12) << action;
        EXPECT_NEAR(e.check_failure[k], f.check_failure[k], 1e-12) << action;
      }
    }
    ASSERT_EQ(x.next_success.size(), y.next_success.size());
    ASSERT_EQ(x.next_failure.size(), y.next_failure.size());
    for (std::size_t p = 0; p < x.next_success.size(); ++p) {
      for (std::size_t k = 0; k < x.next_success[p].size(); ++k) {
        EXPECT_NEAR(x.next_success[p][k], y.next_success[p][k], 1e-12);
        EXPECT_NEAR(x.next_failure[p][k], y.next_failure[p][k], 1e-12);
      }
    }
  }
}

TEST(WriteParams, DefaultFileRoundTrips) {
  const IsolatorParams p = LoadParamsFile(faultline::testing::SourcePath("scenarios/params/default.yaml"));
  const std::string text = WriteParams(p, "round trip\nof the default");
  EXPECT_EQ(text.rfind("# round trip\n# of the default\n", 0), 0u);
  ExpectEqual(p, ParseParams(text, "written.yaml"));
}

TEST(WriteParams, UnroundedProbabilitiesStillSumToOne) {
  IsolatorParams p = LoadParamsFile(faultline::testing::SourcePath("scenarios/params/default.yaml"));
  auto& v = p.models[static_cast<std::size_t>(FailureType::kVision)];
  v.cpt_success = {1.0 / 3, 1.0 / 7, 1.0 / 11, 1.0 / 13, 0.0};
  v.cpt_success[4] = 1.0 - (1.0 / 3 + 1.0 / 7 + 1.0 / 11 + 1.0 / 13);
  v.prior_failure = 1.0 / 3;
  ExpectEqual(p, ParseParams(WriteParams(p, ""), "written.yaml"));
}

// Next-symbol tables of `classes` run classes for a K-symbol CPT pair: row r the CPT rotated
// by r + shift places, so rows differ.
void RotatedTables(const std::vector<double>& cpt_s, const std::vector<double>& cpt_f, std::size_t classes,
                   std::size_t shift, std::vector<std::vector<double>>* next_s, std::vector<std::vector<double>>* next_f) {
  next_s->clear();
  next_f->clear();
  for (std::size_t r = 0; r < classes * cpt_s.size(); ++r) {
    std::vector<double> s = cpt_s, f = cpt_f;
    const auto by = static_cast<long>((r + shift) % cpt_s.size());
    std::rotate(s.begin(), s.begin() + by, s.end());
    std::rotate(f.begin(), f.begin() + by, f.end());
    next_s->push_back(s);
    next_f->push_back(f);
  }
}

TEST(WriteParams, AutoregressiveTablesRoundTrip) {
  // One run class (first order) and three, the type's tables and every action's.
  for (const std::vector<int>& bins : {std::vector<int>{1}, std::vector<int>{1, 4, 16}}) {
    IsolatorParams p = LoadParamsFile(faultline::testing::SourcePath("scenarios/params/default.yaml"));
    p.emissions = EmissionModel::kAutoregressive;
    p.run_bins = bins;
    for (FailureModelParams& m : p.models) {
      RotatedTables(m.cpt_success, m.cpt_failure, bins.size(), 0, &m.next_success, &m.next_failure);
      for (auto& [action, e] : m.by_action) {
        e.evidence_weight = 1.0;
        RotatedTables(e.cpt_success, e.cpt_failure, bins.size(), 1, &e.next_success, &e.next_failure);
      }
    }
    const std::string text = WriteParams(p, "");
    EXPECT_NE(text.find("emissions: autoregressive"), std::string::npos);
    EXPECT_EQ(text.find("run_bins: [1, 4, 16]") != std::string::npos, bins.size() == 3);
    ExpectEqual(p, ParseParams(text, "written.yaml"));
  }
}

TEST(WriteParams, MarkersFrameRoundTrips) {
  IsolatorParams p = LoadParamsFile(faultline::testing::SourcePath("scenarios/params/default.yaml"));
  for (bool on : {true, false}) {
    p.features.markers_frame = on;
    ExpectEqual(p, ParseParams(WriteParams(p, ""), "written.yaml"));
  }
}

TEST(WriteParams, PerActionTablesRoundTrip) {
  IsolatorParams p = LoadParamsFile(faultline::testing::SourcePath("scenarios/params/handset.yaml"));
  FailureModelParams& g = p.models[static_cast<std::size_t>(FailureType::kGripper)];
  g.by_action["observe"] = {1.0 / 37, {0.5, 1.0 / 3, 1.0 / 7, 0.5 - 1.0 / 3 - 1.0 / 7 - 2.0 / 97, 1.0 / 97, 1.0 / 97},
                            {0.5, 0.1, 0.1, 0.15, 0.1, 0.05}, {}, {}, {}, {}, std::nullopt};
  g.by_action["pick-up"] = {1.0, g.cpt_success, g.cpt_failure, {}, {}, {}, {}, 1.0 / 1999};  // with its own onset
  // The default has detection checks; its per-action check tables round-trip too.
  IsolatorParams d = LoadParamsFile(faultline::testing::SourcePath("scenarios/params/default.yaml"));
  const std::size_t checks = d.detection_checks.size();
  ASSERT_GT(checks, 1u);
  ActionEmissions& pick = d.models[static_cast<std::size_t>(FailureType::kExternal)].by_action["pick-up"];
  pick.check_success.assign(checks, 1.0 / static_cast<double>(checks));
  pick.check_failure.assign(checks, 0.0);
  pick.check_failure[1] = 1.0 / 3;
  pick.check_failure[0] = 2.0 / 3;
  const std::string with_checks = WriteParams(d, "");
  EXPECT_NE(with_checks.find("        detection:"), std::string::npos);
  ExpectEqual(d, ParseParams(with_checks, "written.yaml"));
  const std::string text = WriteParams(p, "");
  EXPECT_NE(text.find("    by_action:"), std::string::npos);
  ExpectEqual(p, ParseParams(text, "written.yaml"));
}

TEST(WriteParams, EvidenceWeightsRoundTrip) {
  IsolatorParams p = LoadParamsFile(faultline::testing::SourcePath("scenarios/params/default.yaml"));
  const double weights[] = {1.0 / 19.2, 1.0 / 28.4, 1.0 / 23.0, 1.0};  // FailureType order
  for (FailureType t : kAllFailureTypes) {
    p.models[static_cast<std::size_t>(t)].evidence_weight = weights[static_cast<std::size_t>(t)];
  }
  const std::string text = WriteParams(p, "");
  EXPECT_NE(text.find("    evidence_weight: 1\n"), std::string::npos);
  ExpectEqual(p, ParseParams(text, "written.yaml"));
}

// The maps are written only when one is not the identity, and read back (a conditioned one
// with its flag); a file without them has identity maps; a slope that would reverse the
// ranking, or a flag that is not a boolean, is refused with its line.
TEST(WriteParams, ProbabilityMapsRoundTripAndAreOptional) {
  IsolatorParams p = LoadParamsFile(faultline::testing::SourcePath("scenarios/params/handset.yaml"));
  EXPECT_EQ(p.probability_maps, ProbabilityMaps{});
  EXPECT_EQ(WriteParams(p, "").find("probability_maps"), std::string::npos);
  p.probability_maps.flat = {1.0 / 3, -2.0 / 7};
  p.probability_maps.paper = {2.5, 0.125, true};
  const std::string text = WriteParams(p, "");
  EXPECT_NE(text.find("  exact: {slope: 1, intercept: 0}\n"), std::string::npos);
  EXPECT_NE(text.find("  paper: {slope: 2.5, intercept: 0.125, conditioned: true}\n"), std::string::npos);
  ExpectEqual(p, ParseParams(text, "written.yaml"));
  EXPECT_TRUE(ParseParams(text, "written.yaml").probability_maps.paper.conditioned);
  std::string not_a_flag = text;
  not_a_flag.replace(not_a_flag.find("conditioned: true"), 17, "conditioned: 2");
  EXPECT_THAT([&] { ParseParams(not_a_flag, "flag.yaml"); },
              ::testing::ThrowsMessage<faultline::yaml::YamlError>(::testing::AllOf(
                  ::testing::HasSubstr("flag.yaml:"), ::testing::HasSubstr("probability_maps.paper.conditioned"))));
  std::string bad = text;
  bad.replace(bad.find("slope: 2.5"), 10, "slope: 0");
  const int line = 1 + static_cast<int>(std::count(bad.begin(), bad.begin() + static_cast<long>(bad.find("slope: 0")), '\n'));
  EXPECT_THAT([&] { ParseParams(bad, "bad.yaml"); },
              ::testing::ThrowsMessage<faultline::yaml::YamlError>(::testing::AllOf(
                  ::testing::HasSubstr("bad.yaml:" + std::to_string(line)),
                  ::testing::HasSubstr("probability_maps.paper.slope: must be > 0"))));
}

}  // namespace
}  // namespace faultline::isolation
