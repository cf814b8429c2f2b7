// An agent's exported networks as a PyTorch user reads them: tools/actor_torch.py rebuilds the actor of
// final/actor.safetensors and must give aprl's deterministic action.
#include "aprl/agent/agent_state.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "aprl/agent/replay_buffer.h"
#include "testing/gradient_check.h"

namespace aprl {
namespace {

constexpr int kObs = 59, kAct = 12;

std::string Python() {
  const char* env = std::getenv("APRL_PYTHON");
  return env != nullptr && *env != '\0' ? env : "/usr/bin/python3";
}

// An agent of the configured learner with weights and statistics moved away from their initial values by a
// few updates on random transitions.
std::unique_ptr<Agent> TrainedAgent(const std::string& algorithm) {
  AgentSettings s;
  s.algorithm = algorithm;
  s.threads = 1;
  for (LearnerSettings* l : {&s.droq.common, &s.crossq.common}) {
    l->utd = 1;
    l->batch_size = 64;
    l->actor_hidden = {48, 40};
    l->critic_hidden = {32, 32};
  }
  s.dynamics_hidden = {16};
  s.crossq.renorm_momentum = 0.5;  // running statistics far from their initial 0 and 1 after a few steps
  auto agent = MakeAgent(kObs, kAct, s, 3);
  TransitionBatch batch;
  batch.Resize(kObs, kAct, 64);
  for (int i = 0; i < 9; ++i) {
    batch.observation = testing::RandomMatrix(kObs, 64, 10 + i, 3.0f).array() + 1.0f;
    batch.action = testing::RandomMatrix(kAct, 64, 30 + i, 0.9f);
    batch.reward = testing::RandomMatrix(1, 64, 50 + i);
    batch.mask.setOnes(64);
    batch.next_observation = testing::RandomMatrix(kObs, 64, 70 + i, 3.0f);
    agent->Update(batch, nullptr);
  }
  return agent;
}

void ExpectPyTorchRebuildsTheActor(const std::string& algorithm) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("actor_torch_" + algorithm);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::unique_ptr<Agent> agent = TrainedAgent(algorithm);
  SaveAgentNetworks(*agent, dir);
  const Eigen::MatrixXf obs = testing::RandomMatrix(kObs, 5, 90, 4.0f);
  {
    std::ofstream csv(dir / "obs.csv");
    csv.precision(9);
    for (int j = 0; j < obs.cols(); ++j) {
      for (int i = 0; i < kObs; ++i) csv << (i ? "," : "") << obs(i, j);
      csv << "\n";
    }
  }
  const std::string command = Python() + " " + APRL_SOURCE_DIR + "/tools/actor_torch.py " +
                              (dir / "actor.safetensors").string() + " " + (dir / "obs.csv").string();
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::stringstream out;
  char buffer[4096];
  for (size_t n; (n = fread(buffer, 1, sizeof(buffer), pipe)) > 0;) out.write(buffer, static_cast<long>(n));
  ASSERT_EQ(pclose(pipe), 0) << command;
  double largest = 0;
  std::string line;
  for (int j = 0; j < obs.cols(); ++j) {
    ASSERT_TRUE(std::getline(out, line)) << "row " << j;
    const Eigen::VectorXf ours = agent->DeterministicAction(obs.col(j));
    std::stringstream cells(line);
    std::string cell;
    for (int i = 0; i < kAct; ++i) {
      ASSERT_TRUE(std::getline(cells, cell, ','));
      largest = std::max(largest, std::abs(std::stod(cell) - ours[i]));
    }
  }
  EXPECT_LE(largest, 1e-5) << algorithm;
}

TEST(AgentStateTest, PyTorchRebuildsTheCrossqActorWithItsRunningStatistics) {
  ExpectPyTorchRebuildsTheActor("crossq");
}

TEST(AgentStateTest, PyTorchRebuildsTheDroqActor) { ExpectPyTorchRebuildsTheActor("droq"); }

}  // namespace
}  // namespace aprl
