// The soft action limit A(t) of Algorithm 1: grows linearly from A_start to A_end, restarts growth from a
// shrunk value when the dynamics model is surprised, and asks for network resets after long calm spells.
#pragma once

#include <cstdint>
#include <vector>

#include "aprl/limits/limits_settings.h"

namespace aprl {

// What one Observe call decided.
struct SoftLimitEvent {
  bool shrunk = false;          // the limit was shrunk (surprise)
  bool reset_networks = false;  // the caller must re-initialise actor, critics, dynamics model, temperature
};

class SoftLimit {
 public:
  explicit SoftLimit(const LimitsSettings& settings);

  // The current limit A.
  double value() const;
  // One environment step: `dynamics_error` is the surprise signal of the newest transition (already
  // normalised as configured), `fell` whether it ended in a fall, `updates_per_step` the utd ratio (for the
  // reset rule). Advances the growth counter, applies the shrink and reset rules of the configured variant.
  SoftLimitEvent Observe(double dynamics_error, bool fell, int updates_per_step);

  int64_t shrinks() const { return shrinks_; }
  int64_t resets() const { return resets_; }
  // Every mutable value, for checkpoints; RestoreState throws InputError for a state of another layout.
  std::vector<double> SaveState() const;
  void RestoreState(const std::vector<double>& state);

 private:
  LimitsSettings settings_;
  int64_t counter_ = 0;        // i of Algorithm 1: steps since the growth (re)started
  double growth_start_;        // A_i
  double ema_ = 0;             // released code's EMA of the error at falls
  bool ema_set_ = false;
  int64_t shrinks_ = 0, resets_ = 0;
};

}  // namespace aprl
