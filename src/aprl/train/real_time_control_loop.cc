// The control thread of RealTimeTrainer: exactly one control period per step with the newest policy
// snapshot, episodes started and ended with the operator (or --auto-reset), every step pushed to the
// learner's inbox. It never waits on the learner.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <thread>

#include "aprl/core/realtime_priority.h"
#include "aprl/train/learner_files.h"
#include "aprl/train/real_time_trainer.h"

namespace aprl {
namespace {

using Clock = std::chrono::steady_clock;

// Whether someone stood the robot up (--auto-reset): its trunk within 30° of upright (the z axis of the
// IMU quaternion w, x, y, z) and every joint within 0.3 rad of the nominal pose.
bool Standing(const LowState& state) {
  const std::array<float, 4>& q = state.imu.quaternion;
  const double up_z = 1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2]);
  if (up_z < std::cos(30.0 * M_PI / 180)) return false;
  const JointVector nominal = NominalPose();
  for (int j = 0; j < kNumJoints; ++j)
    if (std::abs(state.motors[j].q - nominal[j]) > 0.3) return false;
  return true;
}

// --auto-reset stands the robot up by itself after a fall, a watchdog or the power limit; a hot joint and
// the emergency stop always need the operator.
bool AutoClearable(const std::optional<Intervention>& reason) {
  return !reason || *reason == Intervention::kStateTimeout || *reason == Intervention::kStateDelay ||
         *reason == Intervention::kTargetTimeout || *reason == Intervention::kPowerLimit;
}

}  // namespace

void RealTimeTrainer::ControlLoop(const std::atomic<bool>& stop) {
  if (config_.real.control_priority > 0 && !SetRealtimePriority(config_.real.control_priority))
    log_("the control thread runs without real-time priority (needs root or CAP_SYS_NICE)");
  Go1Driver& driver = robot_.driver();
  std::optional<Eigen::VectorXf> observation = StartEpisode("ready to start", stop);
  while (observation && !Halted(stop) && control_step_.load() < config_.train.steps) {
    const bool paused = driver.paused();
    const bool stopped = driver.mode() == DriverMode::kDamping || driver.mode() == DriverMode::kSitting;
    if (OdometryGap()) {  // the reading of the episode's start (Reset) had no fresh odometry
      observation = StartEpisode("", stop);
      continue;
    }
    if (paused || stopped) {
      EndEpisodeHere();
      if (paused) log_("paused by the remote at step " + std::to_string(control_step_.load()));
      while (driver.paused() && !Halted(stop)) std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (paused) log_("collecting again");
      if (stopped) CheckEpisodeLength("the driver stopped");
      // after a pause the driver follows targets again from the held pose: a fresh episode, no operator
      observation =
          StartEpisode(stopped ? "the driver stopped (" + DriverModeName(driver.mode()) + ")" : "", stop);
      continue;
    }
    const double soft_limit = soft_limit_value_.load();
    snapshot_.TryTake(control_actor_, &policy_version_);
    const Eigen::VectorXf action =
        control_limits_.Constrain(ChooseAction(*observation, soft_limit, control_step_.load()), soft_limit);
    if (!action.allFinite()) {
      throw TrainingDiverged("the policy produced a non-finite action at step " +
                             std::to_string(control_step_.load()) + "; nothing was sent to the robot");
    }
    const StepResult result = task_.Step(control_limits_.Executed(action));
    if (OdometryGap()) {  // a robot that fell meanwhile is still left to the operator (or --auto-reset)
      observation =
          StartEpisode(result.terminated ? "fell at step " + std::to_string(control_step_.load()) : "", stop);
      continue;
    }
    episode_return_ += result.reward;
    ++episode_length_;
    Transition t;
    t.observation = *observation;
    t.action = action;
    t.reward = static_cast<float>(result.reward);
    t.discount = result.terminated ? 0.0f : 1.0f;
    t.next_observation = result.observation;
    t.fell = result.terminated;
    t.forward_velocity = result.diagnostics.forward_velocity;
    t.reward_terms = result.reward_terms;
    t.soft_limit = soft_limit;
    t.lateness_ms = robot_.last_lateness_ms();
    t.missed_deadlines = robot_.missed_deadlines();
    t.episode_end = result.terminated || result.truncated;
    t.episode_return = episode_return_;
    t.episode_length = episode_length_;
    inbox_.Push(std::move(t));
    ++control_step_;
    if (result.terminated) {
      // a fall says nothing of the link (a learning policy may fall within a second many times in a row);
      // only a long episode clears the count of short ones
      if (!EpisodeUnderASecond()) short_episodes_ = 0;
      observation = StartEpisode("fell at step " + std::to_string(control_step_.load()), stop);
    } else if (result.truncated) {
      short_episodes_ = 0;
      observation = StartEpisode("", stop);
    } else {
      observation = result.observation;
    }
  }
  driver.Relax();
}

Eigen::VectorXf RealTimeTrainer::ChooseAction(const Eigen::VectorXf& observation, double soft_limit,
                                              int64_t step) {
  if (step < config_.train.start_training)
    return control_limits_.RandomAction(soft_limit, config_.train.exploration_eps, warmup_rng_);
  return control_actor_.SampleAction(observation, explore_rng_, act_workspace_, act_sample_);
}

std::optional<Eigen::VectorXf> RealTimeTrainer::StartEpisode(const std::string& why,
                                                             const std::atomic<bool>& stop) {
  episode_return_ = 0;
  episode_length_ = 0;
  Go1Driver& driver = robot_.driver();
  if (!why.empty()) {
    driver.Relax();
    const std::optional<Intervention> reason = driver.stop_reason();
    const std::string what = (reason ? why + ": " + InterventionName(*reason) : why) + SilenceNote();
    log_(what);
    const bool automatic = options_.auto_reset && AutoClearable(reason) && WaitUntilStanding(stop);
    if (Halted(stop)) return std::nullopt;
    if (!automatic) {
      if (!prompt_(what + ". Stand the robot up in a clear space, then press Enter")) return std::nullopt;
    }
    driver.ClearStop();
  }
  return task_.Reset();
}

void RealTimeTrainer::EndEpisodeHere() {
  if (episode_length_ == 0) return;
  Transition end;
  end.is_step = false;
  end.episode_end = true;
  end.episode_return = episode_return_;
  end.episode_length = episode_length_;
  inbox_.Push(std::move(end));
}

bool RealTimeTrainer::OdometryGap() {
  if (!robot_.odometry_missing()) return false;
  EndEpisodeHere();
  ++odometry_gaps_;
  char text[200];
  std::snprintf(text, sizeof(text),
                "no odometry within real.odometry_timeout = %g s at step %lld: the episode ends there, "
                "without that reading",
                config_.real.odometry_timeout, static_cast<long long>(control_step_.load()));
  log_(text);
  CheckEpisodeLength("missing odometry");
  return true;
}

void RealTimeTrainer::CheckEpisodeLength(const std::string& why) {
  short_episodes_ = EpisodeUnderASecond() ? short_episodes_ + 1 : 0;
  if (short_episodes_ < config_.real.max_short_episodes) return;
  robot_.driver().Relax();  // the run ends here: leave the robot damped, not holding its last target
  if (const OdometryReceiver* odometry = robot_.odometry();
      odometry != nullptr && robot_.odometry_missing()) {
    const OdometryCounters o = odometry->counters();
    char text[400];
    std::snprintf(text, sizeof(text),
                  "%d episodes in a row ended within a second (the last by missing odometry after %d steps): "
                  "the odometry stream on UDP port %u had no sample within real.odometry_timeout = %g s at "
                  "%llu of %llu control steps (%llu samples received, %llu refused, %llu stale); check the "
                  "tracker's bridge (real.max_short_episodes = %d)",
                  short_episodes_, episode_length_, static_cast<unsigned>(odometry->port()),
                  config_.real.odometry_timeout, static_cast<unsigned long long>(o.missing),
                  static_cast<unsigned long long>(o.taken), static_cast<unsigned long long>(o.received),
                  static_cast<unsigned long long>(o.refused), static_cast<unsigned long long>(o.stale),
                  config_.real.max_short_episodes);
    throw RobotLinkFailure(text);
  }
  const DriverCounters c = robot_.driver().counters();
  const double expected = static_cast<double>(c.received.accepted + c.dropped);
  char text[320];
  std::snprintf(text, sizeof(text),
                "%d episodes in a row ended within a second (the last by %s after %d steps): the link lost "
                "%.0f %% of the robot's states (%llu of %.0f), %llu arrived corrupted; check the network "
                "between this computer and the robot (real.max_short_episodes = %d)",
                short_episodes_, why.c_str(), episode_length_,
                expected > 0 ? 100 * c.dropped / expected : 0.0, static_cast<unsigned long long>(c.dropped),
                expected, static_cast<unsigned long long>(c.received.rejected()),
                config_.real.max_short_episodes);
  throw RobotLinkFailure(text);
}

std::string RealTimeTrainer::SilenceNote() const {
  double age = 0;
  const bool heard = robot_.driver().LatestState(&age).has_value();
  if (heard && age < config_.real.state_timeout) return "";
  if (!heard) return "; the robot has not answered at all: check its power and the network";
  const std::time_t since = std::time(nullptr) - static_cast<std::time_t>(std::lround(age));
  char clock[16];
  std::strftime(clock, sizeof(clock), "%H:%M:%S", std::localtime(&since));
  char text[160];
  std::snprintf(text, sizeof(text),
                "; the robot stopped answering %.1f s ago (at %s): check its power and the network", age,
                clock);
  return text;
}

bool RealTimeTrainer::WaitUntilStanding(const std::atomic<bool>& stop) {
  const auto give_up = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(config_.real.reset_timeout));
  while (!Halted(stop) && Clock::now() < give_up) {
    double age = 0;
    const std::optional<LowState> state = robot_.driver().LatestState(&age);
    if (state && age < config_.real.state_timeout && Standing(*state)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

}  // namespace aprl
