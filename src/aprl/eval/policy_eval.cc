#include "aprl/eval/policy_eval.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

#include "aprl/core/fault_injection.h"
#include "aprl/eval/eval_environment.h"

namespace aprl {
namespace {

MeanStd Stats(const std::vector<EpisodeEval>& episodes,
              const std::function<double(const EpisodeEval&)>& value) {
  MeanStd s;
  const double n = static_cast<double>(episodes.size());
  if (episodes.empty()) return s;
  for (const EpisodeEval& e : episodes) s.mean += value(e) / n;
  if (episodes.size() < 2) return s;
  double squares = 0;
  for (const EpisodeEval& e : episodes) squares += (value(e) - s.mean) * (value(e) - s.mean);
  s.std = std::sqrt(squares / (n - 1));
  return s;
}

EpisodeEval RunEpisode(const Config& config, Agent& agent, uint64_t seed) {
  const EvalSettings& settings = config.eval;
  EvalEnvironment env(config, seed);
  MujocoGo1& robot = env.robot;
  const double dt = config.robot.control_dt;
  const int64_t window = std::llround(settings.seconds / dt);
  const int64_t cap = std::max<int64_t>(window, std::llround(settings.max_seconds / dt));

  EpisodeEval e;
  double velocity_sum = 0;
  Eigen::VectorXf observation = env.task.Reset();
  const double start_x = robot.trunk_position().x();
  int64_t step = 0;
  while (step < cap && (step < window || (settings.report_finish_time && !e.finished))) {
    const StepResult result = env.Step(agent, observation);
    ++step;
    if (step <= window) velocity_sum += result.diagnostics.forward_velocity;
    const Eigen::Vector3d trunk = robot.trunk_position();
    if (!e.finished && trunk.x() >= settings.path_length) {
      e.finished = true;
      e.finish_time_s = static_cast<double>(step) * dt;
    }
    if (step == window) {
      e.progress_m = trunk.x() - start_x;
      e.body_distance_m = velocity_sum * dt;
    }
    const bool unstable = !robot.TakeWarnings().empty();
    const bool drifted = std::abs(trunk.y()) > settings.max_lateral_drift;
    if (result.terminated || drifted || unstable) {
      e.falls += result.terminated ? 1 : 0;
      e.sim_warnings += unstable ? 1 : 0;
      e.drifts += (drifted && !result.terminated && !unstable) ? 1 : 0;
      robot.set_start_position(trunk.x(), 0.0);
      observation = env.task.Reset();
    } else {
      observation = result.observation;
    }
  }
  if (!e.finished) e.finish_time_s = static_cast<double>(cap) * dt;
  e.forward_velocity_mps = window > 0 ? velocity_sum / static_cast<double>(window) : 0;
  e.seconds = static_cast<double>(step) * dt;
  return e;
}

nlohmann::json ToJson(const MeanStd& s) { return {{"mean", s.mean}, {"std", s.std}}; }

}  // namespace

double EpisodeEval::straight_fraction() const {
  return body_distance_m > 0 ? progress_m / body_distance_m : std::numeric_limits<double>::quiet_NaN();
}

MeanStd PolicyEval::forward_velocity() const {
  return Stats(episodes, [](const EpisodeEval& e) { return e.forward_velocity_mps; });
}
MeanStd PolicyEval::finish_time() const {
  return Stats(episodes, [](const EpisodeEval& e) { return e.finish_time_s; });
}
MeanStd PolicyEval::falls() const {
  return Stats(episodes, [](const EpisodeEval& e) { return static_cast<double>(e.falls); });
}
MeanStd PolicyEval::drifts() const {
  return Stats(episodes, [](const EpisodeEval& e) { return static_cast<double>(e.drifts); });
}
MeanStd PolicyEval::straight_fraction() const {
  return Stats(episodes, [](const EpisodeEval& e) { return e.straight_fraction(); });
}

PolicyEval EvaluatePolicy(const Config& config, Agent& agent, const std::string& scenario) {
  PolicyEval eval;
  eval.scenario = scenario;
  eval.settings = config.eval;
  for (int k = 0; k < config.eval.episodes; ++k) {
    FaultPoint("eval:" + std::to_string(k));  // the crash tests' death during an evaluation
    eval.episodes.push_back(RunEpisode(config, agent, static_cast<uint64_t>(config.eval.seed) + k));
  }
  return eval;
}

nlohmann::json ToJson(const PolicyEval& eval) {
  const EvalSettings& s = eval.settings;
  const bool finish = s.report_finish_time;
  nlohmann::json episodes = nlohmann::json::array();
  for (const EpisodeEval& e : eval.episodes) {
    episodes.push_back({{"forward_velocity_mps", e.forward_velocity_mps},
                        {"finished", finish ? nlohmann::json(e.finished) : nlohmann::json()},
                        {"finish_time_s", finish ? nlohmann::json(e.finish_time_s) : nlohmann::json()},
                        {"progress_m", e.progress_m},
                        {"body_distance_m", e.body_distance_m},
                        {"straight_fraction", e.straight_fraction()},  // NaN is written as null
                        {"falls", e.falls},
                        {"drifts", e.drifts},
                        {"sim_warnings", e.sim_warnings},
                        {"seconds", e.seconds}});
  }
  return {{"scenario", eval.scenario},
          {"settings",
           {{"episodes", s.episodes},
            {"seconds", s.seconds},
            {"path_length_m", s.path_length},
            {"max_seconds", s.max_seconds},
            {"max_lateral_drift_m", s.max_lateral_drift},
            {"seed", s.seed}}},
          {"episodes", episodes},
          {"forward_velocity_mps", ToJson(eval.forward_velocity())},
          {"finish_time_s", finish ? ToJson(eval.finish_time()) : nlohmann::json()},
          {"falls", ToJson(eval.falls())},
          {"drifts", ToJson(eval.drifts())},
          {"straight_fraction", ToJson(eval.straight_fraction())}};
}

std::string Table(const PolicyEval& eval) {
  const bool finish = eval.settings.report_finish_time;
  std::string out = "scenario " + eval.scenario + "\n";
  char line[160];
  std::snprintf(line, sizeof(line), "%-8s %14s %14s %8s %8s %10s %10s\n", "episode", "velocity m/s",
                finish ? "finish time s" : "", "falls", "drifts", "progress m", "along +x");
  out += line;
  for (size_t k = 0; k < eval.episodes.size(); ++k) {
    const EpisodeEval& e = eval.episodes[k];
    char time[32] = "";
    if (finish) std::snprintf(time, sizeof(time), "%.2f%s", e.finish_time_s, e.finished ? "" : " (cap)");
    std::snprintf(line, sizeof(line), "%-8zu %14.3f %14s %8lld %8lld %10.2f %9.0f%%\n", k,
                  e.forward_velocity_mps, time, static_cast<long long>(e.falls),
                  static_cast<long long>(e.drifts), e.progress_m, 100 * e.straight_fraction());
    out += line;
  }
  return out + "mean ± std: " + Summary(eval) + "\n";
}

std::string Summary(const PolicyEval& eval) {
  const MeanStd v = eval.forward_velocity(), t = eval.finish_time(), f = eval.falls();
  char text[200];
  std::snprintf(text, sizeof(text), "velocity %.3f ± %.3f m/s", v.mean, v.std);
  std::string out = text;
  if (eval.settings.report_finish_time) {
    std::snprintf(text, sizeof(text), ", finish time %.2f ± %.2f s (%.0f m)", t.mean, t.std,
                  eval.settings.path_length);
    out += text;
  }
  std::snprintf(text, sizeof(text), ", falls %.2f ± %.2f, %.0f %% of the distance along +x, %.1f put-backs",
                f.mean, f.std, 100 * eval.straight_fraction().mean, eval.drifts().mean);
  out += text;
  std::snprintf(text, sizeof(text), " over %zu episodes", eval.episodes.size());
  return out + text;
}

}  // namespace aprl
