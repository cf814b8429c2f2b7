#include "aprl/agent/crossq_agent.h"

#include <stdexcept>

namespace aprl {

CrossqAgent::CrossqAgent(int obs_dim, int action_dim, const AgentSettings& settings, uint64_t seed)
    : settings_(settings),
      obs_dim_(obs_dim),
      action_dim_(action_dim),
      init_rng_(seed, "init"),
      actor_rng_(seed, "actor"),
      explore_rng_(seed, "explore"),
      actor_(obs_dim, action_dim, CrossqActorSpec(settings.crossq)),
      critics_(obs_dim, action_dim, settings),
      dynamics_(obs_dim, action_dim, settings),
      temperature_(static_cast<float>(settings.init_temperature), static_cast<float>(settings.target_entropy),
                   static_cast<float>(settings.crossq.common.temperature_lr),
                   static_cast<float>(settings.crossq.common.adam_beta1)) {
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
    if (++critic_steps_ % settings_.crossq.policy_delay == 0)
      UpdateActorAndTemperature(batch.observation.middleCols(k * b, b), penalty, info);
  }
  info.critic_loss /= static_cast<float>(slices);
  info.q_mean = critics_.last_q_mean();
  info.critic_gradient_norm = critics_.last_gradient_norm();
  info.temperature = temperature_.value();
  return info;
}

void CrossqAgent::UpdateActorAndTemperature(const ConstMatrixRef& obs, const ActionPenalty* penalty,
                                            UpdateInfo& info) {
  noise_.resize(action_dim_, obs.cols());
  actor_rng_.FillNormal(noise_.data(), static_cast<int>(noise_.size()));
  // The actor normalises with its batch's statistics; the critics, frozen, with their running ones.
  actor_loss_.Gradients(
      actor_, NormMode::kTraining, obs, noise_, temperature_.value(),
      [this](const ConstMatrixRef& o, const ConstMatrixRef& a, float scale, Eigen::RowVectorXf& q,
             Eigen::MatrixXf& d_action) { critics_.MeanValueAndActionGradient(o, a, scale, q, d_action); },
      penalty, info);
  actor_.Step(actor_loss_.workspace());
  info.temperature_loss = temperature_.Update(info.entropy);
  ++info.actor_steps;
}

Eigen::VectorXf CrossqAgent::SampleAction(const Eigen::VectorXf& observation) {
  return actor_.SampleAction(observation, explore_rng_, act_workspace_, act_sample_);
}

Eigen::VectorXf CrossqAgent::DeterministicAction(const Eigen::VectorXf& observation) {
  return actor_.DeterministicAction(observation, act_workspace_).col(0);
}

AgentLayout CrossqAgent::Layout() {
  AgentLayout layout;
  ParameterList critics;
  auto add = [](ParameterList& to, const ParameterList& from) {
    to.insert(to.end(), from.begin(), from.end());
  };
  ParameterList actor = actor_.network().parameters();
  add(actor, actor_.network().statistics());
  layout.optimizers.push_back(&actor_.optimizer());
  for (int k = 0; k < critics_.size(); ++k) {
    add(critics, critics_.critic(k).parameters());
    add(critics, critics_.critic(k).statistics());
    layout.optimizers.push_back(&critics_.optimizer(k));
  }
  layout.networks = {{"actor", actor},
                     {"critics", critics},
                     {"dynamics", dynamics_.network().parameters()},
                     {"temperature", {&temperature_.log_alpha()}}};
  layout.optimizers.push_back(&dynamics_.optimizer());
  layout.optimizers.push_back(&temperature_.optimizer());
  layout.generators = {{"init", &init_rng_}, {"actor", &actor_rng_}, {"explore", &explore_rng_}};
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
  const CrossqSettings& s = settings_.crossq;
  layout.shapes = {{"algorithm", "crossq"},
                   {"actor_hidden", Widths(s.common.actor_hidden)},
                   {"critic_hidden", Widths(s.common.critic_hidden)},
                   {"dynamics_hidden", Widths(settings_.dynamics_hidden)},
                   {"num_critics", std::to_string(settings_.num_critics)},
                   {"actor_batch_renorm", s.actor_batch_renorm ? "true" : "false"}};
  return layout;
}

}  // namespace aprl
