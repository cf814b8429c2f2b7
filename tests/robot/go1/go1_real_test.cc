// The Robot interface over the link, against the emulator on loopback, in real time.
#include "aprl/robot/go1/go1_real.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "aprl/robot/go1/go1_emulator.h"

namespace aprl {
namespace {

struct Rig {
  Rig() : emulator(EmulatorAt()), robot(RealFor(emulator)) { emulator.Start(); }
  ~Rig() {
    robot.driver().Stop();
    emulator.Stop();
  }
  static EmulatorSettings EmulatorAt() {
    EmulatorSettings e;
    e.port = 0;
    e.sim.scene = std::string(APRL_SOURCE_DIR) + "/assets/go1/scene_flat.xml";
    return e;
  }
  static Go1RealSettings RealFor(const Go1Emulator& emulator) {
    Go1RealSettings s;
    s.driver.robot_host = "127.0.0.1";
    s.driver.robot_port = emulator.port();
    s.driver.local_port = 0;
    return s;
  }
  Go1Emulator emulator;
  Go1Real robot;
};

TEST(Go1RealTest, StandsAtTwentyHertzOnSchedule) {
  Rig rig;
  rig.robot.Reset(NominalPose());
  RobotState reading;
  for (int k = 0; k < 60; ++k) reading = rig.robot.Act(NominalPose());  // 3 s
  const ControlTiming t = rig.robot.timing();
  std::printf("20 Hz control: jitter p50 %.3f ms, p99 %.3f ms, max %.3f ms, missed %lld\n", t.jitter_p50_ms,
              t.jitter_p99_ms, t.jitter_max_ms, static_cast<long long>(t.missed_deadlines));
  EXPECT_EQ(t.steps, 60);
  EXPECT_EQ(t.missed_deadlines, 0);
  EXPECT_LT(t.jitter_p99_ms, 10.0);  // of 60 samples, on a machine that may be running other tests
  EXPECT_GT(rig.emulator.TrunkHeight(), 0.2);
  EXPECT_LT(reading.body_velocity.norm(), 0.1);  // standing still, as estimated
  EXPECT_LT((reading.joint_position - NominalPose()).cwiseAbs().maxCoeff(), 0.4);  // PD sag under the weight
  EXPECT_EQ(rig.robot.driver().mode(), DriverMode::kActive);
}

TEST(Go1RealTest, ALateCallerMissesADeadlineAndTheScheduleRestarts) {
  Rig rig;
  rig.robot.Reset(NominalPose());
  rig.robot.Act(NominalPose());
  std::this_thread::sleep_for(std::chrono::milliseconds(80));  // a stalled control step
  rig.robot.Act(NominalPose());
  rig.robot.Act(NominalPose());
  EXPECT_EQ(rig.robot.timing().missed_deadlines, 1);
}

TEST(Go1RealTest, NoRobotIsAClearError) {
  Go1RealSettings s;
  s.driver.robot_host = "127.0.0.1";
  s.driver.robot_port = 9;  // nothing answers there
  s.driver.local_port = 0;
  s.first_state_timeout = 0.2;
  Go1Real robot(s);
  try {
    robot.Reset(NominalPose());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no state from the Go1 at 127.0.0.1:9"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace aprl
