// The one file that knows how a thread's priority is set: SCHED_IDLE on Linux (pthreads),
// THREAD_PRIORITY_IDLE on Windows.
#include "render/idle_priority.h"
#if defined(_WIN32)
#include <windows.h>
#else
#include <pthread.h>
#include <sched.h>
#endif

namespace tp3 {
namespace {

#if defined(_WIN32)
using Native = HANDLE;
Native currentThread() {
    // GetCurrentThread is a pseudo-handle, meaningful only on its own thread: a real one for raise.
    HANDLE h = nullptr;
    DuplicateHandle(GetCurrentProcess(), GetCurrentThread(), GetCurrentProcess(), &h,
                    THREAD_SET_INFORMATION | THREAD_QUERY_INFORMATION, FALSE, 0);
    return h;
}
void lowerToIdle(Native) { (void)SetThreadPriority(GetCurrentThread(), THREAD_PRIORITY_IDLE); }
bool raiseToNormal(Native t) { return t && SetThreadPriority(t, THREAD_PRIORITY_NORMAL) != 0; }
void release(Native t) {
    if (t) CloseHandle(t);
}
#else
static_assert(sizeof(pthread_t) <= sizeof(std::uint64_t), "pthread_t kept in 64 bits");
using Native = pthread_t;
Native currentThread() { return pthread_self(); }
void lowerToIdle(Native t) {
    sched_param none{};
    (void)pthread_setschedparam(t, SCHED_IDLE, &none);
}
bool raiseToNormal(Native t) {
    sched_param normal{};
    return pthread_setschedparam(t, SCHED_OTHER, &normal) == 0;
}
void release(Native) {}
#endif

Native toNative(std::uint64_t v) { return Native(v); }

}  // namespace

void lowerThisThreadToIdle() {
#if defined(_WIN32)
    lowerToIdle(nullptr);
#else
    lowerToIdle(pthread_self());
#endif
}

void IdleThread::enter() {
    std::lock_guard<std::mutex> lock(mu_);
    if (raised_) return;  // needed already: stays at normal priority
    thread_ = std::uint64_t(currentThread());
    lowered_ = true;
    lowerThisThreadToIdle();
}

void IdleThread::leave() {
    std::lock_guard<std::mutex> lock(mu_);
    done_ = true;
    if (thread_) release(toNative(thread_));  // the Windows handle enter took, lowered or raised since
    thread_ = 0;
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
    if (!raiseToNormal(toNative(thread_))) return false;
    lowered_ = false;
    return true;
}

}  // namespace tp3
