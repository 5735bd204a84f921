#include "faultline/isolation/trace.h"

#include <stdexcept>

namespace faultline::isolation {

std::string_view ActionStatusKey(ActionStatus status) {
  switch (status) {
    case ActionStatus::kInExecution: return "inExecution";
    case ActionStatus::kSuccess: return "success";
    case ActionStatus::kFailure: return "failure";
  }
  return "?";
}

namespace {

// Drives the isolator through the events; one instance per replay.
class Replayer {
 public:
  explicit Replayer(const IsolatorModel& model) : model_(model), state_(model) {}

  void operator()(const PlanStartEvent&) {
    if (open_) {
      throw std::invalid_argument("a plan starts while action " + std::to_string(result_.actions.back().index) +
                                  " is running");
    }
    BeginPlan(model_, &state_);
  }

  void operator()(const ActionStartEvent& e) {
    if (failed_ && e.action != kObserveAction) {
      done_ = true;  // the robot stopped at the failure: what follows is no evidence
      return;
    }
    if (open_) {
      throw std::invalid_argument("action " + std::to_string(e.index) + " starts while action " +
                                  std::to_string(result_.actions.back().index) + " is running");
    }
    args_.clear();
    for (const std::string& a : e.args) args_.push_back(model_.ObjectIndex(a));
    BeginAction(model_, e.index, e.action, args_, e.time_s, &state_);
    ActionRecord rec{e.index, e.action, e.args, ActionStatus::kInExecution, e.time_s, e.time_s, 0, {}};
    for (int i : state_.active()) {
      rec.related.push_back(model_.instances()[static_cast<std::size_t>(i)].name);
    }
    result_.actions.push_back(std::move(rec));
    open_ = true;
  }

  void operator()(const TickEvent& e) {
    if (!open_) return;  // ticks between actions carry no action-related evidence
    Update(model_, e.observation, e.expectation, &state_);
    ++result_.actions.back().num_ticks;
  }

  void operator()(const ActionEndEvent& e) {
    if (!open_ || result_.actions.back().index != e.index) {
      throw std::invalid_argument("action_end for action " + std::to_string(e.index) +
                                  " that is not running");
    }
    EndAction(model_, e.time_s, &state_);
    ActionRecord& rec = result_.actions.back();
    rec.status = e.status;
    rec.end_time_s = e.time_s;
    open_ = false;
    if (failed_) {  // the end of the look
      result_.looked = true;
      result_.paper_at_detection = std::move(result_.paper);
      result_.exact_at_detection = std::move(result_.exact);
      result_.flat_at_detection = std::move(result_.flat);
      result_.relation_only_at_detection = std::move(result_.relation_only);
      IsolateAll();
      done_ = true;
    } else if (e.status == ActionStatus::kFailure) {
      if (!e.check.empty()) ObserveDetection(model_, e.check, &state_);
      result_.failure_detected = true;
      result_.failed_action = e.index;
      result_.detection_time_s = e.time_s;
      IsolateAll();
      failed_ = true;
    }
  }

  bool done() const { return done_; }
  ReplayResult Take() { return std::move(result_); }

 private:
  const IsolatorModel& model_;
  IsolatorState state_;
  void IsolateAll() {
    result_.paper = Isolate(model_, state_, VerticalMode::kPaper);
    result_.exact = Isolate(model_, state_, VerticalMode::kExact);
    result_.flat = IsolateFlat(model_, state_);
    result_.relation_only = IsolateRelationOnly(model_, state_);
  }

  ReplayResult result_;
  std::vector<int> args_;
  bool open_ = false;
  bool failed_ = false;  // the first failed action has ended
  bool done_ = false;
};

}  // namespace

ReplayResult Replay(const IsolatorModel& model, const Trace& trace) {
  if (trace.objects != model.object_names()) {
    throw std::invalid_argument("the trace's object list differs from the model's");
  }
  Replayer replayer(model);
  for (std::size_t i = 0; i < trace.events.size(); ++i) {
    try {
      std::visit(replayer, trace.events[i]);
    } catch (const std::logic_error& e) {
      // The isolator's own refusals (std::invalid_argument, std::length_error) included.
      throw ReplayError(i, e.what());
    }
    if (replayer.done()) break;
  }
  return replayer.Take();
}

}  // namespace faultline::isolation
