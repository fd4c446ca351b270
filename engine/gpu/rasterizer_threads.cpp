#include "gpu/rasterizer_threads.h"
#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <utility>
#if defined(__linux__)
#include <sched.h>
#endif

namespace tp3 {
namespace {

#if defined(__linux__)
struct Named {
    int index;  // N of llvmpipe-N
    long tid;
};

std::vector<Named> rasterizerThreads() {
    std::vector<Named> out;
    std::error_code ec;
    for (const auto& task : std::filesystem::directory_iterator("/proc/self/task", ec)) {
        std::ifstream in(task.path() / "comm");
        std::string comm;
        std::getline(in, comm);
        constexpr const char* prefix = "llvmpipe-";
        if (comm.rfind(prefix, 0) != 0) continue;
        const std::string digits = comm.substr(std::strlen(prefix));
        if (digits.empty() || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
            continue;
        out.push_back({std::atoi(digits.c_str()), std::atol(task.path().filename().c_str())});
    }
    std::sort(out.begin(), out.end(), [](const Named& a, const Named& b) {
        return std::pair(a.index, a.tid) < std::pair(b.index, b.tid);
    });
    return out;
}

std::string cpuList(const std::vector<int>& cpus) {
    std::string s;
    for (size_t i = 0; i < cpus.size(); ++i) s += (i ? ", " : "") + std::to_string(cpus[i]);
    return s;
}
#endif

}  // namespace

RasterizerThreads keepRasterizerThreadsApart() {
    RasterizerThreads r;
#if defined(__linux__)
    const std::vector<Named> threads = rasterizerThreads();
    r.found = int(threads.size());
    if (threads.empty()) return r;
    const std::string count = std::to_string(threads.size()) + " rasterizer thread" + (threads.size() > 1 ? "s" : "");
    if (const char* v = std::getenv("TP3_PIN_THREADS"); v && std::strcmp(v, "0") == 0) {
        r.line = count + " left to the scheduler (TP3_PIN_THREADS=0)";
        return r;
    }
    cpu_set_t allowed;
    CPU_ZERO(&allowed);
    if (sched_getaffinity(0, sizeof allowed, &allowed) != 0) {
        r.line = count + " left to the scheduler (sched_getaffinity: " + std::strerror(errno) + ")";
        return r;
    }
    std::vector<int> cores;
    for (int c = 0; c < CPU_SETSIZE; ++c)
        if (CPU_ISSET(c, &allowed)) cores.push_back(c);
    const int threadsPerDevice = threads.back().index + 1;  // sorted by N; one set per device
    if (threadsPerDevice < 2 || size_t(threadsPerDevice) > cores.size()) {
        r.line = count + " for " + std::to_string(cores.size()) + " core" + (cores.size() > 1 ? "s" : "") +
                 ": left to the scheduler";
        return r;
    }
    for (const Named& t : threads) {
        cpu_set_t one;
        CPU_ZERO(&one);
        CPU_SET(cores[size_t(t.index)], &one);
        if (sched_setaffinity(pid_t(t.tid), sizeof one, &one) != 0) {
            r.line = count + ": sched_setaffinity refused (" + std::string(std::strerror(errno)) +
                     "), the rest left to the scheduler";
            return r;
        }
        r.cpus.push_back(cores[size_t(t.index)]);
    }
    r.line = count + ", llvmpipe-N kept on the N-th core (CPUs " + cpuList(r.cpus) +
             "; TP3_PIN_THREADS=0 leaves them to the scheduler)";
#else
    r.line = "rasterizer threads left to the scheduler (keeping them apart is Linux only)";
#endif
    return r;
}

}  // namespace tp3
