#include "report_html.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <map>

#include <fmt/format.h>

#include "faultline/scoring/timeline.h"

namespace faultline::scoring::internal {
namespace {

// Probabilities the records hold with round-trip precision and the timeline recomputes with
// the same arithmetic: anything beyond kTieTolerance (scoring.h) is another computation,
// i.e. other parameters than the episode ran with.
constexpr double kReproductionTolerance = kTieTolerance;

constexpr const char* kStyle = R"(
body { font-family: sans-serif; margin: 1.5em 2em; color: #222; max-width: 1250px; }
h1 { font-size: 1.5em; } h2 { border-bottom: 1px solid #ccc; padding-bottom: 0.2em; margin-top: 1.8em; }
h3 { font-size: 1.05em; margin: 1.2em 0 0.4em; }
table { border-collapse: collapse; margin: 0.5em 0 1em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: left; vertical-align: top; }
th { background: #f2f2f2; }
table.matrix td { text-align: right; min-width: 2.5em; }
table.matrix td.diagonal { background: #e6f2e6; }
table.matrix td.empty { color: #bbb; }
td.num { text-align: right; }
code, pre { background: #f6f6f6; } pre { padding: 0.4em 0.6em; overflow-x: auto; }
.episode { border: 1px solid #ddd; border-radius: 4px; padding: 0.3em 1em 0.6em; margin: 0.8em 0; }
.episode.wrong { border-left: 5px solid #d62728; }
.episode h3 { margin-top: 0.5em; }
.cell { margin: 0.4em 0 0.8em; }
.matrices { display: flex; flex-wrap: wrap; gap: 0 2.5em; align-items: flex-start; }
.note { color: #555; }
img.timeline { max-width: 100%; border: 1px solid #ddd; }
:target { background: #fff8d0; }
)";

std::string Escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// report.md's inline Markdown (**bold**, `code`) as HTML, the rest escaped.
std::string InlineMarkdown(const std::string& md) {
  std::string out;
  bool bold = false, code = false;
  for (std::size_t i = 0; i < md.size(); ++i) {
    if (!code && md.compare(i, 2, "**") == 0) {
      out += bold ? "</strong>" : "<strong>";
      bold = !bold;
      ++i;
    } else if (md[i] == '`') {
      out += code ? "</code>" : "<code>";
      code = !code;
    } else {
      out += Escape(std::string(1, md[i]));
    }
  }
  return out;
}

// `word` as one shell word: as is when it is plain, else in single quotes.
std::string ShellWord(const std::string& word) {
  if (!word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_./-+=:,") ==
                           std::string::npos) {
    return word;
  }
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string CellId(const std::string& isolator, const char* level, std::size_t truth, std::size_t prediction) {
  return fmt::format("cell-{}-{}-{}-{}", isolator, level, truth, prediction);
}

std::string EpisodeId(int episode) { return fmt::format("episode-{}", episode); }

std::string LevelLabel(const Label& label, const char* level) {
  return std::string(level) == "class" ? label.class_label : label.instance_label;
}

// One confusion matrix as a table whose non-empty cells link to their episode lists.
std::string MatrixTable(const IsolatorScore& s, const char* level) {
  const Confusion& c = std::string(level) == "class" ? s.class_confusion : s.instance_confusion;
  std::string html = "<table class=\"matrix\"><tr><th>truth \\ prediction</th>";
  for (const std::string& label : c.labels) html += fmt::format("<th>{}</th>", Escape(label));
  html += "<th>total</th></tr>\n";
  for (std::size_t i = 0; i < c.labels.size(); ++i) {
    int total = 0;
    html += fmt::format("<tr><th>{}</th>", Escape(c.labels[i]));
    for (std::size_t j = 0; j < c.labels.size(); ++j) {
      const int n = c.counts[i][j];
      total += n;
      const std::string cls = n == 0 ? "empty" : i == j ? "diagonal" : "";
      const std::string cell = n == 0 ? "0" : fmt::format("<a href=\"#{}\">{}</a>", CellId(s.name, level, i, j), n);
      html += cls.empty() ? fmt::format("<td>{}</td>", cell) : fmt::format("<td class=\"{}\">{}</td>", cls, cell);
    }
    html += fmt::format("<td>{}</td></tr>\n", total);
  }
  return html + "</table>\n";
}

// Every non-empty cell's episodes, from the same labels the matrix counted.
std::string CellLists(const HtmlReportInput& in, const IsolatorScore& s, const char* level) {
  const Confusion& c = std::string(level) == "class" ? s.class_confusion : s.instance_confusion;
  std::map<std::pair<std::size_t, std::size_t>, std::vector<int>> cells;
  for (std::size_t e = 0; e < in.episodes->size(); ++e) {
    const std::size_t truth = static_cast<std::size_t>(c.Index(LevelLabel(TruthLabel((*in.episodes)[e]), level)));
    const std::size_t prediction = static_cast<std::size_t>(c.Index(LevelLabel(s.predicted[e], level)));
    cells[{truth, prediction}].push_back((*in.episodes)[e].episode);
  }
  std::string html;
  for (const auto& [key, episodes] : cells) {
    html += fmt::format("<div class=\"cell\" id=\"{}\"><strong><code>{}</code>, {}: truth {} &rarr; predicted {}</strong> "
                        "({} episodes):<br>",
                        CellId(s.name, level, key.first, key.second), s.name, level, Escape(c.labels[key.first]),
                        Escape(c.labels[key.second]), episodes.size());
    for (int k : episodes) html += fmt::format(" <a href=\"#{}\">{}</a>", EpisodeId(k), k);
    html += "</div>\n";
  }
  return html;
}

std::string FaultText(const record::FaultTruth& f, const record::EpisodeRecord& r) {
  std::string text = fmt::format("<code>{}</code> {}/{} on {}", Escape(FaultModelName(f.type, f.target)),
                                 Escape(f.type), Escape(f.mode), Escape(f.target));
  if (!f.started) return text + ", never started";
  text += fmt::format(", started at {:.2f} s, {}", f.start_s, f.manifested ? "manifested" : "<em>not manifested</em>");
  if (f.consequence && f.consequence_action) {
    const std::size_t a = static_cast<std::size_t>(*f.consequence_action);
    text += fmt::format(", consequence: action {} {} failed", a, a < r.actions.size() ? Escape(r.actions[a].action) : "");
  } else {
    text += ", no consequence (latent)";
  }
  return text;
}

std::string CandidatesCell(const std::vector<Candidate>& ranked, double threshold) {
  if (ranked.empty()) return "-";
  std::vector<std::string> parts;
  for (const Candidate& c : ranked) {
    const std::string text = fmt::format("{} {:.3f}", Escape(c.model), c.probability);
    parts.push_back(c.probability >= threshold ? "<strong>" + text + "</strong>" : text);
  }
  return fmt::format("{}", fmt::join(parts, ", "));
}

// The timeline figure of one misclassified episode, or a sentence saying why there is none.
std::string TimelineBlock(const HtmlReportInput& in, const record::EpisodeRecord& r, const std::string& origin,
                          std::vector<HtmlFigure>* figures) {
  if (!r.isolation || r.isolation->isolators.count("exact") == 0) {
    return "<p class=\"note\">No belief timeline: the record holds no <code>exact</code> isolation to check it "
           "against.</p>\n";
  }
  BeliefTimeline timeline;
  try {
    timeline = TimelineFromRecord(r, *in.params, origin);
  } catch (const std::exception& e) {
    return fmt::format("<p class=\"note\">No belief timeline: {}</p>\n", Escape(e.what()));
  }
  // The parameters must be the ones the episode ran with: its recorded exact list again.
  double worst = 0.0;
  const auto& exact = r.isolation->isolators.at("exact");
  for (const TimelineSeries& s : timeline.series) {
    const auto it = std::find_if(exact.begin(), exact.end(), [&](const record::Candidate& c) { return c.model == s.model; });
    const double recorded = it == exact.end() ? 0.0 : it->probability;
    const double last = s.p_failure.empty() ? std::nan("") : s.p_failure.back();
    worst = std::max(worst, std::isfinite(last) ? std::abs(last - recorded) : 1.0);
  }
  if (worst > kReproductionTolerance) {
    return fmt::format(
        "<p class=\"note\">No belief timeline: the parameters given do not reproduce this episode's recorded "
        "<code>exact</code> isolation (largest difference {:.3g}); they are not the ones it ran with.</p>\n",
        worst);
  }
  const std::string path = fmt::format("timelines/episode_{}.png", r.episode);
  figures->push_back({path, TimelinePng(timeline, kTimelineWidth, kTimelineHeight)});
  return fmt::format(
      "<p>Belief timeline (<code>exact</code>, P(failure) of each model had the running action ended at that tick; "
      "it ends at the recorded isolation):<br><img class=\"timeline\" src=\"{0}\" width=\"{1}\" height=\"{2}\" "
      "alt=\"belief timeline of episode {3}\"></p>\n",
      path, kTimelineWidth, kTimelineHeight, r.episode);
}

}  // namespace

std::string Fixed(double v, int digits) { return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : "n/a"; }

std::string Rate(int numerator, int denominator) {
  if (denominator == 0) return "n/a";
  return fmt::format("{:.3f} ({}/{})", static_cast<double>(numerator) / denominator, numerator, denominator);
}

std::string EceCell(const IsolatorScore& s) {
  if (!std::isfinite(s.calibration.ece)) return "n/a";
  return fmt::format("{} [{}, {}]", Fixed(s.calibration.ece), Fixed(s.ece_95.lower), Fixed(s.ece_95.upper));
}

std::string ReportHtml(const HtmlReportInput& in, std::vector<HtmlFigure>* figures) {
  const ReportSummary& summary = *in.summary;
  const std::vector<IsolatorScore>& scores = *in.scores;
  const std::vector<ScoredEpisode>& episodes = *in.episodes;
  std::string html = fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>Failure isolation report: {0}</title>"
      "<style>{1}</style></head><body>\n<h1>Failure isolation report: {0}</h1>\n",
      Escape(in.run_name), kStyle);
  html += fmt::format(
      "<p>{} episode records: <strong>{} scored</strong>, {} excluded (crashed, timeout or invalid); {} without a "
      "manifested fault ({} with unmanifested faults only). The full text, with the diagnosis metrics, is "
      "<a href=\"report.md\">report.md</a>; every number is in <a href=\"metrics.json\">metrics.json</a>. The images "
      "are PNG files beside this page (keep the folder together).</p>\n",
      summary.records, summary.scored, summary.excluded, summary.fault_free, summary.unmanifested);

  // Headline numbers: the IsolatorScores report.md prints.
  html += "<h2>Headline</h2>\n<table><tr><th>isolator</th><th>class accuracy, single manifested fault</th>"
          "<th>macro-F1 (class)</th><th>top-2</th><th>Brier</th><th>ECE [95%]</th><th>tied &rarr; multiple</th></tr>\n";
  for (const IsolatorScore& s : scores) {
    const IsolatorSummary& head = summary.isolators.at(s.name);
    html += fmt::format(
        "<tr><td><code>{}</code></td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td>"
        "<td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td></tr>\n",
        s.name, Rate(s.single_fault_correct_class, s.single_fault_episodes), Fixed(head.macro_f1),
        Fixed(head.top2_accuracy), Fixed(head.brier), EceCell(s), s.tied_predictions);
  }
  const IsolatorSummary& shared = summary.isolators.at(scores.front().name);
  html += fmt::format(
      "</table>\n<p>Shared by every isolator (one monitor detects): detection rate {} of the episodes with a "
      "manifested fault, false alarms {} of the episodes without one.</p>\n",
      Fixed(shared.detection_rate), Fixed(shared.false_alarm_rate));
  for (const std::string& paragraph : in.verdict) {
    if (!paragraph.empty()) html += "<p>" + InlineMarkdown(paragraph) + "</p>\n";
  }

  // Confusion matrices, each cell linking to its episodes.
  html += "<h2>Confusion matrices</h2>\n<p>Rows truth (the manifested injected faults), columns the prediction "
          "(report.md says how it is scored). A count links to the list of its episodes; the diagonal is "
          "shaded.</p>\n";
  html += "<div class=\"matrices\">\n";
  for (const IsolatorScore& s : scores) {
    html += fmt::format("<div><h3><code>{0}</code>, fault class (<a href=\"confusion_{0}_class.png\">heatmap</a>, "
                        "<a href=\"confusion_{0}_class.csv\">csv</a>)</h3>\n",
                        s.name);
    html += MatrixTable(s, "class") + "</div>\n";
  }
  html += "</div>\n<p>Model instance level (which model), folded:</p>\n";
  for (const IsolatorScore& s : scores) {
    html += fmt::format("<details><summary><code>{0}</code>, model instance (<a href=\"confusion_{0}_instance.png\">"
                        "heatmap</a>, <a href=\"confusion_{0}_instance.csv\">csv</a>)</summary>\n",
                        s.name);
    html += MatrixTable(s, "instance") + "</details>\n";
  }
  html += "<h2>Episodes of each cell</h2>\n";
  for (const IsolatorScore& s : scores) html += CellLists(in, s, "class") + CellLists(in, s, "instance");

  // The episodes; the misclassified ones get their belief timelines.
  const auto exact = std::find_if(scores.begin(), scores.end(), [](const IsolatorScore& s) { return s.name == "exact"; });
  std::vector<std::size_t> wrong;
  for (std::size_t e = 0; e < episodes.size(); ++e) {
    if (exact != scores.end() && episodes[e].detected &&
        TruthLabel(episodes[e]).class_label != exact->predicted[e].class_label) {
      wrong.push_back(e);
    }
  }
  html += "<h2>Episodes</h2>\n";
  html += fmt::format("<p>{} scored episodes. <em>Misclassified</em>: detected, and the class <code>exact</code> "
                      "names is not the truth's: {}",
                      episodes.size(), wrong.size());
  if (!wrong.empty()) {
    html += " (";
    for (std::size_t w = 0; w < wrong.size(); ++w) {
      html += fmt::format("{}<a href=\"#{}\">{}</a>", w > 0 ? ", " : "", EpisodeId(episodes[wrong[w]].episode),
                          episodes[wrong[w]].episode);
    }
    html += ")";
  }
  html += ". ";
  if (in.params == nullptr) {
    html += "Their belief timelines are not drawn: they need the isolator parameters the campaign ran with "
            "(<code>faultline report DIR --params P.yaml</code>).";
  } else if (static_cast<int>(wrong.size()) > kMaxTimelines) {
    html += fmt::format("Belief timelines are drawn for the first {} of them (the report's bound); the other {} "
                        "have none here (<code>faultline replay</code> draws any episode's).",
                        kMaxTimelines, wrong.size() - kMaxTimelines);
  } else if (!wrong.empty()) {
    html += "Each has its belief timeline, a file under <code>timelines/</code> beside this page.";
  }
  html += " Each episode below lists the candidates of every isolator (probabilities at or above the threshold in "
          "bold) and the command that replays it with a video.</p>\n";

  int drawn = 0;
  for (std::size_t e = 0; e < episodes.size(); ++e) {
    const ScoredEpisode& ep = episodes[e];
    const record::EpisodeRecord& r = *in.records[e];
    const bool misclassified = std::find(wrong.begin(), wrong.end(), e) != wrong.end();
    html += fmt::format("<div class=\"episode{}\" id=\"{}\"><h3>Episode {} &mdash; {}, seed {}, {}{}</h3>\n",
                        misclassified ? " wrong" : "", EpisodeId(ep.episode), ep.episode, Escape(r.scenario), r.seed,
                        Escape(r.status), misclassified ? " &mdash; misclassified" : "");
    html += "<p><strong>Injected:</strong> ";
    if (r.faults.empty()) {
      html += "no fault";
    } else {
      for (std::size_t f = 0; f < r.faults.size(); ++f) html += (f > 0 ? "; " : "") + FaultText(r.faults[f], r);
    }
    html += fmt::format(". Truth: class <code>{}</code>, instance <code>{}</code>.<br>\n",
                        Escape(TruthLabel(ep).class_label), Escape(TruthLabel(ep).instance_label));
    if (r.detection) {
      html += fmt::format("<strong>Detected</strong> at {:.2f} s in action {} <code>{}</code>, check <code>{}</code>: "
                          "{}.</p>\n",
                          r.detection->time_s, r.detection->action_index, Escape(r.detection->action),
                          Escape(r.detection->check), Escape(r.detection->reason));
    } else {
      html += "<strong>Not detected.</strong></p>\n";
    }
    if (ep.detected) {
      html += fmt::format("<table><tr><th>isolator</th><th>predicted class</th><th>candidates{} (threshold {:g})</th>"
                          "</tr>\n",
                          ep.ranked_at_detection.empty() ? "" : ", after the diagnostic look", ep.threshold);
      for (std::size_t i = 0; i < scores.size(); ++i) {
        const auto it = ep.ranked.find(scores[i].name);
        html += fmt::format("<tr><td><code>{}</code></td><td>{}</td><td>{}</td></tr>\n", scores[i].name,
                            Escape(scores[i].predicted[e].class_label),
                            it == ep.ranked.end() ? std::string("-") : CandidatesCell(it->second, ep.threshold));
      }
      html += "</table>\n";
    }
    if (misclassified && in.params != nullptr && drawn < kMaxTimelines) {
      ++drawn;
      html += TimelineBlock(in, r, ep.origin, figures);
    }
    html += fmt::format("<pre><code>faultline replay {} --episode {} --video episode_{}.mp4</code></pre></div>\n",
                        Escape(ShellWord(in.campaign_dir)), ep.episode, ep.episode);
  }
  return html + "</body></html>\n";
}

}  // namespace faultline::scoring::internal
