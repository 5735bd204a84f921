#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "commands.h"
#include "faultline/common/input_error.h"
#include "faultline/isolation/strict_yaml.h"
#include "faultline/version.h"

namespace faultline::cli {

void AddAllCommands(CLI::App& app) {
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("faultline ") + kVersion);
  AddHmmCommand(app);
  AddIsolateCommand(app);
  AddReportCommand(app);
  AddCalibrateCommand(app);
  AddReisolateCommand(app);
  AddMergeCommand(app);
#ifdef FAULTLINE_WITH_SIM
  AddRunCommand(app);
  AddRenderCommand(app);
  AddCampaignCommand(app);
  AddReplayCommand(app);
  AddCounterfactualsCommand(app);
#endif
}

int RunMain(int argc, const char* const* argv) {
  CLI::App app{"faultline: a testbed for robot failure isolation", "faultline"};
  try {
    AddAllCommands(app);
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      // --help and --version are "errors" with exit code 0 in CLI11.
      if (e.get_exit_code() == 0) return app.exit(e);
      // CLI11 reports a word that names no command as a missing command: name the word.
      const std::vector<std::string> extra = app.remaining();
      if (app.get_subcommands().empty() && !extra.empty()) {
        std::string commands;
        for (const CLI::App* c : app.get_subcommands({})) commands += (commands.empty() ? "" : ", ") + c->get_name();
        std::cerr << "faultline: unknown " << (extra.front().rfind('-', 0) == 0 ? "option" : "command") << " '"
                  << extra.front() << "' (commands: " << commands << "; see --help)\n";
        return kExitUsage;
      }
      std::cerr << "faultline: " << e.what() << " (see --help)\n";
      return kExitUsage;
    }
    return kExitOk;
  } catch (const ExitWith& e) {
    return e.code;
  } catch (const InputError& e) {
    std::cerr << "faultline: " << e.what() << "\n";
    return kExitInputError;
  } catch (const faultline::yaml::YamlError& e) {
    std::cerr << "faultline: " << e.what() << "\n";
    return kExitInputError;
  } catch (const std::invalid_argument& e) {
    // Validation failures of parameters and models (thrown by library constructors).
    std::cerr << "faultline: " << e.what() << "\n";
    return kExitInputError;
  } catch (const std::exception& e) {
    std::cerr << "faultline: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}

}  // namespace faultline::cli
