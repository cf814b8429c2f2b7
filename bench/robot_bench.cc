// Control steps per second of the simulated Go1 on one core: random joint targets around the nominal pose,
// reset after a fall, as training drives it. 20x real time at 20 Hz = 400 control steps/s.
// Run pinned, e.g. `taskset -c 1 build/bench/robot_bench [--scenario grass]`; the times are the process's CPU
// time. --scenario NAME (configs/scenarios: flat, ramp, mattress, grass, frozen_joint) benchmarks that
// scenario's scene and sim keys; the default is the training scene of configs/aprl.toml.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstring>
#include <iostream>
#include <string>

#include "aprl/core/random.h"
#include "aprl/robot/go1_constants.h"
#include "aprl/robot/mujoco_go1.h"
#include "aprl/train/scenario.h"

namespace aprl {
namespace {

SimSettings scenario_sim;  // the sim keys of --scenario (the defaults without it)

void RunRandomTargets(benchmark::State& state, const SimSettings& settings) {
  SimSettings sim = settings;
  sim.scene = std::string(APRL_SOURCE_DIR) + "/" + sim.scene;
  MujocoGo1 robot(sim, RobotSettings{}, 0);
  robot.Reset(NominalPose());
  Rng rng(1, "bench.targets");
  const JointVector lower = JointLowerLimits(), upper = JointUpperLimits();
  int resets = 0;
  // the most contacts and constraint rows any physics step needed (MuJoCo's own high-water marks, which
  // a reset clears): what the scene's <size nconmax njmax> must hold
  int max_contacts = 0, max_rows = 0;
  for (auto _ : state) {
    JointVector target = NominalPose();
    for (int j = 0; j < kNumJoints; ++j) target[j] += rng.Uniform(-0.3, 0.3);
    const RobotState s = robot.Act(target.cwiseMax(lower).cwiseMin(upper));
    max_contacts = std::max(max_contacts, robot.data()->maxuse_con);
    max_rows = std::max(max_rows, robot.data()->maxuse_efc);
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
  state.counters["max_contacts"] = max_contacts;
  state.counters["max_rows"] = max_rows;
  state.counters["buffer_MB"] = robot.data()->nbuffer / 1e6;  // what every reset clears
}

// The defaults (configs/aprl.toml), in the --scenario's scene.
void BM_MujocoGo1Act(benchmark::State& state) { RunRandomTargets(state, scenario_sim); }

// The reference's contact solver settings at our 2 ms step: 5 noslip passes, impratio 100, tolerance 1e-8.
void BM_MujocoGo1ActReferenceSolver(benchmark::State& state) {
  SimSettings sim = scenario_sim;
  sim.noslip_iterations = 5;
  sim.impratio = 100;
  sim.solver_tolerance = 1e-8;
  RunRandomTargets(state, sim);
}

// The defaults at the reference's 5 ms physics step (10 substeps).
void BM_MujocoGo1Act5ms(benchmark::State& state) {
  SimSettings sim = scenario_sim;
  sim.physics_dt = 0.005;
  RunRandomTargets(state, sim);
}

BENCHMARK(BM_MujocoGo1Act)->Unit(benchmark::kMicrosecond)->MeasureProcessCPUTime()->MinTime(2.0);
BENCHMARK(BM_MujocoGo1ActReferenceSolver)
    ->Unit(benchmark::kMicrosecond)
    ->MeasureProcessCPUTime()
    ->MinTime(2.0);
BENCHMARK(BM_MujocoGo1Act5ms)->Unit(benchmark::kMicrosecond)->MeasureProcessCPUTime()->MinTime(2.0);

// Takes --scenario NAME out of the arguments (the rest are Google Benchmark's); false on a bad one.
bool ParseScenario(int* argc, char** argv) {
  for (int i = 1; i < *argc; ++i) {
    if (std::strcmp(argv[i], "--scenario") != 0) continue;
    if (i + 1 >= *argc) {
      std::cerr << "--scenario needs a name: flat, ramp, mattress, grass or frozen_joint\n";
      return false;
    }
    try {
      const std::string name = argv[i + 1];
      scenario_sim = LoadConfigLayers({DefaultConfigPath(), ScenarioPath(name)}, {}).sim;
      std::cout << "scenario " << name << ": " << scenario_sim.scene << "\n";
    } catch (const std::exception& e) {
      std::cerr << e.what() << "\n";
      return false;
    }
    for (int k = i; k + 2 < *argc; ++k) argv[k] = argv[k + 2];
    *argc -= 2;
    return true;
  }
  return true;
}

}  // namespace
}  // namespace aprl

int main(int argc, char** argv) {
  if (!aprl::ParseScenario(&argc, argv)) return 2;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
