// `faultline counterfactuals DIR --out FILE.md`: runs every detected episode of the campaign
// recorded in DIR that has two or more causes once without each cause
// (campaign::RunCausesWithout) and writes what changed (campaign::CausesWithoutReport):
// which causes left nothing an isolator reads. Prints the Markdown's summary lines; progress
// goes to stderr. Campaign files that no longer resolve to the recorded campaign, a missing
// folder or a corrupt record are input errors (exit 1).
#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "commands.h"
#include "output_paths.h"
#include "faultline/campaign/replay.h"
#include "faultline/common/files.h"

namespace faultline::cli {

void AddCounterfactualsCommand(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  auto out_path = std::make_shared<std::string>();
  CLI::App* c = app.add_subcommand(
      "counterfactuals",
      "Run each cause of every episode with two or more out of it again, and say which left nothing an isolator "
      "reads");
  c->add_option("dir", *dir, "The campaign's output folder (campaign.json, episodes*.jsonl)")->required();
  c->add_option("--out", *out_path, "Write the study here (Markdown; - for stdout)")->required()->check(OutputFile());
  c->callback([dir, out_path] {
    const campaign::CausesWithout study = campaign::RunCausesWithout(*dir, [](int done, int total, int episode) {
      if (episode >= 0) std::cerr << fmt::format("\rcounterfactuals: {}/{} (episode {})", done + 1, total, episode);
      if (episode < 0) std::cerr << fmt::format("\rcounterfactuals: {} runs\n", done);
    });
    const std::string md = campaign::CausesWithoutReport(study, *dir);
    if (*out_path == "-") {
      std::cout << md;
      return;
    }
    common::WriteFileAtomic(*out_path, md);
    // The summary: the Markdown's bullet lines.
    for (std::size_t at = md.find("\n- "); at != std::string::npos; at = md.find("\n- ", at + 1)) {
      std::cout << md.substr(at + 1, md.find('\n', at + 1) - at);
    }
    std::cout << "counterfactuals: " << *out_path << "\n";
  });
}

}  // namespace faultline::cli
