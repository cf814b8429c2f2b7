// `aprl report`'s numbers and files from synthetic run folders whose statistics are known by construction.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <functional>
#include <sstream>

#include "aprl/core/error.h"
#include "aprl/eval/report_data.h"
#include "aprl/eval/report_document.h"
#include "aprl/eval/report_writer.h"
#include "aprl/train/run_folder.h"

namespace aprl {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::string Read(const fs::path& path) {
  std::stringstream text;
  text << std::ifstream(path, std::ios::binary).rdbuf();
  return text.str();
}

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// A run of 10 logged rows (steps 1000..10000) with forward velocity v(k) for row k = 1..10.
void MakeRun(const fs::path& dir, const std::string& preset, const std::function<double(int)>& velocity,
             int falls, double wall_seconds, int rows = 10) {
  CreateRunFolder(dir, LoadConfig(ResolveDataPath("configs/" + preset + ".toml"), {}), false);
  std::ofstream csv(dir / kMetricsFile);
  csv << "step,falls,forward_velocity,episode_return,wall_s\n";
  for (int k = 1; k <= rows; ++k) {
    csv << 1000 * k << "," << falls * k / 10 << "," << velocity(k) << ","
        << (k % 2 ? "nan" : std::to_string(10 * k)) << "," << wall_seconds * k / 10 << "\n";
  }
  AddToSummary(dir, "steps", 10000);
  AddToSummary(dir, "falls", falls);
  AddToSummary(dir, "wall_seconds", wall_seconds);
}

nlohmann::json Evaluation(double velocity, double finish) {
  return {{"forward_velocity_mps", {{"mean", velocity}, {"std", 0.01}}},
          {"finish_time_s", {{"mean", finish}, {"std", 0.1}}}};
}

// aprl (2 seeds) and no_reg (2 seeds) for the comparisons, non_adaptive (1 seed) for the ablations, and two
// fine-tuning runs of aprl on the ramp.
fs::path SyntheticRuns() {
  // one folder per process: ctest runs each test of this file in its own process, in parallel
  const fs::path root = fs::path(::testing::TempDir()) / ("report_runs_" + std::to_string(getpid()));
  fs::remove_all(root);
  for (int s = 0; s < 2; ++s) {
    const fs::path aprl = root / ("aprl_s" + std::to_string(s));
    // reaches 0.3 m/s at row 4 (seed 0: 0.35) and row 3 (seed 1: 0.31); final rows 9, 10
    MakeRun(
        aprl, "aprl", [s](int k) { return 0.1 * k + 0.06 * s - 0.05; }, 10 + 3 * s, 600 + 60 * s);
    nlohmann::json eval = Evaluation(0.7 + 0.1 * s, 5);
    eval["straight_fraction"] = {{"mean", 0.9 - 0.1 * s}, {"std", 0.0}};
    eval["drifts"] = {{"mean", 1.0 + 2 * s}, {"std", 0.0}};
    AddToSummary(aprl, "eval", eval);
    // seed 1 delivers its checkpoint of step 9000 (eval.select_policy), seed 0 its last step's
    AddToSummary(aprl, "selection", {{"policy_step", 10000 - 1000 * s}});
    WriteEvalResult(aprl, "ramp", Evaluation(0.5 - 0.1 * s, 8 + 2 * s));
    MakeRun(
        root / ("no_reg_s" + std::to_string(s)), "no_reg", [](int) { return 0.2; }, 50 + 10 * s, 900);
    const fs::path ft = root / "ft" / ("aprl_s" + std::to_string(s) + "_ft_ramp");
    MakeRun(
        ft, "aprl", [](int) { return 1.0; }, 99, 99);
    WriteEvalResult(ft, "ramp_before", Evaluation(0.9, 1));  // the training run's own evaluation wins
    WriteEvalResult(ft, "ramp", Evaluation(0.6 - 0.1 * s, 7 + 2 * s));
  }
  MakeRun(
      root / "non_adaptive_s0", "non_adaptive", [](int k) { return 0.1 * k; }, 30, 300);
  return root;
}

class ReportTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = new fs::path(SyntheticRuns());
    data_ = new ReportData(BuildReport(FindRuns({*root_}), ReportSettings{}));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete data_;
    delete root_;
  }
  static fs::path* root_;
  static ReportData* data_;
};
fs::path* ReportTest::root_ = nullptr;
ReportData* ReportTest::data_ = nullptr;

TEST_F(ReportTest, MethodTableMatchesTheSyntheticRuns) {
  ASSERT_EQ(data_->methods.size(), 3u);
  const MethodRow& aprl = data_->methods[0];
  EXPECT_EQ(aprl.method, "aprl");
  EXPECT_EQ(aprl.runs, 2);  // the fine-tuning runs are not training runs
  EXPECT_EQ(aprl.steps, 10000);
  EXPECT_NEAR(aprl.final_velocity.mean, 0.93, 1e-9);  // seeds: (0.85 + 0.95) / 2, (0.91 + 1.01) / 2
  EXPECT_NEAR(aprl.final_velocity.se, 0.03, 1e-9);
  EXPECT_NEAR(aprl.falls.mean, 11.5, 1e-9);
  EXPECT_NEAR(aprl.falls.se, 1.5, 1e-9);
  EXPECT_NEAR(aprl.steps_to_target.mean, 3500, 1e-9);
  EXPECT_NEAR(aprl.steps_to_target.se, 500, 1e-9);
  EXPECT_EQ(aprl.reached, 2);
  EXPECT_NEAR(aprl.wall_minutes.mean, 10.5, 1e-9);
  EXPECT_NEAR(aprl.eval_velocity.mean, 0.75, 1e-9);
  EXPECT_NEAR(aprl.eval_straight.mean, 0.85, 1e-9);
  EXPECT_NEAR(aprl.eval_drifts.mean, 2.0, 1e-9);
  EXPECT_EQ(aprl.earlier_policies, 1);
  EXPECT_EQ(data_->runs[1].policy_step, 9000);
  EXPECT_EQ(data_->runs[2].policy_step, 10000);     // no_reg without a choice: its last step
  EXPECT_EQ(data_->methods[1].eval_straight.n, 0);  // evaluations from before the key: no value
  EXPECT_EQ(data_->methods[1].method, "no_reg");    // the paper's order, not the alphabet
  EXPECT_EQ(data_->methods[1].reached, 0);
  EXPECT_NEAR(data_->methods[1].falls.mean, 55, 1e-9);
  EXPECT_EQ(data_->methods[2].method, "non_adaptive");
  EXPECT_EQ(data_->methods[2].runs, 1);
  EXPECT_EQ(data_->methods[2].final_velocity.se, 0);
}

TEST_F(ReportTest, CurvesAreMeanAndStandardErrorPerStep) {
  const Curve* velocity = nullptr;
  const Curve* ret = nullptr;
  for (const Curve& c : data_->curves) {
    if (c.method == "aprl" && c.metric == "forward_velocity") velocity = &c;
    if (c.method == "aprl" && c.metric == "episode_return") ret = &c;
  }
  ASSERT_TRUE(velocity && ret);
  ASSERT_EQ(velocity->steps.size(), 10u);
  EXPECT_EQ(velocity->steps[2], 3000);
  EXPECT_NEAR(velocity->values[2].mean, 0.28, 1e-9);  // (0.25 + 0.31) / 2
  EXPECT_NEAR(velocity->values[2].se, 0.03, 1e-9);
  EXPECT_EQ(ret->steps.size(), 5u);  // rows without a finished episode (nan) are left out
  EXPECT_EQ(ret->steps[0], 2000);
}

TEST_F(ReportTest, ScenarioTableTakesBeforeFromTrainingAndAfterFromFinetuning) {
  ASSERT_EQ(data_->scenarios.size(), 1u);
  const ScenarioCell& ramp = data_->scenarios[0];
  EXPECT_EQ(ramp.method, "aprl");
  EXPECT_EQ(ramp.scenario, "ramp");
  EXPECT_NEAR(ramp.before_velocity.mean, 0.45, 1e-9);
  EXPECT_NEAR(ramp.before_velocity.se, 0.05, 1e-9);
  EXPECT_NEAR(ramp.after_velocity.mean, 0.55, 1e-9);
  EXPECT_NEAR(ramp.before_finish.mean, 9, 1e-9);
  EXPECT_NEAR(ramp.after_finish.mean, 8, 1e-9);
  EXPECT_EQ(ramp.after_velocity.n, 2);
}

TEST_F(ReportTest, ConfigDifferencesNameTheMethodsKeys) {
  ASSERT_TRUE(data_->config_differences.count("limits.mode"));
  EXPECT_EQ(data_->config_differences.at("limits.mode").at("no_reg"), "'none'");
  EXPECT_EQ(data_->config_differences.at("limits.adaptive").at("non_adaptive"), "false");
  EXPECT_FALSE(data_->config_differences.count("droq.utd"));  // the same in all three
}

TEST_F(ReportTest, WritesFiguresWithOneSeriesPerMethodAndTheTables) {
  const fs::path out = *root_ / "report";
  WriteReport(*data_, ReportSettings{}, out, PlotSettings{});
  const std::string md = Read(out / "report.md");
  EXPECT_THAT(
      md,
      HasSubstr("| aprl | 2 | 10000 | 0.930 ± 0.030 | 0.750 ± 0.050 | 1 | 85 ± 5 | 2.0 ± 1.0 | 11.5 ± 1.5 | "
                "3500 ± 500 (2/2) | 10.5 ± 0.5 |"));
  EXPECT_THAT(
      md, HasSubstr(
              "| no_reg | 2 | 10000 | 0.200 ± 0.000 | - | 0 | - | - | 55.0 ± 5.0 | - (0/2) | 15.0 ± 0.0 |"));
  EXPECT_THAT(md, HasSubstr("| aprl | 1 | 10000 | 0.960 | 0.800 | 9000 | 13 |"));  // its policy's step
  EXPECT_THAT(md,
              HasSubstr("| aprl | ramp | 0.450 ± 0.050 | 0.550 ± 0.050 | 9.00 ± 1.00 | 8.00 ± 1.00 | 2 |"));
  EXPECT_THAT(md, HasSubstr("![Comparisons"));

  const std::string comparisons = Read(out / "comparisons.svg"), ablations = Read(out / "ablations.svg");
  for (const std::string metric : {"falls", "forward_velocity", "episode_return"}) {
    EXPECT_EQ(Count(comparisons, "id=\"series-" + metric + "-aprl\""), 1) << metric;
    EXPECT_EQ(Count(comparisons, "id=\"series-" + metric + "-no_reg\""), 1) << metric;
    EXPECT_EQ(Count(comparisons, "-non_adaptive\""), 0);
    EXPECT_EQ(Count(ablations, "id=\"series-" + metric + "-aprl\""), 1) << metric;
    EXPECT_EQ(Count(ablations, "id=\"series-" + metric + "-non_adaptive\""), 1) << metric;
  }
  EXPECT_EQ(Count(comparisons, "id=\"series-"), 6);
  EXPECT_EQ(Read(out / "comparisons.png").substr(1, 3), "PNG");
  EXPECT_EQ(Read(out / "ablations.png").substr(1, 3), "PNG");

  const std::string html = Read(out / "report.html");
  EXPECT_EQ(Count(html, "src=\"data:image/png;base64,iVBORw0KGgo"), 2);
  EXPECT_THAT(html, HasSubstr("<td>3500 ± 500 (2/2)</td>"));
  EXPECT_THAT(Read(out / kCurvesFile), HasSubstr("aprl,forward_velocity,3000,0.28"));
}

TEST(ReportCurveTest, EndsAtTheShortestRunsLastStep) {
  const fs::path root = fs::path(::testing::TempDir()) / ("report_curve_" + std::to_string(getpid()));
  fs::remove_all(root);
  MakeRun(
      root / "aprl_s0", "aprl", [](int k) { return 0.1 * k; }, 10, 100);
  MakeRun(
      root / "aprl_s1", "aprl", [](int k) { return 0.1 * k; }, 10, 100, 6);  // a run still going
  const ReportData data = BuildReport(FindRuns({root}), ReportSettings{});
  ASSERT_FALSE(data.curves.empty());
  EXPECT_EQ(data.curves[0].steps.back(), 6000);
  EXPECT_EQ(data.curves[0].values.back().n, 2);
  EXPECT_EQ(data.methods[0].steps, 6000);
  fs::remove_all(root);
}

TEST(ReportCurveTest, ADamagedRowInTheMiddleIsSkippedAndNamedButACrashedLastRowIsNot) {
  const fs::path root = fs::path(::testing::TempDir()) / ("report_damaged_" + std::to_string(getpid()));
  fs::remove_all(root);
  MakeRun(
      root / "aprl_s0", "aprl", [](int k) { return 0.1 * k; }, 10, 100);
  const fs::path csv = root / "aprl_s0" / kMetricsFile;
  std::string text = Read(csv);
  const size_t third_row = text.find("\n3000,");
  text.erase(text.find(',', third_row + 7), text.find('\n', third_row + 1) - text.find(',', third_row + 7));
  std::ofstream(csv, std::ios::binary) << text << "11000,1";  // and a last row cut short by a crash
  const ReportData data = BuildReport(FindRuns({root}), ReportSettings{});
  ASSERT_EQ(data.warnings.size(), 1u);
  EXPECT_EQ(data.warnings[0], csv.string() + " line 4: 2 cells where the header has 5; the row was skipped");
  EXPECT_EQ(data.curves[0].steps.size(), 9u);
  fs::remove_all(root);
}

TEST(ReportFiguresTest, AblationsOnlyWithAnAblatedMethod) {
  const auto groups = FigureGroups({"aprl", "restricted", "custom"});
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_EQ(groups[0].second, (std::vector<std::string>{"aprl", "restricted", "custom"}));
  EXPECT_EQ(FigureGroups({"aprl", "hard_constraint"}).size(), 2u);
}

TEST(ReportFilterTest, MethodsOptionSelectsAndOrders) {
  ReportSettings settings;
  settings.methods = {"no_reg", "aprl"};
  const ReportData data = BuildReport(FindRuns({SyntheticRuns()}), settings);
  ASSERT_EQ(data.methods.size(), 2u);
  EXPECT_EQ(data.methods[0].method, "no_reg");
  settings.methods = {"nothing"};
  EXPECT_THROW(BuildReport(FindRuns({SyntheticRuns()}), settings), InputError);
}

TEST(Base64Test, Rfc4648Vectors) {
  EXPECT_EQ(Base64(""), "");
  EXPECT_EQ(Base64("f"), "Zg==");
  EXPECT_EQ(Base64("fo"), "Zm8=");
  EXPECT_EQ(Base64("foo"), "Zm9v");
  EXPECT_EQ(Base64("foob"), "Zm9vYg==");
  EXPECT_EQ(Base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(Base64("foobar"), "Zm9vYmFy");
}

}  // namespace
}  // namespace aprl
