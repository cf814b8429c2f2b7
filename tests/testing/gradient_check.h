// Finite-difference checks of hand-written gradients, shared by the nn and agent tests.
// Losses are evaluated in double from the float network outputs; central differences with step h.
#pragma once

#include <cmath>
#include <functional>
#include <string>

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
  for (Eigen::Index i = 0; i < n; i += stride) {
    const float original = values.data()[i];
    values.data()[i] = original + static_cast<float>(options.step);
    const double up = loss();
    values.data()[i] = original - static_cast<float>(options.step);
    const double down = loss();
    values.data()[i] = original;
    const double numeric = (up - down) / (2 * options.step);
    const double exact = analytic.data()[i];
    const double tolerance =
        options.absolute_tolerance + options.relative_tolerance * std::max(std::abs(numeric), std::abs(exact));
    EXPECT_NEAR(exact, numeric, tolerance) << what << " entry " << i;
  }
}

// The same for every parameter of a network, whose grads hold the analytic gradient.
inline void ExpectParameterGradientsMatch(const ParameterList& params, const std::function<double()>& loss,
                                          const GradientCheckOptions& options = {}) {
  for (Parameter* p : params) {
    const Eigen::MatrixXf analytic = p->grad;
    ExpectGradientMatches(p->value, analytic, loss, p->name, options);
  }
}

// A fixed random matrix with entries in [-scale, scale], for inputs and loss weights.
inline Eigen::MatrixXf RandomMatrix(int rows, int cols, unsigned seed, float scale = 1.0f) {
  std::srand(seed);
  return Eigen::MatrixXf::Random(rows, cols) * scale;
}

}  // namespace aprl::testing
