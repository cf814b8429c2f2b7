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

// A free UDP port now (the emulator must know where to send odometry before the receiver exists).
uint16_t FreePort() { return UdpSocket(0).local_port(); }

// The emulator publishing its truth as odometry at 100 Hz, and a Go1Real whose velocity is that odometry
// (or, with use_odometry false, its own estimate, the odometry only measuring it).
struct OdometryRig {
  explicit OdometryRig(bool from_pose = false, double loss = 0, bool use_odometry = true)
      : port(FreePort()),
        emulator(EmulatorAt(port, loss)),
        robot(RealFor(emulator, port, from_pose, use_odometry)) {
    emulator.Start();
  }
  ~OdometryRig() {
    robot.driver().Stop();
    emulator.Stop();
  }
  static EmulatorSettings EmulatorAt(uint16_t port, double loss) {
    EmulatorSettings e = Rig::EmulatorAt();
    e.odometry.port = port;
    e.odometry.loss = loss;
    return e;
  }
  static Go1RealSettings RealFor(const Go1Emulator& emulator, uint16_t port, bool from_pose,
                                 bool use_odometry) {
    Go1RealSettings s = Rig::RealFor(emulator);
    s.odometry = true;
    s.use_odometry = use_odometry;
    s.odometry_stream.port = port;
    s.odometry_stream.from_pose = from_pose;
    return s;
  }
  uint16_t port;
  Go1Emulator emulator;
  Go1Real robot;
};

// The nominal pose with every thigh 0.3 rad further back: held by the legs' PD, it moves the trunk.
JointVector ThighsLeanedBack() {
  JointVector lean = NominalPose();
  for (int leg = 0; leg < kNumLegs; ++leg) lean[3 * leg + 1] += 0.3;
  return lean;
}

// Pushes the standing robot forward with its own legs' PD: a target leaning the thighs back makes the trunk
// move, so velocities are not all zero; checks each reading's velocity against the emulator's truth.
void ExpectVelocityFollowsTheTruth(OdometryRig& rig, double tolerance) {
  rig.robot.Reset(NominalPose());
  const JointVector lean = ThighsLeanedBack();
  double largest_error = 0, largest_speed = 0;
  for (int k = 0; k < 40; ++k) {
    const RobotState reading = rig.robot.Act(k % 20 < 10 ? lean : NominalPose());
    ASSERT_FALSE(rig.robot.odometry_missing()) << "step " << k;
    const Eigen::Vector3d truth = rig.emulator.TrueState().body_velocity;
    EXPECT_EQ(reading.reference_velocity, reading.body_velocity) << "step " << k;  // the odometry, twice
    largest_error = std::max(largest_error, (reading.body_velocity - truth).norm());
    largest_speed = std::max(largest_speed, truth.norm());
  }
  std::printf("odometry against the truth: largest error %.3f m/s at speeds up to %.3f m/s\n", largest_error,
              largest_speed);
  EXPECT_GT(largest_speed, 0.05);  // the trunk did move
  EXPECT_LT(largest_error, tolerance);
  EXPECT_EQ(rig.robot.estimator_error().samples, 41);  // the reset's reading and every step's
  EXPECT_EQ(rig.robot.odometry()->counters().missing, 0u);
}

TEST(Go1RealTest, TheVelocityIsTheEmulatorsOdometry) {
  OdometryRig rig;
  // the mean of the stream's samples over the control period against the truth at its end
  ExpectVelocityFollowsTheTruth(rig, 0.15);
}

TEST(Go1RealTest, TheOdometrysPoseDifferentiatedGivesTheVelocity) {
  OdometryRig rig(/*from_pose=*/true);
  ExpectVelocityFollowsTheTruth(rig, 0.15);
}

TEST(Go1RealTest, WithTheEstimatorTheOdometryIsTheReferenceBesideIt) {
  OdometryRig rig(/*from_pose=*/false, /*loss=*/0, /*use_odometry=*/false);
  rig.robot.Reset(NominalPose());
  const JointVector lean = ThighsLeanedBack();
  double largest_error = 0, largest_difference = 0;
  for (int k = 0; k < 20; ++k) {
    const RobotState reading = rig.robot.Act(k < 10 ? lean : NominalPose());
    ASSERT_TRUE(reading.reference_velocity.allFinite()) << "step " << k;
    const Eigen::Vector3d truth = rig.emulator.TrueState().body_velocity;
    largest_error = std::max(largest_error, (reading.reference_velocity - truth).norm());
    largest_difference =
        std::max(largest_difference, (reading.reference_velocity - reading.body_velocity).norm());
  }
  EXPECT_LT(largest_error, 0.15);      // the reference is the odometry
  EXPECT_GT(largest_difference, 0.0);  // and the velocity the estimator's own
  EXPECT_EQ(rig.robot.estimator_error().samples, 21);
}

TEST(Go1RealTest, OdometryThatStopsIsMissingNotReused) {
  OdometryRig rig;
  rig.robot.Reset(NominalPose());
  rig.robot.Act(NominalPose());
  EXPECT_FALSE(rig.robot.odometry_missing());
  rig.emulator.Stop();  // the tracker and the robot both go quiet; the odometry's timeout is the shorter
  for (int k = 0; k < 3; ++k) rig.robot.Act(NominalPose());
  EXPECT_TRUE(rig.robot.odometry_missing());
  EXPECT_GE(rig.robot.odometry()->counters().missing, 1u);
}

TEST(Go1RealTest, NoOdometryIsAClearError) {
  Rig plain;  // a robot, but nobody sends odometry
  Go1RealSettings s = Rig::RealFor(plain.emulator);
  s.odometry = s.use_odometry = true;
  s.first_state_timeout = 0.2;
  plain.robot.driver().Stop();  // one driver talks to the emulator at a time
  Go1Real robot(s);
  try {
    robot.Reset(NominalPose());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(
        std::string(e.what()).find("no odometry on UDP port " + std::to_string(robot.odometry()->port())),
        std::string::npos)
        << e.what();
  }
  robot.driver().Stop();
}

}  // namespace
}  // namespace aprl
