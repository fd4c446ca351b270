// tp3 --bench: three tables. The state table: what each state the keys reach costs the window
// (bench/window/state_table.h). The steady table: the window's steady frame against the headless
// renderer's (tp3-dump's) of the same scene, in the same run, on both present paths, with the
// X server's CPU per frame. The key table: whether each key of a scripted sequence freezes the
// paced window (bench/window/key_table.h). A benchmark that prints figures; no test asserts them.
#pragma once
#include "bench/window/bench_options.h"

namespace tp3w {

struct Options;

// Runs the tables b selects with o's device, validation and pipeline-cache options; starts an
// Xvfb of its own when DISPLAY is not set (the X server's CPU is measured only then). Prints
// Markdown tables; returns the exit status (1: a key-table run failed, 3: validation messages).
int runBench(const Options& o, BenchOptions b);

}  // namespace tp3w
