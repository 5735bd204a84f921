#pragma once
// Validators of output paths (common::CheckOutputFile, CheckOutputDirectory), so that a
// directory given for a file, or a file in the way of a directory, is a usage error named
// by its option while the command line is parsed, before any work.
#include <string>

#include <CLI/CLI.hpp>

#include "faultline/common/files.h"
#include "faultline/common/input_error.h"

namespace faultline::cli {

/// A file the command writes (`-`: the standard output).
inline CLI::Validator OutputFile() {
  return CLI::Validator(
      [](std::string& path) {
        try {
          common::CheckOutputFile(path);
          return std::string();
        } catch (const InputError& e) {
          return std::string(e.what());
        }
      },
      "FILE");
}

/// A directory the command writes into (created when missing).
inline CLI::Validator OutputDirectory() {
  return CLI::Validator(
      [](std::string& dir) {
        try {
          common::CheckOutputDirectory(dir);
          return std::string();
        } catch (const InputError& e) {
          return std::string(e.what());
        }
      },
      "DIR");
}

}  // namespace faultline::cli
