#pragma once
/// @file
/// The `faultline` program's commands. Each Add*Command registers one CLI11
/// subcommand whose callback does the work; main() only dispatches and maps
/// exceptions to exit codes (see ExitCode).

#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

namespace faultline::tools {

/// Documented exit codes of the `faultline` program.
enum ExitCode : int {
  kExitOk = 0,
  kExitInputError = 1,   ///< a file (trace, parameters, scenario, URDF) is malformed or missing
  kExitUsage = 2,        ///< bad command-line arguments
  kExitInternal = 3,     ///< a bug: an unexpected exception
};

/// Bad input named by file and place; main prints what() on one line and exits 1.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void AddHmmCommand(CLI::App& app);
void AddIsolateCommand(CLI::App& app);
#ifdef FAULTLINE_WITH_SIM
void AddSimCommands(CLI::App& app);  // run, render (sim_commands.cc)
#endif

/// Builds the whole program's CLI; used by main() and by the CLI tests.
void AddAllCommands(CLI::App& app);

/// Parses argv and runs the chosen command; returns the exit code. Never throws.
int RunMain(int argc, const char* const* argv);

}  // namespace faultline::tools
