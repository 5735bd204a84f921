#include <algorithm>
#include <string>

#include <fmt/format.h>

#include "faultline/common/input_error.h"
#include "faultline/isolation/features.h"
#include "faultline/isolation/params.h"
#include "faultline/isolation/trace.h"
#include "faultline/testbed/monitor.h"
#include "faultline/testbed/scenario_loader.h"

namespace faultline::testbed {

namespace {

// The relation table's row for `action` with `args` object arguments: present, and relating
// no model to an argument the action lacks. `where` names the plan step.
void CheckRelationRow(const isolation::IsolatorParams& params, const std::string& action, std::size_t args,
                      const std::string& where) {
  const auto row = params.relations.find(action);
  if (row == params.relations.end()) {
    throw InputError(fmt::format("{}: the parameters' relation table has no '{}' row", where, action));
  }
  for (const isolation::Relation& r : row->second) {
    if (r.argument >= static_cast<int>(args)) {
      throw InputError(fmt::format("{}: the relation table's '{}' row relates {} to object argument {}, but the action has {}",
                                   where, action, isolation::FailureTypeKey(r.type), r.argument + 1, args));
    }
  }
}

}  // namespace

void CheckParamsFitScenario(const isolation::IsolatorParams& params, const Scenario& scenario) {
  const std::vector<std::string>& checks = params.detection_checks;
  for (const char* check : kVerdictChecks) {
    if (!checks.empty() && std::find(checks.begin(), checks.end(), check) == checks.end()) {
      throw InputError(fmt::format("the parameters' detection_checks lack '{}', a check of the monitor", check));
    }
  }
  for (std::size_t k = 0; k < scenario.plan.size(); ++k) {
    const sim::ActionCall& call = scenario.plan[k];
    CheckRelationRow(params, sim::ActionName(call.type), call.objects.size(),
                     fmt::format("scenario '{}', plan[{}]", scenario.name, k));
  }
  if (scenario.monitor.look) {
    CheckRelationRow(params, isolation::kObserveAction, 1,
                     fmt::format("scenario '{}': the diagnostic look (monitor.look)", scenario.name));
  }
}

}  // namespace faultline::testbed
