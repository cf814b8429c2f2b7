#include "aprl/eval/report_data.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <regex>
#include <set>
#include <sstream>

#include "aprl/core/error.h"
#include "aprl/train/config.h"
#include "aprl/train/metrics_table.h"
#include "aprl/train/run_folder.h"
#include "aprl/train/sweep.h"

namespace aprl {
namespace {

// The paper's order: APRL, its comparisons, then its ablations; other methods follow by name.
const std::vector<std::string> kPaperOrder = {"aprl",         "aprl_paper",    "restricted",
                                              "no_reg",       "safety_critic", "hard_constraint",
                                              "non_adaptive", "reward_reg",    "reference"};
// Keys that differ between runs without making a different method.
const std::set<std::string> kRunKeys = {"run.seed", "agent.threads"};
constexpr char kBeforeSuffix[] = "_before";

bool IsFinetune(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir / kEvalFolder)) return false;
  for (const auto& entry : std::filesystem::directory_iterator(dir / kEvalFolder)) {
    if (entry.path().stem().string().ends_with(kBeforeSuffix)) return true;
  }
  return false;
}

ReportRun Identify(const std::filesystem::path& dir) {
  ReportRun run{dir, dir.filename().string(), 0, IsFinetune(dir)};
  if (std::filesystem::exists(dir.parent_path() / kSweepFile)) {
    const Sweep sweep = Sweep::Open(dir.parent_path());
    for (const SweepRun& listed : sweep.runs()) {
      if (listed.name() == dir.filename().string()) {
        run.method = listed.method;
        run.seed = listed.seed;
        return run;
      }
    }
  }
  std::smatch match;
  const std::string name = dir.filename().string();
  if (std::regex_match(name, match, std::regex(R"((.+?)_s(\d+)(_.*)?)"))) {
    run.method = match[1];
    run.seed = std::stoi(match[2]);
  }
  return run;
}

int OrderOf(const std::string& method, const std::vector<std::string>& order) {
  const auto it = std::find(order.begin(), order.end(), method);
  return it == order.end() ? static_cast<int>(order.size()) : static_cast<int>(it - order.begin());
}

std::vector<double> Finite(const std::vector<double>& values) {
  std::vector<double> finite;
  for (double v : values) {
    if (std::isfinite(v)) finite.push_back(v);
  }
  return finite;
}

// The mean forward velocity of an evaluation: {"forward_velocity_mps": {"mean": v}}, or a single-episode
// {"mean_forward_velocity_mps": v} of runs from before the evaluation protocol.
double EvalVelocity(const nlohmann::json& eval, const std::filesystem::path& file) {
  try {
    if (eval.contains("forward_velocity_mps")) return eval["forward_velocity_mps"]["mean"].get<double>();
    if (eval.contains("mean_forward_velocity_mps")) return eval["mean_forward_velocity_mps"].get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string() + ": unexpected evaluation layout (" + e.what() + ")");
  }
  throw InputError(file.string() + ": the evaluation has no forward_velocity_mps.mean");
}

// eval[key]["mean"] when the evaluation has it as a number (older runs lack the newer keys).
std::optional<double> EvalMean(const nlohmann::json& eval, const char* key) {
  if (!eval.contains(key) || !eval[key].is_object() || !eval[key].contains("mean")) return std::nullopt;
  const nlohmann::json& mean = eval[key]["mean"];
  return mean.is_number() ? std::optional<double>(mean.get<double>()) : std::nullopt;
}

// A training run with its metrics.csv, read once for its row and its curves.
struct TrainingRun {
  ReportRun run;
  MetricsTable metrics;
};

RunStats ReadRunStats(const TrainingRun& training, const ReportSettings& settings) {
  const ReportRun& run = training.run;
  const MetricsTable& metrics = training.metrics;
  const std::vector<double> steps = metrics.Column("step"), velocity = metrics.Column("forward_velocity");
  RunStats stats;
  stats.run = run;
  stats.steps = static_cast<int64_t>(metrics.Last("step").value_or(0));
  std::vector<double> final_rows;
  for (size_t i = 0; i < steps.size(); ++i) {
    if (steps[i] >= stats.steps * (1 - settings.final_fraction)) final_rows.push_back(velocity[i]);
    if (!stats.steps_to_target && velocity[i] >= settings.velocity_target) stats.steps_to_target = steps[i];
  }
  stats.final_velocity = MeanAndStandardError(Finite(final_rows)).mean;
  stats.falls = static_cast<int64_t>(metrics.Last("falls").value_or(0));
  stats.wall_seconds = metrics.Last("wall_s").value_or(0);
  stats.policy_step = stats.steps;
  if (const auto summary = ReadJsonFile(run.dir / kSummaryFile)) {
    stats.falls = summary->value("falls", stats.falls);
    stats.wall_seconds = summary->value("wall_seconds", stats.wall_seconds);
    if (summary->contains("eval")) {
      const nlohmann::json& eval = (*summary)["eval"];
      stats.eval_velocity = EvalVelocity(eval, run.dir / kSummaryFile);
      stats.eval_straight = EvalMean(eval, "straight_fraction");
      stats.eval_drifts = EvalMean(eval, "drifts");
    }
    if (summary->contains("selection"))
      stats.policy_step = (*summary)["selection"].value("policy_step", stats.policy_step);
  }
  return stats;
}

MethodRow Aggregate(const std::string& method, const std::vector<RunStats>& runs) {
  MethodRow row;
  row.method = method;
  std::vector<double> velocity, falls, to_target, wall, eval, straight, drifts;
  for (const auto& r : runs) {
    if (r.run.method != method) continue;
    row.steps = row.runs == 0 ? r.steps : std::min(row.steps, r.steps);
    ++row.runs;
    velocity.push_back(r.final_velocity);
    falls.push_back(static_cast<double>(r.falls));
    wall.push_back(r.wall_seconds / 60);
    if (r.steps_to_target) to_target.push_back(static_cast<double>(*r.steps_to_target));
    if (r.eval_velocity) eval.push_back(*r.eval_velocity);
    if (r.eval_straight) straight.push_back(*r.eval_straight);
    if (r.eval_drifts) drifts.push_back(*r.eval_drifts);
    if (r.policy_step < r.steps) ++row.earlier_policies;
  }
  row.reached = static_cast<int>(to_target.size());
  row.final_velocity = MeanAndStandardError(velocity);
  row.falls = MeanAndStandardError(falls);
  row.steps_to_target = MeanAndStandardError(to_target);
  row.wall_minutes = MeanAndStandardError(wall);
  row.eval_velocity = MeanAndStandardError(eval);
  row.eval_straight = MeanAndStandardError(straight);
  row.eval_drifts = MeanAndStandardError(drifts);
  return row;
}

// Up to the shortest run's last step, so that the mean never jumps where a seed's curve ends.
Curve MethodCurve(const std::string& method, const std::string& metric,
                  const std::vector<TrainingRun>& runs) {
  std::map<int64_t, std::vector<double>> at_step;
  double shortest = std::numeric_limits<double>::infinity();
  for (const auto& [run, metrics] : runs) {
    if (run.method != method) continue;
    if (!metrics.Has(metric)) continue;
    const std::vector<double> steps = metrics.Column("step"), values = metrics.Column(metric);
    shortest = std::min(shortest, steps.empty() ? 0.0 : steps.back());
    for (size_t i = 0; i < steps.size(); ++i) {
      if (std::isfinite(values[i])) at_step[static_cast<int64_t>(steps[i])].push_back(values[i]);
    }
  }
  Curve curve{method, metric, {}, {}};
  for (const auto& [step, values] : at_step) {
    if (step > shortest) break;
    curve.steps.push_back(step);
    curve.values.push_back(MeanAndStandardError(values));
  }
  return curve;
}

struct Evaluation {
  std::optional<double> velocity, finish;
  std::filesystem::file_time_type written;
};

Evaluation ReadEvaluation(const std::filesystem::path& path) {
  Evaluation e;
  const auto j = ReadJsonFile(path);
  if (!j || !j->is_object()) throw InputError("cannot read evaluation " + path.string());
  e.velocity = EvalVelocity(*j, path);
  const nlohmann::json finish = j->value("finish_time_s", nlohmann::json());  // null where not reported
  if (finish.is_object() && finish["mean"].is_number()) e.finish = finish["mean"].get<double>();
  e.written = std::filesystem::last_write_time(path);
  return e;
}

// Keeps the newest of two fine-tuning results of the same run and scenario (a repeated experiment).
void KeepNewest(std::map<int, Evaluation>& by_seed, int seed, const Evaluation& e) {
  const auto it = by_seed.find(seed);
  if (it == by_seed.end() || it->second.written < e.written) by_seed[seed] = e;
}

// (method, scenario) → seed → evaluation; the training run's own evaluation is the "before" one when both
// exist.
using SeedEvaluations = std::map<std::pair<std::string, std::string>, std::map<int, Evaluation>>;

void CollectEvaluations(const ReportRun& run, SeedEvaluations& before, SeedEvaluations& after) {
  if (!std::filesystem::is_directory(run.dir / kEvalFolder)) return;
  for (const auto& entry : std::filesystem::directory_iterator(run.dir / kEvalFolder)) {
    if (entry.path().extension() != ".json") continue;
    std::string scenario = entry.path().stem().string();
    const bool is_before = scenario.ends_with(kBeforeSuffix);
    if (is_before) scenario.resize(scenario.size() - std::string(kBeforeSuffix).size());
    const Evaluation e = ReadEvaluation(entry.path());
    if (run.finetune && !is_before) {
      KeepNewest(after[{run.method, scenario}], run.seed, e);
    } else if (!run.finetune) {
      before[{run.method, scenario}][run.seed] = e;
    } else {
      before[{run.method, scenario}].emplace(run.seed, e);  // keeps a training run's own result
    }
  }
}

void Summarise(const std::map<int, Evaluation>& by_seed, MeanSe& velocity, MeanSe& finish) {
  std::vector<double> v, f;
  for (const auto& [seed, e] : by_seed) {
    if (e.velocity) v.push_back(*e.velocity);
    if (e.finish) f.push_back(*e.finish);
  }
  velocity = MeanAndStandardError(v);
  finish = MeanAndStandardError(f);
}

std::vector<ScenarioCell> ScenarioTable(const std::vector<ReportRun>& runs) {
  SeedEvaluations before, after;
  // training runs first, so that their evaluations take precedence over a fine-tuning run's "before"
  for (const auto& run : runs) {
    if (!run.finetune) CollectEvaluations(run, before, after);
  }
  for (const auto& run : runs) {
    if (run.finetune) CollectEvaluations(run, before, after);
  }
  std::set<std::pair<std::string, std::string>> keys;
  for (const auto& [key, unused] : before) keys.insert(key);
  for (const auto& [key, unused] : after) keys.insert(key);
  std::vector<ScenarioCell> cells;
  for (const auto& key : keys) {
    ScenarioCell cell;
    cell.method = key.first;
    cell.scenario = key.second;
    if (before.count(key)) Summarise(before[key], cell.before_velocity, cell.before_finish);
    if (after.count(key)) Summarise(after[key], cell.after_velocity, cell.after_finish);
    cells.push_back(cell);
  }
  return cells;
}

void Flatten(const toml::table& table, const std::string& prefix, std::map<std::string, std::string>& out) {
  for (const auto& [key, node] : table) {
    const std::string path = prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    if (const toml::table* sub = node.as_table()) {
      Flatten(*sub, path, out);
    } else {
      std::ostringstream text;
      node.visit([&text](const auto& value) { text << value; });
      out[path] = text.str();
    }
  }
}

void CompareConfigs(const std::vector<std::string>& methods, ReportData& data) {
  std::map<std::string, std::map<std::string, std::string>> values;  // method → key → value
  std::set<std::string> keys;
  for (const auto& method : methods) {
    // the resolved config, so keys that a run from an older version lacks show their defaults
    const std::filesystem::path dir = data.method_config.at(method).parent_path();
    Flatten(toml::parse(ConfigToToml(LoadRunConfig(dir))), "", values[method]);
    for (const auto& [key, value] : values[method]) keys.insert(key);
  }
  for (const auto& key : keys) {
    if (kRunKeys.count(key)) continue;
    std::set<std::string> distinct;
    for (const auto& method : methods) distinct.insert(values[method][key]);
    if (distinct.size() < 2) continue;
    for (const auto& method : methods) data.config_differences[key][method] = values[method][key];
  }
}

RunLimits ReadRunLimits(const ReportRun& run) {
  const Config config = LoadRunConfig(run.dir);
  RunLimits limits{.run = run,
                   .settings = {.from_step = config.train.start_training + config.limits.surprise_start,
                                .threshold = config.limits.shrink_threshold}};
  limits.stats = ReadLimitsStats(run.dir / kLimitsFile, limits.settings);
  return limits;
}

}  // namespace

MeanSe MeanAndStandardError(const std::vector<double>& values) {
  MeanSe m;
  m.n = static_cast<int>(values.size());
  if (m.n == 0) return m;
  for (double v : values) m.mean += v;
  m.mean /= m.n;
  if (m.n < 2) return m;
  double squares = 0;
  for (double v : values) squares += (v - m.mean) * (v - m.mean);
  m.se = std::sqrt(squares / (m.n - 1)) / std::sqrt(static_cast<double>(m.n));
  return m;
}

std::vector<ReportRun> FindRuns(const std::vector<std::filesystem::path>& roots) {
  std::vector<ReportRun> runs;
  for (const auto& root : roots) {
    if (!std::filesystem::is_directory(root))
      throw InputError("--runs " + root.string() + " is not a folder");
    if (std::filesystem::exists(root / kRunConfigFile)) {
      runs.push_back(Identify(root));
      continue;
    }
    auto options = std::filesystem::directory_options::follow_directory_symlink;
    for (auto it = std::filesystem::recursive_directory_iterator(root, options);
         it != std::filesystem::recursive_directory_iterator(); ++it) {
      if (!it->is_directory() || !std::filesystem::exists(it->path() / kRunConfigFile)) continue;
      runs.push_back(Identify(it->path()));
      it.disable_recursion_pending();  // checkpoints/ and final/ are not runs
    }
  }
  return runs;
}

ReportData BuildReport(const std::vector<ReportRun>& found, const ReportSettings& settings) {
  std::vector<ReportRun> runs;
  for (const auto& run : found) {
    const bool wanted = settings.methods.empty() ||
                        OrderOf(run.method, settings.methods) < static_cast<int>(settings.methods.size());
    if (wanted && std::filesystem::exists(run.dir / kMetricsFile)) runs.push_back(run);
  }
  if (runs.empty()) throw InputError("no run folder with metrics.csv matches; check --runs and --methods");
  const std::vector<std::string>& order = settings.methods.empty() ? kPaperOrder : settings.methods;
  std::sort(runs.begin(), runs.end(), [&order](const ReportRun& a, const ReportRun& b) {
    return std::tuple(OrderOf(a.method, order), a.method, a.seed, a.dir) <
           std::tuple(OrderOf(b.method, order), b.method, b.seed, b.dir);
  });
  ReportData data;
  std::vector<std::string> methods;
  std::vector<TrainingRun> training;
  for (const auto& run : runs) {
    if (run.finetune) continue;
    training.push_back({run, MetricsTable::Read(run.dir / kMetricsFile)});
    const std::vector<std::string>& skipped = training.back().metrics.skipped();
    data.warnings.insert(data.warnings.end(), skipped.begin(), skipped.end());
    data.runs.push_back(ReadRunStats(training.back(), settings));
    if (std::filesystem::exists(run.dir / kLimitsFile)) data.limits.push_back(ReadRunLimits(run));
    if (std::find(methods.begin(), methods.end(), run.method) == methods.end()) {
      methods.push_back(run.method);
      data.method_config[run.method] = run.dir / kRunConfigFile;
    }
  }
  for (const auto& method : methods) {
    data.methods.push_back(Aggregate(method, data.runs));
    for (const auto& metric : kCurveMetrics) data.curves.push_back(MethodCurve(method, metric, training));
  }
  data.scenarios = ScenarioTable(runs);
  CompareConfigs(methods, data);
  return data;
}

}  // namespace aprl
