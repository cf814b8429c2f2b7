// A test hook for crash and disk-full tests: the environment variable APRL_FAULT = "<action>@<point>"
// makes the process die (kill: SIGKILL, as a crash or a power cut would) or fail (fail: a write error, as a
// full disk would) when it reaches the named point. Unset, every point is a cheap no-op.
#pragma once

#include <string_view>

namespace aprl {

// The environment variable that names the fault, e.g. APRL_FAULT=kill@step:120 or fail@write:summary.json.
inline constexpr char kFaultVariable[] = "APRL_FAULT";

enum class Fault { kNone, kKill, kFail };

// The fault APRL_FAULT asks for at `point`; the caller acts it out where a partial effect matters.
Fault FaultAt(std::string_view point);
// Acts out the fault at `point` at once: SIGKILL, or a std::runtime_error "<point>: No space left on
// device".
void FaultPoint(std::string_view point);
// Ends the process as a crash would: SIGKILL, no clean-up.
[[noreturn]] void CrashNow();

}  // namespace aprl
