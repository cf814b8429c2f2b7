#include "aprl/agent/crossq_critics.h"

#include <numbers>

namespace aprl {
namespace {

MlpSpec CriticSpec(int obs_dim, int action_dim, const AgentSettings& settings) {
  return MlpSpec{.inputs = obs_dim + action_dim,
                 .hidden = settings.crossq.common.critic_hidden,
                 .outputs = 1,
                 .batch_renorm = true,
                 .renorm = RenormSettings(settings.crossq),
                 .matmul = settings.critic_matmul()};
}

}  // namespace

BatchRenormSettings RenormSettings(const CrossqSettings& s) {
  BatchRenormSettings renorm;
  renorm.momentum = static_cast<float>(s.renorm_momentum);
  renorm.warmup_steps = s.renorm_warmup;
  return renorm;
}

CrossqCritics::Member::Member(const MlpSpec& spec, int index, const AdamSettings& adam_settings)
    : critic(spec, "critic" + std::to_string(index)), adam(critic.parameters(), adam_settings) {}

CrossqCritics::CrossqCritics(int obs_dim, int action_dim, const AgentSettings& settings)
    : obs_dim_(obs_dim),
      action_dim_(action_dim),
      threads_(settings.threads),
      discount_(static_cast<float>(settings.discount)) {
  const MlpSpec spec = CriticSpec(obs_dim, action_dim, settings);
  const AdamSettings adam{.learning_rate = static_cast<float>(settings.crossq.common.critic_lr),
                          .beta1 = static_cast<float>(settings.crossq.common.adam_beta1)};
  for (int k = 0; k < settings.num_critics; ++k) {
    members_.push_back(std::make_unique<Member>(spec, k, adam));
    const ParameterList& p = members_.back()->critic.parameters();
    all_parameters_.insert(all_parameters_.end(), p.begin(), p.end());
  }
}

void CrossqCritics::Reinitialize(Rng& init_rng) {
  for (auto& m : members_) {
    m->critic.InitOrthogonal(std::numbers::sqrt2_v<float>, init_rng);
    m->adam.Reset();
  }
}

float CrossqCritics::Update(const ConstMatrixRef& observation, const ConstMatrixRef& action,
                            const CriticTargetInputs& target) {
  const float loss = Gradients(observation, action, target);
  ApplyGradients();
  return loss;
}

float CrossqCritics::Gradients(const ConstMatrixRef& observation, const ConstMatrixRef& action,
                               const CriticTargetInputs& target) {
  const Eigen::Index batch = observation.cols();
  input_.resize(obs_dim_ + action_dim_, 2 * batch);
  input_.topLeftCorner(obs_dim_, batch) = observation;
  input_.bottomLeftCorner(action_dim_, batch) = action;
  input_.topRightCorner(obs_dim_, batch) = target.next_observation;
  input_.bottomRightCorner(action_dim_, batch) = target.next_action;
  const int members = size();
  const float d_scale = 1.0f / static_cast<float>(batch);  // of 0.5 · mean_b (Q − y)²
  // One parallel region; the min over the critics' Q(s', a') needs every member, so one thread forms it.
#pragma omp parallel num_threads(threads_)
  {
#pragma omp for schedule(static, 1)
    for (int k = 0; k < members; ++k) {
      Member& m = *members_[k];
      m.critic.Forward(input_, m.workspace, nullptr, NormMode::kTraining);
    }
#pragma omp single
    {
      min_next_ = members_[0]->workspace.output.rightCols(batch);
      for (int k = 1; k < members; ++k)
        min_next_ = min_next_.cwiseMin(members_[k]->workspace.output.rightCols(batch));
      y_ =
          target.reward.array() + discount_ * target.mask.array() *
                                      (min_next_.array() - target.temperature * target.next_log_prob.array());
    }
#pragma omp for schedule(static, 1)
    for (int k = 0; k < members; ++k) {
      Member& m = *members_[k];
      // The target half gets no gradient of its own (y is a constant), but its columns shaped the batch
      // statistics, so the backward pass runs over the whole joint batch.
      m.d_q.setZero(1, 2 * batch);
      m.d_q.leftCols(batch) = m.workspace.output.leftCols(batch) - y_;
      m.squared_error = m.d_q.squaredNorm();
      m.d_q *= d_scale;
      m.critic.Backward(input_, m.d_q, m.workspace, /*parameter_gradients=*/true);
    }
  }
  double loss = 0, q_sum = 0;
  for (const auto& m : members_) {
    loss += 0.5 * m->squared_error / static_cast<double>(batch);
    q_sum += m->workspace.output.leftCols(batch).sum();
  }
  last_q_mean_ = static_cast<float>(q_sum / (members * batch));
  return static_cast<float>(loss);
}

void CrossqCritics::ApplyGradients() {
  last_gradient_norm_ = GlobalGradientNorm(all_parameters_);
  const int members = size();
#pragma omp parallel for num_threads(threads_) schedule(static, 1)
  for (int k = 0; k < members; ++k) {
    Member& m = *members_[k];
    m.adam.Step();
    m.critic.UpdateStatistics(m.workspace);
  }
}

void CrossqCritics::MeanValueAndActionGradient(const ConstMatrixRef& observation,
                                               const ConstMatrixRef& action, float scale,
                                               Eigen::RowVectorXf& q, Eigen::MatrixXf& d_action) {
  value_input_.resize(obs_dim_ + action_dim_, observation.cols());
  value_input_.topRows(obs_dim_) = observation;
  value_input_.bottomRows(action_dim_) = action;
  const int members = size();
#pragma omp parallel for num_threads(threads_) schedule(static, 1)
  for (int k = 0; k < members; ++k) {
    Member& m = *members_[k];
    m.critic.Forward(value_input_, m.value_workspace, nullptr, NormMode::kEval);
    m.d_value.setConstant(1, value_input_.cols(), scale / static_cast<float>(members));
    m.critic.Backward(value_input_, m.d_value, m.value_workspace, /*parameter_gradients=*/false, obs_dim_,
                      action_dim_);
  }
  q = members_[0]->value_workspace.output;
  d_action = members_[0]->value_workspace.input_grad;
  for (int k = 1; k < members; ++k) {
    q += members_[k]->value_workspace.output;
    d_action += members_[k]->value_workspace.input_grad;
  }
  q /= static_cast<float>(members);
}

}  // namespace aprl
