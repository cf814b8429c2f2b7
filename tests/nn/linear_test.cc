#include "aprl/nn/linear.h"

#include <gtest/gtest.h>

#include "aprl/core/random.h"
#include "aprl/nn/init.h"
#include "testing/gradient_check.h"

namespace aprl {
namespace {

using testing::RandomMatrix;

TEST(LinearTest, ForwardIsAffine) {
  Linear layer(3, 2, "l");
  layer.weight.value << 1, 2, 3, 4, 5, 6;
  layer.bias.value << 0.5, -1;
  Eigen::MatrixXf x(3, 2);
  x << 1, 0, 1, 1, 1, 2;
  Eigen::MatrixXf y;
  layer.Forward(x, y);
  EXPECT_FLOAT_EQ(y(0, 0), 6.5f);
  EXPECT_FLOAT_EQ(y(1, 0), 14.0f);
  EXPECT_FLOAT_EQ(y(0, 1), 8.5f);
  EXPECT_FLOAT_EQ(y(1, 1), 16.0f);
}

TEST(LinearTest, GradientsMatchFiniteDifferences) {
  Linear layer(5, 4, "l");
  Rng rng(1);
  InitOrthogonal(layer.weight.value, 1.0f, rng);
  layer.bias.value = RandomMatrix(4, 1, 2);
  Eigen::MatrixXf x = RandomMatrix(5, 7, 3);
  const Eigen::MatrixXf c = RandomMatrix(4, 7, 4);  // loss = Σ c ⊙ y
  auto loss = [&] {
    Eigen::MatrixXf y;
    layer.Forward(x, y);
    return static_cast<double>((c.array() * y.array()).sum());
  };
  layer.ParameterGradients(x, c);
  testing::ExpectParameterGradientsMatch({&layer.weight, &layer.bias}, loss);
  Eigen::MatrixXf dx;
  layer.InputGradient(c, dx);
  testing::ExpectGradientMatches(x, dx, loss, "input");
}

TEST(LinearTest, InputGradientOfARowBand) {
  Linear layer(6, 3, "l");
  Rng rng(5);
  InitOrthogonal(layer.weight.value, 1.0f, rng);
  const Eigen::MatrixXf dy = RandomMatrix(3, 4, 6);
  Eigen::MatrixXf full, band;
  layer.InputGradient(dy, full);
  layer.InputGradient(dy, band, 4, 2);
  EXPECT_TRUE(band.isApprox(full.bottomRows(2)));
}

}  // namespace
}  // namespace aprl
