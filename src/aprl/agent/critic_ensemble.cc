#include "aprl/agent/critic_ensemble.h"

#include <cmath>
#include <numbers>

namespace aprl {
namespace {

MlpSpec CriticSpec(int obs_dim, int action_dim, const AgentSettings& settings) {
  const DroqSettings& s = settings.droq;
  return MlpSpec{.inputs = obs_dim + action_dim,
                 .hidden = s.common.critic_hidden,
                 .outputs = 1,
                 .dropout = static_cast<float>(s.critic_dropout),
                 .layer_norm = s.critic_layer_norm,
                 .matmul = settings.critic_matmul()};
}

}  // namespace

CriticEnsemble::Member::Member(const MlpSpec& spec, int index, const AdamSettings& adam_settings,
                               uint64_t seed)
    : critic(spec, "critic" + std::to_string(index)),
      target(spec, "target_critic" + std::to_string(index)),
      adam(critic.parameters(), adam_settings),
      dropout_rng(seed, "critic_dropout" + std::to_string(index)) {}

CriticEnsemble::CriticEnsemble(int obs_dim, int action_dim, const AgentSettings& settings, uint64_t seed)
    : obs_dim_(obs_dim),
      action_dim_(action_dim),
      threads_(settings.threads),
      discount_(static_cast<float>(settings.discount)),
      tau_(static_cast<float>(settings.droq.tau)),
      grad_clip_(static_cast<float>(settings.droq.critic_grad_clip)) {
  const MlpSpec spec = CriticSpec(obs_dim, action_dim, settings);
  const AdamSettings adam{.learning_rate = static_cast<float>(settings.droq.common.critic_lr),
                          .beta1 = static_cast<float>(settings.droq.common.adam_beta1)};
  for (int k = 0; k < settings.num_critics; ++k) {
    members_.push_back(std::make_unique<Member>(spec, k, adam, seed));
    const ParameterList& p = members_.back()->critic.parameters();
    all_parameters_.insert(all_parameters_.end(), p.begin(), p.end());
  }
}

void CriticEnsemble::Reinitialize(Rng& init_rng) {
  for (auto& m : members_) {
    m->critic.InitOrthogonal(std::numbers::sqrt2_v<float>, init_rng);
    CopyValues(m->critic.parameters(), m->target.parameters());
    m->adam.Reset();
  }
}

void CriticEnsemble::StackInputs(const ConstMatrixRef& observation, const ConstMatrixRef& action,
                                 Eigen::MatrixXf& input) const {
  input.resize(obs_dim_ + action_dim_, observation.cols());
  input.topRows(obs_dim_) = observation;
  input.bottomRows(action_dim_) = action;
}

float CriticEnsemble::Update(const ConstMatrixRef& observation, const ConstMatrixRef& action,
                             const CriticTargetInputs& target) {
  const float loss = Gradients(observation, action, target);
  ApplyGradients();
  return loss;
}

float CriticEnsemble::Gradients(const ConstMatrixRef& observation, const ConstMatrixRef& action,
                                const CriticTargetInputs& target) {
  StackInputs(observation, action, input_);
  StackInputs(target.next_observation, target.next_action, target_input_);
  const int members = size();
  const Eigen::Index batch = observation.cols();
  const float d_scale = 2.0f / static_cast<float>(members * batch);
  // One parallel region; the min over the targets needs every member, so one thread forms it.
#pragma omp parallel num_threads(threads_)
  {
#pragma omp for schedule(static, 1)
    for (int k = 0; k < members; ++k) {
      Member& m = *members_[k];
      m.target.Forward(target_input_, m.target_workspace, &m.dropout_rng);
    }
#pragma omp single
    {
      min_target_ = members_[0]->target_workspace.output;
      for (int k = 1; k < members; ++k)
        min_target_ = min_target_.cwiseMin(members_[k]->target_workspace.output);
      y_ = target.reward.array() +
           discount_ * target.mask.array() *
               (min_target_.array() - target.temperature * target.next_log_prob.array());
    }
#pragma omp for schedule(static, 1)
    for (int k = 0; k < members; ++k) {
      Member& m = *members_[k];
      m.critic.Forward(input_, m.workspace, &m.dropout_rng);
      m.d_q = m.workspace.output - y_;
      m.squared_error = m.d_q.squaredNorm();
      m.d_q *= d_scale;
      m.critic.Backward(input_, m.d_q, m.workspace, /*parameter_gradients=*/true);
    }
  }
  double squared_error = 0, q_sum = 0;
  for (const auto& m : members_) {
    squared_error += m->squared_error;
    q_sum += m->workspace.output.sum();
  }
  last_q_mean_ = static_cast<float>(q_sum / (members * batch));
  return static_cast<float>(squared_error / (members * batch));
}

void CriticEnsemble::ApplyGradients() {
  const int members = size();
  // The clip acts on the norm over the whole ensemble, as one optimizer over all members would.
  last_gradient_norm_ = GlobalGradientNorm(all_parameters_);
  const float factor =
      grad_clip_ > 0 && last_gradient_norm_ > grad_clip_ ? grad_clip_ / last_gradient_norm_ : 1.0f;
#pragma omp parallel for num_threads(threads_) schedule(static, 1)
  for (int k = 0; k < members; ++k) {
    Member& m = *members_[k];
    if (factor != 1.0f) ScaleGradients(m.critic.parameters(), factor);
    m.adam.Step();
    PolyakUpdate(m.critic.parameters(), m.target.parameters(), tau_);
  }
}

void CriticEnsemble::MeanValueAndActionGradient(const ConstMatrixRef& observation,
                                                const ConstMatrixRef& action, float scale,
                                                Eigen::RowVectorXf& q, Eigen::MatrixXf& d_action) {
  StackInputs(observation, action, input_);
  const int members = size();
#pragma omp parallel for num_threads(threads_) schedule(static, 1)
  for (int k = 0; k < members; ++k) {
    Member& m = *members_[k];
    m.critic.Forward(input_, m.workspace, &m.dropout_rng);
    m.d_q.setConstant(1, input_.cols(), scale / static_cast<float>(members));
    m.critic.Backward(input_, m.d_q, m.workspace, /*parameter_gradients=*/false, obs_dim_, action_dim_);
  }
  q = members_[0]->workspace.output;
  d_action = members_[0]->workspace.input_grad;
  for (int k = 1; k < members; ++k) {
    q += members_[k]->workspace.output;
    d_action += members_[k]->workspace.input_grad;
  }
  q /= static_cast<float>(members);
}

}  // namespace aprl
