#include "aprl/core/fma_peak.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace aprl {
namespace {

TEST(FmaPeakTest, MeasuresAPositiveRateWithThisBuildsVectorWidth) {
  const FmaPeak peak = MeasureFmaPeak(2, 0.02, 2);
  EXPECT_EQ(peak.threads, 2);
#if defined(__AVX512F__)
  EXPECT_EQ(peak.vector_floats, 16);
#elif defined(__FMA__)
  EXPECT_EQ(peak.vector_floats, 8);
#else
  EXPECT_EQ(peak.vector_floats, 1);
#endif
  EXPECT_TRUE(std::isfinite(peak.gflops));
  EXPECT_GT(peak.gflops, 0.0);
}

// vdpbf16ps does twice an FMA's work per lane; without AVX512_BF16 there is no BF16 peak to quote.
TEST(FmaPeakTest, Bf16PeakWhereTheBuildHasIt) {
  const FmaPeak peak = MeasureBf16Peak(1, 0.02, 2);
  EXPECT_EQ(peak.threads, 1);
#if defined(__AVX512BF16__)
  EXPECT_EQ(peak.vector_floats, 16);
  EXPECT_GT(peak.gflops, 0.0);
#else
  EXPECT_EQ(peak.vector_floats, 0);
  EXPECT_EQ(peak.gflops, 0.0);
#endif
  EXPECT_THROW(MeasureBf16Peak(0), std::invalid_argument);
}

TEST(FmaPeakTest, RefusesNoThreadsNoTimeOrNoRepetitions) {
  EXPECT_THROW(MeasureFmaPeak(0), std::invalid_argument);
  EXPECT_THROW(MeasureFmaPeak(1, 0.0), std::invalid_argument);
  EXPECT_THROW(MeasureFmaPeak(1, 0.1, 0), std::invalid_argument);
}

}  // namespace
}  // namespace aprl
