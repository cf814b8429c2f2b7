// Batch renormalisation (Ioffe 2017) as CrossQ codes it: per-feature statistics over the batch's columns,
// corrected towards running statistics once a warm-up of plain batch normalisation has built them up.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "aprl/nn/linear.h"  // ConstMatrixRef
#include "aprl/nn/parameter.h"

namespace aprl {

struct BatchRenormSettings {
  float momentum = 0.99f;         // running statistics <- momentum * running + (1 - momentum) * batch
  float epsilon = 1e-3f;          // added to every variance
  float r_max = 3.0f;             // r clipped to [1/r_max, r_max]
  float d_max = 5.0f;             // d clipped to [-d_max, d_max]
  int64_t warmup_steps = 100000;  // statistics updates with plain batch normalisation (r = 1, d = 0) first
};

// What a training-mode forward pass keeps for Backward and UpdateStatistics.
struct BatchRenormCache {
  Eigen::MatrixXf x_hat;                  // (x - mu_B) / sigma_B, features x batch
  Eigen::VectorXf inv_std;                // 1 / sigma_B per feature
  Eigen::VectorXf r, d;                   // the renormalisation per feature (1 and 0 during the warm-up)
  Eigen::VectorXf batch_mean, batch_var;  // the batch's statistics (biased variance)
};

class BatchRenorm {
 public:
  // A fresh layer (see Reset) for `features` rows; parameter names start with `name`.
  BatchRenorm(int features, const std::string& name, const BatchRenormSettings& settings = {});

  // Training mode: y = weight * (r * x_hat + d) + bias per feature (row), with the batch's statistics over
  // the columns; r = clip(sigma_B / sigma_r, 1/r_max, r_max), d = clip((mu_B - mu_r) / sigma_r, -d_max,
  // d_max) from the running statistics as they are before this batch, or 1 and 0 while steps() <
  // warmup_steps. `cache` keeps what Backward and UpdateStatistics need. y may alias x.
  void ForwardTraining(const ConstMatrixRef& x, BatchRenormCache& cache, Eigen::MatrixXf& y) const;
  // Evaluation mode: y = weight * (x - running_mean) / sqrt(running_var + eps) + bias. y may alias x.
  void ForwardEval(const ConstMatrixRef& x, Eigen::MatrixXf& y) const;
  // dx from dy through the last ForwardTraining with `cache` (r and d are constants: stop-gradients);
  // sets weight.grad and bias.grad when parameter_gradients. dx may alias dy.
  void Backward(const BatchRenormCache& cache, const Eigen::MatrixXf& dy, Eigen::MatrixXf& dx,
                bool parameter_gradients);
  // After a training step: the running statistics move towards the batch's, and the step count grows by one.
  void UpdateStatistics(const BatchRenormCache& cache);
  // weight 1, bias 0, running mean 0, running variance 1, step count 0 (a fresh layer, e.g. a network reset).
  void Reset();

  int64_t steps() const { return steps_; }
  void set_steps(int64_t steps) { steps_ = steps; }  // for checkpoints
  const BatchRenormSettings& settings() const { return settings_; }

  Parameter weight;        // gamma, features x 1, named <name>.weight (PyTorch BatchNorm1d's names)
  Parameter bias;          // beta, features x 1, <name>.bias
  Parameter running_mean;  // mu_r, features x 1, <name>.running_mean; not trained (no optimizer touches it)
  Parameter running_var;   // sigma^2_r, features x 1, <name>.running_var

 private:
  BatchRenormSettings settings_;
  int64_t steps_ = 0;
  // Backward's per-feature scratch, sized once so that a call allocates nothing.
  Eigen::ArrayXf sum_dy_, sum_dy_x_hat_, gain_;
};

}  // namespace aprl
