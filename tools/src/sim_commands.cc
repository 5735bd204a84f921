// The simulator's commands; compiled only with FAULTLINE_BUILD_SIM.
#include "commands.h"
#include "run_command.h"

namespace faultline::tools {

void AddSimCommands(CLI::App& app) {
  AddRunCommand(app);
}

}  // namespace faultline::tools
