// `aprl train` and `aprl resume`: start a run from a config, or continue a stopped one exactly.
#include <unistd.h>

#include <iostream>
#include <memory>

#include "aprl/app/commands.h"
#include "aprl/app/config_options.h"
#include "aprl/app/policy_selection.h"
#include "aprl/app/stop_signal.h"
#include "aprl/core/error.h"
#include "aprl/eval/policy_eval.h"
#include "aprl/eval/policy_video.h"
#include "aprl/train/run_folder.h"
#include "aprl/train/trainer.h"

namespace aprl {
namespace {

void Log(const std::string& line) { std::cerr << line << "\n"; }

// Every train.video_every steps, a clip of the current deterministic policy into run/videos/ (drawn in its
// own simulator, so training continues exactly as without it).
void InstallVideoClips(const Config& config, const std::filesystem::path& run_dir, Trainer& trainer) {
  if (config.train.video_every <= 0) return;
  std::filesystem::create_directories(run_dir / kVideoFolder);
  trainer.set_step_hook([&config, run_dir, &trainer](int64_t step) {
    if (step % config.train.video_every != 0) return;
    VideoSettings video;
    video.seconds = config.train.video_seconds;
    const std::filesystem::path path = run_dir / kVideoFolder / ("step_" + std::to_string(step) + ".mp4");
    RecordPolicyVideo(config, trainer.agent(), video, path);
    Log("step " + std::to_string(step) + ": clip " + path.string());
  });
}

// Trains `run_dir` to its configured length, or only finishes its ending when a resume found the steps
// done; exits 130 when stopped by a signal (after the checkpoint). The ending delivers the policy that
// eval.select_policy chooses and evaluates it.
void TrainToEnd(const Config& config, const std::filesystem::path& run_dir, Trainer& trainer) {
  InstallVideoClips(config, run_dir, trainer);
  if (config.train.eval_seconds > 0) {
    // the protocol in the run's own scene, with the velocity window of train.eval_seconds
    trainer.set_ending([config, run_dir, &trainer](Agent& agent) {
      Config eval_config = config;
      eval_config.eval.set_window(config.train.eval_seconds);
      RunEnding ending;
      if (config.eval.select_policy) {
        ending = SelectPolicy(eval_config, run_dir, agent, trainer.step());
        Log("delivered policy: step " + std::to_string(ending.policy_step) +
            ", the fastest on validation episodes of " + ending.summary["selection"]["candidates"].dump());
      }
      const PolicyEval eval =
          EvaluatePolicy(eval_config, ending.policy ? *ending.policy : agent, "training scene");
      Log("evaluation: " + Summary(eval));
      ending.summary["eval"] = ToJson(eval);
      return ending;
    });
  }
  if (!trainer.Run(InstallStopSignals())) std::exit(130);
  std::cout << "run complete: " << run_dir.string() << " (metrics.csv, summary.json, final/)\n";
}

// A run folder named on the command line; the empty name would silently mean the working folder.
std::filesystem::path RunFolderOption(const std::string& text, const std::string& option) {
  if (text.empty()) throw InputError(option + " '': give a folder name, e.g. runs/NAME");
  return text;
}

struct TrainOptions {
  ConfigOptions config;
  int steps = 0;
  int seed = -1;
  std::string out;
  bool out_given = false;  // --out '' is refused, not taken as the default folder
  int video_every = 0;
  bool force = false;
};

struct ResumeOptions {
  std::string run;
  int steps = 0;
};

}  // namespace

void AddTrainCommand(CLI::App& app) {
  auto o = std::make_shared<TrainOptions>();
  CLI::App* command = app.add_subcommand("train", "Train a policy from scratch into a run folder");
  AddConfigOptions(command, &o->config);
  command->add_option("--steps", o->steps, "environment steps (overrides train.steps)")->check(IntAtLeast(1));
  command->add_option("--seed", o->seed, "run seed (overrides run.seed)")->check(IntAtLeast(0));
  command->add_option("--out", o->out, "run folder (default runs/<preset>_s<seed>)")
      ->each([o](const std::string&) { o->out_given = true; });
  command->add_flag("--force", o->force, "replace a run already in the folder");
  command->add_option("--video-every", o->video_every, "save a clip every N steps (sets train.video_every)")
      ->check(IntAtLeast(0));
  command->callback([o] {
    ConfigOptions options = o->config;
    if (o->video_every > 0)
      options.overrides.push_back("train.video_every=" + std::to_string(o->video_every));
    if (o->steps > 0) options.overrides.push_back("train.steps=" + std::to_string(o->steps));
    if (o->seed >= 0) options.overrides.push_back("run.seed=" + std::to_string(o->seed));
    const Config config = LoadConfig(options);
    const std::filesystem::path run_dir =
        o->out_given ? RunFolderOption(o->out, "--out")
                     : DefaultRunFolder(options.path, config.run.seed, options.scenario);
    // Everything that can fail on bad input happens before the folder is touched.
    CheckValidationEpisodes(config.eval);
    Trainer trainer(config, run_dir, Log, isatty(STDERR_FILENO) != 0);
    CreateRunFolder(run_dir, config, o->force);
    Log("training " + std::to_string(config.train.steps) + " steps into " + run_dir.string());
    TrainToEnd(config, run_dir, trainer);
  });
}

void AddResumeCommand(CLI::App& app) {
  auto o = std::make_shared<ResumeOptions>();
  CLI::App* command = app.add_subcommand("resume", "Continue a stopped run from its newest valid checkpoint");
  command->add_option("--run", o->run, "run folder")->required();
  command->add_option("--steps", o->steps, "new total length (to extend a finished run)")
      ->check(IntAtLeast(1));
  command->callback([o] {
    const std::filesystem::path run = RunFolderOption(o->run, "--run");
    const Config stored = LoadRunConfig(run);
    if (o->steps > 0 && o->steps < stored.train.steps) {
      throw InputError("--steps " + std::to_string(o->steps) + " is below the run's train.steps (" +
                       std::to_string(stored.train.steps) +
                       "); --steps extends a run, it cannot shorten one. Nothing was changed");
    }
    std::vector<std::string> overrides;
    if (o->steps > 0) overrides.push_back("train.steps=" + std::to_string(o->steps));
    const Config config = LoadRunConfig(run, overrides);
    Trainer trainer(config, run, Log, isatty(STDERR_FILENO) != 0);
    const int64_t step = trainer.ResumeFromCheckpoint();
    if (step == 0) Log("no checkpoint in " + run.string() + ": starting the run from its beginning");
    const std::optional<std::string> incomplete = IncompleteEnding(run, config);
    if (step >= config.train.steps && !incomplete) {
      std::cout << "run already complete at step " << step << "; pass --steps N to extend it\n";
      return;
    }
    if (step >= config.train.steps) Log("finishing the run's ending: " + *incomplete);
    if (o->steps > stored.train.steps) WriteRunConfig(run, config);
    TrainToEnd(config, run, trainer);
  });
}

}  // namespace aprl
