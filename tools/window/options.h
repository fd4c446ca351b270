// tp3's command line: what to open, which inputs to apply first, and the test aids (--frames,
// --screenshot, the hidden --resize-at).
#pragma once
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include "cli_args.h"
#include "window/bench.h"
#include "window/presenter.h"
#include "window/soak.h"

namespace tp3w {

using tp3cli::UsageError;

struct ResizeAt {
    int frame = 0;  // before this frame (0-based) is drawn
    int width = 0, height = 0;
};

struct Options {
    std::optional<std::pair<int, int>> size;  // window size in screen coordinates
    std::string stateIn;
    std::string keys;
    int frames = 0;          // 0: run until the window is closed
    std::string screenshot;  // written after the last frame
    std::string shaderDir;   // GLSL sources for key v
    bool validate = false;
    std::string device;
    tp3::Shading shading = tp3::Shading::Hybrid;
    bool pipelineCache = true;
    bool listDevices = false;
    bool help = false;
    PresentPath present = PresentPath::Auto;
    // --max-fps N; 0 is unpaced. Unset: the monitor's refresh rate, or unpaced with --frames
    // (window/pacing.h).
    std::optional<int> maxFps;
    BenchOptions bench;  // --bench and its options (window/bench.h)
    std::optional<ResizeAt> resizeAt;  // hidden: exercises resize handling in tests
    SoakOptions soak;                  // hidden: --soak, --seed, --report-memory (window/soak.h)
};

extern const char* const kUsage;
// The --help text (options; the caller appends the key table).
extern const char* const kHelp;

// Throws UsageError naming the option.
Options parseOptions(int argc, char** argv);

}  // namespace tp3w
