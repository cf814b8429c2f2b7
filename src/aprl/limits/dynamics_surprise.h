// The surprise signal of the soft limit: the dynamics model's squared prediction error, averaged over the
// observation dimensions, optionally with each dimension scaled by the running spread of the observations.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "aprl/agent/dynamics_model.h"
#include "aprl/agent/replay_buffer.h"
#include "aprl/agent/transition_batch.h"
#include "aprl/limits/limits_settings.h"

namespace aprl {

// Transitions averaged by RecentError: the released code's batch of the latest 256 (spec §6.8).
inline constexpr int kRecentTransitions = 256;

// Scale of dimension d (error_normalization = "observation_std"): σ_d, the population standard deviation of
// the observations shown so far (Welford), floored at kRelativeStdFloor · max_k σ_k so that a dimension
// that has barely moved does not dominate. While fewer than 2 observations were shown, or all were equal,
// the scale is 1 (the raw error). With "none" the scale is always 1. The error is mean_d (e_d / scale_d)².
inline constexpr double kRelativeStdFloor = 1e-3;

class DynamicsSurprise {
 public:
  // Throws std::invalid_argument for an unknown error_normalization or a non-positive obs_dim.
  DynamicsSurprise(const LimitsSettings& settings, int obs_dim);

  // The newest transition's surprise (Algorithm 1 line 9): (s, a, s') as single columns. The error is
  // measured with the scale of the observations before this one, then s' joins the running statistics.
  // No allocation after the first call.
  double NewestError(const DynamicsModel& model, const ConstMatrixRef& observation,
                     const ConstMatrixRef& action, const ConstMatrixRef& next_observation);
  // The mean surprise over the latest min(256, size) transitions of `buffer` (indices max(0, len − 256) …
  // len − 1), for the "ema_at_falls" signal; 0 for an empty buffer. The statistics are not changed.
  // No allocation once the buffer holds 256 transitions.
  double RecentError(const DynamicsModel& model, const ReplayBuffer& buffer);

  // The current per-dimension scale (see kRelativeStdFloor).
  const Eigen::VectorXf& scale() const { return scale_; }
  int64_t observation_count() const { return count_; }

  // The running statistics, layout version first, for checkpoints; RestoreState throws InputError for a
  // state of another layout or observation size.
  std::vector<double> SaveState() const;
  void RestoreState(const std::vector<double>& state);

 private:
  // Adds one observation to the running mean and variance and refreshes scale_.
  void AddObservation(const Eigen::Ref<const Eigen::VectorXf>& observation);
  void UpdateScale();
  // mean over the entries of (residual / scale)².
  double MeanScaledSquare(const Eigen::MatrixXf& residual) const;

  int obs_dim_;
  bool normalize_;
  int64_t count_ = 0;
  Eigen::VectorXd mean_, m2_;  // Welford's running mean and sum of squared deviations
  Eigen::VectorXd std_;        // scratch for UpdateScale
  Eigen::VectorXf scale_;
  DynamicsWorkspace newest_, recent_;  // one per batch size, so neither ever resizes after warm-up
  TransitionBatch recent_batch_;
};

}  // namespace aprl
