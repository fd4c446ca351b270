// tp3 --soak's command line (bench/window/soak.h): its options, declared beside the window's
// (tools/tp3_window.cpp puts them in the help's test aids), and the run's length they set.
#pragma once
#include <cstdint>
#include <string>

namespace tp3cli {
class OptionReader;
}

namespace tp3w {

struct SoakOptions {
    int frames = 0;            // --soak N: 0 is off
    uint64_t seed = 1;         // --seed S
    bool reportMemory = false;  // --report-memory (implied by --soak)
    std::string log;            // --soak-log FILE: one line per frame (bench/window/frame_times.h)
    std::string framesDir;      // --soak-frames DIR: frames presented and their states
    std::string fixTextures;    // --soak-fix-textures DIR: TP3_TEXTURE_DIR from frame 600
};

// Declares --soak N (which implies --report-memory), --seed S, --soak-log FILE and
// --report-memory (a malformed or out-of-range value is a UsageError naming the option).
void declareSoakOptions(tp3cli::OptionReader& cli, SoakOptions& options);
// After parsing, before the window's own defaults (window/options.h finishOptions): --soak N
// is the run's --frames when that was not given.
void finishSoakOptions(const SoakOptions& options, int& frames);

}  // namespace tp3w
