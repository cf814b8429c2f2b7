#include "aprl/nn/adam.h"

#include <cmath>

#include <gtest/gtest.h>

namespace aprl {
namespace {

TEST(AdamTest, FirstStepsMatchHandComputation) {
  Parameter p("p", 2, 1);
  p.value << 1.0f, -2.0f;
  Adam adam({&p}, AdamSettings{.learning_rate = 0.1f});
  p.grad << 0.5f, -4.0f;
  adam.Step();
  // Bias-corrected first step moves every entry by lr · sign(g) (up to ε).
  EXPECT_NEAR(p.value(0), 0.9f, 1e-6f);
  EXPECT_NEAR(p.value(1), -1.9f, 1e-6f);
  p.grad << 1.0f, 0.0f;
  adam.Step();
  const double m = 0.9 * 0.05 + 0.1 * 1.0, v = 0.999 * 0.00025 + 0.001 * 1.0;
  const double step = 0.1 * (m / (1 - 0.81)) / (std::sqrt(v / (1 - 0.999 * 0.999)) + 1e-8);
  EXPECT_NEAR(p.value(0), 0.9 - step, 1e-6);
  EXPECT_EQ(adam.steps(), 2);
}

TEST(AdamTest, MinimisesAQuadratic) {
  Parameter p("p", 3, 1);
  p.value << 3.0f, -1.0f, 2.0f;
  Adam adam({&p}, AdamSettings{.learning_rate = 0.05f});
  for (int i = 0; i < 2000; ++i) {
    p.grad = 2.0f * p.value;  // d|x|²/dx
    adam.Step();
  }
  EXPECT_LT(p.value.norm(), 1e-2f);
}

TEST(AdamTest, ResetClearsMoments) {
  Parameter p("p", 1, 1);
  Adam adam({&p}, AdamSettings{});
  p.grad(0) = 1.0f;
  adam.Step();
  adam.Reset();
  EXPECT_EQ(adam.steps(), 0);
  EXPECT_EQ(adam.first_moments()[0](0), 0.0f);
  EXPECT_EQ(adam.second_moments()[0](0), 0.0f);
}

}  // namespace
}  // namespace aprl
