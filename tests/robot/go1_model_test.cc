// The MJCF of assets/go1 against the facts of spec/reference_behaviour.md §1 (through MujocoGo1's model).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <array>
#include <cmath>
#include <set>
#include <string>

#include "aprl/core/error.h"
#include "aprl/robot/go1_constants.h"
#include "aprl/robot/mujoco_go1.h"
#include "robot/mujoco_test_util.h"

namespace aprl {
namespace {

class Go1ModelTest : public testing::Test {
 protected:
  MujocoGo1 robot_{FlatSim(), RobotSettings{}, 0};
  const mjModel* m_ = robot_.model();
};

TEST_F(Go1ModelTest, TotalMassIsTheSpecs) {
  EXPECT_NEAR(robot_.total_mass(), 11.986, 0.01 * 11.986);
  EXPECT_NEAR(robot_.total_mass(), kGo1TotalMass, 1e-6);
}

TEST_F(Go1ModelTest, HasTwelveLimitedJointsWithTheSpecsParameters) {
  EXPECT_EQ(m_->njnt, kNumJoints + 1);  // + the trunk's free joint
  const std::array<double, 3> damping = {1, 2, 2};
  for (int j = 0; j < kNumJoints; ++j) {
    const int id = mj_name2id(m_, mjOBJ_JOINT, JointName(j).c_str());
    ASSERT_GE(id, 0) << JointName(j);
    EXPECT_EQ(m_->jnt_limited[id], 1);
    EXPECT_DOUBLE_EQ(m_->jnt_range[2 * id], kJointMin[j % 3]) << JointName(j);
    EXPECT_DOUBLE_EQ(m_->jnt_range[2 * id + 1], kJointMax[j % 3]) << JointName(j);
    const int dof = m_->jnt_dofadr[id];
    EXPECT_DOUBLE_EQ(m_->dof_damping[dof], damping[j % 3]);
    EXPECT_DOUBLE_EQ(m_->dof_armature[dof], 0.01);
    EXPECT_DOUBLE_EQ(m_->dof_frictionloss[dof], 0.2);
    const double axis_x = m_->jnt_axis[3 * id], axis_y = m_->jnt_axis[3 * id + 1];
    EXPECT_DOUBLE_EQ(j % 3 == 0 ? axis_x : axis_y, 1.0) << JointName(j);
  }
}

TEST_F(Go1ModelTest, ActuatorsFollowTheJointOrder) {
  ASSERT_EQ(m_->nu, kNumJoints);
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_EQ(mj_id2name(m_, mjOBJ_ACTUATOR, j), JointName(j));
    EXPECT_EQ(mj_id2name(m_, mjOBJ_JOINT, m_->actuator_trnid[2 * j]), JointName(j));
    EXPECT_DOUBLE_EQ(m_->actuator_gear[6 * j], 1.0);
    EXPECT_EQ(m_->actuator_ctrllimited[j], 1);
    EXPECT_DOUBLE_EQ(m_->actuator_ctrlrange[2 * j + 1], kActuatorTorqueLimit[j % 3]);
    EXPECT_DOUBLE_EQ(m_->actuator_ctrlrange[2 * j], -kActuatorTorqueLimit[j % 3]);
  }
}

TEST_F(Go1ModelTest, BodiesHaveTheSpecsMassesAndOffsets) {
  const auto body = [this](const std::string& name) {
    const int id = mj_name2id(m_, mjOBJ_BODY, name.c_str());
    EXPECT_GE(id, 0) << name;
    return id;
  };
  EXPECT_DOUBLE_EQ(m_->body_mass[body("trunk")], 4.801);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const std::string prefix(kLegNames[leg]);
    const int hip = body(prefix + "_hip"), thigh = body(prefix + "_thigh"), calf = body(prefix + "_calf");
    EXPECT_EQ(m_->body_parentid[hip], body("trunk"));
    EXPECT_EQ(m_->body_parentid[thigh], hip);
    EXPECT_EQ(m_->body_parentid[calf], thigh);
    EXPECT_DOUBLE_EQ(m_->body_mass[hip], 0.679292);
    EXPECT_DOUBLE_EQ(m_->body_mass[thigh], 0.898919);
    EXPECT_DOUBLE_EQ(m_->body_mass[calf], 0.218015);
    const double front = leg < 2 ? 1 : -1, left = leg % 2 == 1 ? 1 : -1;
    EXPECT_DOUBLE_EQ(m_->body_pos[3 * hip], 0.1881 * front);
    EXPECT_DOUBLE_EQ(m_->body_pos[3 * hip + 1], 0.04675 * left);
    EXPECT_DOUBLE_EQ(m_->body_pos[3 * thigh + 1], 0.08 * left);
    EXPECT_DOUBLE_EQ(m_->body_pos[3 * calf + 2], -0.213);
    EXPECT_NEAR(m_->body_ipos[3 * hip + 1], 0.0193463 * left, 1e-12);
    EXPECT_NEAR(m_->body_ipos[3 * thigh + 1], -0.018947 * left, 1e-12);
    EXPECT_NEAR(m_->body_ipos[3 * calf + 2], -0.147239, 1e-12);
  }
}

TEST_F(Go1ModelTest, CollisionGeomsArePrimitives) {
  EXPECT_EQ(m_->nmesh, 0);
  EXPECT_EQ(m_->nhfield, 0);
  const std::set<int> primitives = {mjGEOM_BOX, mjGEOM_CAPSULE, mjGEOM_CYLINDER, mjGEOM_SPHERE};
  int robot_collision_geoms = 0;
  for (int g = 0; g < m_->ngeom; ++g) {
    if (m_->geom_bodyid[g] == 0) continue;  // the scene's ground
    const bool collides = m_->geom_contype[g] != 0 || m_->geom_conaffinity[g] != 0;
    EXPECT_TRUE(primitives.contains(m_->geom_type[g])) << "geom " << g;
    EXPECT_DOUBLE_EQ(m_->geom_margin[g], 0.001) << "geom " << g;
    if (!collides) continue;
    ++robot_collision_geoms;
    const bool is_foot = m_->geom_priority[g] == 1;
    EXPECT_EQ(m_->geom_condim[g], is_foot ? 6 : 1) << "geom " << g;
    EXPECT_DOUBLE_EQ(m_->geom_friction[3 * g], is_foot ? 0.8 : 0.6) << "geom " << g;
  }
  EXPECT_GE(robot_collision_geoms, 1 + 3 * kNumLegs + kNumLegs);
  const int trunk = mj_name2id(m_, mjOBJ_GEOM, "trunk");
  ASSERT_GE(trunk, 0);
  EXPECT_EQ(m_->geom_type[trunk], mjGEOM_BOX);
  EXPECT_DOUBLE_EQ(m_->geom_size[3 * trunk], 0.125);
  EXPECT_DOUBLE_EQ(m_->geom_size[3 * trunk + 1], 0.04);
  EXPECT_DOUBLE_EQ(m_->geom_size[3 * trunk + 2], 0.057);
}

TEST_F(Go1ModelTest, FeetAreTheSpecsSpheres) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const std::string name = std::string(kLegNames[leg]) + "_foot";
    const int g = mj_name2id(m_, mjOBJ_GEOM, name.c_str());
    ASSERT_GE(g, 0) << name;
    EXPECT_EQ(m_->geom_type[g], mjGEOM_SPHERE);
    EXPECT_DOUBLE_EQ(m_->geom_size[3 * g], 0.023);
    EXPECT_DOUBLE_EQ(m_->geom_pos[3 * g + 2], -0.213);
    EXPECT_EQ(m_->geom_priority[g], 1);
    EXPECT_EQ(m_->geom_condim[g], 6);
    EXPECT_DOUBLE_EQ(m_->geom_friction[3 * g + 1], 0.02);
    EXPECT_DOUBLE_EQ(m_->geom_friction[3 * g + 2], 0.01);
    EXPECT_DOUBLE_EQ(m_->geom_solimp[mjNIMP * g], 0.015);
    EXPECT_DOUBLE_EQ(m_->geom_solimp[mjNIMP * g + 1], 1.0);
    EXPECT_DOUBLE_EQ(m_->geom_solimp[mjNIMP * g + 2], 0.031);
    const int site = mj_name2id(m_, mjOBJ_SITE, name.c_str());
    ASSERT_GE(site, 0) << name;
    EXPECT_EQ(m_->site_bodyid[site], m_->geom_bodyid[g]);
    EXPECT_DOUBLE_EQ(m_->site_size[3 * site], 0.023);
  }
}

TEST_F(Go1ModelTest, OptionsAreTheReferencesContactModelWithOurSolverSettings) {
  const SimSettings defaults;
  EXPECT_EQ(m_->opt.cone, mjCONE_ELLIPTIC);
  EXPECT_EQ(m_->opt.jacobian, mjJAC_SPARSE);
  EXPECT_EQ(m_->opt.solver, mjSOL_NEWTON);
  EXPECT_DOUBLE_EQ(m_->opt.impratio, defaults.impratio);
  EXPECT_DOUBLE_EQ(m_->opt.tolerance, defaults.solver_tolerance);
  EXPECT_EQ(m_->opt.noslip_iterations, defaults.noslip_iterations);
  EXPECT_DOUBLE_EQ(m_->opt.noslip_tolerance, 0);
  EXPECT_DOUBLE_EQ(m_->opt.gravity[2], -9.81);
  EXPECT_DOUBLE_EQ(m_->opt.timestep, defaults.physics_dt);
}

// The MJCF states the defaults too, so the scene behaves the same when opened outside aprl (e.g. simulate).
TEST(Go1ModelFileTest, FileOptionsAreTheSettingsDefaults) {
  std::array<char, 1000> error{};
  mjModel* m = mj_loadXML(FlatSim().scene.c_str(), nullptr, error.data(), static_cast<int>(error.size()));
  ASSERT_NE(m, nullptr) << error.data();
  const SimSettings defaults;
  EXPECT_DOUBLE_EQ(m->opt.timestep, defaults.physics_dt);
  EXPECT_DOUBLE_EQ(m->opt.impratio, defaults.impratio);
  EXPECT_DOUBLE_EQ(m->opt.tolerance, defaults.solver_tolerance);
  EXPECT_EQ(m->opt.noslip_iterations, defaults.noslip_iterations);
  mj_deleteModel(m);
}

TEST(Go1ModelSolverTest, SolverOptionsComeFromTheSettings) {
  SimSettings sim = FlatSim();
  sim.noslip_iterations = 5;
  sim.impratio = 100;
  sim.solver_tolerance = 1e-8;
  const MujocoGo1 robot(sim, RobotSettings{}, 0);
  EXPECT_EQ(robot.model()->opt.noslip_iterations, 5);
  EXPECT_DOUBLE_EQ(robot.model()->opt.impratio, 100);
  EXPECT_DOUBLE_EQ(robot.model()->opt.tolerance, 1e-8);
  sim.impratio = 0;
  EXPECT_THROW(MujocoGo1(sim, RobotSettings{}, 0), InputError);
  sim.impratio = 1;
  sim.solver_tolerance = -1;
  EXPECT_THROW(MujocoGo1(sim, RobotSettings{}, 0), InputError);
}

// Collision geoms are drawn themselves: a look-alike visual copy would make the collision driver test one
// more geom pair per nearby body pair.
TEST_F(Go1ModelTest, CollisionGeomsAreTheVisibleShapes) {
  int visual_only = 0;
  for (int g = 0; g < m_->ngeom; ++g) {
    if (m_->geom_bodyid[g] == 0) continue;
    EXPECT_EQ(m_->geom_group[g], 2) << "geom " << g;
    if (m_->geom_contype[g] == 0 && m_->geom_conaffinity[g] == 0) ++visual_only;
  }
  EXPECT_LE(visual_only, 1);  // the head's front plate
}

TEST(Go1ModelTimestepTest, TimestepComesFromTheSettings) {
  SimSettings sim = FlatSim();
  sim.physics_dt = 0.005;
  const MujocoGo1 robot(sim, RobotSettings{}, 0);
  EXPECT_DOUBLE_EQ(robot.model()->opt.timestep, 0.005);
  EXPECT_EQ(robot.substeps(), 10);
}

}  // namespace
}  // namespace aprl
