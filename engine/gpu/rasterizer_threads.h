// llvmpipe's rasterizer threads, one per core. A paced window's light frames (2-3 ms of work in
// a 16.7 ms refresh) let the scheduler wake both on one core; on a machine whose topology gives
// the scheduler no shared cache to search (a 2-vCPU VM), the next heavy frame then runs on that
// one core until periodic balancing moves a thread, 5-12 ms later: the first transparent frame
// after opaque ones took 21-42 ms instead of 18 (docs/performance.md). Each thread kept on a core
// of its own, the work is split from the frame's first tile.
#pragma once
#include <string>
#include <vector>

namespace tp3 {

struct RasterizerThreads {
    int found = 0;                 // threads named llvmpipe-N in this process
    std::vector<int> cpus;         // the core each was kept on, in N's order; empty: none kept
    std::string line;              // what was done, for the console ("" where nothing was found)
};

// Keeps each llvmpipe-N thread of this process on the N-th of the cores the process may use
// (several devices: their thread N share that core); leaves them alone where a device has more
// threads than there are cores, or where the environment says TP3_PIN_THREADS=0. Best effort:
// a refusal is reported in the line.
// Call once the device has drawn (the threads name themselves as they start).
RasterizerThreads keepRasterizerThreadsApart();

}  // namespace tp3
