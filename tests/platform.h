// The few process calls the tests make, on Linux and on Windows (the mingw-w64 build,
// tools/build-windows.sh): the process id (unique temporary names), the environment and the
// calling thread's priority. Implemented in platform.cpp (windows.h stays out of the tests).
#pragma once
#include <string>

namespace tp3::test {

int processId();
void setEnv(const char* name, const std::string& value);
void unsetEnv(const char* name);

// The calling thread's priority, as render/idle_priority.h sets it: idle (Linux SCHED_IDLE,
// Windows THREAD_PRIORITY_IDLE), normal (SCHED_OTHER, THREAD_PRIORITY_NORMAL), or other.
enum class ThreadPriority { Idle, Normal, Other };
ThreadPriority thisThreadPriority();

}  // namespace tp3::test
