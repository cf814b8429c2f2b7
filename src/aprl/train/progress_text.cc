#include "aprl/train/progress_text.h"

#include <cmath>
#include <cstdio>

namespace aprl {
namespace {

// A value with `digits` decimals, or "-" when there is none yet (NaN: no episode ended in the interval).
std::string Fixed(double value, int digits) {
  if (!std::isfinite(value)) return "-";
  char text[32];
  std::snprintf(text, sizeof(text), "%.*f", digits, value);
  return text;
}

}  // namespace

double StepRate::Add(double seconds, int64_t step) {
  samples_.emplace_back(seconds, step);
  // The oldest sample kept is the newest one at least a window old, so the rate spans the whole window.
  while (samples_.size() > 2 && seconds - samples_[1].first >= window_) samples_.pop_front();
  const auto& [first_seconds, first_step] = samples_.front();
  const double elapsed = seconds - first_seconds;
  return elapsed > 0 ? static_cast<double>(step - first_step) / elapsed : 0.0;
}

std::string FormatDuration(double seconds) {
  const int s = static_cast<int>(seconds + 0.5);
  char text[32];
  if (s >= 3600) {
    std::snprintf(text, sizeof(text), "%dh%02dm", s / 3600, (s / 60) % 60);
  } else {
    std::snprintf(text, sizeof(text), "%dm%02ds", s / 60, s % 60);
  }
  return text;
}

std::string ProgressText(const ProgressFields& f) {
  const std::string eta = f.steps_per_second > 0
                              ? FormatDuration(static_cast<double>(f.total - f.step) / f.steps_per_second)
                              : "-";
  char text[256];
  std::snprintf(text, sizeof(text),
                "step %lld/%lld | %.1f steps/s | ETA %s | return %s | v %s m/s | A %s | falls %lld",
                static_cast<long long>(f.step), static_cast<long long>(f.total), f.steps_per_second,
                eta.c_str(), Fixed(f.episode_return, 1).c_str(), Fixed(f.forward_velocity, 2).c_str(),
                Fixed(f.soft_limit.value_or(std::nan("")), 3).c_str(), static_cast<long long>(f.falls));
  return text;
}

}  // namespace aprl
