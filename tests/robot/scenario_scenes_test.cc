// The scenario scenes (assets/go1/scene_*.xml) do what DESIGN.md §5 says of them.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "aprl/core/random.h"
#include "robot/mujoco_test_util.h"

namespace aprl {
namespace {

SimSettings Scene(const std::string& name) {
  SimSettings sim;
  sim.scene = SourcePath("assets/go1/scene_" + name + ".xml");
  sim.push_force_fraction = 0;
  return sim;
}

// Stands `seconds` holding the nominal pose.
void Stand(MujocoGo1& robot, double seconds) {
  robot.Reset(NominalPose());
  for (int i = 0; i < std::lround(seconds / robot.control_dt()); ++i) robot.Act(NominalPose());
}

// How far each foot's lowest point is below z = 0.
Eigen::Vector4d FootSink(const MujocoGo1& robot) {
  Eigen::Vector4d sink;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int g = mj_name2id(robot.model(), mjOBJ_GEOM, (std::string(kLegNames[leg]) + "_foot").c_str());
    sink[leg] = robot.model()->geom_size[3 * g] - robot.data()->geom_xpos[3 * g + 2];
  }
  return sink;
}

TEST(ScenarioScenesTest, MattressFeetSinkTwoToFourCentimetres) {
  MujocoGo1 mattress(Scene("mattress"), RobotSettings{}, 0);
  Stand(mattress, 3.0);
  const Eigen::Vector4d sink = FootSink(mattress);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_GE(sink[leg], 0.02) << kLegNames[leg];
    EXPECT_LE(sink[leg], 0.04) << kLegNames[leg];
  }
  // deeper than into flat ground, whose contact is the feet's own soft one
  MujocoGo1 flat(Scene("flat"), RobotSettings{}, 0);
  Stand(flat, 3.0);
  EXPECT_GT(sink.minCoeff(), FootSink(flat).maxCoeff() + 0.005);
  std::cout << "mattress sink (m): " << sink.transpose() << "; flat: " << FootSink(flat).transpose() << "\n";
  ExpectNoMujocoWarnings(mattress.data());
}

TEST(ScenarioScenesTest, FrozenThighStaysAtItsNominalAngleWhateverTheCommands) {
  MujocoGo1 robot(Scene("frozen_joint"), RobotSettings{}, 0);
  constexpr int kRrThigh = 7;
  for (int j = 0; j < kNumJoints; ++j) EXPECT_EQ(robot.frozen(j), j == kRrThigh) << JointName(j);
  // the scene pins the joint at NominalPose's angle
  const int eq = mj_name2id(robot.model(), mjOBJ_EQUALITY, "frozen_RR_thigh");
  ASSERT_GE(eq, 0);
  EXPECT_DOUBLE_EQ(robot.model()->eq_data[mjNEQDATA * eq], NominalPose()[kRrThigh]);

  robot.Reset(NominalPose());
  Rng rng(5);
  const int qadr = robot.model()->jnt_qposadr[mj_name2id(robot.model(), mjOBJ_JOINT, "RR_thigh")];
  double worst = 0;
  for (int i = 0; i < 100; ++i) {
    JointVector target = NominalPose();
    for (int j = 0; j < kNumJoints; ++j) target[j] += rng.Uniform(-0.4, 0.4);
    const RobotState s = robot.Act(target);
    worst = std::max(worst, std::abs(robot.data()->qpos[qadr] - NominalPose()[kRrThigh]));
    EXPECT_EQ(s.joint_torque[kRrThigh], 0.0);
  }
  EXPECT_LT(worst, 1e-3);
  std::cout << "frozen thigh: largest deviation " << worst << " rad in 5 s of random targets\n";
  ExpectNoMujocoWarnings(robot.data());
}

TEST(ScenarioScenesTest, RampIsSlipperyAndRisesAlongX) {
  MujocoGo1 robot(Scene("ramp"), RobotSettings{}, 0);
  robot.set_start_position(3.0, 0.0);
  robot.Reset(NominalPose());
  EXPECT_EQ(robot.data()->ncon, 0);
  EXPECT_DOUBLE_EQ(robot.trunk_position().x(), 3.0);
  // the reset searched from the ramp's height there, 3 m × tan 5°
  EXPECT_NEAR(robot.trunk_position().z(), 3.0 * std::tan(5.0 * std::numbers::pi / 180) + 0.325, 0.03);
  Stand(robot, 1.0);
  ASSERT_GT(robot.data()->ncon, 0);
  for (int i = 0; i < robot.data()->ncon; ++i) EXPECT_DOUBLE_EQ(robot.data()->contact[i].friction[0], 0.4);
  ExpectNoMujocoWarnings(robot.data());
}

double FieldHeight(const MujocoGo1& robot, const std::string& field, int row, int col) {
  const mjModel* m = robot.model();
  const int h = mj_name2id(m, mjOBJ_HFIELD, field.c_str());
  return m->hfield_data[m->hfield_adr[h] + row * m->hfield_ncol[h] + col];
}

TEST(ScenarioScenesTest, GrassIsRegeneratedFromTheSeedContinuousAndVaried) {
  SimSettings sim = Scene("grass");
  MujocoGo1 a(sim, RobotSettings{}, 0), b(sim, RobotSettings{}, 7);  // the run seed does not matter
  sim.terrain_seed = 1;
  MujocoGo1 c(sim, RobotSettings{}, 0);
  const mjModel* m = a.model();
  ASSERT_GT(m->nhfield, 100);
  float lo = 1, hi = 0;
  for (int i = 0; i < m->nhfielddata; ++i) {
    lo = std::min(lo, m->hfield_data[i]);
    hi = std::max(hi, m->hfield_data[i]);
    ASSERT_EQ(m->hfield_data[i], b.model()->hfield_data[i]);
  }
  EXPECT_GE(lo, 0.0f);
  EXPECT_LE(hi, 1.0f);
  EXPECT_GT(hi - lo, 0.3f);
  // neighbouring tiles share their border samples; the area's outer edge is at height 0
  const int n = m->hfield_ncol[0];
  for (int r = 0; r < n; ++r) {
    EXPECT_EQ(FieldHeight(a, "terrain_05_05", r, n - 1), FieldHeight(a, "terrain_06_05", r, 0));
    EXPECT_FLOAT_EQ(FieldHeight(a, "terrain_00_05", r, 0), 0.0f);
  }
  EXPECT_NE(FieldHeight(a, "terrain_05_05", 3, 3), FieldHeight(c, "terrain_05_05", 3, 3));
  // patch frictions vary inside [0.5, 1]
  double fmin = 10, fmax = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (std::string(mj_id2name(m, mjOBJ_GEOM, g) ?: "").rfind("terrain_patch_", 0) != 0) continue;
    fmin = std::min(fmin, m->geom_friction[3 * g]);
    fmax = std::max(fmax, m->geom_friction[3 * g]);
  }
  EXPECT_GE(fmin, 0.5);
  EXPECT_LE(fmax, 1.0);
  EXPECT_GT(fmax - fmin, 0.3);
}

TEST(ScenarioScenesTest, EveryScenarioStandsWithoutWarnings) {
  for (const std::string name : {"flat", "ramp", "mattress", "grass", "frozen_joint"}) {
    MujocoGo1 robot(Scene(name), RobotSettings{}, 0);
    Stand(robot, 2.0);
    EXPECT_GT(robot.trunk_position().z(), 0.15) << name;
    ExpectNoMujocoWarnings(robot.data());
  }
}

}  // namespace
}  // namespace aprl
