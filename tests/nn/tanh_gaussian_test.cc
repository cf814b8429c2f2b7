#include "aprl/nn/tanh_gaussian.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "testing/gradient_check.h"

namespace aprl {
namespace {

using testing::RandomMatrix;

TEST(TanhGaussianTest, LogProbMatchesTheChangeOfVariables) {
  Eigen::MatrixXf head = RandomMatrix(6, 5, 1);
  head(3, 0) = 5.0f;    // clipped to 2
  head(4, 1) = -30.0f;  // clipped to -20
  Rng rng(2);
  TanhGaussianSample s;
  SampleTanhGaussian(head, rng, s);
  for (int j = 0; j < 5; ++j) {
    double expected = 0;
    for (int i = 0; i < 3; ++i) {
      const double log_std = std::clamp<double>(head(3 + i, j), -20, 2);
      const double sigma = std::exp(log_std);
      const double u = head(i, j) + sigma * s.noise(i, j);
      EXPECT_NEAR(s.pre_tanh(i, j), u, 1e-5);
      const double z = (u - head(i, j)) / sigma;
      expected += -0.5 * z * z - log_std - 0.5 * std::log(2 * std::numbers::pi) - std::log(1 - std::tanh(u) * std::tanh(u));
    }
    EXPECT_NEAR(s.log_prob[j], expected, 1e-3) << j;
  }
}

TEST(TanhGaussianTest, LogProbStaysFiniteForSaturatedActions) {
  Eigen::MatrixXf head(2, 1);
  head << 30.0f, -1.0f;  // tanh(30) is 1 in float; the safe form still gives a finite log-prob
  TanhGaussianSample s;
  s.noise = Eigen::MatrixXf::Zero(1, 1);
  EvaluateTanhGaussian(head, s);
  EXPECT_TRUE(std::isfinite(s.log_prob[0]));
  EXPECT_NEAR(s.log_prob[0], -0.5 * std::log(2 * std::numbers::pi) + 1.0 - 2 * (std::log(2.0) - 30.0), 1e-3);
}

TEST(TanhGaussianTest, GradientsMatchFiniteDifferences) {
  Eigen::MatrixXf head = RandomMatrix(8, 6, 3);
  head(5, 2) = 3.0f;  // a clipped log-std gets no gradient
  TanhGaussianSample s;
  Rng rng(4);
  SampleTanhGaussian(head, rng, s);
  const Eigen::MatrixXf c = RandomMatrix(4, 6, 5);
  const Eigen::RowVectorXf d = RandomMatrix(1, 6, 6);
  auto loss = [&] {
    TanhGaussianSample t;
    t.noise = s.noise;
    EvaluateTanhGaussian(head, t);
    return static_cast<double>((c.array() * t.action.array()).sum() + (d.array() * t.log_prob.array()).sum());
  };
  Eigen::MatrixXf d_head;
  TanhGaussianBackward(head, s, c, d, d_head);
  EXPECT_EQ(d_head(5, 2), 0.0f);
  testing::ExpectGradientMatches(head, d_head, loss, "head", {.max_entries = 48});
}

TEST(TanhGaussianTest, DeterministicActionIsTanhOfMean) {
  Eigen::MatrixXf head(4, 1);
  head << 0.5f, -2.0f, 1.0f, 1.0f;
  const Eigen::MatrixXf a = DeterministicAction(head);
  EXPECT_FLOAT_EQ(a(0, 0), std::tanh(0.5f));
  EXPECT_FLOAT_EQ(a(1, 0), std::tanh(-2.0f));
}

}  // namespace
}  // namespace aprl
