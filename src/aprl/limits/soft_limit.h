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
  // A_curr of Algorithm 1 line 8 for this step: the limit of this step's updates (the actor's penalty).
  // It is computed before the shrink and reset rules, exactly as in the pseudocode.
  double soft_limit = 0;
  double threshold = 0;  // the Δ this step's surprise was compared with (Δ_M unless threshold_z > 0)
};

// One Observe call per environment step, after the step's transition is stored (Algorithm 1 line 4) and
// before the step's updates (lines 13-17). Its order, line by line ("newest" signal):
//   1. i ← i + 1                                   (line 6)
//   2. α ← clip(i / N, 0, 1)                       (line 7)
//   3. A_curr ← α·A_end + (1 − α)·A_i              (line 8)   → event.soft_limit
//   4. if adaptive and Δ ≥ Δ_M (and i > shrink_cooldown, 0 by default):   (lines 9-10)
//      (Δ_M: max(Δ_M, exp(μ + z·σ)) with threshold_z > 0; a fall's step skipped with shrink_at_falls false;
//      with level_shift > 1 also when the recent surprise level reaches level_shift × the long-run one)
//        i ← 0, A_i ← shrink_factor·A_curr (A_start with restart_from_start), shrinks += 1   (line 11)
//        (A_i is floored at min_restart, 0 by default, so the default is line 11 as written)
//   5. if ∇_M > 0 and i·rr > ∇_M:                  (lines 19-20)
//        reset_networks, i ← 0, resets += 1 (A_i is kept, so growth restarts from A_i)
// With recovery_steps R > 0, line 8 becomes A_curr ← S(j) − d·(1 − clip(i / R, 0, 1)), S(j) the schedule
// α(j)·A_end + (1 − α(j))·A_start at j steps since the run began (never reset), d the dip: a shrink sets
// d ← S(j) − A_i (A_i as in step 4), a reset keeps the dip still open (d ← d·(1 − clip(i / R)), A unchanged).
// With calm_growth g > 1 (and adaptive), j advances by g instead of 1 on a step that ends calm_steps or more
// steps after the last fall: the schedule grows faster while the policy keeps the robot up.
// The updates never change i, so deciding the reset (step 5) before them gives the paper's answer; the
// caller re-initialises the networks after this step's updates, where line 20 stands.
// The "ema_at_falls" signal (the released code, spec §6.8) replaces step 4: only when the step ended in a
// fall, ema ← Δ if unset, else 0.5·Δ + 0.5·ema; if ema > Δ_M: i ← 0, A_i as in step 4, ema unset. Δ is then
// the mean error over the latest transitions (DynamicsSurprise::RecentError), read only at falls.
// value() is A from the current (i, A_i): A_start before the first step, event.soft_limit after a calm step,
// and A_i, where growth restarts, after a shrink or a reset. It is the limit for the next action taken
// (the warm-up's random scaling, the hard clip), which Algorithm 1 collects before line 6 increments i.
class SoftLimit {
 public:
  // Throws std::invalid_argument for settings outside their documented ranges.
  explicit SoftLimit(const LimitsSettings& settings);

  // The current limit A.
  double value() const;
  // One environment step: `dynamics_error` is the surprise signal (already normalised as configured): the
  // newest transition's error for "newest", the recent mean at falls for "ema_at_falls" (ignored when
  // `fell` is false). `fell` is whether the step ended in a fall, `updates_per_step` the utd ratio rr.
  SoftLimitEvent Observe(double dynamics_error, bool fell, int updates_per_step);

  int64_t shrinks() const { return shrinks_; }
  int64_t resets() const { return resets_; }
  int64_t counter() const { return counter_; }               // i
  double growth_start() const { return growth_start_; }      // A_i
  double schedule_steps() const { return schedule_steps_; }  // j, for recovery_steps
  int64_t steps_since_fall() const { return steps_since_fall_; }  // for calm_growth
  // The released code's EMA; meaningful only while ema_set().
  double ema() const { return ema_; }
  bool ema_set() const { return ema_set_; }

  // Every mutable value, for checkpoints, layout version first; RestoreState throws InputError for a state
  // of another layout.
  std::vector<double> SaveState() const;
  void RestoreState(const std::vector<double>& state);

 private:
  // A for counter i from the current A_i (line 7-8), or from the schedule and the dip (recovery_steps).
  double LimitAt(int64_t i) const;
  // S(j): the growth schedule from the run's start, which recovery_steps climbs back to.
  double Schedule() const;
  // The part of the dip still open at counter i (recovery_steps).
  double OpenDip(int64_t i) const;
  // The Δ a surprise is compared with now (threshold_z), and the running log-surprise statistics' update.
  double Threshold() const;
  void AddSurprise(double dynamics_error);
  // Whether the recent surprise level has reached level_shift × the long-run one (level_shift); if so the
  // long-run level takes the recent one.
  bool LevelShifted();
  // Restarts growth after a surprise (line 11).
  void Shrink(double current);

  LimitsSettings settings_;
  int64_t counter_ = 0;           // i of Algorithm 1: steps since the growth (re)started
  double growth_start_;           // A_i
  double schedule_steps_ = 0;     // j: steps since the run began (recovery_steps), faster while calm
  int64_t steps_since_fall_ = 0;  // for calm_growth
  double dip_ = 0;                // d: depth below the schedule at the last shrink (recovery_steps)
  double ema_ = 0;                // released code's EMA of the error at falls
  bool ema_set_ = false;
  int64_t shrinks_ = 0, resets_ = 0;
  // Running mean and variance of log-surprise for threshold_z, and how many steps they hold.
  double log_mean_ = 0, log_variance_ = 0;
  int64_t log_count_ = 0;
  double recent_level_ = 0;  // recent mean of the log-surprise (level_shift)
};

}  // namespace aprl
