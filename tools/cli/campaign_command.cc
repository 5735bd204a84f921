// `faultline campaign CAMPAIGN.yaml --out DIR [--episodes N] [--control MODE] [--jobs J] [--resume] [--shard I/N]`
// (campaign/campaign_runner.h). Exit codes: 0 when every episode of the shard is recorded
// (crashed and timeout episodes are results, not errors); on SIGINT/SIGTERM the program ends
// by that signal (shell status 130/143) after keeping every complete record.
#include <signal.h>
#include <unistd.h>

#include <iostream>
#include <memory>
#include <regex>

#include "commands.h"
#include "control_option.h"
#include "output_paths.h"
#include "faultline/campaign/campaign_runner.h"
#include "faultline/results/results_file.h"

namespace faultline::cli {
namespace {

// "I/N" with 0 <= I < N.
bool ParseShard(const std::string& text, int* index, int* count) {
  std::smatch m;
  if (!std::regex_match(text, m, std::regex(R"(([0-9]{1,6})/([0-9]{1,6}))"))) return false;
  *index = std::stoi(m[1]);
  *count = std::stoi(m[2]);
  return *count >= 1 && *index < *count;
}

}  // namespace

void AddCampaignCommand(CLI::App& app) {
  auto options = std::make_shared<campaign::CampaignOptions>();
  auto shard = std::make_shared<std::string>();
  CLI::App* c = app.add_subcommand(
      "campaign", "Run a fault-injection campaign in worker processes (append-only, resumable, shardable)");
  c->add_option("campaign", options->campaign_path, "Campaign YAML file")->required()->check(CLI::ExistingFile);
  c->add_option("--out", options->out_dir, "Output directory (campaign.json, episodes*.jsonl, report)")
      ->required()
      ->check(OutputDirectory());
  c->add_option("--episodes", options->episodes, "Override the campaign's episode count")
      ->check(CLI::Range(1, results::kMaxEpisodes));
  AddControlOption(c, &options->control, "the campaign's `control`, else each scenario's");
  c->add_option("--jobs,-j", options->jobs, "Worker processes (default 1)")->check(CLI::Range(1, 1024));
  c->add_flag("--profile", options->profile,
              "Time each stage of every episode's loop: the records get a `profile`, the report its table");
  c->add_flag("--resume", options->resume, "Continue: keep the recorded episodes, run only the missing ones");
  c->add_option("--shard", *shard, "Run only the episodes k with k % N == I, into episodes.shard-I-of-N.jsonl")
      ->type_name("I/N")
      ->check(CLI::Validator(
          [](std::string& s) {
            int i = 0, n = 0;
            return ParseShard(s, &i, &n) ? std::string() : std::string("expected I/N with 0 <= I < N, got '" + s + "'");
          },
          "I/N"));
  c->callback([options, shard] {
    if (!shard->empty()) ParseShard(*shard, &options->shard_index, &options->shard_count);
    options->progress_is_terminal = ::isatty(STDERR_FILENO) == 1;
    options->hooks = campaign::TestHooksFromEnvironment();
    const campaign::CampaignOutcome outcome = campaign::RunCampaign(*options, std::cerr);
    if (outcome.interrupted_by != 0) {
      // End the way the signal would have (exit status 128 + signal for the shell).
      std::cerr.flush();
      ::signal(outcome.interrupted_by, SIG_DFL);
      ::raise(outcome.interrupted_by);
    }
  });
}

}  // namespace faultline::cli
