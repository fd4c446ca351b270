// tp3's command line: what to open, which inputs to apply first, and the test aids (--frames,
// --screenshot, the hidden --resize-at).
#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include "cli_args.h"
#include "window/presenter.h"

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
    std::string frameLog;    // --frame-log FILE: one line per presented frame (window/frame_log.h)
    std::string shaderDir;   // GLSL sources for key v
    bool validate = false;
    std::string device;
    tp3::Shading shading = tp3::Shading::Hybrid;
    tp3::WireframeStyle wireframe = tp3::WireframeStyle::Auto;  // --wireframe
    std::optional<bool> lambertByDerivatives;  // --lambert; unset: the state file's
    bool pipelineCache = true;
    bool listDevices = false;
    PresentPath present = PresentPath::Auto;
    // --max-fps N; 0 is unpaced. Unset: the monitor's refresh rate, or unpaced with --frames
    // (window/pacing.h).
    std::optional<int> maxFps;
    std::optional<ResizeAt> resizeAt;  // hidden: exercises resize handling in tests
    std::optional<int> maxVariants;    // hidden: hybrid's variant bound (measuring what it costs)
};

// Options that a program built on the window declares beside the window's own, at the places
// its help shows them (tools/tp3_window.cpp: the bench's and the soak's); each may be empty.
struct MoreOptions {
    std::function<void(tp3cli::OptionReader&)> afterPacing;  // after --max-fps, in the usage
    std::function<void(tp3cli::OptionReader&)> testAids;     // the help's "Test aids"
    std::function<void(tp3cli::OptionReader&)> hidden;       // neither in the usage nor the help
};

// The command line, each option declared once (tools/cli_args.h): parsing it fills o (and
// whatever `more` declares).
std::unique_ptr<tp3cli::OptionReader> optionReader(Options& o, const MoreOptions& more = {});
// After parsing, the defaults that depend on other options: --screenshot sets the frames to 1
// when they are still 0 (no --frames, nor a default the program set before this call), the
// shaders are the source tree's.
void finishOptions(Options& o);

}  // namespace tp3w
