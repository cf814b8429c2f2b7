#include "aprl/agent/crossq_agent.h"

#include <stdexcept>

namespace aprl {

CrossqAgent::CrossqAgent(int obs_dim, int action_dim, const AgentSettings& settings, uint64_t seed)
    : SacAgent(obs_dim, action_dim, settings, settings.crossq.common, CrossqActorSpec(settings), seed),
      critics_(obs_dim, action_dim, settings) {
  Reinitialize();
}

void CrossqAgent::Reinitialize() {
  actor_.Reinitialize(init_rng_);
  critics_.Reinitialize(init_rng_);
  dynamics_.Reinitialize(init_rng_);
  temperature_.Reinitialize();
}

UpdateInfo CrossqAgent::Update(const TransitionBatch& batch, const ActionPenalty* penalty) {
  const int b = batch_size(), slices = utd();
  if (batch.size() != b * slices) {
    throw std::invalid_argument("CrossqAgent::Update needs utd × batch_size = " + std::to_string(b * slices) +
                                " transitions, got " + std::to_string(batch.size()));
  }
  UpdateInfo info;
  const int last = (slices - 1) * b;
  for (int k = 0; k < slices; ++k) {
    const auto next_observation = batch.next_observation.middleCols(k * b, b);
    next_sample_.noise.resize(action_dim_, b);
    actor_rng_.FillNormal(next_sample_.noise.data(), static_cast<int>(next_sample_.noise.size()));
    // The dynamics step is independent of the critics and the actor: it fills the other thread's time
    // while a' is drawn for the first slice.
#pragma omp parallel for num_threads(settings_.threads) schedule(static, 1)
    for (int task = 0; task < 2; ++task) {
      if (task == 0) {
        actor_.Sample(next_observation, next_workspace_, next_sample_);
      } else if (k == 0) {
        info.dynamics_loss =
            dynamics_.Update(batch.observation.middleCols(last, b), batch.action.middleCols(last, b),
                             batch.next_observation.middleCols(last, b));
      }
    }
    const CriticTargetInputs target{next_observation,
                                    next_sample_.action,
                                    next_sample_.log_prob,
                                    batch.reward.segment(k * b, b),
                                    batch.mask.segment(k * b, b),
                                    temperature_.value()};
    info.critic_loss +=
        critics_.Update(batch.observation.middleCols(k * b, b), batch.action.middleCols(k * b, b), target);
    if (++critic_steps_ % settings_.crossq.policy_delay == 0) {
      // The actor normalises with its batch's statistics; the critics, frozen, with their running ones.
      UpdateActorAndTemperature(
          NormMode::kTraining, batch.observation.middleCols(k * b, b),
          [this](const ConstMatrixRef& o, const ConstMatrixRef& a, float scale, Eigen::RowVectorXf& q,
                 Eigen::MatrixXf& d_action) {
            critics_.MeanValueAndActionGradient(o, a, scale, q, d_action);
          },
          penalty, info);
    }
  }
  info.critic_loss /= static_cast<float>(slices);
  info.q_mean = critics_.last_q_mean();
  info.critic_gradient_norm = critics_.last_gradient_norm();
  info.temperature = temperature_.value();
  return info;
}

AgentLayout CrossqAgent::Layout() {
  ParameterList critics;
  std::vector<Adam*> optimizers;
  for (int k = 0; k < critics_.size(); ++k) {
    const ParameterList &p = critics_.critic(k).parameters(), &s = critics_.critic(k).statistics();
    critics.insert(critics.end(), p.begin(), p.end());
    critics.insert(critics.end(), s.begin(), s.end());
    optimizers.push_back(&critics_.optimizer(k));
  }
  AgentLayout layout = SharedLayout("crossq", {{"critics", critics}}, optimizers);
  layout.shapes["actor_batch_renorm"] = settings_.crossq.actor_batch_renorm ? "true" : "false";
  layout.counters.push_back(
      {"critic_steps", [this] { return critic_steps_; }, [this](int64_t steps) { critic_steps_ = steps; }});
  // Every layer of a network counts the same statistics updates; one count per network restores them all.
  auto renorm_steps = [&layout](const std::string& name, Mlp& network) {
    if (network.renorms().empty()) return;
    layout.counters.push_back({"renorm_steps/" + name,
                               [&network] { return network.renorms().front().steps(); },
                               [&network](int64_t steps) {
                                 for (BatchRenorm& r : network.renorms()) r.set_steps(steps);
                               }});
  };
  renorm_steps("actor", actor_.network());
  for (int k = 0; k < critics_.size(); ++k) renorm_steps("critic" + std::to_string(k), critics_.critic(k));
  return layout;
}

}  // namespace aprl
