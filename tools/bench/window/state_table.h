// tp3 --bench --bench-table states: what each state the keys reach costs the window, a new
// user's way (a process of its own, `tp3 --keys K --frames N --frame-log F`, unpaced), as the
// median and 95th-percentile present interval after the first frames, sorted worst first, with
// how many miss 60 Hz and each one's ratio to the default state's frame of the same run.
#pragma once
#include "bench/window/state_sample.h"

namespace tp3w {

struct Options;
struct BenchOptions;

// Prints the table per size; returns 1 if a run failed, 3 if one reported validation messages.
int runStateTable(const Options& o, const BenchOptions& b, const std::string& xServer);

}  // namespace tp3w
