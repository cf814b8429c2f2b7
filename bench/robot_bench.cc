// Control steps per second of the simulated Go1 on one core: random joint targets around the nominal pose,
// reset after a fall, as training drives it. 20x real time at 20 Hz = 400 control steps/s.
// Run pinned, e.g. `taskset -c 1 build/bench/robot_bench`; the times are the process's CPU time.
#include <benchmark/benchmark.h>

#include <string>

#include "aprl/core/random.h"
#include "aprl/robot/go1_constants.h"
#include "aprl/robot/mujoco_go1.h"

namespace aprl {
namespace {

void RunRandomTargets(benchmark::State& state, const SimSettings& settings) {
  SimSettings sim = settings;
  sim.scene = std::string(APRL_SOURCE_DIR) + "/" + sim.scene;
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

// The defaults (configs/aprl.toml).
void BM_MujocoGo1Act(benchmark::State& state) { RunRandomTargets(state, SimSettings{}); }

// The reference's contact solver settings at our 2 ms step: 5 noslip passes, impratio 100, tolerance 1e-8.
void BM_MujocoGo1ActReferenceSolver(benchmark::State& state) {
  SimSettings sim;
  sim.noslip_iterations = 5;
  sim.impratio = 100;
  sim.solver_tolerance = 1e-8;
  RunRandomTargets(state, sim);
}

// The defaults at the reference's 5 ms physics step (10 substeps).
void BM_MujocoGo1Act5ms(benchmark::State& state) {
  SimSettings sim;
  sim.physics_dt = 0.005;
  RunRandomTargets(state, sim);
}

BENCHMARK(BM_MujocoGo1Act)->Unit(benchmark::kMicrosecond)->MeasureProcessCPUTime()->MinTime(2.0);
BENCHMARK(BM_MujocoGo1ActReferenceSolver)
    ->Unit(benchmark::kMicrosecond)
    ->MeasureProcessCPUTime()
    ->MinTime(2.0);
BENCHMARK(BM_MujocoGo1Act5ms)->Unit(benchmark::kMicrosecond)->MeasureProcessCPUTime()->MinTime(2.0);

}  // namespace
}  // namespace aprl

BENCHMARK_MAIN();
