#include "aprl/nn/layer_norm.h"

#include <gtest/gtest.h>

#include "testing/gradient_check.h"

namespace aprl {
namespace {

using testing::RandomMatrix;

TEST(LayerNormTest, NormalisesEachColumn) {
  LayerNorm norm(8, "n");
  const Eigen::MatrixXf x = RandomMatrix(8, 5, 1, 3.0f).array() + 2.0f;
  Eigen::MatrixXf x_hat, y;
  Eigen::RowVectorXf inv_std;
  norm.Forward(x, x_hat, inv_std, y);
  for (int j = 0; j < 5; ++j) {
    EXPECT_NEAR(y.col(j).mean(), 0.0f, 1e-5f);
    EXPECT_NEAR((y.col(j).array() - y.col(j).mean()).square().mean(), 1.0f, 1e-4f);
  }
}

TEST(LayerNormTest, EpsilonKeepsConstantColumnsFinite) {
  LayerNorm norm(4, "n");
  const Eigen::MatrixXf x = Eigen::MatrixXf::Constant(4, 1, 3.0f);
  Eigen::MatrixXf x_hat, y;
  Eigen::RowVectorXf inv_std;
  norm.Forward(x, x_hat, inv_std, y);
  EXPECT_FLOAT_EQ(inv_std[0], 1000.0f);  // 1 / sqrt(0 + 1e-6)
  EXPECT_TRUE(y.isZero());
}

TEST(LayerNormTest, GradientsMatchFiniteDifferences) {
  LayerNorm norm(6, "n");
  norm.scale.value = RandomMatrix(6, 1, 2).array() + 1.5f;
  norm.bias.value = RandomMatrix(6, 1, 3);
  Eigen::MatrixXf x = RandomMatrix(6, 5, 4, 2.0f);
  const Eigen::MatrixXf c = RandomMatrix(6, 5, 5);
  Eigen::MatrixXf x_hat, y;
  Eigen::RowVectorXf inv_std;
  auto loss = [&] {
    Eigen::MatrixXf xh, out;
    Eigen::RowVectorXf s;
    norm.Forward(x, xh, s, out);
    return static_cast<double>((c.array() * out.array()).sum());
  };
  norm.Forward(x, x_hat, inv_std, y);
  Eigen::MatrixXf dx;
  norm.Backward(x_hat, inv_std, c, dx, true);
  testing::ExpectParameterGradientsMatch({&norm.scale, &norm.bias}, loss);
  testing::ExpectGradientMatches(x, dx, loss, "input");
}

TEST(LayerNormTest, BackwardInPlaceEqualsOutOfPlace) {
  LayerNorm norm(6, "n");
  norm.scale.value = RandomMatrix(6, 1, 2).array() + 1.5f;
  const Eigen::MatrixXf x = RandomMatrix(6, 5, 4, 2.0f);
  Eigen::MatrixXf x_hat, y, dx;
  Eigen::RowVectorXf inv_std;
  norm.Forward(x, x_hat, inv_std, y);
  Eigen::MatrixXf d = RandomMatrix(6, 5, 5);
  norm.Backward(x_hat, inv_std, d, dx, false);
  norm.Backward(x_hat, inv_std, d, d, false);
  EXPECT_EQ(d, dx);
}

}  // namespace
}  // namespace aprl
