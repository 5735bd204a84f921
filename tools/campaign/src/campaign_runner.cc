#include "faultline/campaign/campaign_runner.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <fmt/format.h>

#include "faultline/common/files.h"
#include "faultline/common/input_error.h"
#include "faultline/learned/forest.h"
#include "faultline/results/campaign_report.h"
#include "faultline/results/results_file.h"
#include "faultline/robots/robot_model.h"
#include "faultline/testbed/episode_loop.h"
#include "faultline/version.h"

namespace faultline::campaign {
namespace {

using Clock = std::chrono::steady_clock;

std::string Dump(const nlohmann::json& j) { return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace); }

void WriteLineToFd(int fd, const std::string& text) {
  const std::string line = text + "\n";
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) ::_exit(4);  // the parent is gone
    done += static_cast<std::size_t>(n);
  }
}

std::string SignalReason(int sig) {
  const char* abbrev = ::sigabbrev_np(sig);
  const char* desc = ::strsignal(sig);
  return fmt::format("worker killed by signal SIG{} ({})", abbrev ? abbrev : std::to_string(sig).c_str(),
                     desc ? desc : "unknown");
}

std::string ExitReason(int status) {
  if (WIFSIGNALED(status)) return SignalReason(WTERMSIG(status));
  if (WIFEXITED(status)) return fmt::format("worker exited with status {}", WEXITSTATUS(status));
  return "worker ended abnormally";
}

// ---- signals of the parent ---------------------------------------------------------------

int g_signal_pipe_write = -1;

extern "C" void OnStopSignal(int sig) {
  const unsigned char b = static_cast<unsigned char>(sig);
  if (g_signal_pipe_write >= 0) {
    [[maybe_unused]] const ssize_t n = ::write(g_signal_pipe_write, &b, 1);
  }
}

// Installs SIGINT/SIGTERM handlers writing to a self-pipe and ignores SIGPIPE (a
// worker that died must not kill the parent through a write); restores on exit.
class SignalGuard {
 public:
  SignalGuard() {
    if (::pipe2(fds_, O_CLOEXEC | O_NONBLOCK) != 0) throw std::runtime_error("pipe2 failed");
    g_signal_pipe_write = fds_[1];
    struct sigaction sa {};
    sa.sa_handler = OnStopSignal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;  // no SA_RESTART: poll() returns EINTR, and the pipe wakes it anyway
    ::sigaction(SIGINT, &sa, &old_int_);
    ::sigaction(SIGTERM, &sa, &old_term_);
    struct sigaction ign {};
    ign.sa_handler = SIG_IGN;
    sigemptyset(&ign.sa_mask);
    ::sigaction(SIGPIPE, &ign, &old_pipe_);
  }
  ~SignalGuard() {
    ::sigaction(SIGINT, &old_int_, nullptr);
    ::sigaction(SIGTERM, &old_term_, nullptr);
    ::sigaction(SIGPIPE, &old_pipe_, nullptr);
    g_signal_pipe_write = -1;
    ::close(fds_[0]);
    ::close(fds_[1]);
  }
  SignalGuard(const SignalGuard&) = delete;
  SignalGuard& operator=(const SignalGuard&) = delete;
  int read_fd() const { return fds_[0]; }
  int write_fd() const { return fds_[1]; }
  /// The last signal received, or 0.
  int Drain() {
    unsigned char b = 0;
    int sig = 0;
    while (::read(fds_[0], &b, 1) == 1) sig = b;
    return sig;
  }

 private:
  int fds_[2] = {-1, -1};
  struct sigaction old_int_ {}, old_term_ {}, old_pipe_ {};
};

// ---- the worker process --------------------------------------------------------------------

// Resident set size of this process [kB] from /proc/self/statm (pages), or -1 where the
// file is missing (not Linux).
long ResidentKb() {
  std::ifstream statm("/proc/self/statm");
  long size_pages = 0, resident_pages = 0;
  if (!(statm >> size_pages >> resident_pages)) return -1;
  return resident_pages * (::sysconf(_SC_PAGESIZE) / 1024);
}

[[noreturn]] void WorkerMain(int task_fd, int result_fd, const Campaign& campaign, const TestHooks& hooks,
                             bool profile) {
  int code = 0;
  try {
    testbed::EpisodeRunner runner(campaign.params, learned::LoadForestBeside(campaign.params_resolved_path));
    WriteLineToFd(result_fd, R"({"ready":true})");
    int episodes_run = 0;
    std::string buffer;
    char chunk[256];
    for (;;) {
      std::size_t nl;
      while ((nl = buffer.find('\n')) == std::string::npos) {
        const ssize_t n = ::read(task_fd, chunk, sizeof chunk);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) ::_exit(0);  // the parent closed the task pipe: done
        buffer.append(chunk, static_cast<std::size_t>(n));
      }
      const int k = std::stoi(buffer.substr(0, nl));
      buffer.erase(0, nl + 1);
      if (hooks.crash_episodes.count(k)) {
        ::signal(SIGSEGV, SIG_DFL);
        ::raise(SIGSEGV);
      }
      if (hooks.hang_episodes.count(k)) {
        for (;;) ::pause();
      }
      const EpisodeSpec spec = DeriveEpisode(campaign, k);
      const testbed::Scenario scenario = EpisodeScenario(campaign, spec);
      record::EpisodeRecord record;
      const auto start = Clock::now();
      try {
        testbed::EpisodeOptions episode_options;
        episode_options.profile = profile;
        record = runner.Run(scenario, spec.seed, k, episode_options);
      } catch (const std::exception& e) {
        const double wall = std::chrono::duration<double>(Clock::now() - start).count();
        record = SyntheticRecord(campaign, spec, "crashed", std::string("exception: ") + e.what(), wall);
      }
      // Which worker ran it, its how-manieth episode and the worker's resident size after it:
      // memory growth over a long campaign reads off these (like wall_time_s, they depend on
      // the pool, not on the episode).
      record.worker = record::WorkerInfo{static_cast<long>(::getpid()), ++episodes_run, ResidentKb()};
      WriteLineToFd(result_fd, Dump(record::ToJson(record)));
    }
  } catch (const std::exception& e) {
    WriteLineToFd(result_fd, Dump(nlohmann::json{{"error", e.what()}}));
    code = 1;
  } catch (...) {
    WriteLineToFd(result_fd, R"({"error":"unknown exception"})");
    code = 1;
  }
  ::_exit(code);
}

struct Worker {
  pid_t pid = -1;
  int task_fd = -1;    // parent writes task indices
  int result_fd = -1;  // parent reads JSON lines
  std::string buffer;
  bool ready = false;
  int task = -1;
  Clock::time_point task_start;
  bool alive() const { return pid > 0; }
};

// ---- progress ------------------------------------------------------------------------------

std::string Duration(double s) {
  if (!(s >= 0.0) || s > 1e8) return "?";
  const long t = static_cast<long>(s + 0.5);
  if (t >= 3600) return fmt::format("{}h{:02}m", t / 3600, (t % 3600) / 60);
  if (t >= 60) return fmt::format("{}m{:02}s", t / 60, t % 60);
  return fmt::format("{}s", t);
}

class Progress {
 public:
  Progress(std::ostream& log, bool terminal, std::string name, int to_run)
      : log_(log), terminal_(terminal), name_(std::move(name)), to_run_(to_run), start_(Clock::now()) {}

  void Update(int done, const std::map<std::string, int>& by_status, bool final) {
    const auto now = Clock::now();
    if (!final && !terminal_ && now - last_ < std::chrono::seconds(10)) return;
    if (!final && terminal_ && now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate_per_s = elapsed > 0.0 ? done / elapsed : 0.0;
    const double eta = rate_per_s > 0.0 ? (to_run_ - done) / rate_per_s : -1.0;
    std::string statuses;
    for (const auto& [s, n] : by_status) statuses += fmt::format(" {} {}", s, n);
    const double pct = to_run_ > 0 ? 100.0 * done / to_run_ : 100.0;
    if (terminal_) {
      constexpr int kWidth = 30;
      const int filled = to_run_ > 0 ? done * kWidth / to_run_ : kWidth;
      log_ << fmt::format("\r\033[K{} [{}{}] {}/{} {:.0f}% {:.1f} ep/min ETA {} |{}", name_, std::string(filled, '#'),
                          std::string(kWidth - filled, '.'), done, to_run_, pct, rate_per_s * 60.0,
                          final ? "-" : Duration(eta), statuses);
      if (final) log_ << "\n";
      log_ << std::flush;
    } else {
      log_ << fmt::format("campaign {}: {}/{} episodes ({:.0f}%), {:.1f} episodes/min, elapsed {}, ETA {};{}\n", name_,
                          done, to_run_, pct, rate_per_s * 60.0, Duration(elapsed), final ? "-" : Duration(eta),
                          statuses)
           << std::flush;
    }
  }

 private:
  std::ostream& log_;
  bool terminal_;
  std::string name_;
  int to_run_;
  Clock::time_point start_;
  Clock::time_point last_{};
};

// ---- the pool --------------------------------------------------------------------------------

class Pool {
 public:
  Pool(const Campaign& campaign, const TestHooks& hooks, bool profile, std::vector<int> parent_fds)
      : campaign_(campaign), hooks_(hooks), profile_(profile), parent_fds_(std::move(parent_fds)) {}
  ~Pool() { KillAll(); }
  Pool(const Pool&) = delete;
  Pool& operator=(const Pool&) = delete;

  std::vector<Worker>& workers() { return workers_; }

  void Spawn(Worker* w) {
    int task[2], result[2];
    if (::pipe2(task, O_CLOEXEC) != 0) throw std::runtime_error("pipe2 failed");
    if (::pipe2(result, O_CLOEXEC) != 0) {
      ::close(task[0]);
      ::close(task[1]);
      throw std::runtime_error("pipe2 failed");
    }
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
    if (pid == 0) {
      // The worker: nothing of the parent's but its own pipe ends.
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // a killed campaign takes its workers along
      if (::getppid() != parent) ::_exit(5);
      ::signal(SIGINT, SIG_IGN);           // Ctrl-C is the parent's to handle
      ::signal(SIGTERM, SIG_DFL);
      ::signal(SIGPIPE, SIG_DFL);
      for (const Worker& o : workers_) {
        if (o.task_fd >= 0) ::close(o.task_fd);
        if (o.result_fd >= 0) ::close(o.result_fd);
      }
      for (int fd : parent_fds_) ::close(fd);
      ::close(task[1]);
      ::close(result[0]);
      ::setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
      WorkerMain(task[0], result[1], campaign_, hooks_, profile_);
    }
    ::close(task[0]);
    ::close(result[1]);
    *w = Worker{};
    w->pid = pid;
    w->task_fd = task[1];
    w->result_fd = result[0];
  }

  /// Closes the pipes and reaps the process (after it exits or is killed).
  int Reap(Worker* w) {
    CloseFds(w);
    int status = 0;
    while (::waitpid(w->pid, &status, 0) < 0 && errno == EINTR) {
    }
    w->pid = -1;
    return status;
  }

  void Kill(Worker* w) {
    if (!w->alive()) return;
    ::kill(w->pid, SIGKILL);
    Reap(w);
  }

  void KillAll() {
    for (Worker& w : workers_) Kill(&w);
  }

 private:
  static void CloseFds(Worker* w) {
    if (w->task_fd >= 0) ::close(w->task_fd);
    if (w->result_fd >= 0) ::close(w->result_fd);
    w->task_fd = w->result_fd = -1;
  }

  const Campaign& campaign_;
  const TestHooks& hooks_;
  const bool profile_;  // the workers time their episodes' stages
  std::vector<int> parent_fds_;
  std::vector<Worker> workers_;
};

std::set<int> ParseIndexList(const char* name) {
  std::set<int> out;
  const char* v = std::getenv(name);
  if (v == nullptr || *v == '\0') return out;
  std::stringstream s(v);
  std::string item;
  while (std::getline(s, item, ',')) {
    if (!std::regex_match(item, std::regex("[0-9]{1,9}"))) {
      throw InputError(std::string(name) + "='" + v + "': expected episode indices separated by commas");
    }
    out.insert(std::stoi(item));
  }
  return out;
}

void CheckRobots(const Campaign& campaign) {
  std::set<std::string> seen;
  for (const CampaignScenario& s : campaign.scenarios) {
    const std::string& urdf = s.scenario.world.robot.urdf_path;
    if (seen.insert(urdf).second) robots::LoadRobotModel(urdf);  // throws naming the file
  }
}

}  // namespace

TestHooks TestHooksFromEnvironment() {
  TestHooks h;
  h.crash_episodes = ParseIndexList("FAULTLINE_TEST_CRASH_EPISODE");
  h.hang_episodes = ParseIndexList("FAULTLINE_TEST_HANG_EPISODE");
  return h;
}

std::string ResultsFileName(int shard_index, int shard_count) {
  if (shard_count == 1) return "episodes.jsonl";
  return fmt::format("episodes.shard-{}-of-{}.jsonl", shard_index, shard_count);
}

nlohmann::json CampaignFileJson(const Campaign& campaign) {
  const nlohmann::json hashed = {{"campaign", ResolvedJson(campaign)}, {"version", kVersion}};
  return {{"format", "faultline-campaign/1"},
          {"version", kVersion},
          {"hash", Fnv1a64Hex(hashed.dump())},
          {"source", campaign.source},
          {"campaign", hashed["campaign"]}};
}

record::EpisodeRecord SyntheticRecord(const Campaign& campaign, const EpisodeSpec& spec, const std::string& status,
                                      const std::string& reason, double wall_time_s) {
  const CampaignScenario& cs = campaign.scenarios.at(static_cast<std::size_t>(spec.scenario));
  const sim::Scenario& scenario = cs.scenario;
  record::EpisodeRecord r;
  r.version = kVersion;
  r.scenario = scenario.name;
  r.source = scenario.source;
  r.control = testbed::ControlModeName(campaign.control.value_or(cs.scenario.control));
  r.episode = spec.index;
  r.seed = spec.seed;
  r.status = status;
  r.invalid_reason = reason;
  for (const sim::FaultSpec& f : spec.faults) {
    r.faults.push_back({sim::FaultTypeName(f.type),
                        f.target >= 0 ? scenario.world.objects.at(static_cast<std::size_t>(f.target)).name : "robot",
                        f.mode, f.onset.action, f.onset.time_s, f.persistent, f.duration_s, f.intensity,
                        /*started=*/false, /*start_s=*/0.0, /*manifested=*/false});
  }
  r.wall_time_s = wall_time_s;
  return r;
}

namespace {

// campaign.json (`identity`, CampaignFileJson) names the campaign of every results file
// beside it: an existing one of another campaign is an error.
void CheckCampaignIdentity(const nlohmann::json& identity, const std::string& path) {
  if (!std::filesystem::exists(path)) return;
  const std::string old_hash = results::ReadCampaignIdentity(path).hash;
  if (old_hash != identity["hash"].get<std::string>()) {
    throw InputError(fmt::format("{}: written by another campaign (hash \"{}\", this campaign {}); use another --out",
                                 path, old_hash, identity["hash"].dump()));
  }
}

// The campaign's run: the shard's pending episodes handed to the worker pool, records
// appended as they come back, the watchdog, and the signals that stop it.
class Scheduler {
 public:
  Scheduler(const Campaign& campaign, const CampaignOptions& options, CampaignOutcome* outcome, std::ostream& log)
      : campaign_(campaign), options_(options), outcome_(*outcome), log_(log),
        results_(outcome->results_path) {}

  // Locks and reads the results file; with --resume, keeps its records and returns the
  // shard's episodes still missing.
  std::deque<int> ResumeExisting(const std::vector<int>& shard);
  void Run(std::deque<int> pending);
  std::vector<record::EpisodeRecord>& records() { return records_; }

 private:
  void Finish(const std::string& line, const record::EpisodeRecord& record);
  void FinishSynthetic(Worker* w, const std::string& status, const std::string& reason);
  void StartWorkers(Pool* pool, int remaining);
  void HandOutTasks(Pool* pool, std::deque<int>* pending);
  // Reads what worker `w` sent (records, readiness) or reaps it when it ended.
  void ReadWorker(Pool* pool, Worker* w);
  void Watchdog(Pool* pool);

  const Campaign& campaign_;
  const CampaignOptions& options_;
  CampaignOutcome& outcome_;
  std::ostream& log_;
  results::AppendFile results_;
  std::vector<record::EpisodeRecord> records_;
  std::map<std::string, int> run_status_;
  std::unique_ptr<Progress> progress_;
  int busy_ = 0;
};

std::deque<int> Scheduler::ResumeExisting(const std::vector<int>& shard) {
  // Lock the results file before reading it: two campaigns appending to one file
  // (a shard resubmitted while its first task still runs) would duplicate episodes.
  if (!results_.TryLock()) {
    throw InputError(outcome_.results_path + ": another faultline campaign is writing this file");
  }
  results::ResultsContents existing = results::ReadResults(outcome_.results_path);
  if (!options_.resume && existing.file_bytes > 0) {
    throw InputError(outcome_.results_path + ": already holds results; pass --resume to continue the campaign");
  }
  if (existing.truncated_tail()) {
    log_ << fmt::format("campaign {}: dropping a truncated last line of {} ({} bytes)\n", campaign_.name,
                        outcome_.results_path, existing.file_bytes - existing.complete_bytes);
    results::TruncateFile(outcome_.results_path, existing.complete_bytes);
  }
  std::set<int> done;
  for (std::size_t i = 0; i < existing.records.size(); ++i) {
    const int k = existing.records[i].episode;
    if (k < 0 || k >= campaign_.episodes || k % options_.shard_count != options_.shard_index) {
      throw InputError(fmt::format("{}:{}: episode {} does not belong to this campaign shard ({} episodes, shard {}/{})",
                                   outcome_.results_path, i + 1, k, campaign_.episodes, options_.shard_index,
                                   options_.shard_count));
    }
    if (!done.insert(k).second) {
      throw InputError(fmt::format("{}:{}: episode {} is recorded twice", outcome_.results_path, i + 1, k));
    }
    // Another campaign's record with a matching index would be kept and scored as this one's.
    const EpisodeSpec spec = DeriveEpisode(campaign_, k);
    const std::string& scenario = campaign_.scenarios.at(static_cast<std::size_t>(spec.scenario)).scenario.name;
    if (existing.records[i].scenario != scenario || existing.records[i].seed != spec.seed) {
      throw InputError(fmt::format(
          "{}:{}: episode {} is not this campaign's: recorded scenario '{}' seed {}, the campaign derives scenario "
          "'{}' seed {}",
          outcome_.results_path, i + 1, k, existing.records[i].scenario, existing.records[i].seed, scenario, spec.seed));
    }
    ++outcome_.by_status[existing.records[i].status];
    records_.push_back(std::move(existing.records[i]));
  }
  outcome_.already_done = static_cast<int>(done.size());
  std::deque<int> pending;
  for (int k : shard) {
    if (!done.count(k)) pending.push_back(k);
  }
  return pending;
}

void Scheduler::Finish(const std::string& line, const record::EpisodeRecord& record) {
  results_.Append(line + "\n");
  ++outcome_.run;
  ++outcome_.by_status[record.status];
  ++run_status_[record.status];
  records_.push_back(record);
  progress_->Update(outcome_.run, run_status_, false);
}

void Scheduler::FinishSynthetic(Worker* w, const std::string& status, const std::string& reason) {
  const double wall = std::chrono::duration<double>(Clock::now() - w->task_start).count();
  const record::EpisodeRecord rec = SyntheticRecord(campaign_, DeriveEpisode(campaign_, w->task), status, reason, wall);
  log_ << fmt::format("{}campaign {}: episode {} {}: {}\n", options_.progress_is_terminal ? "\r\033[K" : "",
                      campaign_.name, w->task, status, reason);
  Finish(Dump(record::ToJson(rec)), rec);
  w->task = -1;
}

void Scheduler::StartWorkers(Pool* pool, int remaining) {
  int live = 0;
  for (Worker& w : pool->workers()) live += w.alive() ? 1 : 0;
  for (Worker& w : pool->workers()) {
    if (live >= remaining) break;
    if (!w.alive()) {
      pool->Spawn(&w);
      ++live;
    }
  }
}

void Scheduler::HandOutTasks(Pool* pool, std::deque<int>* pending) {
  for (Worker& w : pool->workers()) {
    if (!w.alive() || !w.ready || w.task >= 0 || pending->empty()) continue;
    w.task = pending->front();
    pending->pop_front();
    w.task_start = Clock::now();
    ++busy_;
    const std::string msg = std::to_string(w.task) + "\n";
    if (::write(w.task_fd, msg.data(), msg.size()) != static_cast<ssize_t>(msg.size())) {
      // The worker died; its EOF is handled by ReadWorker and records the episode.
    }
  }
}

void Scheduler::ReadWorker(Pool* pool, Worker* w) {
  char chunk[65536];
  const ssize_t got = ::read(w->result_fd, chunk, sizeof chunk);
  if (got < 0 && errno == EINTR) return;
  if (got > 0) {
    w->buffer.append(chunk, static_cast<std::size_t>(got));
    std::size_t nl;
    while ((nl = w->buffer.find('\n')) != std::string::npos) {
      const std::string line = w->buffer.substr(0, nl);
      w->buffer.erase(0, nl + 1);
      const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
      if (j.is_discarded() || !j.is_object()) {
        throw std::runtime_error("campaign: a worker sent a line that is not JSON: " + line.substr(0, 200));
      }
      if (!w->ready) {
        if (j.contains("error")) {
          throw std::runtime_error("campaign: a worker could not start: " + j["error"].get<std::string>());
        }
        w->ready = true;
        continue;
      }
      const record::EpisodeRecord record = record::FromJson(j, "worker record");
      if (w->task < 0 || record.episode != w->task) {
        throw std::runtime_error(fmt::format("campaign: a worker sent a record for episode {} while running {}",
                                             record.episode, w->task));
      }
      w->task = -1;
      --busy_;
      Finish(line, record);
    }
    return;
  }
  // EOF or error: the worker has ended.
  const int status = pool->Reap(w);
  if (!w->ready) throw std::runtime_error("campaign: a worker ended before it was ready: " + ExitReason(status));
  if (w->task >= 0) {
    --busy_;
    FinishSynthetic(w, "crashed", ExitReason(status));
  }
}

void Scheduler::Watchdog(Pool* pool) {
  const auto now = Clock::now();
  for (Worker& w : pool->workers()) {
    if (!w.alive() || w.task < 0) continue;
    if (std::chrono::duration<double>(now - w.task_start).count() <= campaign_.timeout_s) continue;
    pool->Kill(&w);
    --busy_;
    FinishSynthetic(&w, "timeout", fmt::format("exceeded timeout_s = {} s of wall time", campaign_.timeout_s));
  }
}

void Scheduler::Run(std::deque<int> pending) {
  const int to_run = static_cast<int>(pending.size());
  SignalGuard signals;
  Pool pool(campaign_, options_.hooks, options_.profile, {results_.fd(), signals.read_fd(), signals.write_fd()});
  const int jobs = std::min(options_.jobs, std::max(1, to_run));
  pool.workers().resize(static_cast<std::size_t>(jobs));
  progress_ = std::make_unique<Progress>(log_, options_.progress_is_terminal, campaign_.name, to_run);
  while (outcome_.run < to_run) {
    StartWorkers(&pool, static_cast<int>(pending.size()) + busy_);
    HandOutTasks(&pool, &pending);
    // Wait for records, deaths, signals or the next deadline.
    std::vector<pollfd> fds = {{signals.read_fd(), POLLIN, 0}};
    std::vector<Worker*> by_fd = {nullptr};
    int wait_ms = 1000;
    const auto now = Clock::now();
    for (Worker& w : pool.workers()) {
      if (!w.alive()) continue;
      fds.push_back({w.result_fd, POLLIN, 0});
      by_fd.push_back(&w);
      if (w.task >= 0) {
        const auto deadline = w.task_start + std::chrono::duration_cast<Clock::duration>(
                                                 std::chrono::duration<double>(campaign_.timeout_s));
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now).count() + 1;
        wait_ms = static_cast<int>(std::clamp<long long>(left, 0, wait_ms));
      }
    }
    const int n = ::poll(fds.data(), fds.size(), wait_ms);
    if (n < 0 && errno != EINTR) throw std::runtime_error(std::string("poll failed: ") + std::strerror(errno));
    if (const int sig = signals.Drain(); sig != 0) {
      outcome_.interrupted_by = sig;
      break;
    }
    for (std::size_t i = 1; n > 0 && i < fds.size(); ++i) {
      if (fds[i].revents & (POLLIN | POLLHUP | POLLERR)) ReadWorker(&pool, by_fd[i]);
    }
    Watchdog(&pool);
  }
  pool.KillAll();
  progress_->Update(outcome_.run, run_status_, true);
}

}  // namespace

CampaignOutcome RunCampaign(const CampaignOptions& options, std::ostream& log) {
  if (options.jobs < 1) throw InputError("--jobs must be at least 1");
  if (options.shard_count < 1 || options.shard_index < 0 || options.shard_index >= options.shard_count) {
    throw InputError("--shard I/N needs 0 <= I < N");
  }
  Campaign campaign = LoadCampaign(options.campaign_path);
  if (options.episodes) {
    if (*options.episodes < 1) throw InputError("--episodes must be at least 1");
    campaign.episodes = *options.episodes;
  }
  if (options.control) campaign.control = options.control;
  CheckRobots(campaign);

  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  if (ec) throw InputError(options.out_dir + ": cannot create the output directory: " + ec.message());
  const std::filesystem::path dir(options.out_dir);

  const nlohmann::json identity = CampaignFileJson(campaign);
  const std::string identity_path = (dir / "campaign.json").string();
  CheckCampaignIdentity(identity, identity_path);

  CampaignOutcome outcome;
  outcome.results_path = (dir / ResultsFileName(options.shard_index, options.shard_count)).string();
  std::vector<int> shard;
  for (int k = options.shard_index; k < campaign.episodes; k += options.shard_count) shard.push_back(k);
  outcome.shard_episodes = static_cast<int>(shard.size());

  Scheduler scheduler(campaign, options, &outcome, log);
  std::deque<int> pending = scheduler.ResumeExisting(shard);
  // Written once the results on disk are known to be this campaign's, before any episode.
  common::WriteFileAtomic(identity_path, identity.dump(2) + "\n");
  log << fmt::format("campaign {}: {} episodes{}, {} to run ({} already done), {} worker(s); results in {}\n",
                     campaign.name, outcome.shard_episodes,
                     options.shard_count > 1 ? fmt::format(" in shard {}/{}", options.shard_index, options.shard_count)
                                             : std::string(),
                     pending.size(), outcome.already_done, options.jobs, outcome.results_path);
  if (!options.hooks.empty()) {
    log << "campaign: WARNING: test hooks active (FAULTLINE_TEST_CRASH_EPISODE / FAULTLINE_TEST_HANG_EPISODE)\n";
  }
  scheduler.Run(std::move(pending));
  const std::vector<record::EpisodeRecord>& records = scheduler.records();
  if (outcome.interrupted_by != 0) {
    log << fmt::format("campaign {}: stopped by SIG{}; {} complete records kept in {}; continue with --resume\n",
                       campaign.name, ::sigabbrev_np(outcome.interrupted_by), records.size(), outcome.results_path);
    return outcome;
  }
  std::string statuses;
  for (const auto& [s, count] : outcome.by_status) statuses += fmt::format(" {} {}", s, count);
  log << fmt::format("campaign {}: {} of {} episodes recorded in {};{}\n", campaign.name, records.size(),
                     outcome.shard_episodes, outcome.results_path, statuses);
  if (options.shard_count == 1) results::WriteCampaignReport(options.out_dir, records, log, &campaign.params);
  return outcome;
}

}  // namespace faultline::campaign
