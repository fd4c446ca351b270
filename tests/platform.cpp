#include "platform.h"
#include <cstdlib>
#if defined(_WIN32)
#include <process.h>
#include <windows.h>
#else
#include <sched.h>
#include <unistd.h>
#endif

namespace tp3::test {

int processId() {
#if defined(_WIN32)
    return _getpid();
#else
    return int(getpid());
#endif
}

void setEnv(const char* name, const std::string& value) {
#if defined(_WIN32)
    _putenv_s(name, value.c_str());
#else
    setenv(name, value.c_str(), 1);
#endif
}

void unsetEnv(const char* name) {
#if defined(_WIN32)
    _putenv_s(name, "");  // an empty value removes the variable
#else
    unsetenv(name);
#endif
}

ThreadPriority thisThreadPriority() {
#if defined(_WIN32)
    const int p = GetThreadPriority(GetCurrentThread());
    if (p == THREAD_PRIORITY_IDLE) return ThreadPriority::Idle;
    return p == THREAD_PRIORITY_NORMAL ? ThreadPriority::Normal : ThreadPriority::Other;
#else
    const int p = sched_getscheduler(0);
    if (p == SCHED_IDLE) return ThreadPriority::Idle;
    return p == SCHED_OTHER ? ThreadPriority::Normal : ThreadPriority::Other;
#endif
}

}  // namespace tp3::test
