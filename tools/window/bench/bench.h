// tp3 --bench: the window's steady frame against the headless renderer's (tp3-dump's) of the
// same scene, in the same run, on both present paths, with the X server's CPU per frame. A
// benchmark that prints figures; no test asserts them.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace tp3cli {
class OptionReader;
}

namespace tp3w {

struct Options;

struct BenchOptions {
    bool on = false;
    // Steady frame = (time after `last` frames - time after `first`) / (last - first): the
    // start (window, device, first pipelines) cancels out.
    int first = 21, last = 321;
    int repeats = 3;  // each figure is the median of this many runs
    std::vector<std::pair<int, int>> sizes;  // empty: 900x600 and 1800x1200
};

// Declares --bench, --bench-frames A,B, --bench-repeat N and --bench-size WxH (repeatable; a
// malformed or out-of-range value is a UsageError naming the option).
void declareBenchOptions(tp3cli::OptionReader& cli, BenchOptions& b);

// Runs the bench with o's device, validation and pipeline-cache options; starts an Xvfb of its
// own when DISPLAY is not set (the X server's CPU is measured only then). Prints a Markdown
// table; returns the exit status (3: validation messages).
int runBench(const Options& o);

}  // namespace tp3w
