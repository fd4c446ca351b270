#include "render/idle_priority.h"
#include <pthread.h>
#include <sched.h>

namespace tp3 {

static_assert(sizeof(pthread_t) <= sizeof(std::uint64_t), "pthread_t kept in 64 bits");

void lowerThisThreadToIdle() {
    sched_param none{};
    (void)pthread_setschedparam(pthread_self(), SCHED_IDLE, &none);
}

void IdleThread::enter() {
    std::lock_guard<std::mutex> lock(mu_);
    if (raised_) return;  // needed already: stays at normal priority
    thread_ = std::uint64_t(pthread_self());
    lowered_ = true;
    lowerThisThreadToIdle();
}

void IdleThread::leave() {
    std::lock_guard<std::mutex> lock(mu_);
    done_ = true;
}

bool IdleThread::running() const {
    std::lock_guard<std::mutex> lock(mu_);
    return !done_;
}

bool IdleThread::raise() {
    // Under the lock the worker cannot leave, so its id still names it.
    std::lock_guard<std::mutex> lock(mu_);
    raised_ = true;
    if (!lowered_ || done_) return true;
    sched_param normal{};
    if (pthread_setschedparam(pthread_t(thread_), SCHED_OTHER, &normal) != 0) return false;
    lowered_ = false;
    return true;
}

}  // namespace tp3
