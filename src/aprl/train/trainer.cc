#include "aprl/train/trainer.h"

#include <chrono>
#include <cmath>
#include <limits>

#include "aprl/agent/agent_state.h"
#include "aprl/core/atomic_file.h"
#include "aprl/core/error.h"
#include "aprl/core/fault_injection.h"
#include "aprl/train/run_action_limits.h"
#include "aprl/train/run_folder.h"

namespace aprl {
namespace {

constexpr int kStateFormat = 1;

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

SimSettings ResolvedSim(const Config& c) {
  SimSettings sim = c.sim;
  sim.scene = ResolveDataPath(sim.scene).string();
  return sim;
}

}  // namespace

Trainer::Safety::Safety(const Config& config, uint64_t seed)
    : critic(ObservationDim(config.task.hold_heading), kActionDim, config.safety, seed),
      penalty(&critic, static_cast<float>(config.safety.weight)) {}

Trainer::Trainer(const Config& config, const std::filesystem::path& run_dir,
                 std::function<void(const std::string&)> log, bool terminal)
    : config_(config),
      run_dir_(run_dir),
      log_(std::move(log)),
      robot_(ResolvedSim(config), config.robot, static_cast<uint64_t>(config.run.seed)),
      task_(robot_, config.task, config.reward, config.robot.control_dt,
            static_cast<uint64_t>(config.run.seed)),
      agent_(MakeAgent(task_.observation_dim(), kActionDim, config.agent,
                       static_cast<uint64_t>(config.run.seed))),
      buffer_(config.agent.replay_capacity, task_.observation_dim(), kActionDim,
              static_cast<uint64_t>(config.run.seed)),
      soft_limit_(config.limits),
      action_limits_(RunActionLimits(config.limits, task_.action_pipeline().rescale())),
      surprise_(config.limits, task_.observation_dim()),
      warmup_rng_(static_cast<uint64_t>(config.run.seed), "warmup"),
      checkpoints_(run_dir, config.train.keep_checkpoints),
      progress_(terminal) {
  if (config.safety.weight > 0)
    safety_ = std::make_unique<Safety>(config, static_cast<uint64_t>(config.run.seed));
  observation_ = task_.Reset();
}

Trainer::~Trainer() = default;

int64_t Trainer::ResumeFromCheckpoint() {
  checkpoints_.LoadNewest([this](const std::filesystem::path& checkpoint) { LoadCheckpoint(checkpoint); },
                          log_);
  if (config_.train.finetune_anchor > 0 && config_.train.finetune_start > 0) LoadAnchor();
  // Rows after the checkpoint are rewritten by this session, identically.
  MetricsWriter::TruncateAfter(run_dir_ / kMetricsFile, counters_.step);
  LimitsLog::TruncateAfter(run_dir_, counters_.step);
  return counters_.step;
}

int64_t Trainer::ContinueFrom(const std::filesystem::path& checkpoint) {
  LoadCheckpoint(checkpoint, /*environment=*/false);
  if (config_.train.finetune_anchor > 0) {
    SaveAgentWeights(*agent_, run_dir_ / kAnchorFile);
    LoadAnchor();
  }
  MetricsWriter::TruncateAfter(run_dir_ / kMetricsFile, counters_.step);
  LimitsLog::TruncateAfter(run_dir_, counters_.step);
  SaveCheckpoint();
  return counters_.step;
}

// The policy the fine-tuning started from, read from the file ContinueFrom wrote, so that a resumed
// fine-tuning is pulled towards the same one.
void Trainer::LoadAnchor() {
  anchor_agent_ =
      MakeAgent(task_.observation_dim(), kActionDim, config_.agent, static_cast<uint64_t>(config_.run.seed));
  LoadAgent(*anchor_agent_, run_dir_ / kAnchorFile);
  anchor_ = std::make_unique<PolicyAnchor>(&anchor_agent_->actor(),
                                           static_cast<float>(config_.train.finetune_anchor));
}

Eigen::VectorXf Trainer::ChooseAction(double soft_limit) {
  if (counters_.step < config_.train.start_training) {
    return action_limits_.RandomAction(soft_limit, config_.train.exploration_eps, warmup_rng_);
  }
  return agent_->SampleAction(observation_);
}

void Trainer::Step() {
  const double soft_limit = soft_limit_.value();
  const Eigen::VectorXf action = action_limits_.Constrain(ChooseAction(soft_limit), soft_limit);
  if (!action.allFinite()) {
    throw TrainingDiverged("the policy produced a non-finite action at step " +
                           std::to_string(counters_.step) +
                           "; nothing was sent to the robot, the last good checkpoint is kept");
  }
  const StepResult result = task_.Step(action_limits_.Executed(action));
  const bool fell = result.terminated;
  // MuJoCo resets its own state when a step goes unstable: the transition is not physics, so the episode
  // is cut there (not counted as a fall) and the warning reported.
  const std::string warnings = robot_.TakeWarnings();
  const bool unstable = !warnings.empty();
  if (unstable) {
    ++counters_.sim_warnings;
    log_("step " + std::to_string(counters_.step + 1) + ": MuJoCo warning (" + warnings + "); episode ended");
  }
  buffer_.Insert(observation_.data(), action.data(), static_cast<float>(result.reward), fell ? 0.0f : 1.0f,
                 result.observation.data());

  // Algorithm 1: the regularisation is updated from the newest transition before the gradient steps.
  const bool learning = counters_.step >= config_.train.start_training;
  double newest_error = 0;
  const double signal = SurpriseSignal(config_.limits, config_.train,
                                       {observation_, action, result.observation, fell, counters_.step},
                                       agent_->dynamics(), buffer_, surprise_, &newest_error);
  interval_.AddDynamicsError(newest_error);
  const SoftLimitEvent event = soft_limit_.Observe(signal, fell, agent_->utd());
  limits_log_->Record({.step = counters_.step + 1,
                       .surprise = newest_error,
                       .signal = signal,
                       .fell = fell,
                       .soft_limit = ShownLimit(config_.limits, event.soft_limit),
                       .limit_after = ShownLimit(config_.limits, soft_limit_.value()),
                       .threshold = event.threshold},
                      event);
  if (learning) Update(event.soft_limit);
  if (event.reset_networks) {
    agent_->Reinitialize();
    if (safety_) safety_->critic.Reinitialize();
    log_("step " + std::to_string(counters_.step + 1) + ": networks re-initialised (calm for " +
         std::to_string(config_.limits.reset_interval) + " gradient steps)");
    FitToLimit(counters_.step + 1);
  }
  counters_.shrinks = soft_limit_.shrinks();
  counters_.resets = soft_limit_.resets();

  interval_.AddStep(result.diagnostics.forward_velocity, result.reward_terms,
                    ShownLimit(config_.limits, soft_limit), action);
  episode_return_ += result.reward;
  ++episode_length_;
  ++counters_.step;
  if (counters_.step == config_.train.start_training) FitToLimit(counters_.step);
  if (fell || result.truncated || unstable) {
    interval_.AddEpisode(episode_return_, episode_length_);
    ++counters_.episodes;
    if (fell) ++counters_.falls;
    episode_return_ = 0;
    episode_length_ = 0;
    observation_ = task_.Reset();
  } else {
    observation_ = result.observation;
  }
}

void Trainer::FitToLimit(int64_t step) {
  const std::string fitted =
      FitPolicyToLimit(config_.limits, soft_limit_.value(), step, action_limits_, *agent_, buffer_, batch_);
  if (!fitted.empty()) log_(fitted);
}

void Trainer::Update(double soft_limit) {
  buffer_.Sample(agent_->samples_per_update(), &batch_);
  const ActionPenalty* penalty = action_limits_.Penalty(soft_limit);
  if (anchor_) {
    anchor_sum_.set(penalty, anchor_.get());
    penalty = &anchor_sum_;
  }
  if (safety_) {
    safety_->sum.set(penalty, &safety_->penalty);
    penalty = &safety_->sum;
  }
  const UpdateInfo info = agent_->Update(batch_, penalty);
  CheckFinite(info, counters_.step);
  interval_.AddUpdate(info);
  // After the agent's step, so a' for the fall critic's target comes from the updated actor.
  if (safety_)
    interval_.AddSafetyLoss(
        safety_->critic.UpdateFromAgentBatch(batch_, agent_->batch_size(), agent_->actor()));
  ++counters_.updates;
}

bool Trainer::Run(const std::atomic<bool>& stop, int64_t pause_at) {
  if (!metrics_writer_)
    metrics_writer_ = std::make_unique<MetricsWriter>(run_dir_ / kMetricsFile, IntervalMetrics::Columns());
  if (!limits_log_) limits_log_ = std::make_unique<LimitsLog>(run_dir_);
  session_start_ = interval_start_ = Now();
  wall_at_session_start_ = counters_.wall_seconds;
  rate_.Clear();
  const int64_t total = config_.train.steps;
  while (counters_.step < total) {
    if (stop.load() || (pause_at > 0 && counters_.step >= pause_at)) {
      SaveCheckpoint();
      progress_.Finish();
      log_("stopped at step " + std::to_string(counters_.step) + "; continue with `aprl resume --run " +
           run_dir_.string() + "`");
      return false;
    }
    Step();
    if (step_hook_) step_hook_(counters_.step);
    counters_.wall_seconds = wall_at_session_start_ + (Now() - session_start_);
    if (counters_.step % config_.train.log_every == 0) EndInterval();
    if (counters_.step % config_.train.checkpoint_every == 0 || counters_.step == total) SaveCheckpoint();
    ShowProgress(false);
    FaultPoint("step:" + std::to_string(counters_.step));
  }
  ShowProgress(true);
  progress_.Finish();
  Finish();
  return true;
}

void Trainer::EndInterval() {
  const double now = Now();
  // The progress line shows the latest interval's values until the new one has its own.
  if (std::isfinite(interval_.episode_return())) last_return_ = interval_.episode_return();
  last_velocity_ = interval_.forward_velocity();
  metrics_writer_->Write(interval_.TakeRow(counters_, now - interval_start_));
  interval_start_ = now;
}

void Trainer::ShowProgress(bool force) {
  const double now = Now();
  if (!force && now - last_progress_ < 1.0) return;
  last_progress_ = now;
  ProgressFields fields{
      .step = counters_.step,
      .total = config_.train.steps,
      .steps_per_second = rate_.Add(now, counters_.step),
      .episode_return = std::isfinite(interval_.episode_return()) ? interval_.episode_return() : last_return_,
      .forward_velocity =
          std::isfinite(interval_.forward_velocity()) ? interval_.forward_velocity() : last_velocity_,
      .falls = counters_.falls};
  if (UsesSoftLimit(config_.limits)) fields.soft_limit = soft_limit_.value();
  progress_.Show(ProgressText(fields));
}

nlohmann::json Trainer::StateJson() const {
  nlohmann::json s;
  s["format"] = kStateFormat;
  s["step"] = counters_.step;
  AddCounters(counters_, s);
  s["episode_return"] = episode_return_;
  s["episode_length"] = episode_length_;
  s["observation"] = std::vector<float>(observation_.data(), observation_.data() + observation_.size());
  s["robot"] = robot_.SaveState();
  s["task"] = task_.SaveState();
  AddLearningState(soft_limit_, surprise_, interval_, s);
  s["warmup_rng"] = warmup_rng_.state();
  return s;
}

void Trainer::CheckState(const nlohmann::json& s) const {
  const int format = s.at("format").get<int>();
  if (format != kStateFormat) {
    throw InputError("state format " + std::to_string(format) + ", this version of aprl reads format " +
                     std::to_string(kStateFormat));
  }
  if (s.value("real_time", false)) throw InputError("a checkpoint of `aprl robot`, not of `aprl train`");
  const size_t observation = s.at("observation").size();
  const int expected = task_.observation_dim();
  if (observation != static_cast<size_t>(expected)) {
    throw InputError("the observation has " + std::to_string(observation) + " values, this task has " +
                     std::to_string(expected) + " (task.hold_heading adds 2)");
  }
}

void Trainer::RestoreStateJson(const nlohmann::json& s, const std::string& origin, bool environment) {
  ReadState(origin, [&] {
    ReadCounters(s, counters_);
    if (environment) {
      episode_return_ = s.at("episode_return").get<double>();
      episode_length_ = s.at("episode_length").get<int>();
      const auto obs = s.at("observation").get<std::vector<float>>();
      observation_ = Eigen::Map<const Eigen::VectorXf>(obs.data(), static_cast<Eigen::Index>(obs.size()));
      robot_.RestoreState(s.at("robot").get<std::vector<double>>());
      task_.RestoreState(s.at("task").get<std::vector<double>>());
    }
    RestoreLearningState(s, soft_limit_, surprise_, interval_);
    warmup_rng_.set_state(s.at("warmup_rng").get<Rng::State>());
  });
  counters_.shrinks = soft_limit_.shrinks();
  counters_.resets = soft_limit_.resets();
}

void Trainer::SaveCheckpoint() {
  CheckFiniteWeights(*agent_, counters_.step);
  const nlohmann::json state = StateJson();
  checkpoints_.Save(counters_.step, [&](const std::filesystem::path& dir) {
    SaveLearnerFiles(dir, *agent_, buffer_, safety_ ? &safety_->critic : nullptr, state);
  });
}

void Trainer::LoadCheckpoint(const std::filesystem::path& checkpoint, bool environment) {
  const nlohmann::json state =
      LoadLearnerFiles(checkpoint, *agent_, buffer_, safety_ ? &safety_->critic : nullptr,
                       [this](const nlohmann::json& s) { CheckState(s); });
  RestoreStateJson(state, StateFilePath(checkpoint).string(), environment);
  log_((environment ? "resumed from " : "continuing the learning state of ") + checkpoint.string() +
       " at step " + std::to_string(counters_.step));
}

void Trainer::Finish() {
  FaultPoint("finish");
  RunEnding ending = ending_ ? ending_(*agent_) : RunEnding{};
  Agent& policy = ending.policy ? *ending.policy : *agent_;
  WriteFinalFolder(run_dir_, ending.policy ? ending.policy_step : counters_.step, [&](const auto& folder) {
    SaveAgentNetworks(policy, folder);
    // the last step's fall critic even beside an earlier policy: it only filters training actions
    if (!safety_) return;
    TensorMap tensors;
    std::map<std::string, std::string> metadata;
    AddSafetyCriticTensors(safety_->critic, /*training_state=*/false, tensors, metadata);
    SaveSafetensors(folder / kSafetyCriticFile, tensors, metadata);
  });
  FaultPoint("final");
  nlohmann::json summary = RunSummary(counters_, soft_limit_, config_.limits);
  summary.update(ending.summary);
  // Last: a summary.json that reports every step is what marks the run complete.
  WriteFileAtomically(run_dir_ / kSummaryFile, summary.dump(2) + "\n");
}

}  // namespace aprl
