#include "aprl/agent/droq_agent.h"

#include <omp.h>

#include <stdexcept>

namespace aprl {

DroqAgent::DroqAgent(int obs_dim, int action_dim, const AgentSettings& settings, uint64_t seed)
    : SacAgent(obs_dim, action_dim, settings, settings.droq.common, DroqActorSpec(settings), seed),
      critics_(obs_dim, action_dim, settings, seed),
      next_samples_(settings.droq.common.utd),
      slice_workspaces_(settings.threads) {
  Reinitialize();
  // Any thread may sample any slice, so every per-thread workspace is sized now, not on first use inside
  // an update (which would allocate whenever the schedule first gives a thread a slice).
  const Eigen::MatrixXf zeros = Eigen::MatrixXf::Zero(obs_dim, batch_size());
  TanhGaussianSample sample;
  sample.noise = Eigen::MatrixXf::Zero(action_dim, batch_size());
  for (MlpWorkspace& ws : slice_workspaces_) actor_.Sample(zeros, ws, sample);
}

void DroqAgent::Reinitialize() {
  actor_.Reinitialize(init_rng_);
  critics_.Reinitialize(init_rng_);
  dynamics_.Reinitialize(init_rng_);
  temperature_.Reinitialize();
}

float DroqAgent::SampleNextActionsAndUpdateDynamics(const TransitionBatch& batch) {
  // The actor does not change during the critic steps, so a' ~ π(s') for all slices is drawn up front:
  // noise serially (one stream, independent of the thread count), the forward passes in parallel. The
  // dynamics step is independent of both and shares the work. The schedule is static so that a task
  // always runs on the same thread: a oneDNN primitive belongs to the thread that built it, and a
  // dynamic schedule that moved the dynamics step to the other thread built its primitives again there,
  // in the middle of training (caught by the allocation test on a loaded machine).
  const int b = batch_size(), slices = utd(), last = (slices - 1) * b;
  for (auto& s : next_samples_) {
    s.noise.resize(action_dim_, b);
    actor_rng_.FillNormal(s.noise.data(), static_cast<int>(s.noise.size()));
  }
  float dynamics_loss = 0;
#pragma omp parallel for num_threads(settings_.threads) schedule(static, 1)
  for (int task = 0; task <= slices; ++task) {
    if (task == 0) {
      dynamics_loss =
          dynamics_.Update(batch.observation.middleCols(last, b), batch.action.middleCols(last, b),
                           batch.next_observation.middleCols(last, b));
    } else {
      const int k = task - 1;
      actor_.Sample(batch.next_observation.middleCols(k * b, b), slice_workspaces_[omp_get_thread_num()],
                    next_samples_[k]);
    }
  }
  return dynamics_loss;
}

UpdateInfo DroqAgent::Update(const TransitionBatch& batch, const ActionPenalty* penalty) {
  const int b = batch_size(), slices = utd();
  if (batch.size() != b * slices) {
    throw std::invalid_argument("DroqAgent::Update needs utd × batch_size = " + std::to_string(b * slices) +
                                " transitions, got " + std::to_string(batch.size()));
  }
  UpdateInfo info;
  info.dynamics_loss = SampleNextActionsAndUpdateDynamics(batch);
  const float alpha = temperature_.value();
  for (int k = 0; k < slices; ++k) {
    const CriticTargetInputs target{batch.next_observation.middleCols(k * b, b),
                                    next_samples_[k].action,
                                    next_samples_[k].log_prob,
                                    batch.reward.segment(k * b, b),
                                    batch.mask.segment(k * b, b),
                                    alpha};
    info.critic_loss +=
        critics_.Update(batch.observation.middleCols(k * b, b), batch.action.middleCols(k * b, b), target);
  }
  info.critic_loss /= static_cast<float>(slices);
  info.q_mean = critics_.last_q_mean();
  info.critic_gradient_norm = critics_.last_gradient_norm();

  UpdateActorAndTemperature(NormMode::kEval, batch.observation.middleCols((slices - 1) * b, b), Critics(),
                            penalty, info);
  return info;
}

ActionValueGradient DroqAgent::Critics() {
  return [this](const ConstMatrixRef& o, const ConstMatrixRef& a, float scale, Eigen::RowVectorXf& q,
                Eigen::MatrixXf& d_action) { critics_.MeanValueAndActionGradient(o, a, scale, q, d_action); };
}

float DroqAgent::ActorGradients(const ConstMatrixRef& obs, const Eigen::MatrixXf& noise,
                                const ActionPenalty* penalty, UpdateInfo& info) {
  return actor_loss_.Gradients(actor_, NormMode::kEval, obs, noise, temperature_.value(), Critics(), penalty,
                               info);
}

AgentLayout DroqAgent::Layout() {
  ParameterList critics, targets;
  std::vector<Adam*> optimizers;
  for (int k = 0; k < critics_.size(); ++k) {
    const ParameterList& c = critics_.critic(k).parameters();
    const ParameterList& t = critics_.target(k).parameters();
    critics.insert(critics.end(), c.begin(), c.end());
    targets.insert(targets.end(), t.begin(), t.end());
    optimizers.push_back(&critics_.optimizer(k));
  }
  AgentLayout layout = SharedLayout("droq", {{"critics", critics}, {"target_critics", targets}}, optimizers);
  for (int k = 0; k < critics_.size(); ++k)
    layout.generators.emplace_back("critic_dropout" + std::to_string(k), &critics_.dropout_rng(k));
  return layout;
}

}  // namespace aprl
