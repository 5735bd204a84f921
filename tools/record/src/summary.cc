#include "faultline/record/summary.h"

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
