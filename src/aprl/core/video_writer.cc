#include "aprl/core/video_writer.h"

#include <stdexcept>
#include <string>

#include "aprl/core/error.h"

namespace aprl {
namespace {

// Single quotes for /bin/sh, with embedded quotes closed and escaped.
std::string ShellQuote(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

VideoWriter::VideoWriter(const std::filesystem::path& path, int width, int height, int fps)
    : path_(path), frame_bytes_(static_cast<size_t>(width) * height * 3) {
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
  if (!std::filesystem::is_directory(folder)) {
    throw InputError("cannot write video " + path.string() + ": folder " + folder.string() +
                     " does not exist");
  }
  if (width % 2 != 0 || height % 2 != 0) {
    throw InputError("video size " + std::to_string(width) + "x" + std::to_string(height) +
                     " must be even in both directions (H.264 with 4:2:0 colour)");
  }
  partial_ = path;
  partial_ += ".partial";
  const std::string command =
      "ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgb24 -s " + std::to_string(width) + "x" +
      std::to_string(height) + " -r " + std::to_string(fps) +
      " -i - -c:v libx264 -pix_fmt yuv420p -preset veryfast -crf 23 -f mp4 " + ShellQuote(partial_.string());
  pipe_ = popen(command.c_str(), "w");
  if (pipe_ == nullptr) throw InputError("cannot start ffmpeg (install Debian's ffmpeg package)");
}

VideoWriter::~VideoWriter() {
  if (pipe_ == nullptr) return;
  pclose(pipe_);
  std::error_code ignored;
  std::filesystem::remove(partial_, ignored);
}

void VideoWriter::Write(const std::vector<uint8_t>& rgb) {
  if (pipe_ == nullptr) throw std::logic_error("VideoWriter::Write after Close");
  if (rgb.size() != frame_bytes_) throw std::invalid_argument("VideoWriter::Write: frame of the wrong size");
  if (std::fwrite(rgb.data(), 1, rgb.size(), pipe_) != rgb.size()) {
    throw std::runtime_error("writing video " + path_.string() + ": ffmpeg stopped reading frames");
  }
  ++frames_;
}

void VideoWriter::Close() {
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  if (status != 0) {
    std::error_code ignored;
    std::filesystem::remove(partial_, ignored);
    throw std::runtime_error("ffmpeg failed writing " + path_.string() + " (status " +
                             std::to_string(status) + "; is Debian's ffmpeg installed?)");
  }
  std::filesystem::rename(partial_, path_);
}

}  // namespace aprl
