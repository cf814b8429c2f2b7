// `aprl render`: an MP4 of a run's deterministic policy in a scenario, drawn offscreen (OSMesa, no display
// or GPU) by a camera that follows the trunk.
#include <iostream>
#include <memory>

#include "aprl/app/commands.h"
#include "aprl/app/trained_agent.h"
#include "aprl/eval/policy_video.h"
#include "aprl/train/scenario.h"

namespace aprl {
namespace {

struct RenderOptions {
  std::string run;
  std::string scenario = "flat";
  std::string out;
  VideoSettings video;
};

}  // namespace

void AddRenderCommand(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* command = app.add_subcommand("render", "Render a video of a run's deterministic policy");
  command->add_option("--run", o->run, "run folder")->required();
  command->add_option("--scenario", o->scenario, "flat (default), ramp, mattress, grass, frozen_joint");
  command->add_option("--seconds", o->video.seconds, "simulated seconds (default 10)")
      ->check(CLI::Range(0.05, 3600.0));
  command->add_option("--out", o->out, "video file (.mp4)")->required();
  command->add_option("--width", o->video.width, "pixels (default 640)")->check(CLI::Range(16, 4096));
  command->add_option("--height", o->video.height, "pixels (default 480)")->check(CLI::Range(16, 4096));
  command->add_option("--fps", o->video.fps, "frames per second (default 30)")->check(CLI::Range(1, 240));
  command->callback([o] {
    const Config config = RunConfigInScenario(o->run, o->scenario);
    const std::unique_ptr<Agent> agent = LoadTrainedAgent(o->run, config);
    const int64_t frames = RecordPolicyVideo(config, *agent, o->video, o->out);
    std::cout << "wrote " << o->out << ": " << frames << " frames, " << o->video.width << "x"
              << o->video.height << " at " << o->video.fps << " fps\n";
  });
}

}  // namespace aprl
