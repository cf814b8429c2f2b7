#include "aprl/nn/dropout.h"

#include <cmath>

namespace aprl {

Dropout::Dropout(float rate)
    : threshold_(static_cast<uint32_t>(std::lround(rate * 65536.0f))),
      keep_scale_(65536.0f / static_cast<float>(65536 - threshold_)) {}

void Dropout::Forward(Eigen::MatrixXf& x, Eigen::MatrixXf& mask, Rng& rng) const {
  mask.resize(x.rows(), x.cols());
  float* m = mask.data();
  const Eigen::Index n = mask.size();
  Eigen::Index i = 0;
  for (; i + 4 <= n; i += 4) {
    const uint64_t bits = rng.NextU64();
    for (int k = 0; k < 4; ++k) {
      m[i + k] = ((bits >> (16 * k)) & 0xFFFF) < threshold_ ? 0.0f : keep_scale_;
    }
  }
  if (i < n) {
    const uint64_t bits = rng.NextU64();
    for (int k = 0; i < n; ++i, ++k) m[i] = ((bits >> (16 * k)) & 0xFFFF) < threshold_ ? 0.0f : keep_scale_;
  }
  x.array() *= mask.array();
}

}  // namespace aprl
