#include "aprl/eval/policy_eval.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "aprl/robot/mujoco_go1.h"
#include "aprl/task/observation.h"

namespace aprl {
namespace {

Config SmallConfig(const std::string& mode) {
  Config c;
  c.sim.scene = std::string(APRL_SOURCE_DIR) + "/assets/go1/scene_flat.xml";
  c.agent.droq.common.actor_hidden = {16, 16};
  c.agent.droq.common.critic_hidden = {16, 16};
  c.agent.dynamics_hidden = {16, 16};
  c.limits.mode = mode;
  c.eval.episodes = 2;
  c.eval.seconds = 1.0;
  c.eval.max_seconds = 2.0;
  return c;
}

// An empty restricted box pins every joint target at the nominal pose: the robot stands still.
Config StandingConfig() {
  Config c = SmallConfig("box");
  c.limits.restricted_range = {0.0, 0.0, 0.0};
  return c;
}

PolicyEval Evaluate(const Config& config, uint64_t agent_seed = 3) {
  const std::unique_ptr<Agent> agent =
      MakeAgent(ObservationDim(config.task.hold_heading), kActionDim, config.agent, agent_seed);
  return EvaluatePolicy(config, *agent, "test");
}

TEST(PolicyEvalTest, RunsTheEpisodesAndRepeatsExactly) {
  const Config c = SmallConfig("none");
  const PolicyEval a = Evaluate(c), b = Evaluate(c);
  ASSERT_EQ(a.episodes.size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(a.episodes[k].forward_velocity_mps, b.episodes[k].forward_velocity_mps);
    EXPECT_EQ(a.episodes[k].progress_m, b.episodes[k].progress_m);
    EXPECT_EQ(a.episodes[k].falls, b.episodes[k].falls);
  }
  // the episodes differ only in their pushes and noise (eval.seed + k)
  EXPECT_NE(a.episodes[0].progress_m, a.episodes[1].progress_m);
}

TEST(PolicyEvalTest, AnUnfinishedPathRunsToTheCapAndCountsTheCap) {
  const PolicyEval e = Evaluate(StandingConfig());
  for (const EpisodeEval& ep : e.episodes) {
    EXPECT_FALSE(ep.finished);
    EXPECT_DOUBLE_EQ(ep.finish_time_s, 2.0);
    EXPECT_DOUBLE_EQ(ep.seconds, 2.0);
    EXPECT_EQ(ep.falls, 0);
    EXPECT_LT(std::abs(ep.progress_m), 0.15);  // it settles onto its feet (7.5 cm forward) and stays
  }
  EXPECT_DOUBLE_EQ(e.finish_time().mean, 2.0);
  EXPECT_DOUBLE_EQ(e.finish_time().std, 0.0);
}

TEST(PolicyEvalTest, ThePathIsCoveredWhenPushedAlongItAndTheEpisodeEndsThere) {
  // A push of the full body weight from control step 22 to 42 shoves the standing robot along it. Pick
  // the first evaluation seed whose push points forward (+x) and cover a 0.3 m path with it.
  Config c = StandingConfig();
  c.sim.push_force_fraction = 1.0;
  for (;; ++c.eval.seed) {
    ASSERT_LT(c.eval.seed, 1100) << "no forward push among 100 seeds";
    MujocoGo1 probe(c.sim, c.robot, static_cast<uint64_t>(c.eval.seed));
    probe.Reset(NominalPose());
    for (int i = 0; i < 22; ++i) probe.Act(NominalPose());
    if (probe.push_force().x() > 0.9 * probe.push_force().norm()) break;
  }
  c.eval.episodes = 1;
  c.eval.path_length = 0.3;
  c.eval.seconds = 0.5;
  c.eval.max_seconds = 10.0;
  const EpisodeEval e = Evaluate(c).episodes[0];
  ASSERT_TRUE(e.finished);
  EXPECT_GT(e.finish_time_s, 22 * 0.05);  // not before the push began
  EXPECT_LT(e.finish_time_s, 10.0);
  EXPECT_DOUBLE_EQ(e.seconds, e.finish_time_s);  // past the velocity window, it ends at the finish
}

TEST(PolicyEvalTest, VelocityOnlyScenariosStopAtTheWindowAndReportNoFinishTime) {
  Config c = StandingConfig();
  c.eval.report_finish_time = false;
  const PolicyEval e = Evaluate(c);
  EXPECT_DOUBLE_EQ(e.episodes[0].seconds, 1.0);
  const nlohmann::json j = ToJson(e);
  EXPECT_TRUE(j["finish_time_s"].is_null());
  EXPECT_TRUE(j["episodes"][0]["finish_time_s"].is_null());
  EXPECT_EQ(j["episodes"].size(), 2u);
  EXPECT_THAT(Table(e), ::testing::Not(::testing::HasSubstr("finish time")));
}

TEST(PolicyEvalTest, DriftingOffThePathPutsTheRobotBackAndTheClockKeepsRunning) {
  Config c = SmallConfig("none");
  c.eval.max_lateral_drift = 0.01;
  c.eval.episodes = 1;
  c.eval.seconds = 2.0;
  const PolicyEval e = Evaluate(c);
  EXPECT_GT(e.episodes[0].drifts + e.episodes[0].falls, 0);
  EXPECT_DOUBLE_EQ(e.episodes[0].seconds, 2.0);
  // The body-frame distance is the window's mean forward velocity times its length.
  EXPECT_NEAR(e.episodes[0].body_distance_m, e.episodes[0].forward_velocity_mps * 2.0, 1e-9);
  EXPECT_EQ(ToJson(e)["drifts"]["mean"].get<double>(), static_cast<double>(e.episodes[0].drifts));
}

TEST(PolicyEvalTest, StraightFractionIsWorldXProgressOverBodyFrameDistance) {
  PolicyEval e;
  e.episodes.push_back({.progress_m = 9.0, .body_distance_m = 10.0, .drifts = 1});
  e.episodes.push_back({.progress_m = 7.0, .body_distance_m = 10.0, .drifts = 3});
  EXPECT_DOUBLE_EQ(e.episodes[0].straight_fraction(), 0.9);
  EXPECT_DOUBLE_EQ(e.straight_fraction().mean, 0.8);
  EXPECT_DOUBLE_EQ(e.drifts().mean, 2.0);
  const nlohmann::json j = ToJson(e);
  EXPECT_DOUBLE_EQ(j["straight_fraction"]["mean"].get<double>(), 0.8);
  EXPECT_DOUBLE_EQ(j["episodes"][1]["straight_fraction"].get<double>(), 0.7);
  EXPECT_THAT(Summary(e), ::testing::HasSubstr("80 % of the distance along +x, 2.0 put-backs"));
  // A robot that did not move forwards has no fraction (null in JSON).
  const EpisodeEval still{.progress_m = 0.01, .body_distance_m = 0.0};
  EXPECT_TRUE(std::isnan(still.straight_fraction()));
  PolicyEval standing;
  standing.episodes.push_back(still);
  EXPECT_THAT(ToJson(standing)["episodes"][0].dump(), ::testing::HasSubstr("\"straight_fraction\":null"));
}

TEST(PolicyEvalTest, ExecutesThePolicyInsideTheMethodsActionSpace) {
  // Two different untrained policies give the same run in an empty box, and different runs without one.
  const Config pinned = StandingConfig();
  EXPECT_EQ(Evaluate(pinned, 3).episodes[0].progress_m, Evaluate(pinned, 4).episodes[0].progress_m);
  const Config free = SmallConfig("none");
  EXPECT_NE(Evaluate(free, 3).episodes[0].progress_m, Evaluate(free, 4).episodes[0].progress_m);
}

TEST(PolicyEvalTest, MeanAndSampleStandardDeviation) {
  PolicyEval e;
  for (const double v : {1.0, 2.0, 3.0}) e.episodes.push_back({.forward_velocity_mps = v, .falls = 1});
  EXPECT_DOUBLE_EQ(e.forward_velocity().mean, 2.0);
  EXPECT_DOUBLE_EQ(e.forward_velocity().std, 1.0);
  EXPECT_DOUBLE_EQ(e.falls().mean, 1.0);
  EXPECT_DOUBLE_EQ(e.falls().std, 0.0);
  const nlohmann::json j = ToJson(e);
  EXPECT_DOUBLE_EQ(j["forward_velocity_mps"]["mean"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(j["forward_velocity_mps"]["std"].get<double>(), 1.0);
}

}  // namespace
}  // namespace aprl
