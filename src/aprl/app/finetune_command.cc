// `aprl finetune`: continue a run's training in a scenario (DESIGN.md §5) from the checkpoint of the policy
// it delivers, in a new run folder, with the evaluation protocol before and after. The original run is only
// read.
#include <unistd.h>

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aprl/app/commands.h"
#include "aprl/app/config_options.h"
#include "aprl/app/stop_signal.h"
#include "aprl/core/error.h"
#include "aprl/eval/policy_eval.h"
#include "aprl/train/checkpoint_store.h"
#include "aprl/train/interval_metrics.h"
#include "aprl/train/limits_log.h"
#include "aprl/train/metrics_writer.h"
#include "aprl/train/run_folder.h"
#include "aprl/train/scenario.h"
#include "aprl/train/trainer.h"

namespace aprl {
namespace {

struct FinetuneOptions {
  std::string run;
  std::string scenario;
  int steps = 3000;
  std::string out;
  std::vector<std::string> overrides;
  bool force = false;
};

void Log(const std::string& line) { std::cerr << line << "\n"; }

// The checkpoint of the policy the run delivers (summary.json's selection.policy_step, eval.select_policy),
// else its newest: fine-tuning improves the policy a user has, not one the run passed over.
std::filesystem::path StartCheckpoint(const std::filesystem::path& run) {
  const std::optional<nlohmann::json> summary = ReadJsonFile(run / kSummaryFile);
  if (summary && summary->is_object() && summary->contains("selection")) {
    const int64_t step = summary->at("selection").value("policy_step", int64_t{-1});
    for (const std::filesystem::path& checkpoint : CheckpointStore(run).List()) {
      if (CheckpointStore::StepOf(checkpoint) != step) continue;
      CheckpointStore::Verify(checkpoint);
      return checkpoint;
    }
    throw InputError(
        run.string() + " delivers the policy of step " + std::to_string(step) +
        " (summary.json, selection.policy_step) but holds no checkpoint of that step to fine-tune");
  }
  const auto latest = CheckpointStore(run).LatestValid(Log);
  if (!latest) throw InputError(run.string() + " has no valid checkpoint to fine-tune from");
  return *latest;
}

// Copies one of the source's curves (metrics.csv, limits.csv, shrinks.csv) so the new run's file continues
// it, when its columns are this version's (a run from an older layout starts its curve at the fine-tuning).
void CopyCurve(const std::filesystem::path& from, const std::filesystem::path& to, const char* file,
               const std::vector<std::string>& columns) {
  if (!std::filesystem::exists(from / file)) return;
  if (!MetricsWriter::HasColumns(from / file, columns)) {
    Log((from / file).string() + " has another column layout; the new " + file +
        " starts at the fine-tuning");
    return;
  }
  std::filesystem::copy_file(from / file, to / file, std::filesystem::copy_options::overwrite_existing);
}

}  // namespace

void AddFinetuneCommand(CLI::App& app) {
  auto o = std::make_shared<FinetuneOptions>();
  CLI::App* command = app.add_subcommand(
      "finetune", "Continue a run's training in a scenario, with evaluations before and after");
  command->add_option("--run", o->run, "run folder to start from (read only)")->required();
  command->add_option("--scenario", o->scenario, "flat, ramp, mattress, grass, frozen_joint")->required();
  command->add_option("--steps", o->steps, "environment steps of fine-tuning (default 3000)")
      ->check(IntAtLeast(1));
  command->add_option("--out", o->out, "new run folder (default <run>_ft_<scenario>)");
  command->add_option("--set", o->overrides, "override one key of the run's config, e.g. --set droq.utd=10")
      ->take_all();
  command->add_flag("--force", o->force, "replace a run already in --out");
  command->callback([o] {
    const std::filesystem::path source(o->run), checkpoint = StartCheckpoint(source);
    const std::filesystem::path out = o->out.empty() ? source.string() + "_ft_" + o->scenario : o->out;
    if (std::filesystem::weakly_canonical(out) == std::filesystem::weakly_canonical(source)) {
      throw InputError("--out must differ from --run: fine-tuning never modifies the original run");
    }
    Config config = RunConfigInScenario(source, o->scenario, o->overrides);
    config.train.finetune_start = static_cast<int>(CheckpointStore::StepOf(checkpoint));
    config.train.steps = config.train.finetune_start + o->steps;
    config.train.eval_seconds = 0;  // evaluated here, before and after, with the scenario's protocol
    Trainer trainer(config, out, Log, isatty(STDERR_FILENO) != 0);
    CreateRunFolder(out, config, o->force);
    CopyCurve(source, out, kMetricsFile, IntervalMetrics::Columns());
    CopyCurve(source, out, kLimitsFile, LimitsLog::StepColumns());
    CopyCurve(source, out, kShrinksFile, LimitsLog::ShrinkColumns());
    const int64_t start = trainer.ContinueFrom(checkpoint);

    const PolicyEval before = EvaluatePolicy(config, trainer.agent(), o->scenario);
    WriteEvalResult(out, o->scenario + "_before", ToJson(before));
    std::cout << "before fine-tuning (step " << start << ")\n" << Table(before) << std::flush;
    Log("fine-tuning " + std::to_string(o->steps) + " steps in " + o->scenario + " into " + out.string());
    // No choice of policy here: the fine-tuned policy is the one compared with the one it started from.
    trainer.set_ending([&](Agent& agent) {
      const PolicyEval after = EvaluatePolicy(config, agent, o->scenario);
      WriteEvalResult(out, o->scenario, ToJson(after));
      std::cout << "after fine-tuning (step " << trainer.step() << ")\n" << Table(after);
      RunEnding ending;
      ending.summary = {{"eval_before", ToJson(before)}, {"eval", ToJson(after)}};
      return ending;
    });
    if (!trainer.Run(InstallStopSignals())) std::exit(130);
  });
}

}  // namespace aprl
