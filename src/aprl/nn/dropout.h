// Inverted dropout: each element is kept with probability 1 − rate and scaled by 1 / (1 − rate).
// Masks come from a caller-owned generator; one 64-bit draw decides four elements (16 bits each).
#pragma once

#include <Eigen/Core>

#include "aprl/core/random.h"

namespace aprl {

class Dropout {
 public:
  // The rate is quantised to a multiple of 2^-16; the scale uses the quantised keep probability, so the
  // expectation of the output is exactly the input.
  explicit Dropout(float rate);

  // x ← x ⊙ mask with a fresh mask (0 or 1/keep per element), kept for Backward.
  void Forward(Eigen::MatrixXf& x, Eigen::MatrixXf& mask, Rng& rng) const;
  // dy ← dy ⊙ mask.
  static void Backward(Eigen::MatrixXf& dy, const Eigen::MatrixXf& mask) { dy.array() *= mask.array(); }

  float rate() const { return static_cast<float>(threshold_) / 65536.0f; }
  bool active() const { return threshold_ > 0; }

 private:
  uint32_t threshold_;  // an element is dropped when its 16-bit draw is below this
  float keep_scale_;
};

}  // namespace aprl
