// Inverted dropout: each element is dropped with probability `rate` and the rest scaled by 1 / (1 − rate).
// The dropped positions are drawn by geometric skipping (one draw per dropped element, not per element),
// which makes the DroQ critics' masks nearly free at the rate 0.01.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "aprl/core/random.h"

namespace aprl {

// The positions (column-major linear indices) a Forward dropped, for the matching Backward.
struct DropoutMask {
  std::vector<int64_t> dropped;
};

class Dropout {
 public:
  explicit Dropout(float rate);

  // x ← x ⊙ m with a fresh mask m (0 at the dropped positions, 1 / (1 − rate) elsewhere).
  void Forward(Eigen::MatrixXf& x, DropoutMask& mask, Rng& rng) const;
  // dy ← dy ⊙ m for the mask of the matching Forward.
  void Backward(Eigen::MatrixXf& dy, const DropoutMask& mask) const;

  float rate() const { return rate_; }

 private:
  float rate_;
  float keep_scale_;       // 1 / (1 − rate)
  double inv_log_keep_;    // 1 / log(1 − rate), turns a uniform draw into a geometric gap
};

}  // namespace aprl
