#pragma once
/// @file
/// The `faultline` program's commands, one file each. Each Add*Command registers one CLI11
/// subcommand whose callback parses its flags and calls a library function; RunMain only
/// dispatches and maps exceptions to the documented exit codes.

#include <CLI/CLI.hpp>

namespace faultline::cli {

/// Documented exit codes of the `faultline` program.
enum ExitCode : int {
  kExitOk = 0,
  kExitInputError = 1,  ///< a file (trace, parameters, scenario, URDF, record) is malformed or missing
  kExitUsage = 2,       ///< bad command-line arguments
  kExitInternal = 3,    ///< a bug: an unexpected exception
  /// `replay`: the episode ran, and its record differs from the stored one (the first
  /// differing field is printed): the build, the campaign's files or determinism changed.
  kExitReplayDiffers = 4,
};

/// Thrown by a command's callback, once it has printed its result, to end the program
/// with `code`: an outcome that is not an error but must show in the exit status.
struct ExitWith {
  ExitCode code;
};

// Commands that need no simulator (also in the isolation-only build).
void AddHmmCommand(CLI::App& app);
void AddIsolateCommand(CLI::App& app);
void AddReportCommand(CLI::App& app);
void AddCalibrateCommand(CLI::App& app);
void AddReisolateCommand(CLI::App& app);
void AddMergeCommand(CLI::App& app);
// Commands that run the simulator.
void AddRunCommand(CLI::App& app);
void AddRenderCommand(CLI::App& app);
void AddCampaignCommand(CLI::App& app);
void AddReplayCommand(CLI::App& app);
void AddCounterfactualsCommand(CLI::App& app);

/// Builds the whole program's CLI (the commands this build has); used by main() and the
/// CLI tests.
void AddAllCommands(CLI::App& app);

/// Parses argv and runs the chosen command; returns the exit code. Never throws.
int RunMain(int argc, const char* const* argv);

}  // namespace faultline::cli
