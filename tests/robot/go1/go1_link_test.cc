// The driver and the emulator on loopback: the link, the watchdogs and the faults, in real time.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <functional>
#include <thread>

#include "aprl/robot/go1/go1_driver.h"
#include "aprl/robot/go1/go1_emulator.h"

namespace aprl {
namespace {

using Clock = std::chrono::steady_clock;

EmulatorSettings Emulator(const EmulatorFaults& faults = {}) {
  EmulatorSettings e;
  e.port = 0;
  e.sim.scene = std::string(APRL_SOURCE_DIR) + "/assets/go1/scene_flat.xml";
  e.faults = faults;
  return e;
}

Go1DriverSettings DriverFor(const Go1Emulator& emulator) {
  Go1DriverSettings d;
  d.robot_host = "127.0.0.1";
  d.robot_port = emulator.port();
  d.local_port = 0;
  return d;
}

Go1DriverSettings Adjusted(Go1DriverSettings d, const std::function<void(Go1DriverSettings&)>& adjust) {
  if (adjust) adjust(d);
  return d;
}

// An emulator and a driver talking to it, both running; stopped (driver first) when the rig ends.
struct Link {
  explicit Link(const EmulatorFaults& faults = {}, const std::function<void(Go1DriverSettings&)>& adjust = {})
      : emulator(Emulator(faults)), driver(Adjusted(DriverFor(emulator), adjust)) {
    emulator.Start();
    driver.Start();
  }
  ~Link() {
    driver.Stop();
    emulator.Stop();
  }
  Go1Emulator emulator;
  Go1Driver driver;
};

// Sends the nominal pose at 20 Hz for `seconds`, calling `each` after every target.
void Stand(
    Go1Driver& driver, double seconds, const std::function<void()>& each = [] {}) {
  const auto start = Clock::now();
  for (int k = 0; Clock::now() - start < std::chrono::duration<double>(seconds); ++k) {
    driver.SetTarget(NominalPose());
    each();
    std::this_thread::sleep_until(start + std::chrono::milliseconds(50 * (k + 1)));
  }
}

TEST(Go1LinkTest, DriverHoldsTheEmulatedRobotStanding) {
  Link link;
  Go1Emulator& emulator = link.emulator;
  Go1Driver& driver = link.driver;
  Stand(driver, 2.0);
  const DriverCounters c = driver.counters();
  const EmulatorCounters e = emulator.counters();
  driver.Stop();
  emulator.Stop();
  std::printf(
      "500 Hz driver loop over 2 s: %llu cycles, wake-up jitter p50 %.3f ms, p99 %.3f ms, max %.3f ms, "
      "%llu late%s\n",
      static_cast<unsigned long long>(c.cycles), c.jitter_p50_ms, c.jitter_p99_ms, c.jitter_max_ms,
      static_cast<unsigned long long>(c.late_cycles), c.realtime ? " (SCHED_FIFO)" : "");
  EXPECT_EQ(driver.mode(), DriverMode::kActive);
  EXPECT_GT(emulator.TrunkHeight(), 0.2);  // standing (env-check's range is 0.20-0.32 m)
  EXPECT_GT(c.sent, 800u);                 // 500 Hz
  EXPECT_GT(c.received.accepted, 1500u);   // 1 kHz
  EXPECT_EQ(c.received.rejected(), 0u);
  EXPECT_EQ(e.commands.rejected(), 0u);
  EXPECT_GT(e.commands.accepted, 800u);
  EXPECT_EQ(c.interventions[Intervention::kStateTimeout], 0u);
  // the emulator's loop asks for the same real-time priority as the driver's, and counts its late ticks
  EXPECT_EQ(e.realtime, c.realtime);
  std::printf("emulator: %llu late ticks of %llu\n", static_cast<unsigned long long>(e.late_ticks),
              static_cast<unsigned long long>(e.steps));
}

TEST(Go1LinkTest, SilentRobotMeansDampingWithin25Ms) {
  EmulatorFaults faults;
  faults.silent_from = 1.0;
  faults.silent_seconds = 0.5;
  Link link(faults);
  Go1Emulator& emulator = link.emulator;
  Go1Driver& driver = link.driver;
  Stand(driver, 1.4);
  const DriverCounters c = driver.counters();
  driver.Stop();
  emulator.Stop();
  EXPECT_EQ(driver.mode(), DriverMode::kDamping);
  EXPECT_EQ(c.interventions[Intervention::kStateTimeout], 1u);
  EXPECT_GE(c.stop_state_age_ms, 20.0);  // the configured 20 ms, then the next 2 ms cycle
  EXPECT_LT(c.stop_state_age_ms, 25.0);
}

TEST(Go1LinkTest, PacketLossIsCountedAndTrainingContinues) {
  EmulatorFaults faults;
  faults.packet_loss = 0.1;
  Link link(faults);
  Go1Emulator& emulator = link.emulator;
  Go1Driver& driver = link.driver;
  Stand(driver, 2.0);
  emulator.Stop();  // nothing more in flight
  std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const DriverCounters c = driver.counters();
  const EmulatorCounters e = emulator.counters();
  driver.Stop();
  EXPECT_GT(e.states_lost, 100u);
  // the driver sees a loss as a gap in the robot's tick; losses after the last packet it got are unseen
  EXPECT_LE(c.dropped, e.states_lost);
  EXPECT_GE(c.dropped + 3, e.states_lost);
  EXPECT_EQ(c.received.accepted, e.states_sent);
  EXPECT_EQ(c.interventions[Intervention::kStateTimeout], 0u);
}

TEST(Go1LinkTest, CorruptedPacketsAreRejectedAndCounted) {
  EmulatorFaults faults;
  faults.corrupt = 0.2;
  Link link(faults);
  Go1Emulator& emulator = link.emulator;
  Go1Driver& driver = link.driver;
  Stand(driver, 1.0);
  emulator.Stop();
  std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const DriverCounters c = driver.counters();
  const EmulatorCounters e = emulator.counters();
  driver.Stop();
  EXPECT_GT(e.states_corrupted, 100u);
  EXPECT_EQ(c.received.bad_crc, e.states_corrupted);
  EXPECT_EQ(c.received.accepted + c.received.bad_crc, e.states_sent);
}

TEST(Go1LinkTest, NoNewTargetMeansDamping) {
  Link link;
  Go1Driver& driver = link.driver;
  Stand(driver, 0.5);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(driver.mode(), DriverMode::kDamping);
  EXPECT_EQ(driver.counters().interventions[Intervention::kTargetTimeout], 1u);
  driver.ClearStop();
  Stand(driver, 0.3);
  EXPECT_EQ(driver.mode(), DriverMode::kActive);
}

TEST(Go1LinkTest, RelaxDampsWithoutAnInterventionUntilCleared) {
  Link link;
  Go1Driver& driver = link.driver;
  Stand(driver, 0.3);
  driver.Relax();
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(driver.mode(), DriverMode::kDamping);
  EXPECT_FALSE(driver.stop_reason().has_value());
  uint64_t interventions = 0;
  for (uint64_t n : driver.counters().interventions.count) interventions += n;
  EXPECT_EQ(interventions, driver.counters().interventions[Intervention::kTorqueCutoff] +
                               driver.counters().interventions[Intervention::kJointLimit]);
  driver.ClearStop();
  Stand(driver, 0.2);
  EXPECT_EQ(driver.mode(), DriverMode::kActive);
}

TEST(Go1LinkTest, TheVelocityEstimateOfAStandingRobotIsNearZero) {
  Link link;
  Go1Driver& driver = link.driver;
  Stand(driver, 1.0);
  driver.ResetVelocity();
  double worst = 0;
  Stand(driver, 1.0, [&] { worst = std::max(worst, driver.TakeVelocity().norm()); });
  EXPECT_LT(worst, 0.1);
}

TEST(Go1LinkTest, HotJointSitsDownAndWaitsForTheOperator) {
  EmulatorFaults faults;
  faults.hot_joint = 4;
  faults.hot_from = 0.5;
  Link link(faults);
  Go1Emulator& emulator = link.emulator;
  Go1Driver& driver = link.driver;
  Stand(driver, 3.0);
  EXPECT_EQ(driver.mode(), DriverMode::kSitting);
  EXPECT_EQ(driver.counters().interventions[Intervention::kTemperature], 1u);
  EXPECT_EQ(driver.stop_reason(), Intervention::kTemperature);
  driver.Relax();  // a safety stop stays what it is
  EXPECT_EQ(driver.mode(), DriverMode::kSitting);
  const RobotState sitting = emulator.TrueState();
  EXPECT_NEAR(sitting.joint_position[1], SittingPose()[1], 0.15);  // FR thigh folded
}

TEST(Go1LinkTest, RemotePausesAndStops) {
  Link link;
  Go1Emulator& emulator = link.emulator;
  Go1Driver& driver = link.driver;
  Stand(driver, 0.3);
  RemoteState remote;
  remote.ry = 0.8f;
  emulator.SetRemote(remote);
  Stand(driver, 0.2);
  EXPECT_TRUE(driver.paused());
  remote.ry = 0;
  emulator.SetRemote(remote);
  Stand(driver, 0.2);
  EXPECT_EQ(driver.mode(), DriverMode::kActive);
  remote.buttons = kButtonL2 | kButtonB;
  emulator.SetRemote(remote);
  Stand(driver, 0.2);
  EXPECT_EQ(driver.mode(), DriverMode::kDamping);
  EXPECT_EQ(driver.counters().interventions[Intervention::kEmergencyStop], 1u);
}

TEST(Go1LinkTest, ReplayedStatesAreRefusedAsStale) {
  Link link;
  Go1Emulator& emulator = link.emulator;
  Go1Driver& driver = link.driver;
  Stand(driver, 0.5);
  // Genuine-looking old states (valid header and CRC, an early tick, every joint at 0) from elsewhere.
  UdpSocket replayer(0);
  replayer.SetPeer("127.0.0.1", driver.local_port());
  LowState old;
  old.tick = 5;
  const std::vector<uint8_t> packet = EncodeLowState(old);
  int replayed = 0;
  Stand(driver, 0.5, [&] { replayed += replayer.Send(packet) ? 1 : 0; });
  emulator.Stop();
  std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const DriverCounters c = driver.counters();
  const EmulatorCounters e = emulator.counters();
  driver.Stop();
  EXPECT_EQ(replayed, 10);
  EXPECT_EQ(c.stale, 10u);
  EXPECT_EQ(c.received.accepted, e.states_sent + 10);  // valid packets, refused for their tick
  EXPECT_LE(c.dropped, 3u);  // no lost states: the old ticks did not reset the count
  EXPECT_EQ(driver.mode(), DriverMode::kActive);
  EXPECT_GT(emulator.TrunkHeight(), 0.2);
}

TEST(Go1LinkTest, TheTickWrapsAndARestartedRobotIsFollowed) {
  UdpSocket robot(0);
  Go1DriverSettings settings;
  settings.robot_host = "127.0.0.1";
  settings.robot_port = robot.local_port();
  settings.local_port = 0;
  Go1Driver driver(settings);
  driver.Start();
  robot.SetPeer("127.0.0.1", driver.local_port());
  auto send = [&](std::initializer_list<uint32_t> ticks) {
    for (uint32_t tick : ticks) {
      LowState s;
      s.tick = tick;
      robot.Send(EncodeLowState(s));
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  };
  send({0xFFFFFFFDu, 0xFFFFFFFEu, 0xFFFFFFFFu, 0u, 1u, 3u});
  DriverCounters c = driver.counters();
  EXPECT_EQ(c.received.accepted, 6u);
  EXPECT_EQ(c.stale, 0u);
  EXPECT_EQ(c.dropped, 1u);  // tick 2
  send({2u, 0xFFFFFFFFu});   // backwards: stale
  EXPECT_EQ(driver.counters().stale, 2u);
  // After more than a second of silence a smaller tick is a restarted robot, followed from there.
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  send({1u, 2u});
  c = driver.counters();
  driver.Stop();
  EXPECT_EQ(c.stale, 2u);
  EXPECT_EQ(c.received.accepted, 10u);
  EXPECT_EQ(c.dropped, 1u);
}

TEST(Go1LinkTest, ALatencyThatBuildsUpMeansDamping) {
  EmulatorFaults faults;
  faults.extra_latency = 0.1;
  faults.latency_from = 1.0;
  // a watchdog slower than the delay, so that the states' 100 ms pause is not what stops the robot
  Link link(faults, [](Go1DriverSettings& d) { d.safety.state_timeout = 0.3; });
  Go1Driver& driver = link.driver;
  Stand(driver, 0.9);
  const DriverCounters before = driver.counters();
  Stand(driver, 0.6);
  const DriverCounters c = driver.counters();
  driver.Stop();
  EXPECT_LT(before.delay_p99_ms, 10.0);
  EXPECT_EQ(driver.mode(), DriverMode::kDamping);
  EXPECT_EQ(c.interventions[Intervention::kStateDelay], 1u);
  EXPECT_EQ(c.interventions[Intervention::kStateTimeout], 0u);
  EXPECT_GT(c.delay_max_ms, 90.0);
  EXPECT_EQ(driver.stop_reason(), Intervention::kStateDelay);
}

}  // namespace
}  // namespace aprl
