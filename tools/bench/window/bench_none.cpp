// tp3 --bench where it cannot run (Windows): its tables run tp3 as child processes in an X
// server of its own (bench.cpp, x_server.cpp, child_process.cpp), which are Linux's.
#include "bench/window/bench.h"
#include "cli_args.h"

namespace tp3w {

int runBench(const Options&, BenchOptions) {
    throw tp3cli::UsageError("--bench: runs on Linux only (tp3 in an Xvfb of its own, as child processes)");
}

}  // namespace tp3w
