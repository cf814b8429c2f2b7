#include "aprl/train/scenario.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <set>

#include "aprl/core/error.h"
#include "aprl/train/run_folder.h"

namespace aprl {
namespace {

using ::testing::HasSubstr;

std::set<std::string> Keys(const toml::table& table, const std::string& prefix = "") {
  std::set<std::string> keys;
  for (auto&& [name, node] : table) {
    const std::string key = prefix + std::string(name.str());
    if (const toml::table* sub = node.as_table()) {
      for (const std::string& k : Keys(*sub, key + ".")) keys.insert(k);
    } else {
      keys.insert(key);
    }
  }
  return keys;
}

TEST(ScenarioTest, TheFiveScenariosOfTheDesignSetTheSameKeys) {
  EXPECT_EQ(ScenarioNames(), (std::vector<std::string>{"flat", "frozen_joint", "grass", "mattress", "ramp"}));
  const std::set<std::string> flat = Keys(toml::parse_file(ScenarioPath("flat").string()));
  EXPECT_TRUE(flat.count("sim.scene"));
  for (const std::string& name : ScenarioNames()) {
    EXPECT_EQ(Keys(toml::parse_file(ScenarioPath(name).string())), flat) << name;
    // each scene file exists and the scenario loads over the defaults
    const Config c = LoadConfigLayers({ScenarioPath(name)}, {});
    EXPECT_EQ(c.sim.scene, "assets/go1/scene_" + name + ".xml");
    EXPECT_TRUE(std::filesystem::exists(ResolveDataPath(c.sim.scene))) << c.sim.scene;
  }
}

TEST(ScenarioTest, ARunsConfigInAScenarioKeepsTheRunsKeysAndTakesOverridesLast) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "scenario_run";
  std::filesystem::remove_all(dir);
  Config run;
  run.agent.droq.common.utd = 7;
  CreateRunFolder(dir, run, false);
  const Config c = RunConfigInScenario(dir, "frozen_joint", {"eval.episodes=5"});
  EXPECT_EQ(c.agent.droq.common.utd, 7);
  EXPECT_EQ(c.sim.scene, "assets/go1/scene_frozen_joint.xml");
  EXPECT_FALSE(c.eval.report_finish_time);
  EXPECT_EQ(c.eval.episodes, 5);
  EXPECT_EQ(c.task.max_episode_steps, 400);
}

TEST(ScenarioTest, UnknownScenarioOrFolderIsAnInputErrorNamingTheWayOut) {
  try {
    ScenarioPath("moon");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("choose one of flat, frozen_joint, grass, mattress, ramp"));
  }
  EXPECT_THROW(RunConfigInScenario("/nonexistent/run", "flat"), InputError);
}

}  // namespace
}  // namespace aprl
