#include "aprl/limits/soft_limit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "aprl/core/error.h"

namespace aprl {
namespace {

// How many values SaveState writes in each layout, by layout version (index 0 unused). A change of the
// layout appends its size, so the version is bumped and an old checkpoint is refused instead of misread.
// Older layouts still load: 4 (before calm_growth) lacks the steps since the last fall (they start at 0,
// which delays a faster schedule by calm_steps at most); 3 (before level_shift) also lacks the recent
// surprise level; 2 (before recovery_steps) also lacks j and the dip (they start at 0, which only
// recovery_steps reads, and a folder of that age runs without it); 1 (before threshold_z) also lacks the
// three surprise statistics before them.
constexpr std::array<size_t, 6> kStateSizes = {0, 7, 10, 12, 13, 14};
constexpr double kStateLayoutVersion = kStateSizes.size() - 1;
constexpr double kEmaFactor = 0.5;  // weight of the newest error in the released code's EMA

// The linear growth of Algorithm 1 lines 7–8: `from` after 0 steps, `to` after n steps and beyond.
double Ramp(double from, double to, double steps, int n) {
  const double alpha = std::clamp(steps / n, 0.0, 1.0);
  return alpha * to + (1.0 - alpha) * from;
}

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("limits: " + what);
}

}  // namespace

SoftLimit::SoftLimit(const LimitsSettings& settings) : settings_(settings), growth_start_(settings.start) {
  Require(settings.start > 0 && settings.start <= 1, "start must be in (0, 1]");
  Require(settings.end > 0 && settings.end <= 1, "end must be in (0, 1]");
  Require(settings.growth_steps >= 1, "growth_steps must be at least 1");
  Require(settings.shrink_factor > 0 && settings.shrink_factor <= 1, "shrink_factor must be in (0, 1]");
  Require(settings.shrink_threshold >= 0, "shrink_threshold must be at least 0");
  Require(settings.reset_interval >= 0, "reset_interval must be at least 0");
  Require(settings.shrink_cooldown >= 0, "shrink_cooldown must be at least 0");
  Require(settings.recovery_steps >= 0, "recovery_steps must be at least 0");
  Require(settings.calm_growth >= 1, "calm_growth must be at least 1");
  Require(settings.calm_growth == 1 || settings.recovery_steps > 0,
          "calm_growth above 1 speeds the growth schedule, which only recovery_steps > 0 follows: set "
          "limits.recovery_steps > 0 or limits.calm_growth = 1");
  Require(settings.calm_steps >= 0, "calm_steps must be at least 0");
  Require(settings.threshold_z >= 0, "threshold_z must be at least 0");
  Require(settings.threshold_halflife >= 1, "threshold_halflife must be at least 1");
  Require(settings.level_shift == 0 || settings.level_shift > 1, "level_shift must be 0 (off) or above 1");
  Require(settings.level_halflife >= 1, "level_halflife must be at least 1");
  Require(settings.min_restart >= 0 && settings.min_restart <= settings.start,
          "min_restart must be in [0, start]");
  Require(settings.error_signal == "newest" || settings.error_signal == "ema_at_falls",
          "error_signal must be \"newest\" or \"ema_at_falls\", got \"" + settings.error_signal + "\"");
}

double SoftLimit::LimitAt(int64_t i) const {
  if (settings_.recovery_steps > 0) return Schedule() - OpenDip(i);
  return Ramp(growth_start_, settings_.end, static_cast<double>(i), settings_.growth_steps);
}

double SoftLimit::Schedule() const {
  return Ramp(settings_.start, settings_.end, schedule_steps_, settings_.growth_steps);
}

double SoftLimit::OpenDip(int64_t i) const {
  if (settings_.recovery_steps <= 0) return 0;
  return dip_ * (1.0 - std::clamp(static_cast<double>(i) / settings_.recovery_steps, 0.0, 1.0));
}

double SoftLimit::value() const { return LimitAt(counter_); }

double SoftLimit::Threshold() const {
  if (settings_.threshold_z <= 0 || log_count_ < settings_.threshold_halflife) return settings_.shrink_threshold;
  return std::max(settings_.shrink_threshold,
                  std::exp(log_mean_ + settings_.threshold_z * std::sqrt(log_variance_)));
}

void SoftLimit::AddSurprise(double dynamics_error) {
  // 0 is "does not count yet" (SurpriseSignal); NaN (a diverged model) carries nothing either.
  if ((settings_.threshold_z <= 0 && settings_.level_shift <= 0) || !(dynamics_error > 0) ||
      !std::isfinite(dynamics_error))
    return;
  const double weight = 1.0 - std::exp2(-1.0 / settings_.threshold_halflife);
  const double recent_weight = 1.0 - std::exp2(-1.0 / settings_.level_halflife);
  const double x = std::log(dynamics_error);
  if (log_count_ == 0) {
    log_mean_ = recent_level_ = x;
  } else {
    const double d = x - log_mean_;
    log_mean_ += weight * d;
    log_variance_ = (1.0 - weight) * (log_variance_ + weight * d * d);
    recent_level_ += recent_weight * (x - recent_level_);
  }
  ++log_count_;
}

bool SoftLimit::LevelShifted() {
  if (settings_.level_shift <= 0 || log_count_ < settings_.threshold_halflife ||
      recent_level_ - log_mean_ < std::log(settings_.level_shift))
    return false;
  log_mean_ = recent_level_;  // the new level is the dynamics now: one shift, one shrink
  return true;
}

void SoftLimit::Shrink(double current) {
  counter_ = 0;
  // The released code's max(A_start, 0.5·A) is A_start for every A ≤ 2·A_start, which its settings ensure.
  growth_start_ = settings_.restart_from_start
                      ? settings_.start
                      : std::max(settings_.min_restart, settings_.shrink_factor * current);
  if (settings_.recovery_steps > 0) dip_ = std::max(0.0, Schedule() - growth_start_);
  ++shrinks_;
}

SoftLimitEvent SoftLimit::Observe(double dynamics_error, bool fell, int updates_per_step) {
  SoftLimitEvent event;
  ++counter_;
  steps_since_fall_ = fell ? 0 : steps_since_fall_ + 1;
  const bool calm = settings_.adaptive && steps_since_fall_ >= settings_.calm_steps;
  schedule_steps_ += calm ? settings_.calm_growth : 1.0;
  event.soft_limit = LimitAt(counter_);
  event.threshold = Threshold();
  if (settings_.adaptive) {
    if (settings_.error_signal == "newest") {
      // ≥ as in line 10; a NaN error (a diverged model) compares false and does not shrink. The step is
      // judged against the distribution before it, then joins it.
      const bool may_shrink = counter_ > settings_.shrink_cooldown;
      const bool surprised =
          dynamics_error >= event.threshold && may_shrink && (settings_.shrink_at_falls || !fell);
      AddSurprise(dynamics_error);
      if ((may_shrink && LevelShifted()) || surprised) {
        Shrink(event.soft_limit);
        event.shrunk = true;
      }
    } else if (fell) {
      ema_ = ema_set_ ? kEmaFactor * dynamics_error + (1.0 - kEmaFactor) * ema_ : dynamics_error;
      ema_set_ = true;
      if (ema_ > settings_.shrink_threshold) {  // strict, as coded
        Shrink(event.soft_limit);
        ema_set_ = false;
        ema_ = 0;
        event.shrunk = true;
      }
    }
  }
  if (settings_.reset_interval > 0 &&
      counter_ * static_cast<int64_t>(updates_per_step) > static_cast<int64_t>(settings_.reset_interval)) {
    event.reset_networks = true;
    dip_ = OpenDip(counter_);
    counter_ = 0;
    ++resets_;
  }
  return event;
}

std::vector<double> SoftLimit::SaveState() const {
  // Counters stay below 2^53, so doubles hold them exactly.
  return {kStateLayoutVersion,
          static_cast<double>(counter_),
          growth_start_,
          ema_,
          ema_set_ ? 1.0 : 0.0,
          static_cast<double>(shrinks_),
          static_cast<double>(resets_),
          log_mean_,
          log_variance_,
          static_cast<double>(log_count_),
          schedule_steps_,
          dip_,
          recent_level_,
          static_cast<double>(steps_since_fall_)};
}

void SoftLimit::RestoreState(const std::vector<double>& state) {
  const double version = state.empty() ? 0 : state[0];
  if (!(version >= 1 && version <= kStateLayoutVersion && version == std::floor(version))) {
    throw InputError("soft limit state has layout version " +
                     (state.empty() ? std::string("(none)") : std::to_string(state[0])) + ", expected " +
                     std::to_string(static_cast<int>(kStateLayoutVersion)) +
                     "; the checkpoint was written by another version of aprl");
  }
  const size_t expected = kStateSizes[static_cast<size_t>(version)];
  if (state.size() != expected) {
    throw InputError("soft limit state has " + std::to_string(state.size()) + " values, expected " +
                     std::to_string(expected) + "; the checkpoint is damaged");
  }
  // Values a layout lacks read as 0.
  auto at = [&](size_t k) { return k < state.size() ? state[k] : 0.0; };
  const double growth_start = state[2];
  if (!(state[1] >= 0) || !(growth_start >= 0 && growth_start <= 1) || !(state[5] >= 0) || !(state[6] >= 0) ||
      !(at(8) >= 0) || !(at(9) >= 0) || !(at(10) >= 0) || !(at(11) >= 0 && at(11) <= 1) || !(at(13) >= 0)) {
    throw InputError("soft limit state holds values out of range; the checkpoint is damaged");
  }
  counter_ = static_cast<int64_t>(state[1]);
  growth_start_ = growth_start;
  ema_ = state[3];
  ema_set_ = state[4] != 0;
  shrinks_ = static_cast<int64_t>(state[5]);
  resets_ = static_cast<int64_t>(state[6]);
  log_mean_ = at(7);
  log_variance_ = at(8);
  log_count_ = static_cast<int64_t>(at(9));
  schedule_steps_ = at(10);
  dip_ = at(11);
  recent_level_ = at(12);
  steps_since_fall_ = static_cast<int64_t>(at(13));
}

}  // namespace aprl
