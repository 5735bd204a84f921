// The simulator's commands; compiled only with FAULTLINE_BUILD_SIM.
#include "calibrate_command.h"
#include "campaign/campaign_command.h"
#include "commands.h"
#include "render_command.h"
#include "report/report.h"
#include "run_command.h"

namespace faultline::tools {

void AddSimCommands(CLI::App& app) {
  AddRunCommand(app);
  AddRenderCommand(app);
  AddCampaignCommands(app);
  AddReportCommand(app);
  AddCalibrateCommand(app);
}

}  // namespace faultline::tools
