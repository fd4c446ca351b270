// The few process calls the tests make, on Linux and on Windows (the mingw-w64 build,
// tools/build-windows.sh): the process id (unique temporary names) and the environment.
#pragma once
#include <cstdlib>
#include <string>
#if defined(_WIN32)
#include <process.h>
#else
#include <unistd.h>
#endif

namespace tp3::test {

inline int processId() {
#if defined(_WIN32)
    return _getpid();
#else
    return int(getpid());
#endif
}

inline void setEnv(const char* name, const std::string& value) {
#if defined(_WIN32)
    _putenv_s(name, value.c_str());
#else
    setenv(name, value.c_str(), 1);
#endif
}

inline void unsetEnv(const char* name) {
#if defined(_WIN32)
    _putenv_s(name, "");  // an empty value removes the variable
#else
    unsetenv(name);
#endif
}

}  // namespace tp3::test
