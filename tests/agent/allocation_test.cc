// The update loop must not touch the heap once its workspaces exist (perf_notes.md: freed packing buffers
// cost a page-fault storm); on oneDNN, only its small argument bookkeeping. malloc calls are counted by
// testing/malloc_counter.h.

#include <gtest/gtest.h>

#include "aprl/agent/agent.h"
#include "aprl/agent/replay_buffer.h"
#include "aprl/limits/hinge_penalty.h"
#include "testing/malloc_counter.h"

namespace aprl {
namespace {

// The paper's sizes: 256-unit layers, batch 256, so Eigen's large-product paths run.
void ExpectNoAllocation(AgentSettings settings) {
  settings.threads = 2;
  const std::unique_ptr<Agent> agent = MakeAgent(59, 12, settings, 0);
  ReplayBuffer buffer(2000, 59, 12, 0);
  std::vector<float> obs(59, 0.1f), action(12, 0.2f);
  for (int i = 0; i < 2000; ++i) {
    obs[i % 59] = static_cast<float>(i % 7);
    buffer.Insert(obs.data(), action.data(), 1.0f, 1.0f, obs.data());
  }
  const HingePenalty penalty(10.0f, 0.5f);
  TransitionBatch batch;
  // CrossQ's actor steps every third update: the warm-up must include one.
  for (int i = 0; i < 3; ++i) {
    buffer.Sample(agent->samples_per_update(), &batch);
    agent->Update(batch, &penalty);
  }
  long calls = 0;
  size_t largest = 0;
  {
    const testing::MallocCounter counter;
    for (int i = 0; i < 3; ++i) {
      buffer.Sample(agent->samples_per_update(), &batch);
      agent->Update(batch, &penalty);
    }
    calls = counter.calls();
    largest = counter.largest();
  }
  if (settings.matmul == "eigen") {
    EXPECT_EQ(calls, 0) << settings.algorithm;
  } else {
    EXPECT_LE(largest, testing::kOneDnnBookkeepingBytes) << settings.algorithm << " on " << settings.matmul;
  }
}

AgentSettings Droq(const std::string& matmul) {
  AgentSettings settings;
  settings.droq.common.utd = 4;
  settings.matmul = matmul;
  return settings;
}

AgentSettings Crossq(const std::string& matmul) {
  AgentSettings settings;
  settings.algorithm = "crossq";
  settings.matmul = matmul;
  return settings;
}

TEST(AllocationTest, DroqUpdateAndSamplingDoNotAllocateAfterWarmUp) { ExpectNoAllocation(Droq("eigen")); }

TEST(AllocationTest, CrossqUpdateAndSamplingDoNotAllocateAfterWarmUp) { ExpectNoAllocation(Crossq("eigen")); }

TEST(AllocationTest, OnOneDnnOnlyItsBookkeepingIsAllocated) {
  if (!MatmulKernelAvailable(MatmulKernel::kOneDnn)) GTEST_SKIP() << "this build has no oneDNN";
  for (const MatmulKernel kernel : {MatmulKernel::kOneDnn, MatmulKernel::kOneDnnBf16}) {
    if (!MatmulKernelAvailable(kernel)) continue;  // BF16 needs AVX512_BF16
    const std::string& name = kMatmulKernelNames[static_cast<size_t>(kernel)];
    ExpectNoAllocation(Droq(name));
    ExpectNoAllocation(Crossq(name));
  }
}

}  // namespace
}  // namespace aprl
