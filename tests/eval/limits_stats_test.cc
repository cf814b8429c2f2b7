#include "aprl/eval/limits_stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "aprl/core/error.h"
#include "aprl/eval/report_data.h"
#include "aprl/train/config.h"
#include "aprl/train/run_folder.h"
#include "testing/fresh_dir.h"

namespace aprl {
namespace {

// Eight steps: 1-2 before the surprise counts, a shrink two steps before the fall of step 6 and one at it.
constexpr char kTrace[] =
    "step,surprise,signal,fell,soft_limit,shrunk\n"
    "1,5.0,0,0,0.35,0\n"
    "2,0.1,0,0,0.35,0\n"
    "3,0.2,0.2,0,0.35,0\n"
    "4,1.5,1.5,0,0.25,1\n"
    "5,0.4,0.4,0,0.25,0\n"
    "6,3.0,3.0,1,0.25,1\n"
    "7,0.3,0.3,0,0.25,0\n"
    "8,0.5,0.5,0,0.4,0\n";

std::filesystem::path WriteTrace(const std::string& name, const std::string& text) {
  const auto dir = FreshDir(name);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / kLimitsFile) << text;
  return dir / kLimitsFile;
}

TEST(LimitsStatsTest, SplitsTheSurpriseIntoCalmStepsStepsBeforeAFallAndFalls) {
  const LimitsStatsSettings settings{.from_step = 2,
                                     .threshold = 1.0,
                                     .before_fall_steps = 2,
                                     .burst_steps = 2,
                                     .limit_edges = {0.0, 0.3, 0.6}};
  const LimitsStats s = ReadLimitsStats(WriteTrace("limits_stats", kTrace), settings);
  EXPECT_EQ(s.steps, 8);
  EXPECT_EQ(s.falls, 1);
  EXPECT_EQ(s.shrinks, 2);
  EXPECT_EQ(s.shrinks_at_falls, 1);
  EXPECT_EQ(s.shrinks_before_falls, 1);
  EXPECT_EQ(s.shrinks_in_bursts, 1);  // step 6, two steps after step 4's
  EXPECT_EQ(s.calm.steps, 3);         // steps 3, 7, 8
  EXPECT_EQ(s.calm.p50, 0.3);
  EXPECT_EQ(s.calm.p99, 0.5);
  EXPECT_EQ(s.calm.above_threshold, 0.0);
  EXPECT_EQ(s.before_fall.steps, 2);  // steps 4, 5
  EXPECT_EQ(s.before_fall.p50, 1.5);
  EXPECT_EQ(s.before_fall.above_threshold, 0.5);
  EXPECT_EQ(s.at_fall.steps, 1);
  EXPECT_EQ(s.at_fall.p90, 3.0);
  EXPECT_EQ(s.at_fall.above_threshold, 1.0);
  ASSERT_EQ(s.limit_bins.size(), 2u);
  EXPECT_EQ(s.limit_bins[0].steps, 4);  // A 0.25 at steps 4-7
  EXPECT_EQ(s.limit_bins[0].falls, 1);
  EXPECT_EQ(s.limit_bins[0].FallsPerThousand(), 250.0);
  EXPECT_EQ(s.limit_bins[1].steps, 4);
  EXPECT_EQ(s.limit_bins[1].FallsPerThousand(), 0.0);
}

TEST(LimitsStatsTest, AMethodWithoutALimitHasNoBinsAndAnEmptySampleIsNaN) {
  const LimitsStats s = ReadLimitsStats(
      WriteTrace("limits_stats_none", "step,surprise,signal,fell,soft_limit,shrunk\n1,0.5,0,0,nan,0\n"), {});
  EXPECT_TRUE(s.limit_bins.empty());
  EXPECT_EQ(s.calm.steps, 1);
  EXPECT_EQ(s.at_fall.steps, 0);
  EXPECT_TRUE(std::isnan(s.at_fall.p50));
}

TEST(LimitsStatsTest, AFileWithoutTheColumnsIsNamed) {
  const auto path = WriteTrace("limits_stats_bad", "step,surprise\n1,0.5\n");
  try {
    ReadLimitsStats(path, {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

TEST(LimitsStatsTest, TheReportReadsEachRunsTraceWithItsOwnThresholdAndStart) {
  const auto dir = FreshDir("limits_report") / "aprl_s3";
  Config config = LoadConfig(ResolveDataPath("configs/aprl.toml"), {});
  config.limits.shrink_threshold = 1.0;
  config.train.start_training = 1;
  config.limits.surprise_start = 1;
  CreateRunFolder(dir, config, false);
  std::ofstream(dir / kMetricsFile) << "step,falls,forward_velocity\n8,1,0.2\n";
  std::ofstream(dir / kLimitsFile) << kTrace;
  const ReportData data = BuildReport(FindRuns({dir}), {});
  ASSERT_EQ(data.limits.size(), 1u);
  EXPECT_EQ(data.limits[0].run.seed, 3);
  EXPECT_EQ(data.limits[0].settings.threshold, 1.0);
  EXPECT_EQ(data.limits[0].settings.from_step, 2);
  EXPECT_EQ(data.limits[0].stats.before_fall.steps, 3);  // steps 3-5: the default window is 5 steps
  EXPECT_EQ(data.limits[0].stats.calm.steps, 2);         // steps 7, 8
}

}  // namespace
}  // namespace aprl
