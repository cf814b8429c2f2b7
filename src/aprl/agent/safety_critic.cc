#include "aprl/agent/safety_critic.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "aprl/agent/agent.h"
#include "aprl/core/error.h"
#include "aprl/nn/parameter_io.h"

namespace aprl {
namespace {

constexpr char kFormat[] = "aprl-safety-critic-1";

MlpSpec SafetySpec(int obs_dim, int action_dim, const SafetySettings& s) {
  return MlpSpec{.inputs = obs_dim + action_dim, .hidden = s.hidden, .outputs = 1};
}

float Sigmoid(float z) { return 1.0f / (1.0f + std::exp(-z)); }

// log(1 + e^z) without overflow for large z or loss of digits for very negative z.
double Softplus(double z) { return std::max(z, 0.0) + std::log1p(std::exp(-std::abs(z))); }

ParameterList Weights(SafetyCritic& critic) {
  ParameterList all = critic.network().parameters();
  const ParameterList& t = critic.target().parameters();
  all.insert(all.end(), t.begin(), t.end());
  return all;
}

std::vector<std::pair<std::string, Rng*>> Generators(SafetyCritic& critic) {
  return {{"rng/safety_init", &critic.init_rng()}, {"rng/safety_next_action", &critic.next_action_rng()}};
}

}  // namespace

SafetyCritic::SafetyCritic(int obs_dim, int action_dim, const SafetySettings& settings, uint64_t seed)
    : obs_dim_(obs_dim),
      action_dim_(action_dim),
      settings_(settings),
      init_rng_(seed, "safety_init"),
      next_action_rng_(seed, "safety_next_action"),
      network_(SafetySpec(obs_dim, action_dim, settings), "safety_critic"),
      target_(SafetySpec(obs_dim, action_dim, settings), "target_safety_critic"),
      adam_(network_.parameters(), AdamSettings{.learning_rate = static_cast<float>(settings.lr)}) {
  Reinitialize();
}

void SafetyCritic::Reinitialize(Rng& init_rng) {
  network_.InitOrthogonal(std::numbers::sqrt2_v<float>, init_rng);
  // The final Linear's weight and bias are the last two parameters (no LayerNorm after it).
  const ParameterList& p = network_.parameters();
  p[p.size() - 2]->value *= kOutputScale;
  CopyValues(network_.parameters(), target_.parameters());
  adam_.Reset();
}

void SafetyCritic::StackInputs(const ConstMatrixRef& observation, const ConstMatrixRef& action,
                               Eigen::MatrixXf& input) const {
  if (observation.rows() != obs_dim_ || action.rows() != action_dim_ || observation.cols() != action.cols()) {
    throw std::invalid_argument("SafetyCritic: inputs of " + std::to_string(observation.rows()) + " × " +
                                std::to_string(observation.cols()) + " observations and " +
                                std::to_string(action.rows()) + " × " + std::to_string(action.cols()) +
                                " actions, expected " + std::to_string(obs_dim_) + " and " +
                                std::to_string(action_dim_) + " rows and equal columns");
  }
  input.resize(obs_dim_ + action_dim_, observation.cols());
  input.topRows(obs_dim_) = observation;
  input.bottomRows(action_dim_) = action;
}

const Eigen::MatrixXf& SafetyCritic::SampleNextActions(const Actor& actor,
                                                       const ConstMatrixRef& next_observation) {
  next_sample_.noise.resize(action_dim_, next_observation.cols());
  next_action_rng_.FillNormal(next_sample_.noise.data(), static_cast<int>(next_sample_.noise.size()));
  actor.Sample(next_observation, actor_workspace_, next_sample_);
  return next_sample_.action;
}

float SafetyCritic::Update(const ConstMatrixRef& observation, const ConstMatrixRef& action,
                           const Eigen::Ref<const Eigen::RowVectorXf>& mask,
                           const ConstMatrixRef& next_observation, const ConstMatrixRef& next_action) {
  const float loss = Gradients(observation, action, mask, next_observation, next_action);
  ApplyGradients();
  return loss;
}

float SafetyCritic::Gradients(const ConstMatrixRef& observation, const ConstMatrixRef& action,
                              const Eigen::Ref<const Eigen::RowVectorXf>& mask,
                              const ConstMatrixRef& next_observation, const ConstMatrixRef& next_action) {
  StackInputs(observation, action, input_);
  StackInputs(next_observation, next_action, target_input_);
  const Eigen::Index n = observation.cols();
  if (mask.size() != n) throw std::invalid_argument("SafetyCritic: one mask per transition expected");
  const float discount = static_cast<float>(settings_.discount);
  // y = fall + (1 − fall)·γ·Q'(s', a') with fall = 1 − mask: a fall is certain, otherwise bootstrap.
  target_.Forward(target_input_, target_workspace_, nullptr);
  y_.resize(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const float fall = 1.0f - mask(j);
    y_(j) = fall + (1.0f - fall) * discount * Sigmoid(target_workspace_.output(0, j));
  }
  // BCE on the logit z: −y log σ(z) − (1 − y) log(1 − σ(z)) = softplus(z) − y z, with d/dz = σ(z) − y.
  // Unlike a squared error on σ(z), its gradient does not vanish where a wrong prediction is saturated, and
  // its minimiser is still the mean target, so the Bellman fixed point is the same.
  network_.Forward(input_, workspace_, nullptr);
  d_logit_.resize(1, n);
  double loss = 0, q_sum = 0;
  const float inv_n = 1.0f / static_cast<float>(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const float z = workspace_.output(0, j);
    const float q = Sigmoid(z);
    loss += Softplus(z) - static_cast<double>(y_(j)) * z;
    q_sum += q;
    d_logit_(0, j) = (q - y_(j)) * inv_n;
  }
  network_.Backward(input_, d_logit_, workspace_, /*parameter_gradients=*/true);
  last_q_mean_ = static_cast<float>(q_sum / static_cast<double>(n));
  return static_cast<float>(loss / static_cast<double>(n));
}

void SafetyCritic::ApplyGradients() {
  adam_.Step();
  PolyakUpdate(network_.parameters(), target_.parameters(), static_cast<float>(settings_.tau));
}

float SafetyCritic::UpdateFromAgentBatch(const TransitionBatch& batch, int batch_size, const Actor& actor) {
  const int updates = settings_.updates_per_step;
  const int slices = batch_size > 0 ? batch.size() / batch_size : 0;
  if (slices * batch_size != batch.size() || batch.size() == 0 || updates < 1 || updates > slices) {
    throw std::invalid_argument("SafetyCritic::UpdateFromAgentBatch: " + std::to_string(updates) +
                                " updates on a batch of " + std::to_string(batch.size()) +
                                " transitions in slices of " + std::to_string(batch_size) +
                                "; safety.updates_per_step must be at most the learner's utd");
  }
  double loss = 0;
  for (int k = slices - updates; k < slices; ++k) {
    const auto next_observation = batch.next_observation.middleCols(k * batch_size, batch_size);
    const Eigen::MatrixXf& next_action = SampleNextActions(actor, next_observation);
    loss += Update(batch.observation.middleCols(k * batch_size, batch_size),
                   batch.action.middleCols(k * batch_size, batch_size),
                   batch.mask.segment(k * batch_size, batch_size), next_observation, next_action);
  }
  return static_cast<float>(loss / updates);
}

void SafetyCritic::Predict(const ConstMatrixRef& observation, const ConstMatrixRef& action,
                           Eigen::RowVectorXf& q) {
  StackInputs(observation, action, penalty_input_);
  network_.Forward(penalty_input_, penalty_workspace_, nullptr);
  q.resize(observation.cols());
  for (Eigen::Index j = 0; j < q.size(); ++j) q(j) = Sigmoid(penalty_workspace_.output(0, j));
}

void SafetyCritic::ValueAndActionGradient(const ConstMatrixRef& observation, const ConstMatrixRef& action,
                                          float scale, Eigen::RowVectorXf& q, Eigen::MatrixXf& d_action) {
  Predict(observation, action, q);
  d_penalty_.resize(1, q.size());
  for (Eigen::Index j = 0; j < q.size(); ++j) d_penalty_(0, j) = scale * q(j) * (1.0f - q(j));  // dσ/dz
  network_.Backward(penalty_input_, d_penalty_, penalty_workspace_, /*parameter_gradients=*/false, obs_dim_,
                    action_dim_);
  d_action = penalty_workspace_.input_grad;
}

void SafetyPenalty::Evaluate(const Eigen::MatrixXf& observations, const Eigen::MatrixXf& actions,
                             Eigen::RowVectorXf& penalty, Eigen::MatrixXf& gradient) const {
  critic_->ValueAndActionGradient(observations, actions, weight_, penalty, gradient);
  penalty *= weight_;
}

void AddSafetyCriticTensors(SafetyCritic& critic, bool training_state, TensorMap& tensors,
                            std::map<std::string, std::string>& metadata) {
  AddTensors(Weights(critic), "", tensors);
  metadata["safety_format"] = kFormat;
  metadata["safety_hidden"] = Widths(critic.settings().hidden);
  if (!training_state) return;
  Adam& adam = critic.optimizer();
  const ParameterList& p = adam.parameters();
  AddTensors(p, adam.first_moments(), "adam_m/", tensors);
  AddTensors(p, adam.second_moments(), "adam_v/", tensors);
  metadata["adam_steps/" + p.front()->name] = std::to_string(adam.steps());
  for (auto& [key, rng] : Generators(critic)) metadata[key] = RngStateText(rng->state());
}

void ReadSafetyCriticTensors(SafetyCritic& critic, const TensorMap& tensors,
                             const std::map<std::string, std::string>& metadata, const std::string& origin) {
  const auto hidden = metadata.find("safety_hidden");
  const std::string expected = Widths(critic.settings().hidden);
  if (hidden == metadata.end())
    throw InputError(origin + ": no safety critic in this file (safety_hidden missing)");
  if (hidden->second != expected) {
    throw InputError(origin + ": safety_hidden is '" + hidden->second + "' in the file but '" + expected +
                     "' in the config; load it with the layer sizes it was trained with");
  }
  ReadTensors(tensors, "", Weights(critic), origin);
  if (!metadata.contains("rng/safety_init")) return;  // weights only
  Adam& adam = critic.optimizer();
  const ParameterList& p = adam.parameters();
  ReadTensors(tensors, "adam_m/", p, adam.first_moments(), origin);
  ReadTensors(tensors, "adam_v/", p, adam.second_moments(), origin);
  const auto steps = metadata.find("adam_steps/" + p.front()->name);
  if (steps == metadata.end()) throw InputError(origin + ": adam_steps/" + p.front()->name + " is missing");
  try {
    adam.set_steps(std::stoll(steps->second));
  } catch (const std::exception&) {
    throw InputError(origin + ": malformed step count '" + steps->second + "'");
  }
  for (auto& [key, rng] : Generators(critic)) {
    const auto it = metadata.find(key);
    if (it == metadata.end()) throw InputError(origin + ": generator state " + key + " is missing");
    rng->set_state(ParseRngState(it->second, origin));
  }
}

void SaveSafetyCriticState(SafetyCritic& critic, const std::filesystem::path& path) {
  TensorMap tensors;
  std::map<std::string, std::string> metadata;
  AddSafetyCriticTensors(critic, /*training_state=*/true, tensors, metadata);
  SaveSafetensors(path, tensors, metadata);
}

void LoadSafetyCritic(SafetyCritic& critic, const std::filesystem::path& path) {
  std::map<std::string, std::string> metadata;
  const TensorMap tensors = LoadSafetensors(path, &metadata);
  ReadSafetyCriticTensors(critic, tensors, metadata, path.string());
}

}  // namespace aprl
