// The actor's tanh-Gaussian policy head: mean and state-dependent log-std, reparameterised samples,
// log-probabilities from the pre-tanh sample, and the gradient back to the head's outputs.
#pragma once

#include <Eigen/Core>

#include "aprl/core/random.h"

namespace aprl {

inline constexpr float kLogStdMin = -20.0f;
inline constexpr float kLogStdMax = 2.0f;

// One batch of samples (columns) and what the backward pass needs of them.
struct TanhGaussianSample {
  Eigen::MatrixXf noise;      // ε ~ N(0, I), action_dim × n
  Eigen::MatrixXf std;        // σ = exp(clip(log-std head))
  Eigen::MatrixXf pre_tanh;   // u = μ + σ ε
  Eigen::MatrixXf action;     // a = tanh(u)
  Eigen::RowVectorXf log_prob;  // log π(a | s)
};

// head: 2·action_dim × n, rows [0, A) the mean, rows [A, 2A) the unclipped log-std.
// Draws fresh noise from rng and fills `sample`.
void SampleTanhGaussian(const Eigen::MatrixXf& head, Rng& rng, TanhGaussianSample& sample);
// The same with the noise already in sample.noise (for tests and for replaying a sample).
void EvaluateTanhGaussian(const Eigen::MatrixXf& head, TanhGaussianSample& sample);
// d_head from d loss / d action and d loss / d log_prob of the samples (reparameterised gradient);
// no gradient flows into a log-std outside [kLogStdMin, kLogStdMax] (it is clipped there).
void TanhGaussianBackward(const Eigen::MatrixXf& head, const TanhGaussianSample& sample,
                          const Eigen::MatrixXf& d_action, const Eigen::RowVectorXf& d_log_prob,
                          Eigen::MatrixXf& d_head);
// The deterministic (evaluation) action tanh(μ).
Eigen::MatrixXf DeterministicAction(const Eigen::MatrixXf& head);

}  // namespace aprl
