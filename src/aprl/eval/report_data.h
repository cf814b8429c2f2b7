// The numbers of `aprl report`, gathered from run folders: per-method learning curves (mean and standard
// error across seeds), the per-method and per-run tables, the scenario table of evaluations before and after
// fine-tuning, and the config keys in which the methods differ.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "aprl/eval/limits_stats.h"

namespace aprl {

struct ReportSettings {
  double velocity_target = 0.3;  // m/s of "steps to first reach"
  double final_fraction = 0.1;   // final velocity: mean training velocity over this last share of the steps
  std::vector<std::string> methods;  // only these methods (in this order); empty: every method found
};

// A run folder and who it is: from the sweep.json that lists it, else from its name <method>_s<seed>[_...].
struct ReportRun {
  std::filesystem::path dir;
  std::string method;
  int seed = 0;
  bool finetune = false;  // an `aprl finetune` run (it holds eval/<scenario>_before.json)
};

struct MeanSe {
  double mean = 0;
  double se = 0;  // sample standard deviation / sqrt(n); 0 for one value
  int n = 0;
};
MeanSe MeanAndStandardError(const std::vector<double>& values);

// One training run's row.
struct RunStats {
  ReportRun run;
  int64_t steps = 0;
  double final_velocity = 0;  // m/s
  int64_t falls = 0;
  std::optional<int64_t> steps_to_target;  // first logged step with forward velocity ≥ the target
  double wall_seconds = 0;
  std::optional<double> eval_velocity;  // summary.json's end-of-run evaluation, m/s
  std::optional<double> eval_straight;  // its world-x progress over body-frame distance (newer runs)
  std::optional<double> eval_drifts;    // its lateral put-backs per episode (newer runs)
  // The step of the evaluated (delivered) policy: `steps` unless eval.select_policy chose an earlier one.
  int64_t policy_step = 0;
};

struct MethodRow {
  std::string method;
  int64_t steps = 0;  // the shortest run's
  MeanSe final_velocity, falls, steps_to_target, wall_minutes, eval_velocity, eval_straight, eval_drifts;
  int runs = 0;
  int reached = 0;  // runs that reached the velocity target
  // Runs that deliver a policy of an earlier step than their last (eval.select_policy).
  int earlier_policies = 0;
};

// One metric of one method against environment steps; at each step, the runs logged there.
struct Curve {
  std::string method;
  std::string metric;  // a metrics.csv column: falls, forward_velocity, episode_return
  std::vector<int64_t> steps;
  std::vector<MeanSe> values;
};

// Evaluation velocity and finish time of one method in one scenario, across seeds.
struct ScenarioCell {
  std::string method, scenario;
  MeanSe before_velocity, after_velocity, before_finish, after_finish;  // n = 0: no such evaluation
};

// The soft limit's trace of one training run (runs with limits.csv only).
struct RunLimits {
  ReportRun run;
  LimitsStatsSettings settings;  // from the run's config
  LimitsStats stats{};
};

struct ReportData {
  std::vector<RunStats> runs;  // training runs, by method then seed
  std::vector<RunLimits> limits;
  std::vector<MethodRow> methods;
  std::vector<Curve> curves;
  std::vector<ScenarioCell> scenarios;
  // config key → value per method, for the keys whose values differ between methods
  std::map<std::string, std::map<std::string, std::string>> config_differences;
  std::map<std::string, std::filesystem::path> method_config;  // a config.toml of each method
  std::vector<std::string> warnings;  // what was skipped on the way (damaged metrics rows), file and line
};

inline const std::vector<std::string> kCurveMetrics = {"falls", "forward_velocity", "episode_return"};

// Every run folder (one holding config.toml) under each root, at any depth.
std::vector<ReportRun> FindRuns(const std::vector<std::filesystem::path>& roots);
// The report's numbers; InputError naming the file for an unreadable run, or when no run matches.
ReportData BuildReport(const std::vector<ReportRun>& runs, const ReportSettings& settings);

}  // namespace aprl
