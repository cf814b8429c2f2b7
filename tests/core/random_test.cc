#include "aprl/core/random.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace aprl {
namespace {

TEST(RngTest, SameSeedAndNameGiveSameStream) {
  Rng a(7, "task"), b(7, "task");
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.NextU64(), b.NextU64());
}

TEST(RngTest, DifferentNamesOrSeedsDiffer) {
  Rng a(7, "task"), b(7, "agent"), c(8, "task");
  const uint64_t x = a.NextU64();
  EXPECT_NE(x, b.NextU64());
  EXPECT_NE(x, c.NextU64());
}

TEST(RngTest, StateRestoreContinuesTheStream) {
  Rng a(3);
  for (int i = 0; i < 10; ++i) a.Normal();
  Rng b(99);
  b.set_state(a.state());
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a.Normal(), b.Normal());
}

TEST(RngTest, UniformAndNormalMoments) {
  Rng rng(1);
  const int n = 200000;
  double su = 0, sn = 0, sn2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u;
    const double z = rng.Normal();
    sn += z;
    sn2 += z * z;
  }
  EXPECT_NEAR(su / n, 0.5, 0.005);
  EXPECT_NEAR(sn / n, 0.0, 0.01);
  EXPECT_NEAR(sn2 / n, 1.0, 0.01);
}

TEST(RngTest, FillNormalHasUnitVariance) {
  Rng rng(2);
  std::vector<float> v(100001);
  rng.FillNormal(v.data(), static_cast<int>(v.size()));
  double s2 = 0;
  for (float x : v) s2 += x * x;
  EXPECT_NEAR(s2 / v.size(), 1.0, 0.015);
}

TEST(RngTest, BelowIsInRangeAndCoversIt) {
  Rng rng(4);
  std::vector<int> counts(7, 0);
  for (int i = 0; i < 70000; ++i) {
    const uint64_t k = rng.Below(7);
    ASSERT_LT(k, 7u);
    ++counts[k];
  }
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);
}

}  // namespace
}  // namespace aprl
