// MujocoGo1 behaviour: reset placement, standing, torque limits, interpolation, push, latency, determinism
// and checkpoints (spec/reference_behaviour.md §1.7, §1.8, §2.6, §2.7).
#include "aprl/robot/mujoco_go1.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "aprl/core/error.h"
#include "aprl/core/random.h"
#include "robot/mujoco_test_util.h"

namespace aprl {
namespace {

// Every robot a test makes is checked for engine warnings when the test ends.
class MujocoGo1Test : public testing::Test {
 protected:
  MujocoGo1& MakeRobot(const SimSettings& sim = FlatSim(), const RobotSettings& robot = {},
                       uint64_t seed = 0) {
    robots_.push_back(std::make_unique<MujocoGo1>(sim, robot, seed));
    return *robots_.back();
  }
  void TearDown() override {
    for (const auto& robot : robots_) ExpectNoMujocoWarnings(robot->data());
  }

 private:
  std::vector<std::unique_ptr<MujocoGo1>> robots_;
};

SimSettings NoPush() {
  SimSettings sim = FlatSim();
  sim.push_force_fraction = 0;
  return sim;
}

// The reference's 5 ms physics step: 10 instead of 25 substeps keeps the long determinism and checkpoint
// runs fast, and neither property depends on the step.
SimSettings CoarseSim() {
  SimSettings sim = FlatSim();
  sim.physics_dt = 0.005;
  return sim;
}

// Targets around the nominal pose, inside the joint limits.
JointVector RandomTarget(Rng& rng) {
  JointVector t = NominalPose();
  for (int j = 0; j < kNumJoints; ++j) t[j] += rng.Uniform(-0.4, 0.4);
  return t.cwiseMax(JointLowerLimits()).cwiseMin(JointUpperLimits());
}

bool BitIdentical(const RobotState& a, const RobotState& b) {
  return a.joint_position == b.joint_position && a.joint_velocity == b.joint_velocity &&
         a.joint_torque == b.joint_torque && a.orientation == b.orientation && a.gyro == b.gyro &&
         a.accelerometer == b.accelerometer && a.body_velocity == b.body_velocity &&
         a.foot_force == b.foot_force && a.time == b.time;
}

bool SameSimulation(const MujocoGo1& a, const MujocoGo1& b) {
  const int nq = a.model()->nq, nv = a.model()->nv;
  return std::memcmp(a.data()->qpos, b.data()->qpos, nq * sizeof(double)) == 0 &&
         std::memcmp(a.data()->qvel, b.data()->qvel, nv * sizeof(double)) == 0;
}

TEST_F(MujocoGo1Test, ResetPlacesTheTrunkAtTheLowestContactFreeHeight) {
  MujocoGo1& robot = MakeRobot();
  const RobotState s = robot.Reset(NominalPose());
  EXPECT_NEAR(robot.trunk_position().z(), 0.325, 0.006);
  EXPECT_EQ(robot.data()->ncon, 0);
  EXPECT_EQ(s.joint_position, NominalPose());
  EXPECT_EQ(s.joint_velocity, JointVector::Zero());
  EXPECT_EQ(s.orientation, Eigen::Vector4d(1, 0, 0, 0));
  EXPECT_EQ(s.foot_force, Eigen::Vector4d::Zero());
  EXPECT_EQ(s.time, 0.0);
  EXPECT_EQ(robot.set_point(), NominalPose());
  // one step lower must touch the ground
  mjData* d = robot.data();
  d->qpos[2] -= 0.01;
  mj_forward(robot.model(), d);
  EXPECT_GT(d->ncon, 0);
}

TEST_F(MujocoGo1Test, StandsUprightOnItsFeetHoldingTheNominalPose) {
  MujocoGo1& robot = MakeRobot(NoPush());
  robot.Reset(NominalPose());
  const int steps = static_cast<int>(5.0 / robot.control_dt());
  Eigen::Vector4d last_second_force = Eigen::Vector4d::Zero();
  RobotState s;
  for (int i = 0; i < steps; ++i) {
    s = robot.Act(NominalPose());
    if (i >= steps - 20) last_second_force += s.foot_force / 20;
  }
  const double height = robot.trunk_position().z();
  const double weight = robot.total_mass() * 9.81;
  std::cout << "standing: trunk z " << height << " m, foot force " << last_second_force.transpose()
            << " N (sum " << last_second_force.sum() << " N, weight " << weight << " N)\n";
  EXPECT_GT(height, 0.20);
  EXPECT_LT(height, 0.32);
  EXPECT_NEAR(last_second_force.sum(), weight, 0.1 * weight);
  // upright: body z axis within ~8° of vertical, and at rest
  const Eigen::Vector4d q = s.orientation;
  EXPECT_GT(1 - 2 * (q[1] * q[1] + q[2] * q[2]), std::cos(0.14));
  EXPECT_LT(robot.trunk_velocity_world().norm(), 0.01);
  // only the feet touch anything
  const mjModel* m = robot.model();
  for (int c = 0; c < robot.data()->ncon; ++c) {
    const mjContact& contact = robot.data()->contact[c];
    EXPECT_TRUE(m->geom_priority[contact.geom1] == 1 || m->geom_priority[contact.geom2] == 1)
        << mj_id2name(m, mjOBJ_GEOM, contact.geom1) << " touches "
        << mj_id2name(m, mjOBJ_GEOM, contact.geom2);
  }
  for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_GT(last_second_force[leg], 5.0) << kLegNames[leg];
}

// The random push is on by default: the robot stays upright on its own feet, trunk well off the ground.
// (The rear calves may come down onto the ground under the push, with the reference's solver too.)
TEST_F(MujocoGo1Test, StaysUprightUnderTheRandomPush) {
  MujocoGo1& robot = MakeRobot();
  robot.Reset(NominalPose());
  const int steps = static_cast<int>(10.0 / robot.control_dt());
  double lowest = 1, least_up = 1, last_second_force = 0;
  for (int i = 0; i < steps; ++i) {
    const RobotState s = robot.Act(NominalPose());
    const Eigen::Vector4d& q = s.orientation;
    least_up = std::min(least_up, 1 - 2 * (q[1] * q[1] + q[2] * q[2]));
    if (i >= 20) lowest = std::min(lowest, robot.trunk_position().z());
    if (i >= steps - 20) last_second_force += s.foot_force.sum() / 20;
  }
  const double weight = robot.total_mass() * 9.81;
  std::cout << "pushed: lowest trunk z " << lowest << " m, feet carry " << last_second_force << " N of "
            << weight << " N in the last second\n";
  EXPECT_GT(least_up, std::cos(0.14));
  EXPECT_GT(lowest, 0.20);
  EXPECT_GT(last_second_force, 0.7 * weight);
}

// Loaded feet hold their place on the ground: the contact solver's friction, with noslip, must not let a
// quiet stance creep. Measured over 4 s (from 1 s, when the drop has settled): the reference's solver
// settings 0.3 mm, the defaults (one noslip pass) 5.9 mm, two passes 0.6 mm.
TEST_F(MujocoGo1Test, StandingFeetStayWhereTheyAre) {
  MujocoGo1& robot = MakeRobot(NoPush());
  robot.Reset(NominalPose());
  const mjModel* m = robot.model();
  const auto feet = [&] {
    std::array<Eigen::Vector2d, kNumLegs> xy;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const int g = mj_name2id(m, mjOBJ_GEOM, (std::string(kLegNames[leg]) + "_foot").c_str());
      xy[leg] = Eigen::Map<const Eigen::Vector2d>(robot.data()->geom_xpos + 3 * g);
    }
    return xy;
  };
  for (int i = 0; i < 20; ++i) robot.Act(NominalPose());
  const auto settled = feet();
  for (int i = 0; i < 80; ++i) robot.Act(NominalPose());
  const auto later = feet();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_LT((later[leg] - settled[leg]).norm(), 0.010) << kLegNames[leg];
  }
}

// What the contact hook below saw: contacts between the trunk and a thigh or calf, on any substep.
struct TrunkLegContacts {
  int trunk = -1;
  std::vector<int> leg_bodies;
  int count = 0;
  int substeps = 0;
};
TrunkLegContacts* g_trunk_leg = nullptr;

// mjcb_control runs inside every mj_step2, when d->contact holds that substep's contacts.
void CountTrunkLegContacts(const mjModel* m, mjData* d) {
  if (g_trunk_leg == nullptr) return;
  ++g_trunk_leg->substeps;
  for (int c = 0; c < d->ncon; ++c) {
    const int b1 = m->geom_bodyid[d->contact[c].geom1], b2 = m->geom_bodyid[d->contact[c].geom2];
    for (const int leg : g_trunk_leg->leg_bodies) {
      if ((b1 == g_trunk_leg->trunk && b2 == leg) || (b2 == g_trunk_leg->trunk && b1 == leg)) {
        ++g_trunk_leg->count;
      }
    }
  }
}

// go1.xml excludes trunk-thigh and trunk-calf contacts to save collision tests; this checks, with the
// exclusions lifted, that such contacts indeed never happen, however wild the joint targets.
TEST_F(MujocoGo1Test, TheTrunkNeverTouchesAThighOrCalf) {
  MujocoGo1& robot = MakeRobot();
  // the robot owns its model; lifting the exclusions in place is the point of this test
  mjModel* m = const_cast<mjModel*>(robot.model());
  ASSERT_EQ(m->nexclude, 2 * kNumLegs);
  m->nexclude = 0;
  TrunkLegContacts seen;
  seen.trunk = mj_name2id(m, mjOBJ_BODY, "trunk");
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (const char* part : {"_thigh", "_calf"}) {
      seen.leg_bodies.push_back(mj_name2id(m, mjOBJ_BODY, (std::string(kLegNames[leg]) + part).c_str()));
    }
  }
  g_trunk_leg = &seen;
  mjcb_control = CountTrunkLegContacts;
  robot.Reset(NominalPose());
  Rng rng(19, "targets");
  const JointVector lower = JointLowerLimits(), upper = JointUpperLimits();
  for (int i = 0; i < 1200; ++i) {
    JointVector target;
    for (int j = 0; j < kNumJoints; ++j) {
      // a third of the steps uniform over the joint ranges, the rest up to 1 rad around the nominal pose
      target[j] = i % 3 == 0 ? rng.Uniform(lower[j], upper[j]) : NominalPose()[j] + rng.Uniform(-1.0, 1.0);
    }
    const RobotState s = robot.Act(target.cwiseMax(lower).cwiseMin(upper));
    const Eigen::Vector4d& q = s.orientation;
    if (robot.trunk_position().z() < 0.12 || 1 - 2 * (q[1] * q[1] + q[2] * q[2]) < 0.5) {
      robot.Reset(NominalPose());
    }
  }
  mjcb_control = nullptr;
  g_trunk_leg = nullptr;
  EXPECT_GT(seen.substeps, 1200 * robot.substeps() - 1);
  EXPECT_EQ(seen.count, 0);
}

TEST_F(MujocoGo1Test, TorquesNeverExceedTheProtectedLimit) {
  RobotSettings settings;
  settings.power_protect_factor = 0.3;  // tight enough that random targets saturate it
  MujocoGo1& robot = MakeRobot(FlatSim(), settings);
  robot.Reset(NominalPose());
  Rng rng(7, "targets");
  double largest = 0;
  for (int i = 0; i < 60; ++i) {
    const RobotState s = robot.Act(RandomTarget(rng));
    for (int j = 0; j < kNumJoints; ++j) {
      const double limit = settings.actuator_torque_limit[j % 3] * settings.power_protect_factor;
      EXPECT_LE(std::abs(s.joint_torque[j]), limit) << "joint " << j << " step " << i;
      largest = std::max(largest, std::abs(s.joint_torque[j]) / limit);
    }
  }
  EXPECT_DOUBLE_EQ(largest, 1.0);  // the clip was reached
}

TEST_F(MujocoGo1Test, SetPointCoversTheInterpolationFractionOfTheStep) {
  for (const double fraction : {1.0, 0.4}) {
    RobotSettings settings;
    settings.kd = 0;
    settings.interpolation_fraction = fraction;
    MujocoGo1& robot = MakeRobot(NoPush(), settings);
    robot.Reset(NominalPose());
    JointVector target = NominalPose();
    target[1] += 0.5;  // FR thigh
    target[5] += 0.3;  // FL calf
    robot.Act(target);
    const JointVector expected = NominalPose() + fraction * (target - NominalPose());
    EXPECT_LT((robot.set_point() - expected).cwiseAbs().maxCoeff(), 1e-12) << "fraction " << fraction;
    // the next period starts from the new target, even where the set-point fell short of it
    robot.Act(target);
    EXPECT_LT((robot.set_point() - target).cwiseAbs().maxCoeff(), 1e-12) << "fraction " << fraction;
  }
}

TEST_F(MujocoGo1Test, PdTorqueFollowsTheSetPoint) {
  RobotSettings settings;
  settings.kd = 0;
  MujocoGo1& robot = MakeRobot(NoPush(), settings);
  robot.Reset(NominalPose());
  JointVector target = NominalPose();
  target[1] += 0.5;
  const RobotState s = robot.Act(target);
  // kp only: the last substep's torque is kp (set-point - q) on the joint state before that substep,
  // which differs from the reading's q by at most one substep of motion
  const double predicted = settings.kp * (robot.set_point()[1] - s.joint_position[1]);
  EXPECT_GT(s.joint_torque[1], 0.0);
  EXPECT_NEAR(s.joint_torque[1], predicted, settings.kp * std::abs(s.joint_velocity[1]) * 0.002 + 1e-9);
}

TEST_F(MujocoGo1Test, PushStartsAtControlStep22AndChangesEvery21Steps) {
  MujocoGo1& robot = MakeRobot();
  robot.Reset(NominalPose());
  const int trunk = mj_name2id(robot.model(), mjOBJ_BODY, "trunk");
  const double magnitude = 0.05 * robot.total_mass() * 9.81;
  EXPECT_NEAR(magnitude, 5.879, 0.001);
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  for (int step = 1; step <= 43; ++step) {
    robot.Act(NominalPose());
    const Eigen::Vector3d force = robot.push_force();
    EXPECT_EQ(force, Eigen::Map<const Eigen::Vector3d>(robot.data()->xfrc_applied + 6 * trunk)) << step;
    if (step < 22) {
      EXPECT_EQ(force.norm(), 0.0) << step;
      continue;
    }
    EXPECT_NEAR(force.norm(), magnitude, 1e-9) << step;
    EXPECT_EQ(force.z(), 0.0);
    if (step == 22) first = force;
    if (step < 43) {
      EXPECT_EQ(force, first) << step;
    } else {
      EXPECT_NE(force, first);
    }
  }
  // a new episode starts without a push
  robot.Reset(NominalPose());
  robot.Act(NominalPose());
  EXPECT_EQ(robot.push_force().norm(), 0.0);
}

TEST_F(MujocoGo1Test, ZeroPushFractionNeverPushes) {
  MujocoGo1& robot = MakeRobot(NoPush());
  robot.Reset(NominalPose());
  for (int step = 0; step < 50; ++step) {
    robot.Act(NominalPose());
    EXPECT_EQ(robot.push_force().norm(), 0.0);
  }
}

TEST_F(MujocoGo1Test, SameSeedGivesBitIdenticalTrajectoriesAndOtherSeedsDiffer) {
  MujocoGo1& a = MakeRobot(CoarseSim(), {}, 3);
  MujocoGo1& b = MakeRobot(CoarseSim(), {}, 3);
  MujocoGo1& c = MakeRobot(CoarseSim(), {}, 4);
  a.Reset(NominalPose());
  b.Reset(NominalPose());
  c.Reset(NominalPose());
  Rng rng(11, "targets");
  bool all_identical = true;
  for (int i = 0; i < 200; ++i) {
    const JointVector target = RandomTarget(rng);
    all_identical &= BitIdentical(a.Act(target), b.Act(target));
    if (i < 30) c.Act(target);
    if (i == 29) {
      EXPECT_FALSE(SameSimulation(a, c));  // the push direction differs from step 22 on
    }
  }
  EXPECT_TRUE(all_identical);
  EXPECT_TRUE(SameSimulation(a, b));
}

TEST_F(MujocoGo1Test, RestoredStateContinuesBitForBit) {
  SimSettings sim = CoarseSim();
  sim.sensor_latency = 0.01;  // the latency ring is part of the state
  MujocoGo1& a = MakeRobot(sim, {}, 5);
  MujocoGo1& b = MakeRobot(sim, {}, 99);  // another seed: the Rng state must come from the checkpoint
  a.Reset(NominalPose());
  Rng rng(13, "targets");
  // several save points, since a missed piece of state may show only in some states (e.g. the quaternion
  // renormalisation, which changes the last bit only for some quaternions)
  for (const int steps_before : {0, 17, 13}) {
    for (int i = 0; i < steps_before; ++i) a.Act(RandomTarget(rng));
    const std::vector<double> saved = a.SaveState();
    std::vector<JointVector> targets;
    std::vector<RobotState> expected;
    for (int i = 0; i < 25; ++i) {  // crosses a push at step 22, 43 or 64
      targets.push_back(RandomTarget(rng));
      expected.push_back(a.Act(targets.back()));
    }
    const std::vector<double> saved_after = a.SaveState();
    b.RestoreState(saved);
    a.RestoreState(saved);
    bool identical = true;
    for (int i = 0; i < 25; ++i) {
      identical &= BitIdentical(b.Act(targets[i]), expected[i]);
      identical &= BitIdentical(a.Act(targets[i]), expected[i]);
    }
    EXPECT_TRUE(identical) << "saved after " << steps_before << " more steps";
    EXPECT_TRUE(SameSimulation(a, b));
    EXPECT_EQ(a.SaveState(), saved_after);
    EXPECT_EQ(b.SaveState(), saved_after);
  }
}

TEST_F(MujocoGo1Test, RestoreRejectsAStateOfAnotherSetting) {
  SimSettings sim = FlatSim();
  sim.sensor_latency = 0.01;
  MujocoGo1& with_latency = MakeRobot(sim);
  MujocoGo1& without = MakeRobot();
  EXPECT_THROW(without.RestoreState(with_latency.SaveState()), InputError);
  EXPECT_THROW(without.RestoreState({}), InputError);
}

// The delayed robot records every substep with sensors; the undelayed one skips the sensors on all but the
// last substep, so equal readings (and joint states) also check that skipping them changes nothing.
TEST_F(MujocoGo1Test, LatencyReturnsReadingsThatOld) {
  SimSettings late = NoPush();
  late.sensor_latency = 0.05;  // one control period
  MujocoGo1& delayed = MakeRobot(late);
  MujocoGo1& current = MakeRobot(NoPush());
  EXPECT_EQ(delayed.latency_steps(), 25);
  RobotState previous = current.Reset(NominalPose());
  EXPECT_TRUE(BitIdentical(delayed.Reset(NominalPose()), previous));
  Rng rng(17, "targets");
  for (int i = 0; i < 10; ++i) {
    const JointVector target = RandomTarget(rng);
    const RobotState now = current.Act(target);
    EXPECT_TRUE(BitIdentical(delayed.Act(target), previous)) << "step " << i;
    previous = now;
  }
  // before enough history exists the oldest reading comes back
  SimSettings later = NoPush();
  later.sensor_latency = 0.08;
  MujocoGo1& early = MakeRobot(later);
  early.Reset(NominalPose());
  EXPECT_EQ(early.Act(NominalPose()).time, 0.0);
  EXPECT_NEAR(early.Act(NominalPose()).time, 0.1 - 0.08, 1e-9);
}

TEST(MujocoGo1WarningTest, TakeWarningsReportsAnInstabilityOnce) {
  MujocoGo1 robot(FlatSim(), RobotSettings{}, 0);
  robot.Reset(NominalPose());
  robot.Act(NominalPose());
  EXPECT_EQ(robot.TakeWarnings(), "");
  // A velocity beyond MuJoCo's bound makes it reset its state mid-step and raise a warning.
  robot.data()->qvel[2] = 1e11;
  robot.Act(NominalPose());
  EXPECT_NE(robot.TakeWarnings(), "");
  EXPECT_EQ(robot.TakeWarnings(), "");  // reported once
  robot.Act(NominalPose());
  EXPECT_EQ(robot.TakeWarnings(), "");
}

TEST(MujocoGo1SceneTest, MissingSceneThrowsInputErrorNamingThePath) {
  SimSettings sim;
  sim.scene = "/nonexistent/folder/scene.xml";
  try {
    MujocoGo1 robot(sim, RobotSettings{}, 0);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(sim.scene), std::string::npos) << e.what();
  }
}

TEST(MujocoGo1SceneTest, BrokenOrRobotlessSceneThrowsInputError) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "aprl_robot_test";
  std::filesystem::create_directories(dir);
  const std::filesystem::path broken = dir / "broken.xml", empty = dir / "empty.xml";
  std::ofstream(broken) << "<mujoco><worldbody><geom type='plane' size='1 1 1'</worldbody></mujoco>";
  std::ofstream(empty) << "<mujoco><worldbody><geom type='plane' size='1 1 1'/></worldbody></mujoco>";
  for (const auto& [path, text] :
       {std::pair{broken, std::string("cannot load")}, std::pair{empty, std::string("trunk")}}) {
    SimSettings sim;
    sim.scene = path.string();
    try {
      MujocoGo1 robot(sim, RobotSettings{}, 0);
      FAIL() << "no exception for " << path;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace aprl
