#pragma once
// `--video FILE.mp4`, shared by the commands that run one episode (run, replay).
#include <string>

#include <CLI/CLI.hpp>

#include "output_paths.h"

namespace faultline::cli {

inline CLI::Option* AddVideoOption(CLI::App* command, std::string* path) {
  return command
      ->add_option("--video", *path,
                   "Write the episode video here (MP4, one frame per perception tick: the robot camera with what "
                   "perception made of it, an overview camera, the belief timeline)")
      ->check(OutputFile());
}

}  // namespace faultline::cli
