// Control steps per second of the Go1 walking task on one core: the full step (MuJoCo robot + action
// pipeline + observation + reward) with uniform random actions, and the task's own share on a stub robot.
#include <benchmark/benchmark.h>

#include "aprl/core/random.h"
#include "aprl/robot/mujoco_go1.h"
#include "aprl/task/go1_walk_task.h"

namespace aprl {
namespace {

SimSettings FlatScene() {
  SimSettings sim;
  sim.scene = std::string(APRL_SOURCE_DIR) + "/assets/go1/scene_flat.xml";
  return sim;
}

// Steps `task` with random actions, resetting after falls as training does.
void StepRandom(benchmark::State& state, Go1WalkTask& task) {
  Rng rng(0, "bench.actions");
  Eigen::VectorXf action(kActionDim);
  task.Reset();
  for (auto _ : state) {
    for (float& a : action) a = static_cast<float>(rng.Uniform(-1.0, 1.0));
    const StepResult result = task.Step(action);
    benchmark::DoNotOptimize(result.reward);
    if (result.terminated || result.truncated) task.Reset();
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_TaskStepMujoco(benchmark::State& state) {
  MujocoGo1 robot(FlatScene(), RobotSettings{}, 0);
  Go1WalkTask task(robot, TaskSettings{}, RewardSettings{}, robot.control_dt(), 0);
  StepRandom(state, task);
  state.counters["realtime_factor"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * robot.control_dt(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TaskStepMujoco)->Unit(benchmark::kMicrosecond)->MinTime(3.0);

// A robot that answers at once: what the task itself costs per step.
class StubRobot : public Robot {
 public:
  RobotState Reset(const JointVector& pose) override {
    state_.joint_position = pose;
    return state_;
  }
  RobotState Act(const JointVector& target) override {
    state_.joint_position = target;
    return state_;
  }
  double control_dt() const override { return 0.05; }

 private:
  RobotState state_;
};

void BM_TaskStepStub(benchmark::State& state) {
  StubRobot robot;
  Go1WalkTask task(robot, TaskSettings{}, RewardSettings{}, 0.05, 0);
  StepRandom(state, task);
}
BENCHMARK(BM_TaskStepStub);

}  // namespace
}  // namespace aprl

BENCHMARK_MAIN();
