#include "render/idle_priority.h"
#include <pthread.h>
#include <sched.h>

namespace tp3 {

void lowerThisThreadToIdle() {
    sched_param none{};
    (void)pthread_setschedparam(pthread_self(), SCHED_IDLE, &none);
}

}  // namespace tp3
