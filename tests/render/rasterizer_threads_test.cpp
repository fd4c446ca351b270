// llvmpipe's rasterizer threads kept one per core (gpu/rasterizer_threads.h), and left alone
// when asked: read back from the kernel, thread by thread.
#include <sched.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>
#include "gpu_fixture.h"
#include "gpu/rasterizer_threads.h"

namespace tp3::test {
namespace {

struct Thread {
    int index;
    pid_t tid;
};

std::vector<Thread> llvmpipeThreads() {
    std::vector<Thread> out;
    for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
        std::ifstream in(task.path() / "comm");
        std::string comm;
        std::getline(in, comm);
        if (comm.rfind("llvmpipe-", 0) == 0) out.push_back({std::stoi(comm.substr(9)), pid_t(std::stol(task.path().filename()))});
    }
    return out;
}

std::vector<int> coresOf(pid_t tid) {
    cpu_set_t set;
    CPU_ZERO(&set);
    EXPECT_EQ(sched_getaffinity(tid, sizeof set, &set), 0);
    std::vector<int> cores;
    for (int c = 0; c < CPU_SETSIZE; ++c)
        if (CPU_ISSET(c, &set)) cores.push_back(c);
    return cores;
}

class RasterizerThreads : public GpuTest {
protected:
    void SetUp() override {
        (void)renderFrame(gpu8(), State{});  // the threads have started and named themselves
        allowed = coresOf(0);
        threads = llvmpipeThreads();
        ASSERT_GE(threads.size(), 1u) << "lavapipe draws with llvmpipe-N threads";
        // From the process's whole set, whatever an earlier call did.
        cpu_set_t all;
        CPU_ZERO(&all);
        for (int c : allowed) CPU_SET(c, &all);
        for (const Thread& t : threads) ASSERT_EQ(sched_setaffinity(t.tid, sizeof all, &all), 0);
    }
    std::vector<int> allowed;
    std::vector<Thread> threads;
};

TEST_F(RasterizerThreads, EachIsKeptOnTheCoreOfItsIndex) {
    int perDevice = 0;
    for (const Thread& t : threads) perDevice = std::max(perDevice, t.index + 1);
    const tp3::RasterizerThreads r = keepRasterizerThreadsApart();
    EXPECT_EQ(r.found, int(threads.size()));
    if (perDevice < 2 || size_t(perDevice) > allowed.size()) {  // e.g. LP_NUM_THREADS=4 on 2 cores
        EXPECT_TRUE(r.cpus.empty());
        EXPECT_NE(r.line.find("left to the scheduler"), std::string::npos) << r.line;
        for (const Thread& t : threads) EXPECT_EQ(coresOf(t.tid), allowed) << "llvmpipe-" << t.index;
        return;
    }
    EXPECT_EQ(r.cpus.size(), threads.size()) << r.line;
    std::vector<int> used;
    for (const Thread& t : threads) {
        EXPECT_EQ(coresOf(t.tid), std::vector<int>{allowed.at(size_t(t.index))}) << "llvmpipe-" << t.index;
        used.push_back(coresOf(t.tid).front());
    }
    std::sort(used.begin(), used.end());
    EXPECT_EQ(std::unique(used.begin(), used.end()) - used.begin(), perDevice) << "one core per index";
}

TEST_F(RasterizerThreads, TP3_PIN_THREADS_0LeavesThemToTheScheduler) {
    ASSERT_EQ(setenv("TP3_PIN_THREADS", "0", 1), 0);
    const tp3::RasterizerThreads r = keepRasterizerThreadsApart();
    unsetenv("TP3_PIN_THREADS");
    EXPECT_TRUE(r.cpus.empty());
    EXPECT_NE(r.line.find("TP3_PIN_THREADS=0"), std::string::npos) << r.line;
    for (const Thread& t : threads) EXPECT_EQ(coresOf(t.tid), allowed) << "llvmpipe-" << t.index;
}

}  // namespace
}  // namespace tp3::test
