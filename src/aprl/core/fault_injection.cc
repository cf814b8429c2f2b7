#include "aprl/core/fault_injection.h"

#include <csignal>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace aprl {

Fault FaultAt(std::string_view point) {
  // Read at every call, so that nothing is cached in a global and a test may change it between runs.
  const char* value = std::getenv(kFaultVariable);
  if (value == nullptr) return Fault::kNone;
  const std::string_view fault(value);
  const size_t at = fault.find('@');
  if (at == std::string_view::npos || fault.substr(at + 1) != point) return Fault::kNone;
  const std::string_view action = fault.substr(0, at);
  if (action == "kill") return Fault::kKill;
  if (action == "fail") return Fault::kFail;
  if (action == "term") return Fault::kTerm;
  return Fault::kNone;
}

void FaultPoint(std::string_view point) {
  switch (FaultAt(point)) {
    case Fault::kKill:
      CrashNow();
    case Fault::kFail:
      throw std::runtime_error(std::string(point) + ": No space left on device (" + kFaultVariable + ")");
    case Fault::kTerm:
      std::raise(SIGTERM);
      return;
    case Fault::kNone:
      return;
  }
}

void CrashNow() {
  std::raise(SIGKILL);
  std::abort();  // not reached: SIGKILL cannot be caught
}

}  // namespace aprl
