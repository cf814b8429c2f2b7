#include "aprl/core/realtime_priority.h"

#include <pthread.h>
#include <sched.h>

namespace aprl {

bool SetRealtimePriority(int priority) {
  sched_param param{};
  param.sched_priority = priority;
  return pthread_setschedparam(pthread_self(), SCHED_FIFO, &param) == 0;
}

}  // namespace aprl
