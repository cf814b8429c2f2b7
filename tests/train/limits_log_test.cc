#include "aprl/train/limits_log.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "aprl/train/run_folder.h"
#include "aprl/train/trainer.h"
#include "testing/fresh_dir.h"
#include "testing/small_run.h"

namespace aprl {
namespace {

// The rows of a CSV as numbers, header dropped.
std::vector<std::vector<double>> Rows(const std::filesystem::path& path) {
  std::vector<std::vector<double>> rows;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) row.push_back(std::stod(field));
    rows.push_back(row);
  }
  return rows;
}

SoftLimitEvent Shrunk(bool shrunk) { return {.shrunk = shrunk}; }

TEST(LimitsLogTest, ShrinksCountTheStepsSinceThePreviousOneAcrossAResume) {
  const auto dir = FreshDir("limits_log");
  std::filesystem::create_directories(dir);
  {
    LimitsLog log(dir);
    log.Record({.step = 1, .surprise = 0.2, .signal = 0, .soft_limit = 0.35, .limit_after = 0.36}, Shrunk(false));
    log.Record({.step = 2,
                .surprise = 2.0,
                .signal = 2.0,
                .fell = true,
                .soft_limit = 0.36,
                .limit_after = 0.324,
                .threshold = 1.5},
               Shrunk(true));
    log.Record({.step = 3, .surprise = 0.1, .signal = 0.1, .soft_limit = 0.33, .limit_after = 0.33}, Shrunk(false));
    log.Record({.step = 7, .surprise = 1.9, .signal = 1.9, .soft_limit = 0.34, .limit_after = 0.306},
               Shrunk(true));
  }
  // A resume from a checkpoint at step 5 forgets the shrink of step 7 and counts from step 2.
  LimitsLog::TruncateAfter(dir, 5);
  {
    LimitsLog log(dir);
    log.Record({.step = 9, .surprise = 3.0, .signal = 3.0, .soft_limit = 0.35, .limit_after = 0.315},
               Shrunk(true));
  }
  const auto steps = Rows(dir / kLimitsFile);
  ASSERT_EQ(steps.size(), 4u);  // steps 1, 2, 3 and 9
  EXPECT_EQ(steps[1], (std::vector<double>{2, 2.0, 2.0, 1.5, 1, 0.36, 1}));
  const auto shrinks = Rows(dir / kShrinksFile);
  ASSERT_EQ(shrinks.size(), 2u);
  EXPECT_EQ(shrinks[0], (std::vector<double>{2, 2.0, 2.0, 1, 0.36, 0.324, 2}));
  EXPECT_EQ(shrinks[1], (std::vector<double>{9, 3.0, 3.0, 0, 0.35, 0.315, 7}));
}

TEST(LimitsLogTest, ATrainingRunLogsEveryStepAndEveryShrinkWithTheRuleItApplied) {
  Config config = SmallRun(300);
  config.limits.surprise_start = 0;
  config.limits.shrink_threshold = 0.5;
  config.limits.shrink_cooldown = 0;  // Algorithm 1 as written: every surprising step shrinks
  const auto dir = FreshDir("limits_run");
  CreateRunFolder(dir, config, false);
  std::atomic<bool> stop{false};
  Trainer trainer(config, dir, [](const std::string&) {}, false);
  ASSERT_TRUE(trainer.Run(stop));

  const auto steps = Rows(dir / kLimitsFile);
  ASSERT_EQ(steps.size(), 300u);
  int falls = 0, shrunk = 0;
  for (size_t k = 0; k < steps.size(); ++k) {
    const auto& row = steps[k];
    EXPECT_EQ(row[0], static_cast<double>(k + 1));
    // Surprise counts only from start_training on; the rule shrinks exactly when the signal reaches Δ_M.
    if (row[0] <= config.train.start_training) {
      EXPECT_EQ(row[2], 0.0) << row[0];
    }
    EXPECT_EQ(row[3], config.limits.shrink_threshold);
    EXPECT_EQ(row[6] == 1, row[2] >= config.limits.shrink_threshold) << row[0];
    falls += row[4] == 1;
    shrunk += row[6] == 1;
  }
  const auto shrinks = Rows(dir / kShrinksFile);
  ASSERT_EQ(static_cast<int>(shrinks.size()), shrunk);
  ASSERT_GT(shrunk, 2);
  const nlohmann::json summary = ReadJsonFile(dir / kSummaryFile).value();
  EXPECT_EQ(summary.at("shrinks").get<int>(), shrunk);
  EXPECT_EQ(summary.at("falls").get<int>(), falls);
  double previous = 0;
  for (const auto& row : shrinks) {
    EXPECT_NEAR(row[5], config.limits.shrink_factor * row[4], 1e-12);  // growth restarts from 0.9·A
    EXPECT_EQ(row[6], row[0] - previous);
    previous = row[0];
  }
}

TEST(LimitsLogTest, MethodsWithoutTheSoftLimitLogTheSurpriseButNoLimit) {
  Config config = SmallRun(150);
  config.limits.mode = "none";
  const auto dir = FreshDir("limits_none");
  CreateRunFolder(dir, config, false);
  std::atomic<bool> stop{false};
  Trainer trainer(config, dir, [](const std::string&) {}, false);
  ASSERT_TRUE(trainer.Run(stop));
  const auto steps = Rows(dir / kLimitsFile);
  ASSERT_EQ(steps.size(), 150u);
  EXPECT_TRUE(std::isnan(steps.back()[5]));
  EXPECT_GT(steps.back()[1], 0.0);  // the model's error is still measured
  EXPECT_EQ(steps.back()[2], 0.0);
  EXPECT_TRUE(Rows(dir / kShrinksFile).empty());
}

}  // namespace
}  // namespace aprl
