// The odometry stream's receiving end on loopback: velocity, pose differences, stale and missing samples,
// and tools/odometry_sender.py speaking the documented format.
#include "aprl/robot/odometry_receiver.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <thread>

namespace aprl {
namespace {

// A receiver on a free port and a socket sending to it.
struct Stream {
  explicit Stream(OdometrySettings settings = {}) : receiver(settings), sender(0) {
    sender.SetPeer("127.0.0.1", receiver.port());
    receiver.Start();
  }
  void Send(const OdometrySample& s) { sender.Send(EncodeOdometry(s)); }
  // Waits (up to 2 s) until the receiver has accepted or refused `n` datagrams in all.
  void AwaitCount(uint64_t n) {
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (Count() < n && std::chrono::steady_clock::now() < give_up)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    ASSERT_EQ(Count(), n);
  }
  uint64_t Count() const {
    const OdometryCounters c = receiver.counters();
    return c.received + c.refused + c.stale;
  }
  OdometryReceiver receiver;
  UdpSocket sender;
};

OdometrySample Velocity(double time, const Eigen::Vector3d& v) {
  OdometrySample s;
  s.time = time;
  s.fields = kOdometryHasVelocity;
  s.velocity = v;
  return s;
}

// A pose with the trunk turned `yaw` about z.
OdometrySample Pose(double time, const Eigen::Vector3d& position, double yaw) {
  OdometrySample s;
  s.time = time;
  s.fields = kOdometryHasPose;
  s.position = position;
  s.orientation = {std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)};
  return s;
}

TEST(OdometryReceiverTest, AStepGetsTheMeanVelocitySinceThePreviousStep) {
  Stream stream;
  EXPECT_FALSE(stream.receiver.TakeVelocity());  // nothing has come yet
  stream.Send(Velocity(1.00, {0.4, 0, 0}));
  stream.Send(Velocity(1.01, {0.6, 0.2, 0}));
  stream.AwaitCount(2);
  EXPECT_LT((*stream.receiver.TakeVelocity() - Eigen::Vector3d(0.5, 0.1, 0)).norm(), 1e-6);  // float32
  // no sample since: the newest one, while it is fresh
  EXPECT_LT((*stream.receiver.TakeVelocity() - Eigen::Vector3d(0.6, 0.2, 0)).norm(), 1e-6);
  const OdometryCounters c = stream.receiver.counters();
  EXPECT_EQ(c.received, 2u);
  EXPECT_EQ(c.taken, 3u);
  EXPECT_EQ(c.missing, 1u);
}

TEST(OdometryReceiverTest, ThePoseIsDifferentiatedInTheTrunkFrameAndClipped) {
  Stream stream;
  const double quarter = M_PI / 2;  // facing world +y
  stream.Send(Pose(5.0, {1, 1, 0.3}, quarter));
  stream.AwaitCount(1);
  EXPECT_TRUE(stream.receiver.TakeVelocity()->isZero());  // the first pose is the reference
  stream.Send(Pose(5.1, {1, 1.05, 0.3}, quarter));        // 0.05 m along world +y in the senders' 0.1 s
  stream.AwaitCount(2);
  const Eigen::Vector3d v = *stream.receiver.TakeVelocity();
  EXPECT_NEAR(v.x(), 0.5, 1e-5);  // forward, in the trunk's frame
  EXPECT_NEAR(v.y(), 0.0, 1e-5);
  stream.Send(Pose(5.2, {0, 1.05, 0.3}, quarter));  // 1 m to its left (world −x) in 0.1 s: clipped
  stream.AwaitCount(3);
  EXPECT_NEAR(stream.receiver.TakeVelocity()->y(), 1.5, 1e-9);
}

TEST(OdometryReceiverTest, FromPoseIgnoresTheStreamsVelocity) {
  OdometrySettings settings;
  settings.from_pose = true;
  Stream stream(settings);
  OdometrySample a = Pose(0.0, {0, 0, 0}, 0), b = Pose(0.2, {0.1, 0, 0}, 0);
  a.fields = b.fields = kOdometryHasPose | kOdometryHasVelocity;
  a.velocity = b.velocity = {9, 9, 9};
  stream.Send(a);
  stream.AwaitCount(1);
  stream.receiver.TakeVelocity();
  stream.Send(b);
  stream.AwaitCount(2);
  EXPECT_NEAR(stream.receiver.TakeVelocity()->x(), 0.5, 1e-5);
}

TEST(OdometryReceiverTest, StaleSamplesAreRefusedAndARestartedSenderIsFollowed) {
  OdometrySettings settings;
  settings.restart_after = 0.2;
  Stream stream(settings);
  stream.Send(Velocity(10.0, {0.3, 0, 0}));
  stream.Send(Velocity(9.0, {-1, 0, 0}));   // replayed
  stream.Send(Velocity(10.0, {-1, 0, 0}));  // repeated
  stream.AwaitCount(3);
  EXPECT_EQ(stream.receiver.counters().stale, 2u);
  EXPECT_NEAR(stream.receiver.TakeVelocity()->x(), 0.3, 1e-6);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // silent past restart_after
  stream.Send(Velocity(0.5, {0.7, 0, 0}));                      // its clock began again
  stream.AwaitCount(4);
  EXPECT_EQ(stream.receiver.counters().stale, 2u);
  EXPECT_NEAR(stream.receiver.TakeVelocity()->x(), 0.7, 1e-6);
}

TEST(OdometryReceiverTest, ASampleOlderThanTheTimeoutIsNeverUsed) {
  OdometrySettings settings;
  settings.timeout = 0.05;
  Stream stream(settings);
  stream.Send(Velocity(1.0, {0.3, 0, 0}));
  stream.AwaitCount(1);
  EXPECT_TRUE(stream.receiver.TakeVelocity());
  std::this_thread::sleep_for(std::chrono::milliseconds(80));
  EXPECT_FALSE(stream.receiver.TakeVelocity());
  const OdometryCounters c = stream.receiver.counters();
  EXPECT_EQ(c.missing, 1u);
  EXPECT_GE(c.age_max_ms, 80.0);
}

TEST(OdometryReceiverTest, DatagramsThatAreNotSamplesAreCounted) {
  Stream stream;
  const uint8_t junk[] = {1, 2, 3};
  stream.sender.Send(junk);
  stream.AwaitCount(1);
  EXPECT_EQ(stream.receiver.counters().refused, 1u);
  EXPECT_FALSE(stream.receiver.heard());
}

std::string Python() {
  const char* env = std::getenv("APRL_PYTHON");
  return env != nullptr && *env != '\0' ? env : "/usr/bin/python3";
}

TEST(OdometryReceiverTest, TheDocumentedPythonSenderIsUnderstood) {
  Stream stream;
  const std::string command = Python() + " " + APRL_SOURCE_DIR + "/tools/odometry_sender.py --port " +
                              std::to_string(stream.receiver.port());
  FILE* pipe = popen(command.c_str(), "w");
  ASSERT_NE(pipe, nullptr);
  // the trunk faces world +y (yaw 90°) and moves 0.03 m along it in the tracker's 0.1 s
  std::fputs("100.0 2.0 3.00 0.3 0.70710678 0 0 0.70710678\n", pipe);
  std::fflush(pipe);
  stream.AwaitCount(1);
  stream.receiver.TakeVelocity();
  std::fputs("100.1 2.0 3.03 0.3 0.70710678 0 0 0.70710678\n", pipe);
  std::fflush(pipe);
  stream.AwaitCount(2);
  const Eigen::Vector3d v = *stream.receiver.TakeVelocity();
  EXPECT_EQ(pclose(pipe), 0) << command;
  EXPECT_NEAR(v.x(), 0.3, 1e-4);
  EXPECT_NEAR(v.y(), 0.0, 1e-4);
  EXPECT_EQ(stream.receiver.counters().refused, 0u);
}

}  // namespace
}  // namespace aprl
