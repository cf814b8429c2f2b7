#include "aprl/nn/tanh_gaussian.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace aprl {
namespace {

float Softplus(float x) { return x > 0 ? x + std::log1p(std::exp(-x)) : std::log1p(std::exp(x)); }

}  // namespace

void SampleTanhGaussian(const Eigen::MatrixXf& head, Rng& rng, TanhGaussianSample& sample) {
  const Eigen::Index a = head.rows() / 2;
  sample.noise.resize(a, head.cols());
  rng.FillNormal(sample.noise.data(), static_cast<int>(sample.noise.size()));
  EvaluateTanhGaussian(head, sample);
}

void EvaluateTanhGaussian(const Eigen::MatrixXf& head, TanhGaussianSample& sample) {
  const Eigen::Index a = head.rows() / 2, n = head.cols();
  sample.std.resize(a, n);
  sample.pre_tanh.resize(a, n);
  sample.action.resize(a, n);
  sample.log_prob.resize(n);
  const float half_log_2pi = 0.5f * std::log(2.0f * std::numbers::pi_v<float>);
  const float log2 = std::numbers::ln2_v<float>;
  for (Eigen::Index j = 0; j < n; ++j) {
    float log_prob = 0;
    for (Eigen::Index i = 0; i < a; ++i) {
      const float log_std = std::clamp(head(a + i, j), kLogStdMin, kLogStdMax);
      const float s = std::exp(log_std);
      const float e = sample.noise(i, j);
      const float u = head(i, j) + s * e;
      sample.std(i, j) = s;
      sample.pre_tanh(i, j) = u;
      sample.action(i, j) = std::tanh(u);
      // log(1 − tanh²u) = 2 (log 2 − u − softplus(−2u)): exact and finite for any u.
      log_prob += -0.5f * e * e - log_std - half_log_2pi - 2.0f * (log2 - u - Softplus(-2.0f * u));
    }
    sample.log_prob[j] = log_prob;
  }
}

void TanhGaussianBackward(const Eigen::MatrixXf& head, const TanhGaussianSample& sample,
                          const Eigen::MatrixXf& d_action, const Eigen::RowVectorXf& d_log_prob,
                          Eigen::MatrixXf& d_head) {
  const Eigen::Index a = head.rows() / 2, n = head.cols();
  d_head.resize(2 * a, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = 0; i < a; ++i) {
      const float t = sample.action(i, j);
      // d log π / d u = 2 tanh(u) (from the tanh correction); ε is fixed under reparameterisation.
      const float d_u = d_action(i, j) * (1.0f - t * t) + d_log_prob[j] * 2.0f * t;
      d_head(i, j) = d_u;
      const float raw = head(a + i, j);
      const bool clipped = raw < kLogStdMin || raw > kLogStdMax;
      d_head(a + i, j) = clipped ? 0.0f : d_u * sample.std(i, j) * sample.noise(i, j) - d_log_prob[j];
    }
  }
}

Eigen::MatrixXf DeterministicAction(const Eigen::MatrixXf& head) {
  return head.topRows(head.rows() / 2).array().tanh().matrix();
}

}  // namespace aprl
