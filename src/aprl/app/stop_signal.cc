#include "aprl/app/stop_signal.h"

#include <unistd.h>

#include <csignal>

namespace aprl {
namespace {

std::atomic<bool> stop_requested{false};
std::atomic<bool> skip_rest_requested{false};
std::atomic<int> robot_signals{0};

extern "C" void OnStopSignal(int signal) {
  if (stop_requested.exchange(true)) _exit(128 + signal);  // the user insists
}

extern "C" void OnRobotStopSignal(int signal) {
  const int count = robot_signals.fetch_add(1);
  if (count == 0) {
    stop_requested = true;
  } else if (count == 1) {
    skip_rest_requested = true;
    constexpr char kSkipping[] =
        "\nnot waiting for the robot to come to rest: it is damped but may still be moving (again: exit at "
        "once)\n";
    [[maybe_unused]] const ssize_t written = write(STDERR_FILENO, kSkipping, sizeof(kSkipping) - 1);
  } else {
    _exit(128 + signal);
  }
}

}  // namespace

const std::atomic<bool>& InstallStopSignals() {
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
  return stop_requested;
}

RobotStopSignals InstallRobotStopSignals() {
  std::signal(SIGINT, OnRobotStopSignal);
  std::signal(SIGTERM, OnRobotStopSignal);
  return {stop_requested, skip_rest_requested};
}

}  // namespace aprl
