#include "aprl/train/update_benchmark.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>

#include "aprl/agent/agent.h"
#include "aprl/agent/replay_buffer.h"
#include "aprl/core/line_process.h"
#include "aprl/core/random.h"
#include "aprl/limits/hinge_penalty.h"
#include "aprl/train/update_flops.h"

namespace aprl {
namespace {

// The agent, a replay buffer of random transitions and the penalty the twin uses (σ 10, A 0.5).
class UpdateWorkload {
 public:
  UpdateWorkload(int obs_dim, int action_dim, const AgentSettings& settings)
      : agent_(MakeAgent(obs_dim, action_dim, settings, 0)),
        buffer_(10000, obs_dim, action_dim, 0),
        penalty_(10.0f, 0.5f) {
    Rng rng(0, "bench_data");
    std::vector<float> obs(obs_dim), action(action_dim), next(obs_dim);
    for (int i = 0; i < buffer_.capacity(); ++i) {
      for (float& x : obs) x = static_cast<float>(rng.Normal());
      for (float& x : action) x = static_cast<float>(rng.Uniform(-1, 1));
      for (float& x : next) x = static_cast<float>(rng.Normal());
      buffer_.Insert(obs.data(), action.data(), static_cast<float>(rng.Normal()),
                     rng.Uniform() < 0.02 ? 0.f : 1.f, next.data());
    }
    const int b = agent_->batch_size();
    buffer_.Sample(b, &slice_);
    next_action_ = Eigen::MatrixXf::Random(action_dim, b) * 0.9f;
    next_log_prob_ = Eigen::RowVectorXf::Random(b);
  }

  // Sampling from the buffer included, as in the twin and in training.
  void EnvStep() {
    buffer_.Sample(agent_->samples_per_update(), &batch_);
    agent_->Update(batch_, &penalty_);
  }

  Agent& agent() { return *agent_; }

  void CriticUpdate() {
    const CriticTargetInputs target{slice_.next_observation, next_action_, next_log_prob_,
                                    slice_.reward,           slice_.mask,  0.1f};
    agent_->CriticUpdate(slice_.observation, slice_.action, target);
  }

 private:
  std::unique_ptr<Agent> agent_;
  ReplayBuffer buffer_;
  HingePenalty penalty_;
  TransitionBatch batch_, slice_;
  Eigen::MatrixXf next_action_;
  Eigen::RowVectorXf next_log_prob_;
};

template <typename F>
std::vector<double> Time(int repetitions, F&& f) {
  std::vector<double> ms;
  for (int i = 0; i < repetitions; ++i) {
    const auto start = std::chrono::steady_clock::now();
    f();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  return ms;
}

// The twin's replies are JSON lines; the first is {"ready": true, ...}.
std::vector<double> TwinTimes(LineProcess& twin, const std::string& command, const std::string& key,
                              int count) {
  twin.WriteLine(command + " " + std::to_string(count));
  const nlohmann::json reply = nlohmann::json::parse(twin.ReadLine());
  return reply.at(key).get<std::vector<double>>();
}

}  // namespace

TimingSummary Summarize(std::vector<double> ms) {
  TimingSummary s;
  if (ms.empty()) return s;
  std::sort(ms.begin(), ms.end());
  auto quantile = [&ms](double q) { return ms[static_cast<size_t>(q * (ms.size() - 1) + 0.5)]; };
  const size_t n = ms.size();
  s.median_ms = n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
  s.p10_ms = quantile(0.1);
  s.p90_ms = quantile(0.9);
  s.min_ms = ms.front();
  s.max_ms = ms.back();
  s.samples = static_cast<int>(n);
  return s;
}

namespace {

LearnerBenchmark RunLearner(const AgentSettings& agent, const UpdateBenchmarkSettings& settings,
                            const std::function<void(const std::string&)>& progress) {
  LearnerBenchmark result;
  result.algorithm = agent.algorithm;
  result.env_step_gflop = EnvStepFlops(settings.obs_dim, settings.action_dim, agent) * 1e-9;
  result.critic_update_gflop = CriticUpdateFlops(settings.obs_dim, settings.action_dim, agent) * 1e-9;

  std::vector<std::unique_ptr<UpdateWorkload>> workloads;
  for (int threads : settings.threads) {
    AgentSettings s = agent;
    s.threads = threads;
    workloads.push_back(std::make_unique<UpdateWorkload>(settings.obs_dim, settings.action_dim, s));
    for (int i = 0; i < settings.warmup; ++i) workloads.back()->EnvStep();
  }
  std::unique_ptr<LineProcess> twin;
  if (settings.torch) {
    const std::filesystem::path script = settings.torch_folder / (agent.algorithm + "_torch.py");
    try {
      twin = std::make_unique<LineProcess>(
          std::vector<std::string>{settings.python, script.string(), "--serve"});
      const nlohmann::json ready = nlohmann::json::parse(twin->ReadLine());
      result.torch_version = ready.value("torch_version", "");
      result.torch_threads = ready.value("threads", 0);
    } catch (const std::exception& e) {
      result.torch_error = "the PyTorch twin " + script.string() + " did not start: " + e.what();
      twin.reset();
    }
  }

  const int per_round = std::max(1, settings.repetitions / settings.rounds);
  // A timed sample of an environment step is the mean over the steps that hold one actor step (CrossQ's
  // policy delay: three at utd 1, as its twin times them).
  const int steps = workloads.front()->agent().updates_per_actor_step();
  std::vector<std::vector<double>> env(workloads.size()), critic(workloads.size());
  std::vector<double> torch_env, torch_critic;
  for (int round = 0; round < settings.rounds; ++round) {
    for (size_t w = 0; w < workloads.size(); ++w) {
      for (double t : Time(per_round, [&] {
             for (int i = 0; i < steps; ++i) workloads[w]->EnvStep();
           }))
        env[w].push_back(t / steps);
      for (double t : Time(per_round, [&] { workloads[w]->CriticUpdate(); })) critic[w].push_back(t);
    }
    if (twin) {
      for (double t : TwinTimes(*twin, "env_step", "env_step_ms", per_round)) torch_env.push_back(t);
      for (double t : TwinTimes(*twin, "critic_update", "critic_update_ms", per_round))
        torch_critic.push_back(t);
    }
    progress(agent.algorithm + ": round " + std::to_string(round + 1) + "/" +
             std::to_string(settings.rounds) + " done");
  }

  double best = 1e300;
  for (size_t w = 0; w < workloads.size(); ++w) {
    result.ours.push_back({settings.threads[w], Summarize(env[w]), Summarize(critic[w])});
    if (result.ours.back().env_step.median_ms < best) {
      best = result.ours.back().env_step.median_ms;
      result.best_threads = settings.threads[w];
    }
  }
  if (twin) {
    result.torch_env_step = Summarize(torch_env);
    result.torch_critic_update = Summarize(torch_critic);
  }
  return result;
}

}  // namespace

UpdateBenchmarkResult RunUpdateBenchmark(const AgentSettings& agent, const UpdateBenchmarkSettings& settings,
                                         const std::function<void(const std::string&)>& progress) {
  UpdateBenchmarkResult result;
  for (const std::string& algorithm : settings.algorithms) {
    AgentSettings learner = agent;
    learner.algorithm = algorithm;
    result.learners.push_back(RunLearner(learner, settings, progress));
  }
  return result;
}

}  // namespace aprl
