#include "aprl/nn/init.h"

#include <cmath>

#include <gtest/gtest.h>

#include "aprl/nn/parameter.h"

namespace aprl {
namespace {

TEST(InitTest, OrthogonalTallAndWide) {
  Rng rng(1);
  Eigen::MatrixXf tall(8, 3), wide(3, 8);
  InitOrthogonal(tall, 2.0f, rng);
  InitOrthogonal(wide, 2.0f, rng);
  EXPECT_TRUE((tall.transpose() * tall).isApprox(4.0f * Eigen::MatrixXf::Identity(3, 3), 1e-5f));
  EXPECT_TRUE((wide * wide.transpose()).isApprox(4.0f * Eigen::MatrixXf::Identity(3, 3), 1e-5f));
}

TEST(InitTest, XavierUniformBoundsAndSpread) {
  Rng rng(2);
  Eigen::MatrixXf w(200, 100);
  InitXavierUniform(w, rng);
  const float limit = std::sqrt(6.0f / 300.0f);
  EXPECT_LE(w.cwiseAbs().maxCoeff(), limit);
  EXPECT_GT(w.cwiseAbs().maxCoeff(), 0.98f * limit);
  EXPECT_NEAR(w.array().square().mean(), limit * limit / 3.0f, 0.02f * limit * limit);
}

TEST(ParameterTest, ClipPolyakCopy) {
  Parameter a("a", 2, 1), b("b", 2, 1);
  a.grad << 3.0f, 4.0f;
  EXPECT_FLOAT_EQ(ClipGradientsByGlobalNorm({&a}, 1.0f), 5.0f);
  EXPECT_NEAR(a.grad.norm(), 1.0f, 1e-6f);
  a.grad << 0.3f, 0.4f;
  ClipGradientsByGlobalNorm({&a}, 1.0f);  // below the limit: unchanged
  EXPECT_FLOAT_EQ(a.grad(0), 0.3f);
  a.value << 1.0f, 2.0f;
  b.value << 0.0f, 0.0f;
  PolyakUpdate({&a}, {&b}, 0.25f);
  EXPECT_FLOAT_EQ(b.value(1), 0.5f);
  CopyValues({&a}, {&b});
  EXPECT_EQ(a.value, b.value);
}

}  // namespace
}  // namespace aprl
