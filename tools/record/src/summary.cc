#include "faultline/record/summary.h"

#include <algorithm>

#include <fmt/format.h>

namespace faultline::record {

void PrintEpisodeSummary(const EpisodeRecord& r, std::ostream& out) {
  out << fmt::format("{} (seed {}): {} after {:.2f} s simulated in {:.2f} s wall ({:.1f}x real time, {} ticks)\n",
                     r.scenario, r.seed, r.status, r.sim_time_s, r.wall_time_s,
                     r.wall_time_s > 0.0 ? r.sim_time_s / r.wall_time_s : 0.0, r.ticks);
  out << fmt::format("  {:<28} {:<12} {:<12} {:>17}\n", "action", "monitor", "truth", "time [s]");
  for (const ActionOutcome& a : r.actions) {
    const std::string times = a.ran ? fmt::format("{:7.2f} .. {:7.2f}", a.start_s, a.end_s) : std::string();
    out << fmt::format("  {:<28} {:<12} {:<12} {:>17}  {}\n", a.action, a.status, a.truth, times, a.reason);
  }
  if (!r.invalid_reason.empty()) out << "  invalid: " << r.invalid_reason << "\n";
  if (!r.detection) {
    out << "  no failure detected\n";
  } else {
    out << fmt::format("  failure detected at {:.2f} s in {} by the {} check: {}\n", r.detection->time_s,
                       r.detection->action, r.detection->check, r.detection->reason);
    for (const std::string& mode : kIsolatorNames) {
      std::string line;
      int shown = 0;
      for (const Candidate& c : r.isolation->isolators.at(mode)) {
        if (shown == 3 || c.probability <= 0.0) break;
        line += fmt::format("{}{} {:.3f}{}", shown ? ", " : "", c.model, c.probability,
                            c.probability >= r.isolation->threshold ? " *" : "");
        ++shown;
      }
      out << fmt::format("  candidates ({:<13}) {}\n", mode, line.empty() ? "none" : line);
    }
  }
  if (r.faults.empty()) out << "  injected: none\n";
  for (const FaultTruth& f : r.faults) {
    // Manifested faults are consequential (an action failed by the ground truth at or
    // after the onset) or latent (none did); see FillConsequences.
    const std::string failed =
        f.consequence_action
            ? fmt::format("{} failed", r.actions.at(static_cast<std::size_t>(*f.consequence_action)).action)
            : std::string();
    const std::string effect = f.manifested ? (f.consequence ? ", manifested, consequential (" + failed + ")"
                                                             : ", manifested, latent (no action failed)")
                                            : (f.consequence ? ", not manifested (" + failed + " all the same)"
                                                             : ", not manifested");
    out << fmt::format("  injected: {}({}) {} intensity {:g}, onset action {} + {:.2f} s{}{}\n", f.type, f.target,
                       f.mode, f.intensity, f.onset_action, f.onset_time_s,
                       f.started ? fmt::format(", started at {:.2f} s", f.start_s) : ", never started", effect);
  }
}

}  // namespace faultline::record

namespace faultline::record {

void AddProfile(const EpisodeProfile& profile, EpisodeProfile* total) {
  total->wall_s += profile.wall_s;
  total->cpu_s += profile.cpu_s;
  for (const ProfileStage& s : profile.stages) {
    auto it = std::find_if(total->stages.begin(), total->stages.end(),
                           [&s](const ProfileStage& t) { return t.stage == s.stage; });
    if (it == total->stages.end()) {
      total->stages.push_back(s);
    } else {
      it->wall_s += s.wall_s;
      it->cpu_s += s.cpu_s;
      it->calls += s.calls;
    }
  }
}

std::string ProfileTable(const EpisodeProfile& total, int episodes, long ticks) {
  const double per_episode_ms = episodes > 0 ? 1e3 / episodes : 0.0;
  const double per_tick_ms = ticks > 0 ? 1e3 / static_cast<double>(ticks) : 0.0;
  auto row = [&](const std::string& name, double wall_s, double cpu_s, const std::string& calls) {
    const std::string share = total.wall_s > 0.0 ? fmt::format("{:.1f}%", 100.0 * wall_s / total.wall_s) : "n/a";
    return fmt::format("| {} | {:.1f} | {:.2f} | {} | {:.1f} | {} |\n", name, wall_s * per_episode_ms,
                       wall_s * per_tick_ms, share, cpu_s * per_episode_ms, calls);
  };
  std::string out = fmt::format(
      "{} episode(s), {:.1f} perception ticks per episode\n\n"
      "| stage | wall ms/episode | wall ms/tick | share of wall | CPU ms/episode | calls/episode |\n"
      "|---|---|---|---|---|---|\n",
      episodes, episodes > 0 ? static_cast<double>(ticks) / episodes : 0.0);
  double wall = 0.0, cpu = 0.0;
  for (const ProfileStage& s : total.stages) {
    out += row(s.stage, s.wall_s, s.cpu_s, fmt::format("{:.0f}", episodes > 0 ? static_cast<double>(s.calls) / episodes : 0.0));
    wall += s.wall_s;
    cpu += s.cpu_s;
  }
  out += row("other (the loop's bookkeeping)", std::max(0.0, total.wall_s - wall), std::max(0.0, total.cpu_s - cpu), "");
  out += row("**episode**", total.wall_s, total.cpu_s, "");
  return out;
}

}  // namespace faultline::record
