#pragma once
/// @file
/// Running a program of the build (the `faultline` binary) from a test, as a user would:
/// its own process, stdout and stderr captured to files, the exit status as the shell
/// sees it.

#include <sys/types.h>

#include <map>
#include <string>
#include <vector>

namespace faultline::testing {

/// A started program.
struct Process {
  pid_t pid = -1;
  std::string out_path;  ///< where its stdout goes
  std::string err_path;  ///< where its stderr goes
};

/// How a program ended.
struct ProgramResult {
  int status = 0;  ///< waitpid status
  std::string out;
  std::string err;
  /// The exit code, or -1 when the program did not exit (killed by a signal).
  int exit_code() const;
};

/// Starts `exe args...` with extra environment entries; stdout and stderr go to
/// `log_dir`/`tag`.stdout and .stderr.
Process StartProgram(const std::string& exe, const std::vector<std::string>& args, const std::string& log_dir,
                     const std::string& tag, const std::map<std::string, std::string>& env = {});

/// Waits for `p` to end and reads what it printed.
ProgramResult WaitProgram(const Process& p);

}  // namespace faultline::testing
