#include "aprl/eval/policy_eval.h"

#include <gtest/gtest.h>

#include "aprl/task/observation.h"

namespace aprl {
namespace {

Config SmallConfig(const std::string& mode) {
  Config c;
  c.sim.scene = std::string(APRL_SOURCE_DIR) + "/assets/go1/scene_flat.xml";
  c.agent.actor_hidden = {16, 16};
  c.agent.critic_hidden = {16, 16};
  c.agent.dynamics_hidden = {16, 16};
  c.limits.mode = mode;
  return c;
}

PolicyEvalResult Evaluate(const Config& config, double seconds, uint64_t agent_seed = 3) {
  DroqAgent agent(kObservationDim, kActionDim, config.agent, agent_seed);
  return EvaluatePolicy(config, agent, seconds);
}

TEST(PolicyEvalTest, CountsStepsAndRepeatsExactly) {
  const Config c = SmallConfig("none");
  const PolicyEvalResult a = Evaluate(c, 1.0);
  EXPECT_EQ(a.steps, 20);  // 1 s at the 0.05 s control period
  EXPECT_DOUBLE_EQ(a.seconds, 1.0);
  const PolicyEvalResult b = Evaluate(c, 1.0);
  EXPECT_EQ(a.mean_forward_velocity_mps, b.mean_forward_velocity_mps);
  EXPECT_EQ(a.distance_m, b.distance_m);
  EXPECT_EQ(a.falls, b.falls);
}

TEST(PolicyEvalTest, ExecutesThePolicyInsideTheMethodsActionSpace) {
  // An empty restricted box pins every joint target at the nominal pose whatever the policy says: two
  // different untrained policies then give the same run, while over the full range they do not.
  Config pinned = SmallConfig("box");
  pinned.limits.restricted_range = {0.0, 0.0, 0.0};
  const PolicyEvalResult pinned_a = Evaluate(pinned, 2.0, 3), pinned_b = Evaluate(pinned, 2.0, 4);
  EXPECT_EQ(pinned_a.falls, 0);
  EXPECT_EQ(pinned_a.distance_m, pinned_b.distance_m);
  EXPECT_EQ(pinned_a.mean_forward_velocity_mps, pinned_b.mean_forward_velocity_mps);
  const Config free = SmallConfig("none");
  EXPECT_NE(Evaluate(free, 2.0, 3).distance_m, Evaluate(free, 2.0, 4).distance_m);
}

}  // namespace
}  // namespace aprl
