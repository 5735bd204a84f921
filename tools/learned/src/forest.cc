#include "faultline/learned/forest.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>
#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

#include "faultline/common/files.h"
#include "faultline/common/input_error.h"

namespace faultline::learned {
namespace {

using isolation::FailureType;
using isolation::kAllFailureTypes;
using isolation::kNumFailureTypes;

constexpr int kWindows = 3;  // all, failed, look
constexpr const char* kWindowNames[kWindows] = {"all", "failed", "look"};
constexpr int kFormat = 1;   // the forest file's layout version

// Offset of type t's first symbol within one window.
int TypeOffset(FailureType t) {
  int offset = 0;
  for (FailureType u : kAllFailureTypes) {
    if (u == t) break;
    offset += isolation::NumSymbols(u);
  }
  return offset;
}

int SymbolsPerWindow() { return TypeOffset(FailureType::kExternal) + isolation::NumSymbols(FailureType::kExternal); }

// The digit at `i` of `symbols` as a symbol of type t; throws naming the model.
int SymbolAt(FailureType t, const std::string& model, const std::string& symbols, std::size_t i) {
  const int y = symbols[i] - '0';
  if (y < 0 || y >= isolation::NumSymbols(t)) {
    throw InputError(fmt::format("features: model '{}' has symbol '{}' outside its alphabet", model, symbols[i]));
  }
  return y;
}

std::string ActionName(const std::string& action_text) { return action_text.substr(0, action_text.find('(')); }

}  // namespace

struct Forest::Model {
  cv::Ptr<cv::ml::RTrees> trees;
};

int NumFrequencyEntries() { return kWindows * SymbolsPerWindow(); }

int FeatureLayout::size() const { return NumFrequencyEntries() + static_cast<int>(actions.size() + checks.size()); }

std::vector<std::string> FeatureNames(const FeatureLayout& layout) {
  std::vector<std::string> names;
  for (FailureType t : kAllFailureTypes) {
    for (const char* w : kWindowNames) {
      for (int s = 0; s < isolation::NumSymbols(t); ++s) {
        names.push_back(fmt::format("{}.{}.{}", isolation::FailureTypeKey(t), w, isolation::SymbolName(t, s)));
      }
    }
  }
  for (const std::string& a : layout.actions) names.push_back("action=" + a);
  for (const std::string& c : layout.checks) names.push_back("check=" + c);
  return names;
}

FeatureLayout LayoutForActions(std::vector<std::string> actions) {
  std::sort(actions.begin(), actions.end());
  actions.erase(std::unique(actions.begin(), actions.end()), actions.end());
  FeatureLayout layout;
  layout.actions = std::move(actions);
  return layout;
}

std::vector<float> FeatureVector(const FeatureLayout& layout, const std::vector<record::ActionFeatures>& features,
                                 const std::vector<std::string>& plan, const record::Detection& detection) {
  const int look_index = static_cast<int>(plan.size());
  // counts[t][w][s] and totals[t][w]; the entries are in (type, window, symbol) order.
  std::vector<double> counts(static_cast<std::size_t>(NumFrequencyEntries()), 0.0);
  std::array<std::array<double, kWindows>, kNumFailureTypes> totals{};
  const auto entry = [](FailureType t, int w, int s) {
    return static_cast<std::size_t>(kWindows * TypeOffset(t) + w * isolation::NumSymbols(t) + s);
  };
  for (const record::ActionFeatures& step : features) {
    for (const auto& [model, symbols] : step.models) {
      const std::optional<FailureType> type = record::ModelFailureType(model);
      if (!type) throw InputError(fmt::format("features: unknown model '{}'", model));
      std::vector<int> windows = {0};
      if (step.action_index == detection.action_index) windows.push_back(1);
      if (step.action_index == look_index) windows.push_back(2);
      for (std::size_t i = 0; i < symbols.size(); ++i) {
        const int y = SymbolAt(*type, model, symbols, i);
        for (int w : windows) {
          counts[entry(*type, w, y)] += 1.0;
          totals[static_cast<std::size_t>(*type)][static_cast<std::size_t>(w)] += 1.0;
        }
      }
    }
  }
  std::vector<float> x(static_cast<std::size_t>(layout.size()), 0.0f);
  for (FailureType t : kAllFailureTypes) {
    for (int w = 0; w < kWindows; ++w) {
      const double total = totals[static_cast<std::size_t>(t)][static_cast<std::size_t>(w)];
      if (total == 0.0) continue;
      for (int s = 0; s < isolation::NumSymbols(t); ++s) {
        x[entry(t, w, s)] = static_cast<float>(counts[entry(t, w, s)] / total);
      }
    }
  }
  std::size_t at = static_cast<std::size_t>(NumFrequencyEntries());
  const std::string action = ActionName(detection.action);
  for (const std::string& a : layout.actions) x[at++] = a == action ? 1.0f : 0.0f;
  for (const std::string& c : layout.checks) x[at++] = c == detection.check ? 1.0f : 0.0f;
  return x;
}

std::optional<FailureType> TrainingLabel(const record::EpisodeRecord& record) {
  if (!record.detection) return std::nullopt;
  const record::FaultTruth* only = nullptr;
  for (const record::FaultTruth& f : record.faults) {
    if (!f.manifested) continue;
    if (only != nullptr) return std::nullopt;
    only = &f;
  }
  if (only == nullptr) return std::nullopt;
  return isolation::ParseFailureType(only->type);
}

namespace {

std::vector<std::string> PlanOf(const record::EpisodeRecord& record) {
  std::vector<std::string> plan;
  for (const record::ActionOutcome& a : record.actions) plan.push_back(a.action);
  return plan;
}

}  // namespace

std::vector<float> RecordFeatureVector(const FeatureLayout& layout, const record::EpisodeRecord& record) {
  if (!record.detection) throw std::invalid_argument("RecordFeatureVector: the record has no detection");
  record::RequireCurrentFeatures(record, "episode " + std::to_string(record.episode));
  return FeatureVector(layout, record.features, PlanOf(record), *record.detection);
}

Forest::Forest(FeatureLayout layout, std::array<int, kNumFailureTypes> samples, std::unique_ptr<Model> model)
    : layout_(std::move(layout)), samples_(samples), model_(std::move(model)) {}
Forest::Forest(Forest&&) noexcept = default;
Forest& Forest::operator=(Forest&&) noexcept = default;
Forest::~Forest() = default;

Forest Forest::Train(const FeatureLayout& layout, const TrainingSet& set, const ForestParams& params) {
  if (set.x.size() != set.label.size()) throw std::invalid_argument("Forest::Train: x and label differ in size");
  std::array<int, kNumFailureTypes> samples{};
  for (FailureType t : set.label) ++samples[static_cast<std::size_t>(t)];
  if (std::count_if(samples.begin(), samples.end(), [](int n) { return n > 0; }) < 2) {
    throw std::invalid_argument("Forest::Train: fewer than two classes among the examples");
  }
  const int n = static_cast<int>(set.x.size()), d = layout.size();
  cv::Mat x(n, d, CV_32F), y(n, 1, CV_32S);
  for (int i = 0; i < n; ++i) {
    const std::vector<float>& row = set.x[static_cast<std::size_t>(i)];
    if (static_cast<int>(row.size()) != d) {
      throw std::invalid_argument(fmt::format("Forest::Train: example {} has {} features, the layout {}", i,
                                              row.size(), d));
    }
    std::copy(row.begin(), row.end(), x.ptr<float>(i));
    y.at<int>(i) = static_cast<int>(set.label[static_cast<std::size_t>(i)]);
  }
  cv::Mat var_type(1, d + 1, CV_8U, cv::Scalar(cv::ml::VAR_ORDERED));
  var_type.at<unsigned char>(d) = cv::ml::VAR_CATEGORICAL;
  const cv::Ptr<cv::ml::TrainData> data = cv::ml::TrainData::create(x, cv::ml::ROW_SAMPLE, y, cv::noArray(),
                                                                    cv::noArray(), cv::noArray(), var_type);
  auto model = std::make_unique<Model>();
  model->trees = cv::ml::RTrees::create();
  model->trees->setMaxDepth(params.max_depth);
  model->trees->setMinSampleCount(params.min_sample_count);
  model->trees->setRegressionAccuracy(0.0f);
  model->trees->setUseSurrogates(false);
  model->trees->setCVFolds(0);
  model->trees->setMaxCategories(kNumFailureTypes);
  model->trees->setCalculateVarImportance(false);
  model->trees->setActiveVarCount(params.active_var_count);
  model->trees->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, params.trees, 0.0));
  // The bootstrap samples and split candidates come from OpenCV's RNG: seeded here, so a
  // training is a function of its arguments.
  cv::theRNG() = cv::RNG(params.seed);
  if (!model->trees->train(data)) throw std::runtime_error("Forest::Train: OpenCV RTrees training failed");
  return Forest(layout, samples, std::move(model));
}

std::string Forest::Serialize(const std::string& header) const {
  cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) fs.writeComment(line);
  fs << "faultline_forest" << "{";
  fs << "format" << kFormat;
  fs << "samples" << "{";
  for (FailureType t : kAllFailureTypes) fs << std::string(isolation::FailureTypeKey(t)) << samples_[static_cast<std::size_t>(t)];
  fs << "}";
  fs << "actions" << "[";
  for (const std::string& a : layout_.actions) fs << a;
  fs << "]";
  fs << "checks" << "[";
  for (const std::string& c : layout_.checks) fs << c;
  fs << "]";
  fs << "features" << layout_.size();
  fs << "}";
  fs << "rtrees" << "{";
  model_->trees->write(fs);
  fs << "}";
  return fs.releaseAndGetString();
}

void Forest::Save(const std::string& path, const std::string& header) const {
  common::WriteFileAtomic(path, Serialize(header));
}

Forest Forest::Load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in || !std::filesystem::is_regular_file(path)) throw InputError(path + ": no such forest file");
  std::ostringstream text;
  text << in.rdbuf();
  const auto bad = [&path](const std::string& what) { return InputError(path + ": not a forest file: " + what); };
  try {
    cv::FileStorage fs(text.str(), cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
    const cv::FileNode meta = fs["faultline_forest"];
    if (!meta.isMap()) throw bad("no faultline_forest section");
    if (meta["format"].empty() || static_cast<int>(meta["format"]) != kFormat) {
      throw bad(fmt::format("format is not {}", kFormat));
    }
    FeatureLayout layout;
    layout.actions.clear();
    layout.checks.clear();
    for (const char* key : {"actions", "checks"}) {
      const cv::FileNode list = meta[key];
      if (!list.isSeq()) throw bad(fmt::format("faultline_forest.{} is not a list", key));
      for (const cv::FileNode& item : list) (std::string(key) == "actions" ? layout.actions : layout.checks).push_back(item.string());
    }
    std::array<int, kNumFailureTypes> samples{};
    for (FailureType t : kAllFailureTypes) {
      const cv::FileNode count = meta["samples"][std::string(isolation::FailureTypeKey(t))];
      if (!count.isInt()) throw bad(fmt::format("faultline_forest.samples.{} missing", isolation::FailureTypeKey(t)));
      samples[static_cast<std::size_t>(t)] = static_cast<int>(count);
    }
    if (meta["features"].empty() || static_cast<int>(meta["features"]) != layout.size()) {
      throw bad(fmt::format("faultline_forest.features is not {} (the layout's size)", layout.size()));
    }
    const cv::FileNode trees_node = fs["rtrees"];
    if (!trees_node.isMap()) throw bad("no rtrees section");
    auto model = std::make_unique<Model>();
    model->trees = cv::ml::RTrees::create();
    model->trees->read(trees_node);
    if (!model->trees->isTrained() || model->trees->getVarCount() != layout.size()) {
      throw bad(fmt::format("the trees are not trained on {} features", layout.size()));
    }
    return Forest(std::move(layout), samples, std::move(model));
  } catch (const cv::Exception& e) {
    throw bad(e.err);
  }
}

std::array<double, kNumFailureTypes> Forest::Votes(const std::vector<float>& x) const {
  if (static_cast<int>(x.size()) != layout_.size()) {
    throw std::invalid_argument(fmt::format("Forest::Votes: {} features, the layout has {}", x.size(), layout_.size()));
  }
  const cv::Mat sample(1, layout_.size(), CV_32F, const_cast<float*>(x.data()));
  cv::Mat votes;
  model_->trees->getVotes(sample, votes, 0);
  // Row 0: the class labels; row 1: the trees voting for each.
  std::array<double, kNumFailureTypes> out{};
  double total = 0.0;
  for (int j = 0; j < votes.cols; ++j) total += votes.at<int>(1, j);
  for (int j = 0; j < votes.cols; ++j) {
    const int label = votes.at<int>(0, j);
    if (label < 0 || label >= kNumFailureTypes) continue;
    out[static_cast<std::size_t>(label)] = total > 0.0 ? votes.at<int>(1, j) / total : 0.0;
  }
  return out;
}

FailureType Forest::Classify(const std::vector<float>& x) const {
  const std::array<double, kNumFailureTypes> v = Votes(x);
  return static_cast<FailureType>(std::max_element(v.begin(), v.end()) - v.begin());
}

std::vector<record::Candidate> Forest::Isolate(const std::vector<record::ActionFeatures>& features,
                                               const std::vector<std::string>& plan,
                                               const record::Detection& detection) const {
  const std::array<double, kNumFailureTypes> votes = Votes(FeatureVector(layout_, features, plan, detection));
  const int look_index = static_cast<int>(plan.size());
  const record::ActionFeatures* failed = nullptr;
  for (const record::ActionFeatures& step : features) {
    if (step.action_index == detection.action_index) failed = &step;
  }
  std::vector<record::Candidate> out;
  if (failed == nullptr) return out;
  // Vision: the related instance least often `detected` over the failed action and the look.
  std::string vision_choice;
  double least = 2.0;
  for (const auto& [model, symbols] : failed->models) {
    if (record::ModelFailureType(model) != FailureType::kVision) continue;
    int ticks = 0, detected = 0;
    for (const record::ActionFeatures& step : features) {
      if (step.action_index != detection.action_index && step.action_index != look_index) continue;
      const auto it = step.models.find(model);
      if (it == step.models.end()) continue;
      ticks += static_cast<int>(it->second.size());
      detected += static_cast<int>(std::count(it->second.begin(), it->second.end(),
                                              static_cast<char>('0' + isolation::kVisionDetected)));
    }
    const double rate = ticks > 0 ? static_cast<double>(detected) / ticks : 1.0;
    if (rate < least) least = rate, vision_choice = model;  // map order: first by name on a tie
  }
  for (const auto& [model, symbols] : failed->models) {
    const FailureType t = *record::ModelFailureType(model);
    record::Candidate c;
    c.model = model;
    c.type = std::string(isolation::FailureTypeKey(t));
    const auto open = model.find('('), close = model.rfind(')');
    c.target = t == FailureType::kVision && open != std::string::npos && close > open
                   ? model.substr(open + 1, close - open - 1)
                   : "robot";
    c.probability = t == FailureType::kVision && model != vision_choice ? 0.0 : votes[static_cast<std::size_t>(t)];
    c.calibrated = c.probability;  // no map: see the header
    if (c.probability > 0.0) c.onset_action = detection.action_index;
    out.push_back(std::move(c));
  }
  std::stable_sort(out.begin(), out.end(), [](const record::Candidate& a, const record::Candidate& b) {
    return a.probability > b.probability;
  });
  return out;
}

std::string ForestPathFor(const std::string& params_path) {
  std::filesystem::path p(params_path);
  p.replace_extension(".forest.yml");
  return p.string();
}

std::optional<Forest> LoadForestBeside(const std::string& params_path) {
  const std::string path = ForestPathFor(params_path);
  // The non-throwing lookup: a name the system refuses (longer than NAME_MAX) is the user's
  // input, not an internal error.
  std::error_code error;
  const bool exists = std::filesystem::exists(path, error);
  if (error) throw InputError(path + ": cannot look up the forest beside the parameters: " + error.message());
  if (!exists) return std::nullopt;
  return Forest::Load(path);
}

void AddForestIsolation(const Forest& forest, record::EpisodeRecord* record) {
  if (!record->detection || !record->isolation) return;
  const std::vector<std::string> plan = PlanOf(*record);
  const int look_index = static_cast<int>(plan.size());
  record->isolation->isolators[record::kForestIsolator] = forest.Isolate(record->features, plan, *record->detection);
  const bool looked = std::any_of(record->features.begin(), record->features.end(),
                                  [look_index](const record::ActionFeatures& s) { return s.action_index == look_index; });
  if (looked && !record->isolation->at_detection.empty()) {
    std::vector<record::ActionFeatures> before;
    for (const record::ActionFeatures& s : record->features) {
      if (s.action_index != look_index) before.push_back(s);
    }
    record->isolation->at_detection[record::kForestIsolator] = forest.Isolate(before, plan, *record->detection);
  }
}

TrainingRun TrainFromRecords(const std::vector<record::EpisodeRecord>& records, const FeatureLayout& layout,
                             const ForestParams& params) {
  TrainingRun run;
  TrainingSet set;
  // In episode order (ties: input order): the bootstrap draws index the examples, so the forest
  // must not depend on the order a campaign's workers happened to finish in.
  std::vector<const record::EpisodeRecord*> ordered;
  for (const record::EpisodeRecord& r : records) ordered.push_back(&r);
  std::stable_sort(ordered.begin(), ordered.end(),
                   [](const record::EpisodeRecord* a, const record::EpisodeRecord* b) { return a->episode < b->episode; });
  for (const record::EpisodeRecord* record : ordered) {
    const record::EpisodeRecord& r = *record;
    if (!r.scored()) continue;
    ++run.episodes;
    const std::optional<FailureType> label = TrainingLabel(r);
    if (!label) continue;
    set.x.push_back(RecordFeatureVector(layout, r));
    set.label.push_back(*label);
    ++run.samples[static_cast<std::size_t>(*label)];
  }
  run.header = fmt::format(
      "Trained by `faultline calibrate` from {} scored episodes: the {} with exactly one manifested fault\n"
      "and a detection, labelled with that fault's class. OpenCV ml::RTrees, {} trees, max depth {},\n"
      "min samples per node {}, {} features tried per split, RNG seed {}. Samples per class:\n",
      run.episodes, set.x.size(), params.trees, params.max_depth, params.min_sample_count,
      params.active_var_count == 0 ? std::string("sqrt(n)") : std::to_string(params.active_var_count), params.seed);
  for (FailureType t : kAllFailureTypes) {
    run.header += fmt::format("  {}: {}\n", isolation::FailureTypeKey(t), run.samples[static_cast<std::size_t>(t)]);
  }
  if (std::count_if(run.samples.begin(), run.samples.end(), [](int n) { return n > 0; }) >= 2) {
    run.forest = Forest::Train(layout, set, params);
  }
  return run;
}

}  // namespace faultline::learned
