#include "aprl/app/stop_signal.h"

#include <csignal>
#include <unistd.h>

namespace aprl {
namespace {

std::atomic<bool> stop_requested{false};

extern "C" void OnStopSignal(int signal) {
  if (stop_requested.exchange(true)) _exit(128 + signal);  // the user insists
}

}  // namespace

const std::atomic<bool>& InstallStopSignals() {
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
  return stop_requested;
}

}  // namespace aprl
