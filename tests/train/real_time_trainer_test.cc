// The real-time trainer against the emulated Go1 on loopback, in real time: the control period holds while
// the learner runs at full speed or stalls, and a stopped run resumes its learning state.
#include "aprl/train/real_time_trainer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <mutex>
#include <thread>

#include "aprl/core/error.h"
#include "aprl/robot/go1/go1_emulator.h"
#include "aprl/robot/go1/safety_layer.h"
#include "aprl/train/run_folder.h"
#include "testing/fresh_dir.h"

namespace aprl {
namespace {

using ::testing::HasSubstr;

// The emulator stands the robot up after falls, as --auto-reset does.
// With an odometry port it publishes its truth there at 100 Hz, losing `odometry_loss` of the samples.
struct Emulator {
  explicit Emulator(double packet_loss = 0, uint16_t odometry_port = 0, double odometry_loss = 0)
      : emulator(Settings(packet_loss, odometry_port, odometry_loss)) {
    emulator.Start();
  }
  ~Emulator() { emulator.Stop(); }
  static EmulatorSettings Settings(double packet_loss, uint16_t odometry_port = 0, double odometry_loss = 0) {
    EmulatorSettings e;
    e.port = 0;
    e.sim.scene = std::string(APRL_SOURCE_DIR) + "/assets/go1/scene_flat.xml";
    e.auto_reset = true;
    e.faults.packet_loss = packet_loss;
    e.odometry.port = odometry_port;
    e.odometry.loss = odometry_loss;
    return e;
  }
  Go1Emulator emulator;
};

// The go1_real preset aimed at `emulator`, `steps` long, learning after 100 steps.
Config RunFor(const Go1Emulator& emulator, int steps, std::vector<std::string> overrides = {}) {
  std::vector<std::string> all = {
      "real.host=127.0.0.1", "real.port=" + std::to_string(emulator.port()), "real.local_port=0",
      "train.steps=" + std::to_string(steps), "train.start_training=100", "train.log_every=100",
      "train.checkpoint_every=100", "agent.replay_capacity=5000",
      // the emulator stands a damped robot up after a second, so it may never lie still for long
      "real.rest_timeout=2"};
  all.insert(all.end(), overrides.begin(), overrides.end());
  return LoadConfig(std::string(APRL_SOURCE_DIR) + "/configs/go1_real.toml", all);
}

bool NoOperator(const std::string& request) {
  ADD_FAILURE() << "the operator was asked: " << request;
  return false;
}

struct Trained {
  std::unique_ptr<RealTimeTrainer> trainer;
  bool complete = false;
};

Trained Train(const Config& config, const std::filesystem::path& dir, const std::atomic<bool>& stop,
              std::function<void(RealTimeTrainer&)> prepare = nullptr, bool resume = false,
              std::vector<std::string>* log = nullptr) {
  Trained t;
  auto keep = [log, mutex = std::make_shared<std::mutex>()](const std::string& line) {
    std::lock_guard lock(*mutex);  // both threads log
    if (log) log->push_back(line);
  };
  t.trainer = std::make_unique<RealTimeTrainer>(config, dir, keep, NoOperator,
                                                RealTimeOptions{.auto_reset = true}, false);
  t.trainer->Connect();
  if (resume) {
    t.trainer->ResumeFromCheckpoint();
  } else {
    CreateRunFolder(dir, config, false);
  }
  if (prepare) prepare(*t.trainer);
  t.complete = t.trainer->Run(stop);
  return t;
}

nlohmann::json ReadJson(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

TEST(RealTimeTrainerTest, HoldsTheControlPeriodForThirtySecondsWhileTheLearnerRunsAtFullSpeed) {
  Emulator e;
  // No ceiling on the learner's updates: it uses every cycle the CPU has.
  const Config config = RunFor(e.emulator, 600, {"real.max_updates_per_step=0"});
  const std::filesystem::path dir = FreshDir("real_time_thirty_seconds");
  const std::atomic<bool> stop{false};
  const auto start = std::chrono::steady_clock::now();
  const Trained t = Train(config, dir, stop);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  ASSERT_TRUE(t.complete);
  EXPECT_GE(seconds, 600 * 0.05);  // real time: 600 control periods, plus the stand-ups between episodes
  const ControlTiming timing = t.trainer->timing();
  EXPECT_EQ(timing.steps, 600);
  EXPECT_EQ(timing.missed_deadlines, 0);
  EXPECT_LT(timing.jitter_p99_ms, 5.0);
  EXPECT_GT(t.trainer->counters().updates, 0);
  EXPECT_EQ(t.trainer->driver_counters().received.rejected(), 0u);

  const nlohmann::json summary = ReadJson(dir / kSummaryFile);
  EXPECT_EQ(summary["steps"], 600);
  EXPECT_EQ(summary["missed_deadlines"], 0);
  EXPECT_LT(summary["control_jitter_p99_ms"].get<double>(), 5.0);
  EXPECT_GE(summary["control_jitter_p99_ms"].get<double>(), summary["control_jitter_p50_ms"].get<double>());
  EXPECT_GT(summary["updates_per_step"].get<double>(), 0.0);
  EXPECT_GT(summary["driver"]["sent"].get<int64_t>(), 0);
  EXPECT_TRUE(summary["driver"]["interventions"].contains("power_limit"));
  EXPECT_TRUE(std::filesystem::exists(dir / kFinalFolder / "actor.safetensors"));
  std::ifstream metrics(dir / kMetricsFile);
  int lines = 0;
  for (std::string line; std::getline(metrics, line);) ++lines;
  EXPECT_EQ(lines, 1 + 6);  // the header and a row every 100 steps
}

TEST(RealTimeTrainerTest, ALearnerStallNeverDelaysTheControlThread) {
  Emulator e;
  const Config config = RunFor(e.emulator, 200, {"droq.utd=2", "droq.batch_size=32"});
  const std::filesystem::path dir = FreshDir("real_time_stall");
  const std::atomic<bool> stop{false};
  int64_t stalled_at = -1;
  const Trained t = Train(config, dir, stop, [&stalled_at](RealTimeTrainer& trainer) {
    trainer.set_update_hook([&stalled_at, &trainer] {
      if (stalled_at >= 0) return;
      stalled_at = trainer.step();
      std::this_thread::sleep_for(std::chrono::seconds(2));  // 40 control periods without the learner
    });
  });
  ASSERT_TRUE(t.complete);
  EXPECT_GE(stalled_at, 100);
  const ControlTiming timing = t.trainer->timing();
  EXPECT_EQ(timing.steps, 200);
  EXPECT_EQ(timing.missed_deadlines, 0);
  EXPECT_LT(timing.jitter_max_ms, 20.0);  // not one period lost to the stall
  // the control thread kept acting during the stall: the learner found them all when it came back
  EXPECT_EQ(t.trainer->step(), 200);
}

TEST(RealTimeTrainerTest, AStoppedRunResumesItsLearningStateUnderPacketLoss) {
  Emulator e(/*packet_loss=*/0.1);
  const Config config = RunFor(e.emulator, 300, {"droq.utd=2", "droq.batch_size=32"});
  const std::filesystem::path dir = FreshDir("real_time_resume");
  std::atomic<bool> stop{false};
  Trained first = Train(config, dir, stop, [&stop](RealTimeTrainer& trainer) {
    trainer.set_update_hook([&stop, &trainer] {
      if (trainer.step() >= 150) stop = true;
    });
  });
  ASSERT_FALSE(first.complete);
  const int64_t stopped_at = first.trainer->step();
  const int64_t updates = first.trainer->counters().updates;
  EXPECT_GE(stopped_at, 150);
  EXPECT_GT(updates, 0);
  // 10% of the states lost: counted as dropped, rejected nowhere, and the control period held
  const DriverCounters driver = first.trainer->driver_counters();
  EXPECT_GT(driver.dropped, driver.received.accepted / 20);
  EXPECT_LT(driver.dropped, driver.received.accepted / 5);
  EXPECT_EQ(first.trainer->timing().missed_deadlines, 0);
  first.trainer.reset();  // the link closes, as when the program ends

  stop = false;
  const Trained second = Train(config, dir, stop, nullptr, /*resume=*/true);
  ASSERT_TRUE(second.complete);
  EXPECT_EQ(second.trainer->step(), 300);
  EXPECT_GT(second.trainer->counters().updates, updates);
  EXPECT_EQ(second.trainer->timing().steps, 300 - stopped_at);  // this session's steps
  const nlohmann::json summary = ReadJson(dir / kSummaryFile);
  EXPECT_EQ(summary["steps"], 300);
  // the run's counters are summed over its two sessions
  EXPECT_EQ(summary["sessions"], 2);
  EXPECT_EQ(summary["control_steps"], 300);
  EXPECT_EQ(summary["updates"], second.trainer->counters().updates);
  EXPECT_GT(summary["driver"]["received"].get<uint64_t>(),
            second.trainer->driver_counters().received.accepted);
  EXPECT_GE(summary["driver"]["dropped"].get<uint64_t>(), driver.dropped);
}

TEST(RealTimeTrainerTest, TheRemotesPauseHoldsCollectionAndTrainingGoesOnWithoutTheOperator) {
  Emulator e;
  const Config config = RunFor(e.emulator, 300, {"droq.utd=2", "droq.batch_size=32"});
  const std::filesystem::path dir = FreshDir("real_time_pause");
  const std::atomic<bool> stop{false};
  std::thread remote([&e] {
    std::this_thread::sleep_for(std::chrono::seconds(6));
    RemoteState up;
    up.ry = 0.8f;  // right stick up: pause
    e.emulator.SetRemote(up);
    // longer than a stand-up after a fall (about 2 s), so the control loop sees it whatever it was doing
    std::this_thread::sleep_for(std::chrono::seconds(3));
    e.emulator.SetRemote(RemoteState{});
  });
  std::vector<std::string> log;
  const Trained t = Train(config, dir, stop, nullptr, false, &log);
  remote.join();
  ASSERT_TRUE(t.complete);  // NoOperator fails the test if the operator had been asked
  EXPECT_EQ(t.trainer->step(), 300);
  EXPECT_EQ(t.trainer->timing().missed_deadlines, 0);
  EXPECT_THAT(log, ::testing::Contains(HasSubstr("paused by the remote at step")));
  EXPECT_THAT(log, ::testing::Contains(HasSubstr("collecting again")));
  // the learner fitted the fresh policy inside A before its first snapshot went to the control thread
  EXPECT_THAT(log, ::testing::Contains(HasSubstr("step 100: the policy fitted inside A = ")));
}

TEST(RealTimeTrainerTest, ALinkThatCannotHoldAnEpisodeStopsTheRunWithItsLoss) {
  Emulator e(/*packet_loss=*/0.9);
  const Config config = RunFor(e.emulator, 300, {"real.max_short_episodes=3"});
  const std::filesystem::path dir = FreshDir("real_time_livelock");
  const std::atomic<bool> stop{false};
  std::vector<std::string> log;
  try {
    Train(config, dir, stop, nullptr, false, &log);
    FAIL() << "the run went on";
  } catch (const RobotLinkFailure& failure) {
    EXPECT_THAT(failure.what(), HasSubstr("3 episodes in a row ended within a second"));
    EXPECT_THAT(failure.what(), HasSubstr("% of the robot's states"));
  }
  // every stop is logged, also those --auto-reset recovered from without the operator
  EXPECT_THAT(log, ::testing::Contains(HasSubstr("state_timeout")));
}

uint16_t FreePort() { return UdpSocket(0).local_port(); }

TEST(RealTimeTrainerTest, LearnsOnOdometryAndMeasuresTheEstimatorAgainstIt) {
  const uint16_t port = FreePort();
  Emulator e(0, port, /*odometry_loss=*/0.1);
  const Config config = RunFor(
      e.emulator, 200, {"real.velocity_source=odometry", "real.odometry_port=" + std::to_string(port)});
  const std::filesystem::path dir = FreshDir("real_time_odometry");
  const std::atomic<bool> stop{false};
  std::vector<std::string> log;
  const Trained t = Train(config, dir, stop, nullptr, false, &log);
  ASSERT_TRUE(t.complete);
  const nlohmann::json odometry = ReadJson(dir / kSummaryFile)["odometry"];
  EXPECT_GT(odometry["received"].get<int64_t>(), 200 * 5 * 0.8);  // 100 Hz less the lost tenth, ≥ 10 s
  EXPECT_EQ(odometry["missing"].get<int64_t>(), 0);               // a 100 ms gap needs 10 losses in a row
  EXPECT_EQ(odometry["episodes_ended"].get<int64_t>(), 0);
  EXPECT_GE(odometry["estimator_error_m_s"]["samples"].get<int64_t>(), 200);
  EXPECT_EQ(odometry["estimator_error_m_s"]["rmse"].size(), 3u);
  EXPECT_THAT(log, ::testing::Contains(HasSubstr("the velocity estimator against odometry over")));
}

TEST(RealTimeTrainerTest, OdometryThatStopsEndsTheEpisodeAndThenTheRun) {
  const uint16_t port = FreePort();
  Emulator e;
  std::atomic<bool> publishing{true};
  std::thread tracker([&] {  // a tracker that sends the truth for 4 s, then dies
    OdometryStreamSettings settings;
    settings.port = port;
    OdometryPublisher publisher(settings);
    const auto start = std::chrono::steady_clock::now();
    for (double now = 0; publishing && now < 4.0;
         now = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()) {
      publisher.Tick(now, e.emulator.TrueState().body_velocity, Eigen::Vector3d::Zero(), {1, 0, 0, 0});
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  });
  const Config config = RunFor(e.emulator, 2000,
                               {"real.velocity_source=odometry", "real.odometry_port=" + std::to_string(port),
                                "real.max_short_episodes=2", "real.first_state_timeout=0.5"});
  const std::filesystem::path dir = FreshDir("real_time_odometry_stops");
  const std::atomic<bool> stop{false};
  std::vector<std::string> log;
  try {
    Train(config, dir, stop, nullptr, false, &log);
    ADD_FAILURE() << "the run went on";
  } catch (const RobotLinkFailure& failure) {
    EXPECT_THAT(failure.what(), HasSubstr("2 episodes in a row ended within a second"));
    EXPECT_THAT(failure.what(), HasSubstr("the odometry stream on UDP port " + std::to_string(port)));
  }
  publishing = false;
  tracker.join();
  EXPECT_THAT(log,
              ::testing::Contains(HasSubstr("no odometry within real.odometry_timeout = 0.1 s at step")));
}

TEST(RealTimeTrainerTest, TheOperatorIsToldWhenTheRobotStoppedAnswering) {
  Emulator e;
  Config config = RunFor(e.emulator, 300);
  const std::filesystem::path dir = FreshDir("real_time_silent");
  std::vector<std::string> requests;
  auto prompt = [&requests](const std::string& request) {
    requests.push_back(request);
    if (requests.size() == 1) return true;  // stand up and start
    return false;                           // then the operator gives up
  };
  RealTimeTrainer trainer(
      config, dir, [](const std::string&) {}, prompt, RealTimeOptions{}, false);
  trainer.Connect();
  CreateRunFolder(dir, config, false);
  std::thread silence([&e] {
    std::this_thread::sleep_for(std::chrono::seconds(2));
    e.emulator.Stop();  // the robot goes dead
  });
  const std::atomic<bool> stop{false};
  EXPECT_FALSE(trainer.Run(stop));
  silence.join();
  ASSERT_EQ(requests.size(), 2u);
  EXPECT_THAT(requests[1], HasSubstr("state_timeout"));
  EXPECT_THAT(requests[1], HasSubstr("the robot stopped answering"));
}

TEST(RealTimeTrainerTest, AHotJointWithNoOperatorSitsDownFullyAndIsDampedBeforeTheRunLetsGo) {
  EmulatorSettings settings = Emulator::Settings(0);
  settings.auto_reset = false;
  settings.faults.hot_joint = 1;
  settings.faults.hot_from = 2.0;
  Go1Emulator emulator(settings);
  emulator.Start();
  // this test is about leaving the robot, not the link: on a loaded CI machine the in-process emulator
  // once stalled past the 20 ms state timeout before the joint got hot, and the driver damped instead
  const Config config = RunFor(emulator, 300, {"real.state_timeout=0.25"});
  const std::filesystem::path dir = FreshDir("real_time_hot");
  int prompts = 0;
  // the operator starts the run, then is gone (end of input) when the joint is hot
  auto prompt = [&prompts](const std::string&) { return ++prompts == 1; };
  std::vector<std::string> log;
  auto keep = [&log, mutex = std::make_shared<std::mutex>()](const std::string& line) {
    std::lock_guard lock(*mutex);
    log.push_back(line);
  };
  {
    RealTimeTrainer trainer(config, dir, keep, prompt, RealTimeOptions{}, false);
    trainer.Connect();
    CreateRunFolder(dir, config, false);
    const std::atomic<bool> stop{false};
    EXPECT_FALSE(trainer.Run(stop));
  }  // the link is closed here, as when the program exits
  const RobotState rest = emulator.TrueState();
  emulator.Stop();
  EXPECT_EQ(prompts, 2);
  EXPECT_NEAR(rest.joint_position[1], SittingPose()[1], 0.15);  // the sit-down was finished
  EXPECT_TRUE(emulator.Damped());                               // and then damped
  EXPECT_LT(rest.joint_velocity.cwiseAbs().maxCoeff(), 0.2);
  EXPECT_THAT(log, ::testing::Contains(HasSubstr("the robot is at rest")));
}

TEST(RealTimeTrainerTest, RefusesTheFallCritic) {
  Emulator e;
  const Config config = RunFor(e.emulator, 10, {"safety.weight=1"});
  try {
    RealTimeTrainer trainer(
        config, FreshDir("real_time_refused"), [](const std::string&) {}, NoOperator, {}, false);
    FAIL() << "the fall critic was accepted";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("safety.weight"));
  }
}

TEST(RealTimeTrainerTest, TheRobotSettingsComeFromRealAndRobot) {
  Config config;
  config.real.host = "10.0.0.7";
  config.real.port = 9000;
  config.real.state_size = 807;
  config.real.max_power = 321;
  config.robot.kp = 30;
  config.robot.control_dt = 0.04;
  const Go1RealSettings s = RealRobotSettings(config);
  EXPECT_EQ(s.driver.robot_host, "10.0.0.7");
  EXPECT_EQ(s.driver.robot_port, 9000);
  EXPECT_EQ(s.driver.state_size, 807u);
  EXPECT_DOUBLE_EQ(s.driver.safety.max_power, 321);
  EXPECT_DOUBLE_EQ(s.driver.safety.kp, 30);
  EXPECT_DOUBLE_EQ(s.driver.control_dt, 0.04);
}

}  // namespace
}  // namespace aprl
