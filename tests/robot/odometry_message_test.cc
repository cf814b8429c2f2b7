#include "aprl/robot/odometry_message.h"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>

namespace aprl {
namespace {

OdometrySample Sample() {
  OdometrySample s;
  s.sequence = 7;
  s.time = 12.345678901;
  s.fields = kOdometryHasVelocity | kOdometryHasPose;
  s.velocity = {0.5, -0.25, 0.125};
  s.position = {1.5, 2.0, 0.3};
  s.orientation = {0.6, 0.0, 0.0, 0.8};
  return s;
}

TEST(OdometryMessageTest, RoundTripsEveryField) {
  const std::vector<uint8_t> packet = EncodeOdometry(Sample());
  ASSERT_EQ(packet.size(), kOdometrySize);
  EXPECT_EQ(std::string(packet.begin(), packet.begin() + 4), "AOD1");
  const std::optional<OdometrySample> s = DecodeOdometry(packet);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->sequence, 7u);
  EXPECT_EQ(s->time, 12.345678901);  // float64 on the wire: the senders' time differences stay exact
  EXPECT_TRUE(s->has_velocity());
  EXPECT_TRUE(s->has_pose());
  EXPECT_EQ(s->velocity, Eigen::Vector3d(0.5, -0.25, 0.125));
  EXPECT_NEAR((s->position - Eigen::Vector3d(1.5, 2.0, 0.3)).norm(), 0, 1e-6);
  EXPECT_NEAR((s->orientation - Eigen::Vector4d(0.6, 0, 0, 0.8)).norm(), 0, 1e-6);
}

TEST(OdometryMessageTest, TheLayoutIsTheDocumentedOne) {
  const std::vector<uint8_t> packet = EncodeOdometry(Sample());
  float vx;
  std::memcpy(&vx, packet.data() + 20, 4);
  EXPECT_EQ(vx, 0.5f);
  float qz;
  std::memcpy(&qz, packet.data() + 56, 4);
  EXPECT_EQ(qz, 0.8f);
  uint32_t fields;
  std::memcpy(&fields, packet.data() + 16, 4);
  EXPECT_EQ(fields, 3u);
}

TEST(OdometryMessageTest, RefusesWhatIsNotASampleAndSaysWhy) {
  std::string why;
  std::vector<uint8_t> packet = EncodeOdometry(Sample());
  packet.pop_back();
  EXPECT_FALSE(DecodeOdometry(packet, &why));
  EXPECT_EQ(why, "59 bytes, not 60");

  packet = EncodeOdometry(Sample());
  packet[0] = 'X';
  EXPECT_FALSE(DecodeOdometry(packet, &why));
  EXPECT_EQ(why, "no \"AOD1\" magic");

  OdometrySample none = Sample();
  none.fields = 0;
  EXPECT_FALSE(DecodeOdometry(EncodeOdometry(none), &why));
  EXPECT_NE(why.find("neither"), std::string::npos);

  OdometrySample nan = Sample();
  nan.velocity.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(DecodeOdometry(EncodeOdometry(nan), &why));
  EXPECT_EQ(why, "a value that is not finite");
  nan.fields = kOdometryHasPose;  // the velocity is not marked valid: its value does not matter
  EXPECT_TRUE(DecodeOdometry(EncodeOdometry(nan)));

  OdometrySample zero = Sample();
  zero.orientation.setZero();
  EXPECT_FALSE(DecodeOdometry(EncodeOdometry(zero), &why));
}

}  // namespace
}  // namespace aprl
