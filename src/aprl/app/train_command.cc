// `aprl train` and `aprl resume`: start a run from a config, or continue a stopped one exactly.
#include <unistd.h>

#include <iostream>
#include <memory>

#include "aprl/app/commands.h"
#include "aprl/app/config_options.h"
#include "aprl/app/stop_signal.h"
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

// Trains `run_dir` to its configured length; exits 130 when stopped by a signal (after the checkpoint).
void TrainToEnd(const Config& config, const std::filesystem::path& run_dir, Trainer& trainer) {
  InstallVideoClips(config, run_dir, trainer);
  if (!trainer.Run(InstallStopSignals())) std::exit(130);
  if (config.train.eval_seconds > 0) {
    // the protocol in the run's own scene, with the velocity window of train.eval_seconds
    Config eval_config = config;
    eval_config.eval.set_window(config.train.eval_seconds);
    const PolicyEval eval = EvaluatePolicy(eval_config, trainer.agent(), "training scene");
    AddToSummary(run_dir, "eval", ToJson(eval));
    Log("evaluation: " + Summary(eval));
  }
  std::cout << "run complete: " << run_dir.string() << " (metrics.csv, summary.json, final/)\n";
}

struct TrainOptions {
  ConfigOptions config;
  int steps = 0;
  int seed = -1;
  std::string out;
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
  command->add_option("--steps", o->steps, "environment steps (overrides train.steps)")
      ->check(CLI::PositiveNumber);
  command->add_option("--seed", o->seed, "run seed (overrides run.seed)")->check(CLI::NonNegativeNumber);
  command->add_option("--out", o->out, "run folder (default runs/<preset>_s<seed>)");
  command->add_flag("--force", o->force, "replace a run already in the folder");
  command->add_option("--video-every", o->video_every, "save a clip every N steps (sets train.video_every)")
      ->check(CLI::NonNegativeNumber);
  command->callback([o] {
    ConfigOptions options = o->config;
    if (o->video_every > 0)
      options.overrides.push_back("train.video_every=" + std::to_string(o->video_every));
    if (o->steps > 0) options.overrides.push_back("train.steps=" + std::to_string(o->steps));
    if (o->seed >= 0) options.overrides.push_back("run.seed=" + std::to_string(o->seed));
    const Config config = LoadConfig(options);
    const std::filesystem::path run_dir =
        o->out.empty() ? DefaultRunFolder(options.path, config.run.seed, options.scenario)
                       : std::filesystem::path(o->out);
    // Everything that can fail on bad input happens before the folder is touched.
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
      ->check(CLI::PositiveNumber);
  command->callback([o] {
    std::vector<std::string> overrides;
    if (o->steps > 0) overrides.push_back("train.steps=" + std::to_string(o->steps));
    const Config config = LoadRunConfig(o->run, overrides);
    Trainer trainer(config, o->run, Log, isatty(STDERR_FILENO) != 0);
    if (o->steps > 0) WriteRunConfig(o->run, config);
    const int64_t step = trainer.ResumeFromCheckpoint();
    if (step == 0) Log("no checkpoint in " + o->run + ": starting the run from its beginning");
    if (step >= config.train.steps) {
      std::cout << "run already complete at step " << step << "; pass --steps N to extend it\n";
      return;
    }
    TrainToEnd(config, o->run, trainer);
  });
}

}  // namespace aprl
