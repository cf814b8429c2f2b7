// A child process whose stdout and stderr go to a log file, watched without blocking (the sweep's pool).
// The child runs in its own process group, so terminal signals reach only the parent.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace aprl {

// Replaces this process with argv[0] (searched in PATH); if that fails, says why on stderr and exits 127.
[[noreturn]] void ExecProgram(const std::vector<std::string>& argv);

class ChildProcess {
 public:
  // Starts argv[0] (searched in PATH) with the arguments, appending its output to `log`; throws
  // std::runtime_error naming the log or the program when it cannot start.
  ChildProcess(const std::vector<std::string>& argv, const std::filesystem::path& log);
  // Waits for a child that is still running (after asking it to stop), so no zombie is left.
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // The exit code once the child has ended (128 + signal when killed by one); nullopt while it runs.
  std::optional<int> Poll();
  // Blocks until the child ends; returns its exit code as Poll does.
  int Wait();
  // Sends SIGTERM: an `aprl train` child checkpoints and exits 130.
  void Terminate();

 private:
  static int ExitCode(int status);

  pid_t pid_ = -1;
  std::optional<int> exit_code_;
};

}  // namespace aprl
