// A video of a policy walking: the deterministic policy in the robot and task of a config, drawn offscreen
// every 1/fps s of simulated time by a camera following the trunk, encoded as H.264 MP4.
#pragma once

#include <cstdint>
#include <filesystem>

#include "aprl/agent/agent.h"
#include "aprl/robot/offscreen_renderer.h"
#include "aprl/train/config.h"

namespace aprl {

struct VideoSettings {
  double seconds = 10.0;  // simulated time
  int width = 640;
  int height = 480;
  int fps = 30;
  CameraSettings camera;
};

// Writes the video to `path` and returns its frame count (seconds × fps). A fall restarts the robot at
// the start, as evaluation episodes do; pushes and noise come from eval.seed.
int64_t RecordPolicyVideo(const Config& config, Agent& agent, const VideoSettings& video,
                          const std::filesystem::path& path);

}  // namespace aprl
