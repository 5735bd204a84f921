#include "run_command.h"

#include <chrono>
#include <fstream>
#include <iostream>

#include <fmt/format.h>

#include "commands.h"
#include "faultline/robots/robot_model.h"
#include "scenario_loader.h"

namespace faultline::tools {

nlohmann::json EpisodeJson(const sim::Scenario& scenario, std::uint64_t seed, const sim::EpisodeResult& result,
                           double wall_time_s) {
  nlohmann::json j;
  j["scenario"] = scenario.name;
  j["source"] = scenario.source;
  j["episode"] = 0;
  j["seed"] = seed;
  j["status"] = sim::EpisodeStatusName(result.status);
  j["invalid_reason"] = result.invalid_reason;
  j["faults"] = nlohmann::json::array();
  nlohmann::json actions = nlohmann::json::array();
  for (const sim::ActionRecord& a : result.actions) {
    actions.push_back({{"action", a.action},
                       {"status", sim::StatusName(a.status)},
                       {"start_s", a.start_s},
                       {"end_s", a.end_s},
                       {"reason", a.reason}});
  }
  j["actions"] = actions;
  nlohmann::json objects = nlohmann::json::array();
  for (const sim::ObjectState& o : result.final_objects) {
    const Eigen::Vector3d p = o.X_WO.translation();
    const Eigen::Quaterniond q(o.X_WO.linear());
    objects.push_back({{"name", o.name}, {"p_W", {p.x(), p.y(), p.z()}}, {"q_WO", {q.w(), q.x(), q.y(), q.z()}}});
  }
  j["objects"] = objects;
  j["sim_time_s"] = result.sim_time_s;
  j["wall_time_s"] = wall_time_s;
  j["version"] = FAULTLINE_VERSION;
  return j;
}

nlohmann::json RunScenario(const RunOptions& options, std::ostream& summary) {
  const sim::Scenario scenario = LoadScenario(options.scenario_path);
  const robots::RobotModel robot = robots::LoadRobotModel(scenario.world.robot.urdf_path);
  const std::uint64_t seed = options.seed.value_or(scenario.seed);
  const auto start = std::chrono::steady_clock::now();
  const sim::EpisodeResult result = sim::RunEpisode(scenario, robot, seed);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  summary << fmt::format("{} (seed {}): {} after {:.2f} s simulated in {:.2f} s wall ({:.0f}x real time)\n",
                         scenario.name, seed, sim::EpisodeStatusName(result.status), result.sim_time_s, wall_s,
                         wall_s > 0.0 ? result.sim_time_s / wall_s : 0.0);
  for (const sim::ActionRecord& a : result.actions) {
    summary << fmt::format("  {:<28} {:<11} {:7.2f} .. {:7.2f} s  {}\n", a.action, sim::StatusName(a.status), a.start_s,
                           a.end_s, a.reason);
  }
  if (!result.invalid_reason.empty()) summary << "  invalid: " << result.invalid_reason << "\n";
  return EpisodeJson(scenario, seed, result, wall_s);
}

void AddRunCommand(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand("run", "Run one episode of a scenario headless and print its JSON record");
  run->add_option("scenario", options->scenario_path, "Scenario YAML file")->required();
  run->add_option("--seed", options->seed, "Episode seed (default: the scenario's seed)");
  run->add_option("--out", options->out_path, "Write the JSON line to this file instead of stdout");
  run->callback([options] {
    const nlohmann::json record = RunScenario(*options, std::cerr);
    const std::string line = record.dump() + "\n";
    if (options->out_path.empty()) {
      std::cout << line << std::flush;
      return;
    }
    std::ofstream out(options->out_path, std::ios::trunc);
    out << line;
    out.flush();
    if (!out) throw InputError(options->out_path + ": cannot write the episode record");
  });
}

}  // namespace faultline::tools
