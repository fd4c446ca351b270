// tp3 --bench's command line: its options, declared beside the window's (tools/tp3_window.cpp
// puts them where tp3's help shows them), and what they select.
#pragma once
#include <string>
#include <utility>
#include <vector>
#include "render/effects.h"

namespace tp3cli {
class OptionReader;
}

namespace tp3w {

struct BenchOptions {
    bool on = false;
    // Steady frame = (time after `last` frames - time after `first`) / (last - first): the
    // start (window, device, first pipelines) cancels out.
    int first = 21, last = 321;
    bool framesGiven = false;  // --bench-frames; else the state table's own 10,60
    int repeats = 3;  // each figure is the median of this many runs
    std::vector<std::pair<int, int>> sizes;  // empty: 900x600 and 1800x1200
    // --bench-table steady|keys|states|all, repeatable; default the steady and key tables.
    bool steadyTable = true, keyTable = true, stateTable = false;
    bool tablesGiven = false;
    // The subsets a person can run alone; each empty: its defaults (the steady table's four
    // models and the key table's cube and teapot; all three shadings; cold and warm).
    std::vector<std::string> models;
    std::vector<tp3::Shading> shadings;
    bool cold = false, warm = false;
    // Hidden: what the bench passes to each key-table run (a tp3 process of its own).
    std::string inject;   // --bench-inject KEYS: press them (bench/window/key_script.h), then q
    int keyGapMs = 700;   // --bench-key-gap MS: between two keys (smaller in the test)
    int stateLimit = 0;   // --bench-state-limit N: the state table's first N states only (the test)
};

// Declares --bench, --bench-frames A,B, --bench-repeat N, --bench-size WxH (repeatable),
// --bench-table, and the repeatable --bench-model, --bench-shading and --bench-cache (a
// malformed or out-of-range value is a UsageError naming the option).
void declareBenchOptions(tp3cli::OptionReader& cli, BenchOptions& b);
// The hidden --bench-inject KEYS and --bench-key-gap MS (declared after cli.hidden()).
void declareHiddenBenchOptions(tp3cli::OptionReader& cli, BenchOptions& b);

}  // namespace tp3w
