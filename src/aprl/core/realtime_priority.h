// Real-time scheduling for the threads that must keep their period (the Go1 driver, the control thread).
#pragma once

namespace aprl {

// Gives the calling thread SCHED_FIFO at `priority` (1-99); returns whether it was granted (it needs root
// or CAP_SYS_NICE; without it the thread keeps normal scheduling).
bool SetRealtimePriority(int priority);

}  // namespace aprl
