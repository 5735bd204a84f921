#include "feature_replay.h"

#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "faultline/common/input_error.h"
#include "faultline/isolation/trace.h"

namespace faultline::scoring::internal {
namespace {

struct Step {
  std::string action;
  std::vector<int> args;  // object indices, kNoObject for other arguments
  std::string text;       // as a person reads it
};

// "stack(red_box, blue_box)" -> {"stack", {red, blue}}.
Step ParseAction(const std::string& text, const isolation::IsolatorModel& model, const std::string& where) {
  const auto open = text.find('(');
  if (open == std::string::npos || text.back() != ')') {
    throw InputError(fmt::format("{}: action '{}' is not of the form name(arguments)", where, text));
  }
  Step step{text.substr(0, open), {}, text};
  const std::string inner = text.substr(open + 1, text.size() - open - 2);
  for (std::size_t at = 0; at <= inner.size() && !inner.empty();) {
    std::size_t end = inner.find(',', at);
    if (end == std::string::npos) end = inner.size();
    std::string arg = inner.substr(at, end - at);
    arg.erase(0, arg.find_first_not_of(' '));
    arg.erase(arg.find_last_not_of(' ') + 1);
    step.args.push_back(model.ObjectIndex(arg));
    at = end + 1;
  }
  return step;
}

// The look's step: observe(o), o the object of its Vision model.
Step LookStep(const record::ActionFeatures& f, const isolation::IsolatorModel& model, const std::string& where) {
  for (const auto& [name, symbols] : f.models) {
    for (const isolation::ModelInstance& m : model.instances()) {
      if (m.name == name && m.type == isolation::FailureType::kVision) {
        const std::string& object = model.object_names()[static_cast<std::size_t>(m.object)];
        return {isolation::kObserveAction, {m.object}, fmt::format("{}({})", isolation::kObserveAction, object)};
      }
    }
  }
  throw InputError(fmt::format("{}: the diagnostic look's step (action_index {}) has no Vision model", where,
                               f.action_index));
}

}  // namespace

isolation::IsolatorModel ReplayModel(const record::EpisodeRecord& record, const isolation::IsolatorParams& params) {
  std::vector<std::string> objects;
  for (const record::ObjectPose& o : record.objects) objects.push_back(o.name);
  return isolation::IsolatorModel(params, objects);
}

void ReplayFeatures(const record::EpisodeRecord& record, const isolation::IsolatorModel& model,
                    const std::string& where, const ReplayHooks& hooks) {
  record::RequireCurrentFeatures(record, where);
  isolation::IsolatorState state(model);
  isolation::BeginPlan(model, &state);
  const int plan_size = static_cast<int>(record.actions.size());
  bool detected = false;
  std::vector<int> symbols;
  for (const record::ActionFeatures& f : record.features) {
    const std::string at = fmt::format("{}: features of step {}", where, f.action_index);
    if (f.action_index < 0 || f.action_index > plan_size) {
      throw InputError(fmt::format("{}: no such plan step (the plan has {} actions)", at, plan_size));
    }
    const bool look = f.action_index == plan_size;
    if (look && !detected) throw InputError(at + ": a diagnostic look before the detection");
    const Step step = look ? LookStep(f, model, at)
                           : ParseAction(record.actions[static_cast<std::size_t>(f.action_index)].action, model, at);
    const ReplayStep fed{&f, step.text,
                         !look && record.detection && f.action_index == record.detection->action_index, look};
    const double start = f.times_s.empty() ? 0.0 : f.times_s.front();
    try {
      isolation::BeginAction(model, f.action_index, step.action, step.args, start, &state);
    } catch (const std::exception& e) {
      throw InputError(fmt::format("{}: {}", at, e.what()));
    }
    // The step's models must be exactly the ones the params relate to it.
    if (state.active().size() != f.models.size()) {
      throw InputError(fmt::format("{}: {} models recorded, the relation table relates {} to {}", at, f.models.size(),
                                   state.active().size(), step.action));
    }
    std::vector<const std::string*> columns;
    for (int i : state.active()) {
      const std::string& name = model.instances()[static_cast<std::size_t>(i)].name;
      const auto it = f.models.find(name);
      if (it == f.models.end()) throw InputError(fmt::format("{}: no symbols of {}, which {} relates", at, name, step.action));
      if (it->second.size() != f.times_s.size()) {
        throw InputError(fmt::format("{}: {} has {} symbols for {} ticks", at, name, it->second.size(), f.times_s.size()));
      }
      columns.push_back(&it->second);
    }
    for (std::size_t t = 0; t < f.times_s.size(); ++t) {
      symbols.clear();
      for (const std::string* c : columns) symbols.push_back((*c)[t] - '0');
      try {
        isolation::UpdateSymbols(model, symbols, f.times_s[t], &state);
      } catch (const std::invalid_argument& e) {
        throw InputError(fmt::format("{}, tick {}: {}", at, t, e.what()));
      }
      if (hooks.tick) hooks.tick(fed, t, state);
    }
    isolation::EndAction(model, f.times_s.empty() ? start : f.times_s.back(), &state);
    if (fed.detecting) {
      const std::string& named = record.detection->object;
      const int object = named.empty() ? isolation::kNoObject : model.ObjectIndex(named);
      if (!named.empty() && object == isolation::kNoObject) {
        throw InputError(fmt::format("{}: detection.object '{}' is not one of the episode's objects", where, named));
      }
      try {
        isolation::ObserveDetection(model, record.detection->check, &state, object);
      } catch (const std::exception& e) {
        throw InputError(fmt::format("{}: {}", at, e.what()));
      }
      detected = true;
    }
    if (hooks.step_end) hooks.step_end(fed, state);
    if (look) break;
  }
  if (record.detection && !detected) {
    throw InputError(fmt::format("{}: no features of the detecting action {}", where, record.detection->action_index));
  }
}

}  // namespace faultline::scoring::internal
