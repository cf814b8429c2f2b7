#include "aprl/nn/dropout.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace aprl {

Dropout::Dropout(float rate)
    : rate_(rate), keep_scale_(1.0f / (1.0f - rate)), inv_log_keep_(1.0 / std::log1p(-static_cast<double>(rate))) {
  if (!(rate > 0.0f && rate < 1.0f)) throw std::invalid_argument("dropout rate must be in (0, 1)");
}

void Dropout::Forward(Eigen::MatrixXf& x, DropoutMask& mask, Rng& rng) const {
  mask.dropped.clear();
  const int64_t n = x.size();
  // Kept elements before the next dropped one ~ Geometric(rate): floor(log U / log(1 − rate)), U in (0, 1].
  int64_t position = -1;
  for (;;) {
    const double gap = std::floor(std::log(1.0 - rng.Uniform()) * inv_log_keep_);
    if (gap >= static_cast<double>(n - position - 1)) break;
    position += static_cast<int64_t>(gap) + 1;
    mask.dropped.push_back(position);
  }
  x *= keep_scale_;
  float* data = x.data();
  for (const int64_t i : mask.dropped) data[i] = 0.0f;
}

void Dropout::Backward(Eigen::MatrixXf& dy, const DropoutMask& mask) const {
  dy *= keep_scale_;
  float* data = dy.data();
  for (const int64_t i : mask.dropped) data[i] = 0.0f;
}

}  // namespace aprl
