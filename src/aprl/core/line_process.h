// A child process spoken to line by line over its stdin and stdout (the PyTorch twin of the benchmark).
// Its stderr is passed through; the child is ended when the object is destroyed.
#pragma once

#include <string>
#include <sys/types.h>
#include <vector>

namespace aprl {

class LineProcess {
 public:
  // Starts argv[0] (searched in PATH) with the arguments; throws std::runtime_error if it cannot start.
  explicit LineProcess(const std::vector<std::string>& argv);
  ~LineProcess();
  LineProcess(const LineProcess&) = delete;
  LineProcess& operator=(const LineProcess&) = delete;

  // Sends one line (a newline is appended).
  void WriteLine(const std::string& line);
  // The next line of the child's stdout without its newline; throws std::runtime_error at end of output.
  std::string ReadLine();

 private:
  pid_t pid_ = -1;
  int to_child_ = -1;
  int from_child_ = -1;
  std::string buffer_;
};

}  // namespace aprl
