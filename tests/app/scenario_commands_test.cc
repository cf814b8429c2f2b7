// `aprl eval`, `finetune`, `render` and `train --video-every` run as a user runs them, on a tiny run.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "testing/run_aprl.h"

namespace aprl {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

fs::path TinyRun(const std::string& name, const std::string& extra = "") {
  const fs::path dir = fs::path(::testing::TempDir()) / name;
  fs::remove_all(dir);
  const CommandRun run = RunAprl("train --steps 120 --out " + dir.string() + kSmallRun + extra);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  return dir;
}

nlohmann::json ReadJson(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Every file of a folder with its size and modification time.
std::map<std::string, std::pair<uintmax_t, fs::file_time_type>> Listing(const fs::path& dir) {
  std::map<std::string, std::pair<uintmax_t, fs::file_time_type>> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) files[e.path().string()] = {e.file_size(), e.last_write_time()};
  }
  return files;
}

TEST(ScenarioCommandsTest, EvalWritesTheProtocolsResultPerScenario) {
  const fs::path dir = TinyRun("eval_run");
  const CommandRun ramp = RunAprl("eval --json --run " + dir.string() + " --scenario ramp");
  ASSERT_EQ(ramp.exit_code, 0) << ramp.err;
  const nlohmann::json j = nlohmann::json::parse(ramp.out);
  EXPECT_EQ(j.at("scenario"), "ramp");
  EXPECT_EQ(j.at("episodes").size(), 2u);  // eval.episodes of the run's config
  for (const char* key : {"forward_velocity_mps", "finish_time_s", "falls"}) {
    EXPECT_TRUE(j.at(key).contains("mean") && j.at(key).contains("std")) << key;
  }
  EXPECT_EQ(ReadJson(dir / "eval" / "ramp.json"), j);

  // With --set the result is printed, and the run's own file, of its own config, stays as it was.
  const CommandRun changed = RunAprl("eval --json --run " + dir.string() +
                                     " --scenario ramp --set eval.episodes=1 task.path_lookahead=2");
  ASSERT_EQ(changed.exit_code, 0) << changed.err;
  EXPECT_EQ(nlohmann::json::parse(changed.out).at("episodes").size(), 1u);
  EXPECT_EQ(ReadJson(dir / "eval" / "ramp.json"), j);
  const CommandRun misspelt = RunAprl("eval --run " + dir.string() + " --set task.path_lookahed=2");
  EXPECT_EQ(misspelt.exit_code, 2);
  EXPECT_THAT(misspelt.err, HasSubstr("did you mean 'task.path_lookahead'"));

  const CommandRun frozen =
      RunAprl("eval --json --episodes 1 --run " + dir.string() + " --scenario frozen_joint");
  ASSERT_EQ(frozen.exit_code, 0) << frozen.err;
  EXPECT_TRUE(nlohmann::json::parse(frozen.out).at("finish_time_s").is_null());  // velocity only

  const CommandRun table = RunAprl("eval --run " + dir.string());
  ASSERT_EQ(table.exit_code, 0) << table.err;
  EXPECT_THAT(table.out, HasSubstr("scenario flat"));
  EXPECT_THAT(table.out, HasSubstr("mean ± std: velocity"));

  const CommandRun unknown = RunAprl("eval --run " + dir.string() + " --scenario moon");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_THAT(unknown.err, HasSubstr("unknown scenario 'moon'"));
  EXPECT_THAT(unknown.err, HasSubstr("frozen_joint, grass, mattress, ramp"));
}

TEST(ScenarioCommandsTest, EvalOfACheckpointUsesThatStepsPolicyAndLeavesTheRunsFileAlone) {
  const fs::path dir = TinyRun("eval_checkpoint_run");  // checkpoints at steps 60 and 120
  const auto eval = [&](const std::string& extra) {
    const CommandRun run = RunAprl("eval --json --run " + dir.string() + extra);
    EXPECT_EQ(run.exit_code, 0) << run.err;
    return run.exit_code == 0 ? nlohmann::json::parse(run.out) : nlohmann::json();
  };
  const nlohmann::json final_policy = eval("");
  const nlohmann::json written = ReadJson(dir / "eval" / "flat.json");
  // The last checkpoint holds the final policy; the one 60 steps earlier, 20 steps into learning, another.
  EXPECT_EQ(eval(" --checkpoint 120"), final_policy);
  const nlohmann::json early = eval(" --checkpoint 60");
  EXPECT_NE(early.at("forward_velocity_mps"), final_policy.at("forward_velocity_mps"));
  EXPECT_EQ(ReadJson(dir / "eval" / "flat.json"), written);

  const CommandRun missing = RunAprl("eval --run " + dir.string() + " --checkpoint 61");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.err, HasSubstr("no checkpoint at step 61; it holds steps 60, 120"));
  // A damaged checkpoint is named, not evaluated.
  std::ofstream(dir / "checkpoints" / "step_0000000060" / "agent.safetensors", std::ios::app) << "x";
  const CommandRun damaged = RunAprl("eval --run " + dir.string() + " --checkpoint 60");
  EXPECT_EQ(damaged.exit_code, 2);
  EXPECT_THAT(damaged.err, HasSubstr("agent.safetensors"));
}

TEST(ScenarioCommandsTest, FinetuneContinuesInANewFolderAndLeavesTheOriginalUntouched) {
  const fs::path dir = TinyRun("finetune_source");
  const fs::path out = fs::path(::testing::TempDir()) / "finetune_grass";
  fs::remove_all(out);
  const auto before = Listing(dir);
  const CommandRun run =
      RunAprl("finetune --run " + dir.string() + " --scenario grass --steps 30 --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("before fine-tuning (step 120)"));
  EXPECT_THAT(run.out, HasSubstr("after fine-tuning (step 150)"));
  EXPECT_EQ(Listing(dir), before);
  EXPECT_EQ(ReadJson(out / "summary.json").at("steps"), 150);
  EXPECT_EQ(ReadJson(out / "eval" / "grass.json").at("scenario"), "grass");
  EXPECT_EQ(ReadJson(out / "eval" / "grass_before.json").at("episodes").size(), 2u);
  EXPECT_THAT(ReadText(out / "config.toml"), HasSubstr("scene_grass.xml"));
  EXPECT_THAT(ReadText(out / "config.toml"),
              HasSubstr("finetune_start = 120"));  // the step it continued from
  // the learning curve continues the source's: its rows, then the fine-tuning's
  std::ifstream metrics(out / "metrics.csv");
  std::string line, last;
  int rows = -1;
  while (std::getline(metrics, line)) ++rows, last = line;
  EXPECT_EQ(rows, 7);  // 6 rows of 20 steps, then step 140; step 150 is not a multiple of log_every
  EXPECT_EQ(last.substr(0, 4), "140,");
  // the fine-tuned run resumes like any other
  EXPECT_EQ(RunAprl("resume --run " + out.string()).exit_code, 0);

  EXPECT_EQ(RunAprl("finetune --run " + dir.string() + " --scenario ramp --out " + dir.string()).exit_code,
            2);
  const CommandRun again =
      RunAprl("finetune --run " + dir.string() + " --scenario ramp --out " + out.string());
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_THAT(again.err, HasSubstr("already holds a run"));
  EXPECT_EQ(Listing(dir), before);
}

std::map<std::string, std::string> FinalFiles(const fs::path& run) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(run / "final")) files[e.path().filename()] = ReadText(e.path());
  return files;
}

TEST(ScenarioCommandsTest, AFinetuneIsAnchoredToItsStartPolicyAcrossACrash) {
  const fs::path dir = TinyRun("anchor_source");
  EXPECT_FALSE(fs::exists(dir / "finetune_anchor.safetensors"));  // training has no start policy
  const std::string tmp = ::testing::TempDir();
  const auto finetune = [&](const std::string& name, const std::string& extra, const std::string& env = "") {
    fs::remove_all(tmp + name);
    return RunAprl("finetune --run " + dir.string() + " --scenario frozen_joint --steps 60 --out " + tmp +
                       name + extra,
                   env);
  };
  ASSERT_EQ(finetune("anchor_whole", "").exit_code, 0);  // train.finetune_anchor = 100 by default
  EXPECT_TRUE(fs::exists(tmp + "anchor_whole/finetune_anchor.safetensors"));
  ASSERT_EQ(finetune("anchor_free", " --set train.finetune_anchor=0").exit_code, 0);
  EXPECT_FALSE(fs::exists(tmp + "anchor_free/finetune_anchor.safetensors"));
  EXPECT_TRUE(FinalFiles(tmp + "anchor_whole") != FinalFiles(tmp + "anchor_free"));  // the pull changes it

  // Killed after the first checkpoint (step 120), resumed: the same start policy, so the same result.
  EXPECT_NE(finetune("anchor_crashed", "", "APRL_FAULT=kill@step:150").exit_code, 0);
  ASSERT_EQ(RunAprl("resume --run " + tmp + "anchor_crashed").exit_code, 0);
  EXPECT_TRUE(FinalFiles(tmp + "anchor_crashed") == FinalFiles(tmp + "anchor_whole"));
}

// Frames of a video as RGB bytes, decoded by ffmpeg.
std::vector<std::vector<uint8_t>> DecodeFrames(const fs::path& video, int width, int height) {
  const std::string command = "ffmpeg -v error -i '" + video.string() + "' -f rawvideo -pix_fmt rgb24 -";
  FILE* pipe = popen(command.c_str(), "r");
  std::vector<std::vector<uint8_t>> frames;
  std::vector<uint8_t> frame(static_cast<size_t>(width) * height * 3);
  while (pipe != nullptr && fread(frame.data(), 1, frame.size(), pipe) == frame.size())
    frames.push_back(frame);
  if (pipe != nullptr) pclose(pipe);
  return frames;
}

double PixelStd(const std::vector<uint8_t>& frame) {
  double sum = 0, squares = 0;
  for (const uint8_t v : frame) sum += v, squares += static_cast<double>(v) * v;
  const double n = static_cast<double>(frame.size()), mean = sum / n;
  return std::sqrt(squares / n - mean * mean);
}

int ProbedFrameCount(const fs::path& video) {
  const std::string command =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames -of csv=p=0 '" +
      video.string() + "'";
  FILE* pipe = popen(command.c_str(), "r");
  int frames = -1;
  if (pipe != nullptr && fscanf(pipe, "%d", &frames) != 1) frames = -1;
  if (pipe != nullptr) pclose(pipe);
  return frames;
}

TEST(ScenarioCommandsTest, RenderWritesAVideoWithTheExpectedFramesAndTrainingSavesClips) {
  const fs::path dir =
      TinyRun("render_run", " --scenario mattress --video-every 60 --set train.video_seconds=0.5");
  EXPECT_THAT(ReadText(dir / "config.toml"), HasSubstr("scene = 'assets/go1/scene_mattress.xml'"));
  EXPECT_TRUE(fs::exists(dir / "videos" / "step_60.mp4"));
  EXPECT_EQ(ProbedFrameCount(dir / "videos" / "step_120.mp4"), 15);

  const fs::path video = fs::path(::testing::TempDir()) / "render.mp4";
  fs::remove(video);
  const CommandRun run = RunAprl("render --run " + dir.string() +
                                 " --scenario mattress --seconds 1 --width 320 "
                                 "--height 240 --out " +
                                 video.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(ProbedFrameCount(video), 30);
  const auto frames = DecodeFrames(video, 320, 240);
  ASSERT_EQ(frames.size(), 30u);
  for (const auto& frame : frames) EXPECT_GT(PixelStd(frame), 10.0);  // a scene, not a blank frame
  EXPECT_NE(frames.front(), frames.back());  // the robot moves and the camera follows

  EXPECT_EQ(RunAprl("render --run " + dir.string() + " --out /nonexistent/x.mp4").exit_code, 2);
}

}  // namespace
}  // namespace aprl
