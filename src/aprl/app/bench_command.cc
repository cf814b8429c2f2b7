// `aprl bench`: each learner's update throughput (1 and 2 threads) side by side with its plain PyTorch twin.
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "aprl/app/commands.h"
#include "aprl/app/config_options.h"
#include "aprl/core/error.h"
#include "aprl/core/fma_peak.h"
#include "aprl/train/update_benchmark.h"

namespace aprl {
namespace {

struct BenchOptions {
  ConfigOptions config;
  std::vector<int> threads;
  int repetitions = 40;
  bool json = false;
  bool no_torch = false;
  std::vector<std::string> algorithms;
};

nlohmann::json ToJson(const TimingSummary& t) {
  return {{"median_ms", t.median_ms}, {"p10_ms", t.p10_ms}, {"p90_ms", t.p90_ms},
          {"min_ms", t.min_ms},       {"max_ms", t.max_ms}, {"samples", t.samples}};
}

// The FP32 FMA peak per thread count, measured in the same run as the learners, and the BF16 one where the
// critics' products are BF16 (agent.matmul = onednn_bf16).
struct Peaks {
  std::map<int, FmaPeak> fp32, bf16;
};

Peaks MeasurePeaks(const std::vector<int>& threads, bool bf16) {
  Peaks peaks;
  for (int t : threads) {
    peaks.fp32[t] = MeasureFmaPeak(t);
    if (bf16) peaks.bf16[t] = MeasureBf16Peak(t);
  }
  return peaks;
}

nlohmann::json LearnerJson(const LearnerBenchmark& r, const Peaks& peaks) {
  nlohmann::json j;
  const ThreadTiming* best = nullptr;
  for (const auto& t : r.ours) {
    j["by_threads"][std::to_string(t.threads)] = {{"env_step", ToJson(t.env_step)},
                                                  {"critic_update", ToJson(t.critic_update)}};
    if (t.threads == r.best_threads) best = &t;
  }
  j["algorithm"] = r.algorithm;
  j["threads"] = r.best_threads;
  j["env_step_ms_median"] = best->env_step.median_ms;
  j["critic_update_ms_median"] = best->critic_update.median_ms;
  j["env_step_gflop"] = r.env_step_gflop;
  j["critic_update_gflop"] = r.critic_update_gflop;
  j["gflops_achieved"] = r.env_step_gflop / (best->env_step.median_ms * 1e-3);
  j["fp32_peak_fraction"] = j["gflops_achieved"].get<double>() / peaks.fp32.at(r.best_threads).gflops;
  if (!peaks.bf16.empty() && peaks.bf16.at(r.best_threads).gflops > 0)
    j["bf16_peak_fraction"] = j["gflops_achieved"].get<double>() / peaks.bf16.at(r.best_threads).gflops;
  if (r.torch_env_step) {
    j["torch_env_step_ms_median"] = r.torch_env_step->median_ms;
    j["torch_critic_update_ms_median"] = r.torch_critic_update->median_ms;
    j["torch_threads"] = r.torch_threads;
    j["torch_version"] = r.torch_version;
    j["speedup_vs_torch"] = r.torch_env_step->median_ms / best->env_step.median_ms;
  } else {
    j["torch_env_step_ms_median"] = nullptr;
    j["speedup_vs_torch"] = nullptr;
    if (!r.torch_error.empty()) j["torch_error"] = r.torch_error;
  }
  return j;
}

nlohmann::json PeakJson(const std::map<int, FmaPeak>& peaks) {
  nlohmann::json peak;
  for (const auto& [threads, p] : peaks) peak[std::to_string(threads)] = p.gflops;
  return peak;
}

nlohmann::json ResultJson(const UpdateBenchmarkResult& result, const Peaks& peaks,
                          const std::string& matmul) {
  nlohmann::json learners = nlohmann::json::array();
  for (const LearnerBenchmark& r : result.learners) learners.push_back(LearnerJson(r, peaks));
  nlohmann::json j = {{"learners", learners},
                      {"matmul", matmul},
                      {"fp32_peak_gflops", PeakJson(peaks.fp32)},
                      {"fp32_vector_floats", peaks.fp32.begin()->second.vector_floats}};
  if (!peaks.bf16.empty()) j["bf16_peak_gflops"] = PeakJson(peaks.bf16);
  return j;
}

void PrintPeak(const char* what, const std::map<int, FmaPeak>& peaks) {
  std::printf("%s peak of this machine now (%d floats per instruction):", what,
              peaks.begin()->second.vector_floats);
  for (const auto& [threads, p] : peaks)
    std::printf(" %.1f GFLOP/s at %d thread%s", p.gflops, threads, threads == 1 ? "" : "s");
  std::printf("\n");
}

void PrintPeaks(const Peaks& peaks, const std::string& matmul) {
  std::printf("matrix products: %s\n", matmul.c_str());
  PrintPeak("FP32 FMA", peaks.fp32);
  if (!peaks.bf16.empty()) PrintPeak("BF16 dot-product (vdpbf16ps)", peaks.bf16);
  std::printf("\n");
}

void PrintRow(const std::string& label, const TimingSummary& step, const TimingSummary& critic) {
  std::printf("%-24s %12.2f %6.1f-%-7.1f %18.3f\n", label.c_str(), step.median_ms, step.p10_ms, step.p90_ms,
              critic.median_ms);
}

void PrintLearner(const LearnerBenchmark& r, const Peaks& peaks) {
  std::printf("%s: one environment step of updates = %.3f GFLOP of matrix products\n", r.algorithm.c_str(),
              r.env_step_gflop);
  std::printf("%-24s %12s %14s %18s\n", "", "env step (ms)", "p10-p90", "critic update (ms)");
  for (const auto& t : r.ours) {
    PrintRow("aprl, " + std::to_string(t.threads) + (t.threads == 1 ? " thread" : " threads"), t.env_step,
             t.critic_update);
  }
  if (r.torch_env_step) {
    PrintRow("PyTorch " + r.torch_version + ", " + std::to_string(r.torch_threads) + " thr",
             *r.torch_env_step, *r.torch_critic_update);
  } else if (!r.torch_error.empty()) {
    std::printf("PyTorch twin: %s\n", r.torch_error.c_str());
  }
  const nlohmann::json j = LearnerJson(r, peaks);
  std::printf("best: %d threads, %.1f GFLOP/s (%.0f %% of the FP32 peak", r.best_threads,
              j["gflops_achieved"].get<double>(), 100 * j["fp32_peak_fraction"].get<double>());
  if (j.contains("bf16_peak_fraction"))
    std::printf(", %.0f %% of the BF16 peak", 100 * j["bf16_peak_fraction"].get<double>());
  std::printf(")");
  if (r.torch_env_step) std::printf(", %.1fx faster than PyTorch", j["speedup_vs_torch"].get<double>());
  std::printf("\n");
}

}  // namespace

void AddBenchCommand(CLI::App& app) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* command = app.add_subcommand("bench", "Time the learner's updates against a plain PyTorch twin");
  AddConfigOptions(command, &options->config);
  command->add_option("--threads", options->threads, "thread counts to time (default 1 2)")
      ->check(CLI::Range(1, 256));
  command->add_option("--repetitions", options->repetitions, "timed repetitions per measurement (>= 4)")
      ->check(CLI::Range(4, 100000));
  command->add_flag("--json", options->json, "print one JSON object");
  command->add_flag("--no-torch", options->no_torch, "skip the PyTorch twins");
  command->add_option("--algorithms", options->algorithms, "learners to time (default droq crossq)")
      ->check(CLI::IsMember(kAlgorithms));
  command->callback([options] {
    const Config config = LoadConfig(options->config);
    UpdateBenchmarkSettings settings;
    if (!options->threads.empty()) settings.threads = options->threads;
    settings.repetitions = options->repetitions;
    settings.torch = !options->no_torch;
    settings.torch_folder = ResolveDataPath("bench/compare");
    if (!options->algorithms.empty()) settings.algorithms = options->algorithms;
    const Peaks peaks =
        MeasurePeaks(settings.threads, config.agent.critic_matmul() == MatmulKernel::kOneDnnBf16);
    const UpdateBenchmarkResult result = RunUpdateBenchmark(
        config.agent, settings, [](const std::string& line) { std::cerr << line << "\n"; });
    if (options->json) {
      std::cout << ResultJson(result, peaks, config.agent.matmul).dump(2) << "\n";
      return;
    }
    PrintPeaks(peaks, config.agent.matmul);
    for (size_t i = 0; i < result.learners.size(); ++i) {
      if (i > 0) std::printf("\n");
      PrintLearner(result.learners[i], peaks);
    }
  });
}

}  // namespace aprl
