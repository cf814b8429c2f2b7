// Finite-difference checks of hand-written gradients, shared by the nn and agent tests.
// Losses are evaluated in double from the float network outputs; central differences with step h.
#pragma once

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "aprl/nn/parameter.h"

namespace aprl::testing {

struct GradientCheckOptions {
  double step = 1e-3;
  double relative_tolerance = 2e-2;
  double absolute_tolerance = 2e-4;
  int max_entries = 24;  // entries per tensor, spread evenly over it
};

// Checks `analytic` (same shape as `values`) against central differences of loss() in `values`.
inline void ExpectGradientMatches(Eigen::MatrixXf& values, const Eigen::MatrixXf& analytic,
                                  const std::function<double()>& loss, const std::string& what,
                                  const GradientCheckOptions& options = {}) {
  ASSERT_EQ(values.rows(), analytic.rows()) << what;
  ASSERT_EQ(values.cols(), analytic.cols()) << what;
  const Eigen::Index n = values.size();
  const Eigen::Index stride = std::max<Eigen::Index>(1, n / options.max_entries);
  const double h = options.step;
  int checked = 0, kinks = 0;
  for (Eigen::Index i = 0; i < n; i += stride) {
    const float original = values.data()[i];
    const double mid = loss();
    values.data()[i] = original + static_cast<float>(h);
    const double up = loss();
    values.data()[i] = original - static_cast<float>(h);
    const double down = loss();
    values.data()[i] = original;
    // The losses are float sums: a few units in their last place, divided by the step, is the noise floor.
    const double rounding = 4.0 * std::numeric_limits<float>::epsilon() * std::abs(mid) / h;
    // A ReLU switching inside [x − h, x + h] makes the one-sided slopes disagree: no derivative to check there.
    const double forward = (up - mid) / h, backward = (mid - down) / h;
    ++checked;
    if (std::abs(forward - backward) > 0.02 * std::max(std::abs(forward), std::abs(backward)) + 2 * rounding + 1e-3) {
      ++kinks;
      continue;
    }
    const double numeric = (up - down) / (2 * h);
    const double exact = analytic.data()[i];
    const double tolerance = options.absolute_tolerance + 0.5 * rounding +
                             options.relative_tolerance * std::max(std::abs(numeric), std::abs(exact));
    EXPECT_NEAR(exact, numeric, tolerance) << what << " entry " << i;
  }
  EXPECT_LE(kinks * 2, checked) << what << ": too many entries at a kink to check the gradient";
}

// The same for every parameter of a network, whose grads hold the analytic gradient. All gradients are
// taken before the first evaluation, so a loss() that recomputes gradients does not disturb the check.
inline void ExpectParameterGradientsMatch(const ParameterList& params, const std::function<double()>& loss,
                                          const GradientCheckOptions& options = {}) {
  std::vector<Eigen::MatrixXf> analytic;
  for (const Parameter* p : params) analytic.push_back(p->grad);
  for (size_t i = 0; i < params.size(); ++i) {
    ExpectGradientMatches(params[i]->value, analytic[i], loss, params[i]->name, options);
  }
}

// Checks the whole gradient at once: the slope of loss() along the unit vector g / |g| must be |g|.
// Moving every entry a little makes this immune to single ReLU kinks and to float rounding of the loss.
inline void ExpectDirectionalDerivativeMatches(const ParameterList& params, const std::function<double()>& loss,
                                               double step = 1e-3, double relative_tolerance = 1e-2) {
  std::vector<Eigen::MatrixXf> direction, original;
  double norm2 = 0;
  for (const Parameter* p : params) {
    direction.push_back(p->grad);
    original.push_back(p->value);
    norm2 += p->grad.cast<double>().squaredNorm();
  }
  const double norm = std::sqrt(norm2);
  ASSERT_GT(norm, 0.0);
  auto move = [&](double t) {
    for (size_t i = 0; i < params.size(); ++i) {
      params[i]->value = original[i] + static_cast<float>(t / norm) * direction[i];
    }
  };
  move(step);
  const double up = loss();
  move(-step);
  const double down = loss();
  move(0);
  EXPECT_NEAR((up - down) / (2 * step), norm, relative_tolerance * norm);
}

// A fixed random matrix with entries in [-scale, scale], for inputs and loss weights.
inline Eigen::MatrixXf RandomMatrix(int rows, int cols, unsigned seed, float scale = 1.0f) {
  std::srand(seed);
  return Eigen::MatrixXf::Random(rows, cols) * scale;
}

}  // namespace aprl::testing
