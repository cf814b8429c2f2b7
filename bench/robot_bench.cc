// Control steps per second of the simulated Go1 on one core: random joint targets around the nominal pose,
// reset after a fall, as training drives it. 20x real time at 20 Hz = 400 control steps/s.
#include <benchmark/benchmark.h>

#include <string>

#include "aprl/core/random.h"
#include "aprl/robot/go1_constants.h"
#include "aprl/robot/mujoco_go1.h"

namespace aprl {
namespace {

// range(0): sim.noslip_iterations; range(1): physics step in µs.
void BM_MujocoGo1Act(benchmark::State& state) {
  SimSettings sim;
  sim.scene = std::string(APRL_SOURCE_DIR) + "/" + sim.scene;
  sim.noslip_iterations = static_cast<int>(state.range(0));
  sim.physics_dt = 1e-6 * static_cast<double>(state.range(1));
  MujocoGo1 robot(sim, RobotSettings{}, 0);
  robot.Reset(NominalPose());
  Rng rng(1, "bench.targets");
  const JointVector lower = JointLowerLimits(), upper = JointUpperLimits();
  int resets = 0;
  for (auto _ : state) {
    JointVector target = NominalPose();
    for (int j = 0; j < kNumJoints; ++j) target[j] += rng.Uniform(-0.3, 0.3);
    const RobotState s = robot.Act(target.cwiseMax(lower).cwiseMin(upper));
    const Eigen::Vector4d& q = s.orientation;
    const double up = 1 - 2 * (q[1] * q[1] + q[2] * q[2]);  // body z axis' vertical component
    if (robot.trunk_position().z() < 0.15 || up < 0.866) {
      robot.Reset(NominalPose());
      ++resets;
    }
  }
  state.counters["control_steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["x_real_time"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * robot.control_dt(), benchmark::Counter::kIsRate);
  state.counters["resets"] = resets;
  state.counters["substeps"] = robot.substeps();
}
BENCHMARK(BM_MujocoGo1Act)
    ->ArgNames({"noslip", "dt_us"})
    ->Args({5, 2000})
    ->Args({0, 2000})
    ->Args({5, 5000})
    ->Unit(benchmark::kMicrosecond)
    ->MeasureProcessCPUTime()
    ->MinTime(2.0);

}  // namespace
}  // namespace aprl

BENCHMARK_MAIN();
