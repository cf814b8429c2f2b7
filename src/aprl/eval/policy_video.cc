#include "aprl/eval/policy_video.h"

#include <cmath>

#include "aprl/core/video_writer.h"
#include "aprl/eval/eval_environment.h"

namespace aprl {

int64_t RecordPolicyVideo(const Config& config, Agent& agent, const VideoSettings& video,
                          const std::filesystem::path& path) {
  EvalEnvironment env(config, static_cast<uint64_t>(config.eval.seed));
  MujocoGo1& robot = env.robot;
  OffscreenRenderer renderer(robot.model(), video.width, video.height, video.camera);
  VideoWriter writer(path, video.width, video.height, video.fps);
  const int trunk = mj_name2id(robot.model(), mjOBJ_BODY, "trunk");
  const int64_t frames = std::llround(video.seconds * video.fps);

  // Simulated time runs on across falls; a frame is drawn at the first substep at or past its time.
  double elapsed_before_episode = 0;
  const auto draw_due_frames = [&] {
    const double now = elapsed_before_episode + robot.data()->time;
    while (writer.frames() < frames && now + 1e-9 >= static_cast<double>(writer.frames()) / video.fps) {
      writer.Write(renderer.Render(robot.data(), trunk));
    }
  };
  Eigen::VectorXf observation = env.task.Reset();
  draw_due_frames();
  robot.set_substep_hook(draw_due_frames);
  while (writer.frames() < frames) {
    const StepResult result = env.Step(agent, observation);
    observation = result.observation;
    if (result.terminated || !robot.TakeWarnings().empty()) {
      elapsed_before_episode += robot.data()->time;
      observation = env.task.Reset();
    }
  }
  robot.set_substep_hook(nullptr);
  writer.Close();
  return frames;
}

}  // namespace aprl
