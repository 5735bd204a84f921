#pragma once
/// @file
/// Wall and CPU time of one stage of a loop, accumulated over its calls: the unit of the
/// episode profile (`faultline run --profile`). Timing is opt-in: a ScopedStageTime with a
/// null stage reads no clock, so an unprofiled loop pays one branch per scope.

#include <chrono>
#include <cstdint>
#include <ctime>

namespace faultline::sim {

/// Time spent in one stage, summed over `calls` scopes.
struct StageTime {
  double wall_s = 0.0;  ///< steady-clock time
  double cpu_s = 0.0;   ///< the process's CPU time, all its threads (CLOCK_PROCESS_CPUTIME_ID)
  std::int64_t calls = 0;

  StageTime& operator+=(const StageTime& other) {
    wall_s += other.wall_s;
    cpu_s += other.cpu_s;
    calls += other.calls;
    return *this;
  }
};

/// The process's CPU time [s], all threads (llvmpipe's rasteriser threads too, when LP_NUM_THREADS asks for some).
inline double ProcessCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// Adds the time from construction to destruction to `stage` (nothing when null), as one
/// call of it; with `counts_call` false, as part of a call another scope counts (a stage
/// timed in two parts of one tick).
class ScopedStageTime {
 public:
  explicit ScopedStageTime(StageTime* stage, bool counts_call = true) : stage_(stage), counts_call_(counts_call) {
    if (stage_ == nullptr) return;
    wall_start_ = std::chrono::steady_clock::now();
    cpu_start_ = ProcessCpuSeconds();
  }
  ~ScopedStageTime() {
    if (stage_ == nullptr) return;
    stage_->cpu_s += ProcessCpuSeconds() - cpu_start_;
    stage_->wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
    if (counts_call_) ++stage_->calls;
  }
  ScopedStageTime(const ScopedStageTime&) = delete;
  ScopedStageTime& operator=(const ScopedStageTime&) = delete;

 private:
  StageTime* stage_;
  bool counts_call_;
  std::chrono::steady_clock::time_point wall_start_;
  double cpu_start_ = 0.0;
};

}  // namespace faultline::sim
