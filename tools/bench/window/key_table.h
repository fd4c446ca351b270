// tp3 --bench's key table: whether a key press freezes the window. Each scenario (model, size,
// shading, Mesa's and tp3's caches cold or warm) is one run of tp3 in a child process, paced as
// tp3 runs by default, pressing keySequence() (bench/window/key_script.h) and writing its frame
// log; each key's figures come from that log by the rule of bench/window/key_freezes.h.
#pragma once
#include <string>

namespace tp3w {

struct Options;
struct BenchOptions;

// Runs the scenarios b selects and prints their tables (Markdown). xServer: how the steady
// table names the X server. Returns 0, 1 when a run failed (each failure is printed with its
// scenario and the end of its output), or 3 when a run's validation layer spoke.
int runKeyTable(const Options& o, const BenchOptions& b, const std::string& xServer);

}  // namespace tp3w
