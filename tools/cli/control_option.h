#pragma once
// `--control perceived|oracle`, shared by the commands that run episodes (run, campaign).
#include <map>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "faultline/testbed/scenario_loader.h"

namespace faultline::cli {

inline CLI::Option* AddControlOption(CLI::App* command, std::optional<testbed::ControlMode>* control,
                                     const std::string& default_text) {
  return command
      ->add_option("--control", *control,
                   "Where the controllers aim: perceived (perception in the loop) or oracle (the ablation: the "
                   "true objects through the believed base pose); default: " +
                       default_text)
      ->transform(CLI::CheckedTransformer(std::map<std::string, testbed::ControlMode>{
          {"perceived", testbed::ControlMode::kPerceived}, {"oracle", testbed::ControlMode::kOracle}}));
}

}  // namespace faultline::cli
