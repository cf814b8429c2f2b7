// A test hook for crash and disk-full tests: the environment variable APRL_FAULT = "<action>@<point>"
// makes the process die (kill: SIGKILL, as a crash or a power cut would), fail (fail: a write error, as a
// full disk would) or be asked to stop (term: SIGTERM, as Ctrl-C or a scheduler would) when it reaches the
// named point. Unset, every point is a cheap no-op.
#pragma once

#include <string_view>

namespace aprl {

// The environment variable that names the fault, e.g. APRL_FAULT=kill@step:120 or fail@write:summary.json.
inline constexpr char kFaultVariable[] = "APRL_FAULT";

enum class Fault { kNone, kKill, kFail, kTerm };

// The fault APRL_FAULT asks for at `point`; the caller acts it out where a partial effect matters.
Fault FaultAt(std::string_view point);
// Acts out the fault at `point` at once: SIGKILL, a std::runtime_error "<point>: No space left on
// device", or SIGTERM (the process's handler decides what follows).
void FaultPoint(std::string_view point);
// Ends the process as a crash would: SIGKILL, no clean-up.
[[noreturn]] void CrashNow();

}  // namespace aprl
