#include "aprl/train/real_time_trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#include "aprl/agent/agent_state.h"
#include "aprl/core/atomic_file.h"
#include "aprl/core/error.h"
#include "aprl/core/percentile.h"
#include "aprl/train/learner_files.h"
#include "aprl/train/real_time_summary.h"
#include "aprl/train/run_action_limits.h"
#include "aprl/train/run_folder.h"

namespace aprl {
namespace {

constexpr int kStateFormat = 1;

using Clock = std::chrono::steady_clock;

double Now() { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); }

const Config& CheckedForRealRobot(const Config& config) {
  if (config.safety.weight > 0) {
    throw InputError(
        "safety.weight = " + std::to_string(config.safety.weight) +
        ": the fall critic (safety_critic preset) trains in simulation only; use safety.weight = 0 "
        "with `aprl robot`");
  }
  return config;
}

}  // namespace

Go1RealSettings RealRobotSettings(const Config& config) {
  const RealSettings& r = config.real;
  Go1RealSettings s;
  Go1DriverSettings& d = s.driver;
  d.robot_host = r.host;
  d.robot_port = static_cast<uint16_t>(r.port);
  d.local_port = static_cast<uint16_t>(r.local_port);
  d.state_size = static_cast<size_t>(r.state_size);
  d.realtime_priority = r.driver_priority;
  d.control_dt = config.robot.control_dt;
  d.safety.kp = config.robot.kp;
  d.safety.kd = config.robot.kd;
  d.safety.power_protect_factor = config.robot.power_protect_factor;
  d.safety.torque_limit = config.robot.actuator_torque_limit;
  d.safety.max_power = r.max_power;
  d.safety.max_temperature = r.max_temperature;
  d.safety.state_timeout = r.state_timeout;
  d.safety.max_state_delay = r.max_state_delay;
  d.safety.rest_timeout = r.rest_timeout;
  d.safety.target_timeout = r.target_timeout;
  d.remote.pause_threshold = r.pause_threshold;
  d.estimator.process_noise = r.estimator_process_noise;
  d.estimator.measurement_noise = r.estimator_measurement_noise;
  d.estimator.include_rotation = r.estimator_include_rotation;
  d.estimator.support_fraction = r.estimator_support_fraction;
  s.stand_seconds = r.stand_seconds;
  s.first_state_timeout = r.first_state_timeout;
  s.odometry = r.odometry_port != 0;
  s.use_odometry = r.velocity_source == "odometry";
  s.odometry_stream.port = static_cast<uint16_t>(r.odometry_port);
  s.odometry_stream.timeout = r.odometry_timeout;
  s.odometry_stream.from_pose = r.odometry_from_pose;
  return s;
}

RealTimeTrainer::RealTimeTrainer(const Config& config, const std::filesystem::path& run_dir,
                                 std::function<void(const std::string&)> log, OperatorPrompt prompt,
                                 const RealTimeOptions& options, bool terminal)
    : config_(CheckedForRealRobot(config)),
      run_dir_(run_dir),
      log_(std::move(log)),
      prompt_(std::move(prompt)),
      options_(options),
      robot_(RealRobotSettings(config)),
      task_(robot_, config.task, config.reward, config.robot.control_dt,
            static_cast<uint64_t>(config.run.seed)),
      control_limits_(RunActionLimits(config.limits, task_.action_pipeline().rescale())),
      control_actor_(task_.observation_dim(), kActionDim, ActorSpecFor(config.agent)),
      explore_rng_(static_cast<uint64_t>(config.run.seed), "real.explore"),
      warmup_rng_(static_cast<uint64_t>(config.run.seed), "real.warmup"),
      agent_(MakeAgent(task_.observation_dim(), kActionDim, config.agent,
                       static_cast<uint64_t>(config.run.seed))),
      buffer_(config.agent.replay_capacity, task_.observation_dim(), kActionDim,
              static_cast<uint64_t>(config.run.seed)),
      soft_limit_(config.limits),
      action_limits_(RunActionLimits(config.limits, task_.action_pipeline().rescale())),
      surprise_(config.limits, task_.observation_dim()),
      checkpoints_(run_dir, config.train.keep_checkpoints),
      progress_(terminal) {
  soft_limit_value_ = soft_limit_.value();
  snapshot_.Publish(agent_->actor());
}

RealTimeTrainer::~RealTimeTrainer() {
  robot_.driver().Relax();
  // a few cycles of damping commands reach the robot before the link closes
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  robot_.driver().Stop();
}

void RealTimeTrainer::Connect() { robot_.WaitForState(); }

int64_t RealTimeTrainer::ResumeFromCheckpoint() {
  auto check = [](const nlohmann::json& s) {
    if (s.at("format").get<int>() != kStateFormat || !s.value("real_time", false))
      throw InputError("not a checkpoint of `aprl robot` (state format " + std::to_string(kStateFormat) +
                       ")");
  };
  const auto latest = checkpoints_.LoadNewest(
      [&](const std::filesystem::path& checkpoint) {
        const nlohmann::json s = LoadLearnerFiles(checkpoint, *agent_, buffer_, nullptr, check);
        ReadState(StateFilePath(checkpoint).string(), [&] {
          ReadCounters(s, counters_);
          // what the earlier sessions measured, for the run's totals
          earlier_sessions_ =
              s.contains("timing_total") ? s["timing_total"] : s.value("timing", nlohmann::json());
          RestoreLearningState(s, soft_limit_, surprise_, interval_);
        });
      },
      log_);
  if (!latest) {
    // a robot's run cannot be replayed like a simulated one: starting over would be a new run
    throw InputError(
        "--resume " + run_dir_.string() +
        ": the run has no checkpoint to continue from (it stopped before its first one). Nothing "
        "was changed; start it again with `aprl robot --out " +
        run_dir_.string() + " --force`");
  }
  counters_.shrinks = soft_limit_.shrinks();
  counters_.resets = soft_limit_.resets();
  soft_limit_value_ = soft_limit_.value();
  snapshot_.Publish(agent_->actor());
  log_("resumed the learning state of " + latest->string() + " at step " + std::to_string(counters_.step));
  MetricsWriter::TruncateAfter(run_dir_ / kMetricsFile, counters_.step);
  LimitsLog::TruncateAfter(run_dir_, counters_.step);
  return counters_.step;
}

bool RealTimeTrainer::Run(const std::atomic<bool>& stop) {
  if (!metrics_writer_)
    metrics_writer_ = std::make_unique<MetricsWriter>(run_dir_ / kMetricsFile, IntervalMetrics::Columns());
  if (!limits_log_) limits_log_ = std::make_unique<LimitsLog>(run_dir_);
  session_start_ = interval_start_ = last_checkpoint_ = Now();
  wall_at_session_start_ = counters_.wall_seconds;
  session_start_step_ = counters_.step;
  session_start_updates_ = counters_.updates;
  control_step_ = counters_.step;
  control_done_ = false;
  halt_ = false;
  // Different warm-up and exploration draws in each session of a resumed run.
  warmup_rng_ = Rng(static_cast<uint64_t>(config_.run.seed + counters_.step), "real.warmup");
  explore_rng_ = Rng(static_cast<uint64_t>(config_.run.seed + counters_.step), "real.explore");
  std::thread control([this, &stop] {
    try {
      ControlLoop(stop);
    } catch (...) {
      control_error_ = std::current_exception();
    }
    control_done_ = true;
  });
  try {
    LearnerLoop();
  } catch (...) {
    halt_ = true;
    control.join();
    BringToRest();
    throw;
  }
  control.join();
  BringToRest();
  progress_.Finish();
  if (control_error_) {
    SaveCheckpoint();
    std::rethrow_exception(control_error_);
  }
  SaveCheckpoint();
  if (counters_.step < config_.train.steps) {
    log_("stopped at step " + std::to_string(counters_.step) + "; continue with `aprl robot --resume " +
         run_dir_.string() + "`");
    return false;
  }
  Finish();
  return true;
}

// ---- learner thread -------------------------------------------------------------------------------

void RealTimeTrainer::LearnerLoop() {
  while (true) {
    // read before draining: everything the control thread pushed before it finished is drained below
    const bool control_done = control_done_.load();
    for (const Transition& t : inbox_.Drain()) Absorb(t);
    if (control_done) return;
    ShowProgress(false);
    if (MayUpdate()) {
      if (update_hook_) update_hook_();
      Update();
      snapshot_.Publish(agent_->actor());
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }
}

bool RealTimeTrainer::MayUpdate() const {
  const int64_t learning_steps = counters_.step - config_.train.start_training;
  if (learning_steps < 0 || buffer_.size() == 0) return false;
  const double ceiling = config_.real.max_updates_per_step;
  return ceiling <= 0 ||
         static_cast<double>(counters_.updates) < ceiling * static_cast<double>(learning_steps);
}

void RealTimeTrainer::Absorb(const Transition& t) {
  if (t.is_step) {
    buffer_.Insert(t.observation.data(), t.action.data(), t.reward, t.discount, t.next_observation.data());
    double newest_error = 0;
    const double signal = SurpriseSignal(
        config_.limits, config_.train, {t.observation, t.action, t.next_observation, t.fell, counters_.step},
        agent_->dynamics(), buffer_, surprise_, &newest_error);
    interval_.AddDynamicsError(newest_error);
    const SoftLimitEvent event = soft_limit_.Observe(signal, t.fell, agent_->utd());
    update_limit_ = event.soft_limit;
    soft_limit_value_ = soft_limit_.value();
    limits_log_->Record({.step = counters_.step + 1,
                         .surprise = newest_error,
                         .signal = signal,
                         .fell = t.fell,
                         .soft_limit = ShownLimit(config_.limits, event.soft_limit),
                         .limit_after = ShownLimit(config_.limits, soft_limit_value_),
                         .threshold = event.threshold},
                        event);
    if (event.reset_networks) {
      agent_->Reinitialize();
      log_("step " + std::to_string(counters_.step + 1) + ": networks re-initialised");
      FitToLimit(counters_.step + 1);
      snapshot_.Publish(agent_->actor());
    }
    counters_.shrinks = soft_limit_.shrinks();
    counters_.resets = soft_limit_.resets();
    interval_.AddStep(t.forward_velocity, t.reward_terms, ShownLimit(config_.limits, t.soft_limit), t.action);
    lateness_ms_.push_back(t.lateness_ms);
    missed_deadlines_ = t.missed_deadlines;
    ++counters_.step;
    if (t.fell) ++counters_.falls;
    // The control thread acts with the initial policy until this fit is published.
    if (counters_.step == config_.train.start_training) {
      FitToLimit(counters_.step);
      snapshot_.Publish(agent_->actor());
    }
  }
  if (t.episode_end) {
    interval_.AddEpisode(t.episode_return, t.episode_length);
    ++counters_.episodes;
  }
  counters_.wall_seconds = wall_at_session_start_ + (Now() - session_start_);
  if (!t.is_step) return;
  if (counters_.step % config_.train.log_every == 0) EndInterval();
  if (counters_.step % config_.train.checkpoint_every == 0 ||
      Now() - last_checkpoint_ >= config_.real.checkpoint_seconds)
    SaveCheckpoint();
}

void RealTimeTrainer::FitToLimit(int64_t step) {
  const std::string fitted = FitPolicyToLimit(config_.limits, soft_limit_value_, step,
                                              action_limits_, *agent_, buffer_, batch_);
  if (!fitted.empty()) log_(fitted);
}

void RealTimeTrainer::Update() {
  buffer_.Sample(agent_->samples_per_update(), &batch_);
  const UpdateInfo info = agent_->Update(batch_, action_limits_.Penalty(update_limit_));
  CheckFinite(info, counters_.step);
  interval_.AddUpdate(info);
  ++counters_.updates;
}

void RealTimeTrainer::EndInterval() {
  const double now = Now();
  metrics_writer_->Write(interval_.TakeRow(counters_, now - interval_start_));
  interval_start_ = now;
}

ControlTiming RealTimeTrainer::timing() const {
  ControlTiming t;
  t.jitter_p50_ms = Percentile(lateness_ms_, 0.5);
  t.jitter_p99_ms = Percentile(lateness_ms_, 0.99);
  t.jitter_max_ms = lateness_ms_.empty() ? 0 : *std::max_element(lateness_ms_.begin(), lateness_ms_.end());
  t.steps = static_cast<int64_t>(lateness_ms_.size());
  t.missed_deadlines = missed_deadlines_;
  return t;
}

double RealTimeTrainer::UpdatesPerStep() const {
  const int64_t learning_steps =
      counters_.step - std::max<int64_t>(session_start_step_, config_.train.start_training);
  return learning_steps > 0 ? static_cast<double>(counters_.updates - session_start_updates_) / learning_steps
                            : 0.0;
}

nlohmann::json RealTimeTrainer::TimingJson() const {
  const ControlTiming t = timing();
  nlohmann::json j;
  j["control_jitter_p50_ms"] = t.jitter_p50_ms;
  j["control_jitter_p99_ms"] = t.jitter_p99_ms;
  j["control_jitter_max_ms"] = t.jitter_max_ms;
  j["control_steps"] = t.steps;
  j["missed_deadlines"] = t.missed_deadlines;
  j["updates_per_step"] = UpdatesPerStep();
  j["updates"] = counters_.updates - session_start_updates_;
  j["learning_steps"] = std::max<int64_t>(
      0, counters_.step - std::max<int64_t>(session_start_step_, config_.train.start_training));
  j["sessions"] = 1;
  j["driver"] = DriverJson(driver_counters());
  if (const OdometryReceiver* odometry = robot_.odometry())
    j["odometry"] = OdometryJson(odometry->counters(), robot_.estimator_error(), odometry_gaps_.load());
  return j;
}

void RealTimeTrainer::SaveCheckpoint() {
  CheckFiniteWeights(*agent_, counters_.step);
  nlohmann::json s;
  s["format"] = kStateFormat;
  s["real_time"] = true;
  s["step"] = counters_.step;
  AddCounters(counters_, s);
  AddLearningState(soft_limit_, surprise_, interval_, s);
  s["timing"] = TimingJson();  // this session's
  s["timing_total"] = SumSessions(earlier_sessions_, s["timing"]);
  checkpoints_.Save(counters_.step, [&](const std::filesystem::path& dir) {
    SaveLearnerFiles(dir, *agent_, buffer_, nullptr, s);
  });
  last_checkpoint_ = Now();
}

void RealTimeTrainer::BringToRest() {
  static const std::atomic<bool> kNever{false};
  const std::atomic<bool>& skip = options_.skip_rest != nullptr ? *options_.skip_rest : kNever;
  log_("bringing the robot to rest: a sit-down in progress finishes, then damping until it is still" +
       std::string(options_.skip_rest != nullptr ? " (Ctrl-C again skips this)" : ""));
  if (robot_.driver().ComeToRest(skip)) {
    log_("the robot is at rest");
  } else {
    log_(skip.load()
             ? "skipped waiting for the robot to come to rest: it may still be moving"
             : "the robot was not still within real.rest_timeout (or stopped answering); it is damped");
  }
}

void RealTimeTrainer::Finish() {
  WriteFinalFolder(run_dir_, counters_.step,
                   [this](const std::filesystem::path& folder) { SaveAgentNetworks(*agent_, folder); });
  nlohmann::json summary = RunSummary(counters_, soft_limit_, config_.limits);
  // the whole run's counters, summed over its sessions (each checkpoint's state.json keeps its session's)
  summary.update(SumSessions(earlier_sessions_, TimingJson()));
  WriteFileAtomically(run_dir_ / kSummaryFile, summary.dump(2) + "\n");
  if (const EstimatorError e = robot_.estimator_error(); e.samples > 0) {
    const Eigen::Vector3d bias = e.bias(), rmse = e.rmse();
    char text[240];
    std::snprintf(
        text, sizeof(text),
        "the velocity estimator against odometry over %lld control steps: error bias %+.3f %+.3f %+.3f "
        "m/s, rms %.3f %.3f %.3f m/s (x, y, z)",
        static_cast<long long>(e.samples), bias.x(), bias.y(), bias.z(), rmse.x(), rmse.y(), rmse.z());
    log_(text);
  }
}

void RealTimeTrainer::ShowProgress(bool force) {
  const double now = Now();
  if (!force && now - last_progress_ < 1.0) return;
  last_progress_ = now;
  const ControlTiming t = timing();
  char text[256];
  std::snprintf(text, sizeof(text),
                "step %lld/%d | %.2f updates/step | v %.2f m/s | A %.3f | falls %lld | jitter p99 %.2f ms | "
                "missed %lld",
                static_cast<long long>(counters_.step), config_.train.steps, UpdatesPerStep(),
                interval_.forward_velocity(), soft_limit_.value(), static_cast<long long>(counters_.falls),
                t.jitter_p99_ms, static_cast<long long>(t.missed_deadlines));
  progress_.Show(text);
}

}  // namespace aprl
