// An H.264 MP4 file written frame by frame through ffmpeg (Debian's ffmpeg package, run as a child
// process reading raw RGB on its stdin). The file appears under its name only once it is complete.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <vector>

namespace aprl {

class VideoWriter {
 public:
  // Starts ffmpeg writing `path` (a temporary name beside it until Close); InputError when ffmpeg cannot
  // be started or the folder does not exist.
  VideoWriter(const std::filesystem::path& path, int width, int height, int fps);
  ~VideoWriter();  // abandons an unclosed video (the temporary file is removed)
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Appends one frame: width x height RGB bytes, top row first.
  void Write(const std::vector<uint8_t>& rgb);
  // Finishes the file and moves it to its name; std::runtime_error with ffmpeg's status when it failed.
  void Close();
  int64_t frames() const { return frames_; }

 private:
  std::filesystem::path path_, partial_;
  size_t frame_bytes_;
  FILE* pipe_ = nullptr;
  int64_t frames_ = 0;
};

}  // namespace aprl
