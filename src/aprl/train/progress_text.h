// What a training run's progress line says: step, recent steps/s and ETA, episode return, velocity, soft
// limit and falls. The rate is taken over a recent window, so a phase of another speed (the warm-up
// without updates) stops counting once it is past.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <utility>

namespace aprl {

class StepRate {
 public:
  explicit StepRate(double window_seconds = 60.0) : window_(window_seconds) {}

  // Records that `step` was reached at time `seconds` (a monotonic clock); returns the steps per second
  // over the newest samples spanning at most the window (0 until two samples are apart in time).
  double Add(double seconds, int64_t step);
  // Forgets every sample (a new session of a resumed run).
  void Clear() { samples_.clear(); }

 private:
  double window_;
  std::deque<std::pair<double, int64_t>> samples_;
};

struct ProgressFields {
  int64_t step = 0;
  int64_t total = 0;
  double steps_per_second = 0;       // recent rate; 0: not known yet
  double episode_return = 0;         // mean over the episodes ended in the interval; NaN when none has
  double forward_velocity = 0;       // NaN when the interval has no step yet
  std::optional<double> soft_limit{};  // A, for the methods that use it
  int64_t falls = 0;
};

// "step 1200/40000 | 21.3 steps/s | ETA 30m22s | return 412.5 | v 0.31 m/s | A 0.362 | falls 4", with "-"
// for an unknown ETA, return, velocity or A.
std::string ProgressText(const ProgressFields& fields);
// "4m05s" below an hour, "1h02m" above.
std::string FormatDuration(double seconds);

}  // namespace aprl
