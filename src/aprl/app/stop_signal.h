// SIGINT and SIGTERM as a flag the trainer polls, so an interrupted run checkpoints before it exits.
// A signal handler can only reach static storage: this is the one global of the program.
#pragma once

#include <atomic>

namespace aprl {

// Installs the handlers and returns the flag they set. A second signal exits at once.
const std::atomic<bool>& InstallStopSignals();

}  // namespace aprl
