#include "aprl/agent/sac_agent.h"

namespace aprl {

SacAgent::SacAgent(int obs_dim, int action_dim, const AgentSettings& settings, const LearnerSettings& learner,
                   const ActorSpec& actor, uint64_t seed)
    : settings_(settings),
      learner_(learner),
      obs_dim_(obs_dim),
      action_dim_(action_dim),
      init_rng_(seed, "init"),
      actor_rng_(seed, "actor"),
      explore_rng_(seed, "explore"),
      actor_(obs_dim, action_dim, actor),
      dynamics_(obs_dim, action_dim, settings),
      temperature_(static_cast<float>(settings.init_temperature), static_cast<float>(settings.target_entropy),
                   static_cast<float>(learner.temperature_lr), static_cast<float>(learner.adam_beta1)) {}

Eigen::VectorXf SacAgent::SampleAction(const Eigen::VectorXf& observation) {
  return actor_.SampleAction(observation, explore_rng_, act_workspace_, act_sample_);
}

Eigen::VectorXf SacAgent::DeterministicAction(const Eigen::VectorXf& observation) {
  return actor_.DeterministicAction(observation, act_workspace_).col(0);
}

void SacAgent::DrawPolicyNoise(const ConstMatrixRef& obs) {
  noise_.resize(action_dim_, obs.cols());
  actor_rng_.FillNormal(noise_.data(), static_cast<int>(noise_.size()));
}

float SacAgent::FitActorToPenalty(const ConstMatrixRef& observation, const ActionPenalty& penalty) {
  DrawPolicyNoise(observation);
  // No value yet: Q ≡ 0, so the loss is the entropy term and the penalty.
  const ActionValueGradient no_value = [](const ConstMatrixRef&, const ConstMatrixRef& action, float,
                                          Eigen::RowVectorXf& q, Eigen::MatrixXf& d_action) {
    q.setZero(action.cols());
    d_action.setZero(action.rows(), action.cols());
  };
  UpdateInfo info;
  actor_loss_.Gradients(actor_, NormMode::kTraining, observation, noise_, temperature_.value(), no_value,
                        &penalty, info);
  actor_.Step(actor_loss_.workspace());
  return info.penalty;
}

void SacAgent::UpdateActorAndTemperature(NormMode mode, const ConstMatrixRef& obs,
                                         const ActionValueGradient& critics, const ActionPenalty* penalty,
                                         UpdateInfo& info) {
  DrawPolicyNoise(obs);
  actor_loss_.Gradients(actor_, mode, obs, noise_, temperature_.value(), critics, penalty, info);
  actor_.Step(actor_loss_.workspace());
  // The entropy is that of the pre-update actor's samples, as in the released code.
  info.temperature_loss = temperature_.Update(info.entropy);
  info.temperature = temperature_.value();
  ++info.actor_steps;
}

AgentLayout SacAgent::SharedLayout(const std::string& algorithm, std::vector<AgentLayout::Network> critics,
                                   const std::vector<Adam*>& critic_optimizers) {
  AgentLayout layout;
  ParameterList actor = actor_.network().parameters();
  const ParameterList& statistics = actor_.network().statistics();
  actor.insert(actor.end(), statistics.begin(), statistics.end());
  layout.networks.push_back({"actor", actor});
  for (auto& network : critics) layout.networks.push_back(std::move(network));
  layout.networks.push_back({"dynamics", dynamics_.network().parameters()});
  layout.networks.push_back({"temperature", {&temperature_.log_alpha()}});
  layout.optimizers.push_back(&actor_.optimizer());
  layout.optimizers.insert(layout.optimizers.end(), critic_optimizers.begin(), critic_optimizers.end());
  layout.optimizers.push_back(&dynamics_.optimizer());
  layout.optimizers.push_back(&temperature_.optimizer());
  layout.generators = {{"init", &init_rng_}, {"actor", &actor_rng_}, {"explore", &explore_rng_}};
  layout.shapes = {{"algorithm", algorithm},
                   {"actor_hidden", Widths(learner_.actor_hidden)},
                   {"critic_hidden", Widths(learner_.critic_hidden)},
                   {"dynamics_hidden", Widths(settings_.dynamics_hidden)},
                   {"num_critics", std::to_string(settings_.num_critics)}};
  return layout;
}

}  // namespace aprl
