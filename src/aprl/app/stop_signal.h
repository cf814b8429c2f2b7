// SIGINT and SIGTERM as a flag the trainer polls, so an interrupted run checkpoints before it exits.
// A signal handler can only reach static storage: this is the one global of the program.
#pragma once

#include <atomic>

namespace aprl {

// Installs the handlers and returns the flag they set. A second signal exits at once.
const std::atomic<bool>& InstallStopSignals();

// For `aprl robot`, whose exit first brings the robot to rest: the first signal sets `stop`, the second sets
// `skip_rest` and says so on stderr, a third exits at once.
struct RobotStopSignals {
  const std::atomic<bool>& stop;
  const std::atomic<bool>& skip_rest;
};
RobotStopSignals InstallRobotStopSignals();

}  // namespace aprl
