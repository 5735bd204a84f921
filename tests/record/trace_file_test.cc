// The trace format: what the episode loop writes (TraceEventLine) reads back
// (LoadTraceFile) to the same events.
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "faultline/common/input_error.h"
#include "faultline/record/trace_file.h"
#include "test_paths.h"

namespace faultline::record {
namespace {

TEST(TraceFile, WrittenEventsReadBackEqual) {
  const std::vector<std::string> objects = {"red_box", "blue_box"};
  isolation::TickEvent tick;
  tick.observation.time_s = 0.25;
  tick.observation.objects.push_back({1, Eigen::Vector3d(1.0, 0.5, 0.025), 0.875, true, false, std::nullopt});
  tick.observation.segments.push_back({Eigen::Vector3d(0.5, 0.25, 0.0125), Eigen::Vector3d(0.05, 0.05, 0.025), 312, {1, 0}, {0}});
  tick.observation.handempty = false;
  tick.observation.holding = 0;
  tick.observation.grip_force_N = 11.5;
  tick.observation.finger_gap_m = 0.0625;
  tick.expectation.finger_gap_m = 0.0859375;  // the opening the fingers are held at
  tick.expectation.objects.push_back({0, Eigen::Vector3d(1.25, 0.0, 0.025), false, true});
  tick.expectation.holding = 0;
  tick.expectation.presented = 0;  // the diagnostic look shows it in the hand
  tick.expectation.grip_force_N = 30.0;
  tick.observation.markers.push_back({1, Eigen::Vector3d(2.0, 1.0, 0.001)});
  tick.expectation.markers = {{0, Eigen::Vector3d(3.0, 0.0, 0.0), false}, {1, Eigen::Vector3d(2.0, 1.0, 0.0), true}};
  const std::vector<isolation::TraceEvent> events = {
      isolation::PlanStartEvent{}, isolation::ActionStartEvent{0, "move-to-loc", {"dest"}, 0.0}, tick,
      isolation::ActionEndEvent{0, isolation::ActionStatus::kFailure, 0.5, {}}};
  const std::string path = faultline::testing::MakeTempDir("trace") + "/t.jsonl";
  {
    std::ofstream out(path);
    out << TraceHeaderLine("written", objects);
    for (const auto& e : events) out << TraceEventLine(e, objects);
  }
  const TraceFile file = LoadTraceFile(path);
  EXPECT_EQ(file.name, "written");
  EXPECT_EQ(file.trace.objects, objects);
  ASSERT_EQ(file.trace.events.size(), events.size());
  const auto& start = std::get<isolation::ActionStartEvent>(file.trace.events[1]);
  EXPECT_EQ(start.action, "move-to-loc");
  EXPECT_EQ(start.args, std::vector<std::string>{"dest"});
  const auto& t = std::get<isolation::TickEvent>(file.trace.events[2]);
  EXPECT_EQ(t.observation.time_s, 0.25);
  ASSERT_EQ(t.observation.objects.size(), 1u);
  EXPECT_EQ(t.observation.objects[0].object, 1);
  EXPECT_EQ(t.observation.objects[0].p_W, Eigen::Vector3d(1.0, 0.5, 0.025));
  EXPECT_EQ(t.observation.objects[0].score, 0.875);
  EXPECT_FALSE(t.observation.objects[0].onground);
  ASSERT_EQ(t.observation.segments.size(), 1u);
  EXPECT_EQ(t.observation.segments[0].num_points, 312);
  EXPECT_EQ(t.observation.segments[0].extent_m, Eigen::Vector3d(0.05, 0.05, 0.025));
  EXPECT_EQ(t.observation.segments[0].shaped_like, (std::vector<int>{1, 0}));
  EXPECT_EQ(t.observation.segments[0].coloured_like, std::vector<int>{0});
  EXPECT_FALSE(t.observation.handempty);
  EXPECT_EQ(t.observation.holding, 0);
  EXPECT_EQ(t.observation.grip_force_N, 11.5);
  EXPECT_EQ(t.observation.finger_gap_m, 0.0625);
  EXPECT_EQ(t.expectation.finger_gap_m, 0.0859375);
  ASSERT_EQ(t.expectation.objects.size(), 1u);
  EXPECT_FALSE(t.expectation.objects[0].visible);
  EXPECT_EQ(t.expectation.holding, 0);
  EXPECT_EQ(t.expectation.presented, 0);
  EXPECT_EQ(t.expectation.grip_force_N, 30.0);
  ASSERT_EQ(t.observation.markers.size(), 1u);
  EXPECT_EQ(t.observation.markers[0].marker, 1);
  EXPECT_EQ(t.observation.markers[0].p_W, Eigen::Vector3d(2.0, 1.0, 0.001));
  ASSERT_EQ(t.expectation.markers.size(), 2u);
  EXPECT_FALSE(t.expectation.markers[0].visible);
  EXPECT_EQ(t.expectation.markers[1].p_W, Eigen::Vector3d(2.0, 1.0, 0.0));
  const auto& end = std::get<isolation::ActionEndEvent>(file.trace.events[3]);
  EXPECT_EQ(end.status, isolation::ActionStatus::kFailure);
  EXPECT_EQ(end.time_s, 0.5);
}

// The look for an object the pads lost names it (Expectation::dropped); without it, none.
TEST(TraceFile, TheDroppedObjectReadsBack) {
  const std::vector<std::string> objects = {"red_box", "blue_box"};
  isolation::TickEvent tick;
  tick.expectation.objects.push_back({1, Eigen::Vector3d(0.8, 0.6, 0.025), true, true});
  tick.expectation.holding = 1;
  tick.expectation.dropped = 1;
  isolation::TickEvent plain = tick;
  plain.expectation.dropped = isolation::kNoObject;
  const std::string path = faultline::testing::MakeTempDir("trace") + "/t.jsonl";
  {
    std::ofstream out(path);
    out << TraceHeaderLine("dropped", objects) << TraceEventLine(tick, objects) << TraceEventLine(plain, objects);
  }
  const TraceFile file = LoadTraceFile(path);
  ASSERT_EQ(file.trace.events.size(), 2u);
  EXPECT_EQ(std::get<isolation::TickEvent>(file.trace.events[0]).expectation.dropped, 1);
  EXPECT_EQ(std::get<isolation::TickEvent>(file.trace.events[1]).expectation.dropped, isolation::kNoObject);
}

std::string WriteTrace(const std::string& text) {
  const std::string path = faultline::testing::MakeTempDir("trace") + "/t.jsonl";
  std::ofstream(path) << text;
  return path;
}

const char* kHeader = "{\"event\":\"episode\",\"objects\":[\"a\"]}\n";

std::string ActionLines(int index) {
  const std::string i = std::to_string(index);
  return R"({"event":"action_start","index":)" + i + R"(,"action":"move-to-loc","args":["x"],"time_s":0})" + "\n" +
         R"({"event":"action_end","index":)" + i + R"(,"status":"success","time_s":0})" + "\n";
}

TEST(TraceFile, EveryEventKnowsItsLine) {
  const std::string path = WriteTrace(std::string(kHeader) + "\n" + ActionLines(0) +
                                      R"({"event":"tick","time_s":0,"repeat":3,"expect":{"objects":[]},"observe":{"objects":[]}})");
  const TraceFile file = LoadTraceFile(path);
  ASSERT_EQ(file.trace.events.size(), 5u);
  EXPECT_EQ(file.lines, (std::vector<int>{3, 4, 5, 5, 5}));  // the blank line 2 holds no event
}

// The isolator holds at most kDefaultMaxNodes nodes per instance and plan; a longer plan is
// refused where it is read, at the first action too many.
TEST(TraceFile, PlanLongerThanTheIsolatorsLimitIsRefusedAtItsLine) {
  std::string text = kHeader;
  for (int k = 0; k < isolation::kDefaultMaxNodes; ++k) text += ActionLines(k);
  EXPECT_EQ(LoadTraceFile(WriteTrace(text + "{\"event\":\"plan\"}\n" + ActionLines(0))).trace.events.size(),
            2u * isolation::kDefaultMaxNodes + 3u)
      << "a new plan starts a new count";
  const int line = 2 + 2 * isolation::kDefaultMaxNodes;
  EXPECT_THAT([&] { LoadTraceFile(WriteTrace(text + ActionLines(isolation::kDefaultMaxNodes))); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr(
                  "t.jsonl:" + std::to_string(line) + ": event: the plan has more than 256 actions")));
}

// ParseTrace is the same reader over text (the fuzz target's entry), naming its source.
TEST(TraceFile, TextReadsAsTheFileWithTheSourceNamedInErrors) {
  const std::string text = std::string(kHeader) + "\n" + ActionLines(0);
  const TraceFile from_text = ParseTrace(text, "mem.jsonl");
  const TraceFile from_file = LoadTraceFile(WriteTrace(text));
  EXPECT_EQ(from_text.trace.objects, from_file.trace.objects);
  EXPECT_EQ(from_text.trace.events.size(), from_file.trace.events.size());
  EXPECT_EQ(from_text.lines, from_file.lines);
  EXPECT_THAT([&] { ParseTrace(text + "{\"event\":\"nope\"}\n", "mem.jsonl"); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("mem.jsonl:5: event")));
}

TEST(TraceFile, DirectoryIsNamedAsADirectory) {
  const std::string dir = faultline::testing::MakeTempDir("trace-dir");
  EXPECT_THAT([&] { LoadTraceFile(dir); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr(dir + ": is a directory, not a file")));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace faultline::record
